// A static frame is not blurred: bit-identical to the same passes without
// blur, the blur says it did not run, and no velocity target is allocated;
// the first moving frame after static ones is blurred (it differs from the
// sharp frame). The blur pass on its own over VTK's passes, and the
// pipeline with forward and with deferred lighting. When only props the
// G-buffer cannot hold move, GetBlurApplied() is false; without a delegate
// the blur pass clears its viewport.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredFrameReport.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPipeline.h"
#include "vtkLODActor.h"
#include "vtkPointGaussianMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkSphereSource.h"

int TestMotionBlurStatic(int, char*[])
{
  vtkGBufferTest::Checker check;
  // 0: the blur pass on its own over VTK's passes; 1: the pipeline over
  // VTK's forward lighting (lighting off); 2: the pipeline with deferred
  // lighting.
  for (int variant = 0; variant < 3; ++variant)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
    vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
    vtkSmartPointer<vtkRenderPass> sharp;
    vtkSmartPointer<vtkRenderPass> blurred;
    vtkRadiusMotionBlurPass* blur = nullptr;
    vtkDeferredPipeline* pipeline = nullptr;
    if (variant == 0)
    {
      sharp = vtkSmartPointer<vtkRenderStepsPass>::New();
      auto pass = vtkSmartPointer<vtkRadiusMotionBlurPass>::New();
      pass->SetDelegatePass(sharp);
      blur = pass;
      blurred = pass;
    }
    else
    {
      auto plain = vtkSmartPointer<vtkDeferredPipeline>::New();
      auto withBlur = vtkSmartPointer<vtkDeferredPipeline>::New();
      for (vtkDeferredPipeline* p : { plain.Get(), withBlur.Get() })
      {
        p->SetLighting(variant != 1);
        p->SetMaximumForwardLights(0);
      }
      withBlur->MotionBlurOn();
      blur = withBlur->GetMotionBlurPass();
      pipeline = withBlur;
      sharp = plain;
      blurred = withBlur;
    }
    const char* name =
      variant == 0 ? "VTK" : (variant == 1 ? "pipeline, forward" : "pipeline, deferred");
    auto velocityAllocated = [&]()
    {
      vtkGBufferPass* gbuffer = pipeline ? pipeline->GetGBufferPass() : blur->GetGBufferPass();
      return gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY) != nullptr;
    };
    auto blurApplied = [&]()
    {
      if (!pipeline)
      {
        return blur->GetBlurApplied();
      }
      vtkDeferredFrameReport* report = pipeline->GetFrameReport();
      return report->GetStageRan(report->FindStage("Motion blur")) && blur->GetBlurApplied();
    };

    renderer->SetPass(sharp);
    window->Render();
    const std::vector<unsigned char> alone = vtkDeferredLightingTest::Capture(window);
    renderer->SetPass(blurred);
    window->Render(); // first frame: nothing to compare with, no motion
    check(!blurApplied(), "first frame not blurred");
    window->Render();
    const std::vector<unsigned char> still = vtkDeferredLightingTest::Capture(window);
    check(!blurApplied(), "static frame not blurred");
    int stillDiffering = 0;
    const int stillWorst = vtkMotionBlurTest::MaxDifference(alone, still, &stillDiffering);
    if (stillWorst != 0)
    {
      std::printf(
        "%s: static frame differs by up to %d in %d values\n", name, stillWorst, stillDiffering);
    }
    check(stillWorst == 0, "static frame bit-identical to the same passes without blur");
    check(!velocityAllocated(), "a static scene has no velocity target");
    if (pipeline)
    {
      check(!pipeline->GetFrameReport()->HasChannel(vtkGBufferPass::VELOCITY),
        "the report lists no velocity on a static scene");
    }
    else
    {
      // The own G-buffer skips static frames but its tracker counts them;
      // the moving frame below then still gets its velocity (it is blurred).
      vtkDeferredMotionTracker* tracker = blur->GetGBufferPass()->GetMotionTracker();
      const vtkTypeUInt64 frames = tracker->GetFrameCount();
      const vtkTypeUInt64 drawn = blur->GetGBufferPass()->GetFrameCount();
      window->Render();
      check(
        tracker->GetFrameCount() == frames + 1 && blur->GetGBufferPass()->GetFrameCount() == drawn,
        "a static frame is counted by the tracker, not drawn");
    }
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
    check(blurApplied(), "moving frame blurred");
    check(velocityAllocated(), "a moving frame has velocity");
    renderer->SetPass(sharp);
    window->Render();
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), moving, &differing);
    check(differing > 100, "the first moving frame differs from its sharp picture");
    std::printf("%s: static identical, moving frame blurred (%d values differ)\n", name, differing);
    renderer->SetPass(blurred);
    window->Render(); // static again: velocity kept for a few frames, then given back
    check(
      !blurApplied() && velocityAllocated(), "static again: no blur, velocity kept over a pause");
    for (int frame = 1; frame < 8; ++frame)
    {
      window->Render();
    }
    check(!blurApplied(), "still for 8 frames: no blur");
    if (pipeline)
    {
      check(
        !velocityAllocated() && !pipeline->GetFrameReport()->HasChannel(vtkGBufferPass::VELOCITY),
        "still for 8 frames: the velocity target is released");
    }
    // Moving again: velocity at once, and the first frame is blurred (the
    // drawn parts' matrices were kept over the still frames).
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    check(blurApplied() && velocityAllocated(), "moving again: velocity and the frame blurred");
    blurred->ReleaseGraphicsResources(window);
    sharp->ReleaseGraphicsResources(window);
  }

  // A vtkLODActor draws through an actor of its own, which the G-buffer sees
  // only in its draws: that actor keeps its entry over the still frames
  // without velocity, so the first frame the LOD actor moves again is
  // blurred.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 2.0, nullptr);
    vtkNew<vtkLODActor> actor;
    actor->SetMapper(square->GetMapper());
    renderer->AddActor(actor);
    vtkNew<vtkDeferredPipeline> sharp;
    vtkNew<vtkDeferredPipeline> pipeline;
    sharp->SetMaximumForwardLights(0);
    pipeline->SetMaximumForwardLights(0);
    pipeline->MotionBlurOn();
    renderer->SetPass(pipeline);
    window->Render();
    actor->AddPosition(0.3, 0, 0);
    window->Render(); // moving: drawn with velocity
    for (int frame = 0; frame < 10; ++frame)
    {
      window->Render(); // still: velocity given back after 8
    }
    check(!pipeline->GetFrameReport()->HasChannel(vtkGBufferPass::VELOCITY),
      "LOD actor still: no velocity");
    actor->AddPosition(0.3, 0, 0);
    window->Render();
    const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Motion blur")), "the LOD actor's move is blurred");
    renderer->SetPass(sharp);
    window->Render();
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), moving, &differing);
    check(differing > 100, "the LOD actor's first moving frame differs from its sharp picture");
    std::printf("LOD actor: first moving frame after still ones, %d values blurred\n", differing);
    pipeline->ReleaseGraphicsResources(window);
    sharp->ReleaseGraphicsResources(window);
  }

  // Only forward props move (emissive splats, which no G-buffer holds):
  // nothing is blurred, and GetBlurApplied() says so.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
    vtkNew<vtkSphereSource> ball;
    vtkNew<vtkPointGaussianMapper> glowMapper;
    glowMapper->SetInputConnection(ball->GetOutputPort());
    glowMapper->SetScaleFactor(0.1);
    glowMapper->EmissiveOn();
    vtkNew<vtkActor> glow;
    glow->SetMapper(glowMapper);
    renderer->AddActor(glow);
    renderer->ResetCamera();
    vtkNew<vtkRadiusMotionBlurPass> blur;
    vtkNew<vtkRenderStepsPass> steps;
    blur->SetDelegatePass(steps);
    renderer->SetPass(blur);
    window->Render();
    glow->SetPosition(0.3, 0, 0);
    window->Render();
    check(!blur->GetBlurApplied(), "forward props alone moving: no blur applied");
    renderer->GetActiveCamera()->Azimuth(10);
    window->Render();
    check(!blur->GetBlurApplied(), "a moving camera over forward props alone: no blur applied");
    blur->ReleaseGraphicsResources(window);

    // Without a delegate the viewport is cleared, not left with the last frame.
    vtkNew<vtkRadiusMotionBlurPass> empty;
    renderer->SetBackground(0.2, 0.4, 0.6);
    renderer->SetPass(empty);
    empty->GlobalWarningDisplayOff(); // (it warns that there is nothing to blur)
    window->Render();
    empty->GlobalWarningDisplayOn();
    const std::vector<unsigned char> cleared = vtkDeferredLightingTest::Capture(window);
    bool background = true;
    for (size_t k = 0; k + 2 < cleared.size(); k += 3)
    {
      background = background && std::abs(int(cleared[k]) - 51) <= 1 &&
        std::abs(int(cleared[k + 1]) - 102) <= 1 && std::abs(int(cleared[k + 2]) - 153) <= 1;
    }
    check(background, "a blur pass without a delegate leaves the background, no stale frame");
  }

  // Translucent props appear on still frames as on moving ones with motion
  // blur on (an earlier blur pass switched its lighting delegate's
  // DrawNonOpaqueProps off and on, so they showed on moving frames only).
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
    vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->MotionBlurOn();
    renderer->SetPass(pipeline);
    scene.Cube->GetProperty()->SetOpacity(1.0);
    window->Render();
    window->Render();
    const std::vector<unsigned char> opaque = vtkDeferredLightingTest::Capture(window);
    scene.Cube->GetProperty()->SetOpacity(0.4);
    int changed[2] = { 0, 0 };
    for (int frame = 0; frame < 2; ++frame) // a still frame, then a moving one
    {
      if (frame == 1)
      {
        scene.Isosurface->RotateZ(3.0);
      }
      window->Render();
      vtkMotionBlurTest::MaxDifference(
        opaque, vtkDeferredLightingTest::Capture(window), &changed[frame]);
    }
    std::printf("a translucent cube with motion blur on: %d values change on a still frame, %d on "
                "a moving one\n",
      changed[0], changed[1]);
    check(changed[0] > 300, "the translucent cube shows on a still frame");
    check(changed[1] > 300, "and on a moving one");
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
