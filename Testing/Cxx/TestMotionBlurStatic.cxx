// A static frame is not blurred: the delegate draws straight into the
// target, bit-identical to the delegate alone, the pass says it did not
// run, and no velocity target is allocated; the first moving frame after
// static ones is blurred (it differs from the delegate's sharp frame). With
// a plain VTK delegate and with the deferred lighting pass.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkLODActor.h"
#include "vtkRenderStepsPass.h"

int TestMotionBlurStatic(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (int lightingDelegate = 0; lightingDelegate < 2; ++lightingDelegate)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
    vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
    vtkSmartPointer<vtkRenderPass> delegate;
    if (lightingDelegate)
    {
      delegate = vtkSmartPointer<vtkDeferredLightingPass>::New();
    }
    else
    {
      delegate = vtkSmartPointer<vtkRenderStepsPass>::New();
    }
    vtkNew<vtkRadiusMotionBlurPass> blur;
    blur->SetDelegatePass(delegate);

    renderer->SetPass(delegate);
    window->Render();
    const std::vector<unsigned char> alone = vtkDeferredLightingTest::Capture(window);
    renderer->SetPass(blur);
    window->Render(); // first frame: nothing to compare with, no motion
    check(!blur->GetBlurApplied(), "first frame not blurred");
    window->Render();
    const std::vector<unsigned char> still = vtkDeferredLightingTest::Capture(window);
    check(!blur->GetBlurApplied(), "static frame not blurred");
    check(vtkMotionBlurTest::MaxDifference(alone, still) == 0,
      "static frame bit-identical to the delegate alone");
    vtkGBufferPass* gbuffer = lightingDelegate
      ? vtkDeferredLightingPass::SafeDownCast(delegate)->GetGBufferPass()
      : blur->GetGBufferPass();
    check(!gbuffer->HasChannel(vtkGBufferPass::VELOCITY) &&
        !gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY),
      "a static scene has no velocity target");

    if (!lightingDelegate)
    {
      // The own G-buffer skips static frames but keeps counting them; the
      // moving frame below then still gets its velocity (it is blurred).
      const vtkTypeUInt64 frames = blur->GetGBufferPass()->GetFrameCount();
      window->Render();
      check(blur->GetGBufferPass()->GetFrameCount() == frames + 1,
        "a static frame is counted by the own G-buffer");
    }
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
    check(blur->GetBlurApplied(), "moving frame blurred");
    check(gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY) != nullptr,
      "a moving frame has velocity");
    renderer->SetPass(delegate);
    window->Render();
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), moving, &differing);
    check(differing > 100, "the first moving frame differs from its sharp picture");
    std::printf("%s delegate: static identical, moving frame blurred (%d values differ)\n",
      lightingDelegate ? "lighting" : "VTK", differing);
    renderer->SetPass(blur);
    window->Render(); // static again: velocity kept for a few frames, then given back
    check(!blur->GetBlurApplied() && gbuffer->HasChannel(vtkGBufferPass::VELOCITY),
      "static again: no blur, velocity kept over a pause");
    for (int frame = 1; frame < 8; ++frame)
    {
      window->Render();
    }
    check(!blur->GetBlurApplied() && !gbuffer->HasChannel(vtkGBufferPass::VELOCITY),
      "still for 8 frames: no velocity written");
    if (lightingDelegate)
    {
      // (An own G-buffer is not drawn on static frames, so it frees the
      // target when it is next drawn.)
      check(!gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY),
        "static again: the lighting pass's G-buffer released its velocity target");
    }
    // Moving again: velocity at once, and the first frame is blurred (the
    // drawn parts' matrices were kept over the still frames).
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    check(blur->GetBlurApplied() && gbuffer->HasChannel(vtkGBufferPass::VELOCITY),
      "moving again: velocity requested and the frame blurred");
    // A pass that stops being used gives back what it asked for.
    blur->SetDelegatePass(nullptr);
    check(!gbuffer->HasChannel(vtkGBufferPass::VELOCITY), "a detached pass gives velocity back");
    blur->ReleaseGraphicsResources(window);
    delegate->ReleaseGraphicsResources(window);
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
    vtkNew<vtkDeferredLightingPass> lighting;
    vtkNew<vtkRadiusMotionBlurPass> blur;
    blur->SetDelegatePass(lighting);
    renderer->SetPass(blur);
    window->Render();
    actor->AddPosition(0.3, 0, 0);
    window->Render(); // moving: drawn with velocity
    for (int frame = 0; frame < 10; ++frame)
    {
      window->Render(); // still: velocity given back after 8
    }
    check(!lighting->GetGBufferPass()->HasChannel(vtkGBufferPass::VELOCITY),
      "LOD actor still: no velocity");
    actor->AddPosition(0.3, 0, 0);
    window->Render();
    const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
    check(blur->GetBlurApplied(), "the LOD actor's move is blurred");
    renderer->SetPass(lighting);
    window->Render();
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), moving, &differing);
    check(differing > 100, "the LOD actor's first moving frame differs from its sharp picture");
    std::printf("LOD actor: first moving frame after still ones, %d values blurred\n", differing);
    blur->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
