// A static frame is not blurred: the delegate draws straight into the
// target, bit-identical to the delegate alone, and the pass says it did not
// run; a moving frame is blurred. With a plain VTK delegate and with the
// deferred lighting pass.
#include "vtkMotionBlurTestUtilities.h"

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
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(still, moving, &differing);
    check(blur->GetBlurApplied(), "moving frame blurred");
    check(differing > 100, "the moving frame changed");
    std::printf("%s delegate: static identical, moving frame blurred (%d values differ)\n",
      lightingDelegate ? "lighting" : "VTK", differing);
    blur->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
