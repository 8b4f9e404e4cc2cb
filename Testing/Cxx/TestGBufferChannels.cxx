// Only requested channels are allocated and written; targets follow the
// viewport size; ReleaseGraphicsResources frees everything.
#include "vtkGBufferTestUtilities.h"

#include "vtkProperty.h"
#include "vtkTextureObject.h"

int TestGBufferChannels(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 120, 90);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  vtkSmartPointer<vtkActor> square = vtkGBufferTest::MakeSquare(0, 0, 0, 4.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  renderer->SetPass(gbuffer);

  // VTK's default property has no ambient term: the ambient target is left
  // out, and reads back as zero.
  window->Render();
  check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 0) != nullptr, "albedo allocated");
  check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 1) == nullptr &&
      gbuffer->GetAmbientLeftOut(),
    "ambient left out without an ambient term");
  const auto ambientRange = [&](double range[2])
  {
    vtkNew<vtkImageData> albedo;
    range[0] = range[1] = -1.0;
    vtkDataArray* ambient = gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, albedo)
      ? albedo->GetPointData()->GetArray("Ambient")
      : nullptr;
    if (ambient)
    {
      ambient->GetRange(range, 0);
    }
  };
  double range[2];
  ambientRange(range);
  check(range[0] == 0.0 && range[1] == 0.0, "the left-out ambient reads back as zero");
  // An ambient coefficient, and edges (VTK colours them through the ambient
  // term), each bring it back; the mapper shaders then write it.
  for (int kind = 0; kind < 2; ++kind)
  {
    square->GetProperty()->SetAmbient(kind == 0 ? 0.5 : 0.0);
    square->GetProperty()->SetEdgeVisibility(kind == 1);
    square->GetProperty()->SetEdgeColor(1.0, 1.0, 0.0);
    window->Render();
    check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 1) != nullptr &&
        !gbuffer->GetAmbientLeftOut(),
      kind == 0 ? "ambient allocated with an ambient coefficient" : "ambient allocated with edges");
    ambientRange(range);
    check(range[1] > 0.0, "and written");
  }
  square->GetProperty()->SetEdgeVisibility(false);
  window->Render();
  check(gbuffer->GetAmbientLeftOut(), "left out again without");
  for (int c : { vtkGBufferPass::NORMAL, vtkGBufferPass::DEPTH, vtkGBufferPass::MATERIAL,
         vtkGBufferPass::VELOCITY })
  {
    check(gbuffer->GetChannelTexture(c) == nullptr, "unrequested channel not allocated");
  }
  check(gbuffer->GetDepthTexture() != nullptr, "depth attachment always allocated");
  check(gbuffer->GetNumberOfGBufferDraws() > 0, "geometry drawn into the G-buffer");

  // Requesting a channel allocates it at the next frame; the mapper shaders
  // are rebuilt to write it.
  gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
  window->Render();
  vtkTextureObject* velocity = gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY);
  check(velocity != nullptr, "requested velocity allocated");
  check(velocity && velocity->GetWidth() == 120 && velocity->GetHeight() == 90,
    "velocity sized to the viewport");
  vtkNew<vtkImageData> image;
  check(gbuffer->ReadChannel(vtkGBufferPass::VELOCITY, image), "velocity reads back");

  // Resize: every target follows.
  window->SetSize(101, 77);
  window->Render();
  check(gbuffer->GetWidth() == 101 && gbuffer->GetHeight() == 77, "G-buffer follows resize");
  check(gbuffer->GetDepthTexture()->GetWidth() == 101, "depth follows resize");
  velocity = gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY);
  check(velocity && velocity->GetWidth() == 101 && velocity->GetHeight() == 77,
    "velocity follows resize (odd size)");

  // Dropping channels frees them; with the display off nothing but depth.
  gbuffer->SetChannels(0);
  gbuffer->DisplayEnabledOff();
  window->Render();
  for (int c = 0; c < vtkGBufferPass::NUMBER_OF_CHANNELS; ++c)
  {
    check(gbuffer->GetChannelTexture(c) == nullptr, "no channel allocated when none requested");
  }
  check(gbuffer->GetDepthTexture() != nullptr, "depth kept for the depth test");

  // A pass that never had a colour channel: a depth-only G-buffer from the
  // first frame on (an incomplete framebuffer would print an error).
  vtkNew<vtkGBufferPass> depthOnly;
  depthOnly->SetChannels(0);
  depthOnly->DisplayEnabledOff();
  renderer->SetPass(depthOnly);
  window->Render();
  check(depthOnly->GetNumberOfGBufferDraws() > 0, "depth-only G-buffer drawn");
  depthOnly->ReleaseGraphicsResources(window);
  renderer->SetPass(gbuffer);

  gbuffer->ReleaseGraphicsResources(window);
  check(gbuffer->GetFramebuffer() == nullptr && gbuffer->GetDepthTexture() == nullptr,
    "ReleaseGraphicsResources frees the G-buffer");
  // Rendering again after a release recreates what is needed.
  gbuffer->DisplayEnabledOn();
  window->Render();
  check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO) != nullptr, "recreated after release");
  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
