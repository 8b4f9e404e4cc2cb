// Bad input gets a warning and a safe value, never a crash: unknown channel
// numbers, reading a channel that was not rendered, an empty viewport, and a
// 1x1 window.
#include "vtkGBufferTestUtilities.h"

#include "vtkTestErrorObserver.h"

int TestGBufferBadInput(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkGBufferPass> gbuffer;
  vtkNew<vtkTest::ErrorObserver> warnings;
  gbuffer->AddObserver(vtkCommand::WarningEvent, warnings);

  gbuffer->RequestChannel(42);
  check(warnings->GetWarning() != 0, "RequestChannel(42) warns");
  check(gbuffer->GetChannels() == vtkGBufferPass::GetChannelBit(vtkGBufferPass::ALBEDO),
    "an unknown channel is not requested");
  warnings->Clear();
  gbuffer->SetDisplayChannel(-1);
  check(warnings->GetWarning() != 0, "SetDisplayChannel(-1) warns");
  check(gbuffer->GetDisplayChannel() == vtkGBufferPass::ALBEDO, "display channel kept");
  warnings->Clear();
  gbuffer->SetChannels(0xff);
  check(warnings->GetWarning() != 0, "SetChannels with unknown bits warns");
  check(gbuffer->GetChannels() == 0x1f, "unknown bits dropped");
  gbuffer->SetChannels(vtkGBufferPass::GetChannelBit(vtkGBufferPass::ALBEDO));
  gbuffer->SetVelocityDisplayScale(-5.0);
  check(gbuffer->GetVelocityDisplayScale() > 0.0, "velocity display scale clamped");
  check(std::string(vtkGBufferPass::GetChannelName(9)) == "Unknown", "unknown channel name");

  vtkNew<vtkImageData> image;
  warnings->Clear();
  check(!gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, image), "nothing to read before rendering");
  check(warnings->GetWarning() != 0, "reading before rendering warns");

  // A 1x1 window renders and reads back finite values.
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 1, 1);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 4.0, renderer);
  gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
  gbuffer->RequestChannel(vtkGBufferPass::NORMAL);
  gbuffer->RequestChannel(vtkGBufferPass::DEPTH);
  gbuffer->RequestChannel(vtkGBufferPass::MATERIAL);
  renderer->SetPass(gbuffer);
  window->Render();
  square->AddPosition(0.1, 0, 0);
  window->Render();
  bool finite = true;
  for (int c = 0; c < vtkGBufferPass::NUMBER_OF_CHANNELS; ++c)
  {
    check(gbuffer->ReadChannel(c, image), "1x1 window: channel reads back");
    check(image->GetNumberOfPoints() == 1, "1x1 window: one pixel");
    vtkDataArray* values = image->GetPointData()->GetScalars();
    for (int i = 0; i < values->GetNumberOfComponents(); ++i)
    {
      finite = finite && std::isfinite(values->GetComponent(0, i));
    }
  }
  check(finite, "1x1 window: finite values");

  warnings->Clear();
  check(!gbuffer->ReadChannel(99, image), "unknown channel is not read");
  check(warnings->GetWarning() != 0, "reading an unknown channel warns");

  // An empty viewport: a warning, nothing drawn, no crash.
  window->SetSize(64, 48);
  renderer->SetViewport(0.5, 0.5, 0.5, 0.9);
  warnings->Clear();
  window->Render();
  check(warnings->GetWarning() != 0, "an empty viewport warns");

  // A channel that was not requested is not read.
  vtkNew<vtkGBufferPass> albedoOnly;
  albedoOnly->AddObserver(vtkCommand::WarningEvent, warnings);
  renderer->SetViewport(0, 0, 1, 1);
  renderer->SetPass(albedoOnly);
  window->Render();
  warnings->Clear();
  check(!albedoOnly->ReadChannel(vtkGBufferPass::VELOCITY, image), "unrequested channel not read");
  check(warnings->GetWarning() != 0, "reading an unrequested channel warns");

  gbuffer->ReleaseGraphicsResources(window);
  albedoOnly->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
