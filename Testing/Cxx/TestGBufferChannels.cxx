// Only requested channels are allocated and written; targets follow the
// viewport size; ReleaseGraphicsResources frees everything.
#include "vtkGBufferTestUtilities.h"

#include "vtkTextureObject.h"

int TestGBufferChannels(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 120, 90);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  vtkGBufferTest::MakeSquare(0, 0, 0, 4.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  renderer->SetPass(gbuffer);

  window->Render();
  check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 0) != nullptr, "albedo allocated");
  check(gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 1) != nullptr, "ambient allocated");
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
