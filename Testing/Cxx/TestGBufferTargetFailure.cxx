// A frame whose G-buffer cannot be made (here: a render state whose
// framebuffer is larger than GL's texture limit) changes nothing: the
// G-buffer reports no size (readers skip it rather than read last frame's
// textures), the motion tracker does not advance, one warning is printed
// (not one a frame), no GL error is left, and the next frame that fits draws
// normally, its velocity measured from the last frame drawn.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredTestOutput.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderState.h"

int TestGBufferTargetFailure(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 2, renderer);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  pipeline->MotionBlurOn();
  pipeline->AntiAliasingOn();
  renderer->SetPass(pipeline);
  for (int frame = 0; frame < 3; ++frame)
  {
    square->AddPosition(0.1, 0, 0);
    window->Render();
  }
  vtkGBufferPass* gbuffer = pipeline->GetGBufferPass();
  const vtkTypeUInt64 trackerFrames = gbuffer->GetMotionTracker()->GetFrameCount();
  const vtkTypeUInt64 gbufferFrames = gbuffer->GetFrameCount();
  check(gbuffer->GetWidth() == 160 && gbuffer->GetHeight() == 120, "a normal frame's size");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error before");
  output->Clear();

  // A frame too large for any texture of this GL.
  window->MakeCurrent();
  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  vtkNew<vtkOpenGLFramebufferObject> huge;
  huge->SetContext(vtkOpenGLRenderWindow::SafeDownCast(window));
  huge->Resize(maxTexture + 1, 8); // only its size: nothing is allocated
  vtkRenderState state(renderer);
  state.SetFrameBuffer(huge);
  state.SetPropArrayAndCount(nullptr, 0);
  square->AddPosition(5.0, 0, 0); // motion the tracker must not take in
  for (int frame = 0; frame < 3; ++frame)
  {
    pipeline->Render(&state);
  }
  std::printf("after the failed frames: size %dx%d, tracker frames %llu (before %llu), "
              "warnings %d, errors %d, last \"%s\"\n",
    gbuffer->GetWidth(), gbuffer->GetHeight(),
    static_cast<unsigned long long>(gbuffer->GetMotionTracker()->GetFrameCount()),
    static_cast<unsigned long long>(trackerFrames), output->Warnings, output->Errors,
    output->Last.c_str());
  check(gbuffer->GetWidth() == 0 && gbuffer->GetHeight() == 0,
    "a G-buffer that could not be made has no size (readers skip it)");
  check(gbuffer->GetMotionTracker()->GetFrameCount() == trackerFrames,
    "the tracker did not advance on frames not drawn");
  check(gbuffer->GetFrameCount() == gbufferFrames, "the frames not drawn are not counted");
  check(
    output->Warnings == 1 && output->Errors == 0, "one warning for three failed frames, no error");
  check(output->Last.find("cannot be made") != std::string::npos, "the warning says why");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error after the failed frames");
  vtkNew<vtkImageData> image;
  output->Clear();
  check(!gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, image) && output->Warnings == 1,
    "last frame's channels are not read back as this frame's (a warning says so)");

  // The next frame that fits draws, with the motion since the last frame
  // drawn: the square is now 0.1 units right of where it was drawn (had the
  // failed frames advanced the tracker, it would be 4.9 units left).
  square->AddPosition(-4.9, 0, 0);
  output->Clear();
  window->Render();
  check(gbuffer->GetWidth() == 160 && gbuffer->GetHeight() == 120, "the next frame has its size");
  check(gbuffer->GetMotionTracker()->GetFrameCount() == trackerFrames + 1,
    "the tracker advanced by one frame");
  const double expected = 0.1 * vtkGBufferTest::PixelsPerUnit(renderer, 10);
  double fastest = 0.0;
  vtkNew<vtkImageData> velocity;
  if (check(gbuffer->ReadChannel(vtkGBufferPass::VELOCITY, velocity), "velocity read back"))
  {
    vtkDataArray* v = velocity->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      fastest = std::max(fastest, std::abs(v->GetComponent(i, 0)));
    }
  }
  std::printf("velocity after the failed frames: %g px (expected %g)\n", fastest, expected);
  check(std::abs(fastest - expected) < 0.01, "velocity is measured from the last frame drawn");
  check(output->Warnings == 0 && output->Errors == 0, "the frame that fits is quiet");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error at the end");

  // A new failure warns again.
  output->Clear();
  pipeline->Render(&state);
  check(output->Warnings == 1, "a failure after a good frame warns again");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
