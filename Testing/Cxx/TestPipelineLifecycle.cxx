// Resource-life bugs a review found in the pipeline, each checked here:
// 1. Subframes average on still frames too: after the velocity's 8-frame
//    hysteresis the pipeline released the blur stage every still frame,
//    which reset the subframe accumulator (and reallocated it): with
//    SetSubFrames(4) and a colour changing each render, every output frame
//    showed the raw colour, not the average.
// 2. The volume front is released with the pipeline
//    (ReleaseGraphicsResources held 360,000 bytes of it before).
// 3. SSAO's sampling before any occlusion was computed dereferenced a null
//    texture (SetSampleShaderParameters, a backdoor the lighting called).
//    Its replacement, the "ao" product the frame graph hands on, is null
//    until an occlusion is computed, and for any other G-buffer.
// 4. The held props' bounds read after a frame skip a prop deleted since
//    (raw pointers kept across frames; AddressSanitizer sees the old read).
// 5. One pipeline on renderers in two windows: the first window went black
//    from its second frame (FRAMEBUFFER_INCOMPLETE_ATTACHMENT, a GL error):
//    the stages shared by the renderers kept textures of the other context.
#include "vtkDeferredPropCompositor.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDeferredPipeline.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

int TestPipelineLifecycle(int, char*[])
{
  vtkGBufferTest::Checker check;

  // 1. Subframes on still frames.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 120, 90);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 20, renderer);
    square->GetProperty()->LightingOff();
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->MotionBlurOn();
    pipeline->GetMotionBlurPass()->SetSubFrames(4);
    renderer->SetPass(pipeline);
    int lastGrey = -1;
    int raw = 0, averaged = 0;
    for (int render = 0; render < 48; ++render)
    {
      const double v = (render % 2) ? 1.0 : 0.0; // black, white, black, white: average 0.5
      square->GetProperty()->SetColor(v, v, v);
      window->Render();
      if (render >= 24 && render % 4 == 3) // output frames, well after the hysteresis
      {
        const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(window);
        lastGrey = picture[3 * (45 * 120 + 60)];
        (lastGrey == 0 || lastGrey == 255 ? raw : averaged) += 1;
      }
    }
    std::printf("subframes on still frames: centre %d/255 at the last output frame; %d output "
                "frames averaged, %d raw\n",
      lastGrey, averaged, raw);
    check(raw == 0 && std::abs(lastGrey - 128) <= 2,
      "still output frames show the average of their subframes");
    pipeline->ReleaseGraphicsResources(window);
  }

  // 2. The volume front, released with the pipeline.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 150, 100);
    renderer->AddVolume(vtkDeferredTest::WaveletVolume(0.5));
    renderer->ResetCamera();
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    renderer->SetPass(pipeline);
    window->Render();
    const vtkTypeInt64 before = pipeline->GetVolumeFront()->GetAllocatedBytes();
    pipeline->ReleaseGraphicsResources(window);
    const vtkTypeInt64 after = pipeline->GetVolumeFront()->GetAllocatedBytes();
    std::printf("volume front: %lld bytes after a frame, %lld after the release\n",
      static_cast<long long>(before), static_cast<long long>(after));
    check(before > 0 && after == 0, "the volume front is released with the pipeline");

    // 3. SSAO's product before any occlusion: none.
    vtkNew<vtkDeferredSSAOPass> fresh;
    check(!fresh->HasAmbientOcclusion(pipeline->GetGBufferPass()) &&
        !fresh->HasAmbientOcclusion(nullptr),
      "no occlusion computed: no ao product");
    window->Render();
    vtkDeferredSSAOPass* ssao = pipeline->GetSSAOPass();
    check(ssao->HasAmbientOcclusion(pipeline->GetGBufferPass()),
      "a frame with SSAO: its G-buffer's ao product");
    check(!ssao->HasAmbientOcclusion(fresh->GetGBufferPass()), "and none for another G-buffer");
    pipeline->ReleaseGraphicsResources(window);
    check(!ssao->HasAmbientOcclusion(pipeline->GetGBufferPass()), "released: no ao product");
    check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  }

  // 4. Held props' bounds after one of them was deleted.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 120, 90);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    auto keep = vtkGBufferTest::MakeSquare(-2, 0, 0, 1, renderer);
    vtkSmartPointer<vtkActor> gone = vtkGBufferTest::MakeSquare(2, 0, 0, 1, renderer);
    vtkNew<vtkGBufferPass> gbuffer;
    renderer->SetPass(gbuffer);
    window->Render();
    double bounds[6];
    check(gbuffer->GetHeldPropBounds(bounds) && bounds[1] > 2.0, "both squares in the bounds");
    renderer->RemoveActor(gone);
    gone = nullptr; // deleted between frames
    const bool found = gbuffer->GetHeldPropBounds(bounds);
    std::printf("held bounds after a deletion: x from %g to %g\n", bounds[0], bounds[1]);
    check(found && bounds[1] < 0.0, "the deleted square is skipped, the kept one counted");
    gbuffer->ReleaseGraphicsResources(window);
  }

  // 5. One pipeline, renderers in two windows, every effect on. The dark
  // frames are what fails on the bug (4 of 8 with the fix taken out); its
  // GL errors (FRAMEBUFFER_INCOMPLETE_ATTACHMENT) show only with MESA_DEBUG=1,
  // since the pipeline clears GL errors before its frame: the error counts
  // below guard what glGetError and VTK's output window still see.
  {
    vtkNew<vtkDeferredTest::CountingOutputWindow> output;
    vtkDeferredTest::ScopedOutputWindow scopedOutput(output);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    pipeline->MotionBlurOn();
    pipeline->AntiAliasingOn();
    vtkNew<vtkRenderer> renderers[2];
    vtkSmartPointer<vtkRenderWindow> windows[2];
    for (int i = 0; i < 2; ++i)
    {
      windows[i] = vtkGBufferTest::MakeWindow(renderers[i], 120, 90);
      vtkGBufferTest::SetCamera(renderers[i], 0, 0, 10, 30, 1, 100);
      vtkGBufferTest::MakeSquare(0, 0, 0, 3, renderers[i]);
      renderers[i]->SetBackground(0.2, 0.3, 0.4);
      renderers[i]->SetPass(pipeline);
    }
    int dark = 0;
    int errors = 0;
    for (int frame = 0; frame < 4; ++frame)
    {
      for (int i = 0; i < 2; ++i)
      {
        renderers[i]->GetActiveCamera()->Azimuth(2.0); // moving: every stage runs
        windows[i]->Render();
        const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(windows[i]);
        const int centre = picture[3 * (45 * 120 + 60)] + picture[3 * (45 * 120 + 60) + 1];
        const int corner = picture[3 * (2 * 120 + 2) + 2]; // the background's blue
        dark += (centre < 40 || corner < 80) ? 1 : 0;
        errors += vtkDeferredTest::GLErrors(windows[i]);
      }
    }
    std::printf("one pipeline in two windows: %d of 8 frames dark, %d GL errors, %d VTK errors "
                "printed\n",
      dark, errors, output->Errors);
    check(dark == 0, "both windows show their square on its background, every frame");
    check(errors == 0 && output->Errors == 0, "no GL error, no error printed");
    for (int i = 0; i < 2; ++i)
    {
      pipeline->ReleaseGraphicsResources(windows[i]);
    }
  }
  return check.ExitCode();
}
