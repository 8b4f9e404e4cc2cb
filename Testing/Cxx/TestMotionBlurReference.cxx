// Motion blur against accumulated subframes (256, stratified over the
// shutter) on a model turning 20 degrees a frame and a camera orbiting 8
// degrees a frame. Every method (CAMERA_ONLY on the orbit only) must come
// 10 % closer to the temporal integral than the sharp frame. Measured when
// this was written (RMSE / sharp frame's): turning model RADIUS 0.79,
// RECONSTRUCTION 0.64; orbit RADIUS 0.86, CAMERA_ONLY 0.70, RECONSTRUCTION
// 0.85. (RADIUS with the notes' plain average was farther than the sharp
// frame on the orbit.)
#include "vtkMotionBlurTestUtilities.h"

#include "vtkReferenceMotionBlur.h"

int TestMotionBlurReference(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (int orbit = 0; orbit < 2; ++orbit)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 140);
    vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
    vtkNew<vtkCamera> start;
    start->DeepCopy(renderer->GetActiveCamera());
    auto setTime = [&](double t) {
      if (orbit)
      {
        renderer->GetActiveCamera()->DeepCopy(start);
        renderer->GetActiveCamera()->Azimuth(8.0 * t);
      }
      else
      {
        scene.Isosurface->SetOrientation(0, 0, 20.0 * t);
      }
      renderer->ResetCameraClippingRange();
    };
    vtkNew<vtkDeferredLightingPass> lighting;
    renderer->SetPass(lighting);
    const double shutter = 0.5;
    const std::vector<float> reference =
      vtkReferenceMotionBlur::Accumulate(window, setTime, shutter, 256);
    setTime(1.0);
    window->Render();
    const double sharp = vtkReferenceMotionBlur::RMSE(reference, vtkReferenceMotionBlur::Capture(window));
    for (int method = 0; method < 3; ++method)
    {
      if (method == vtkRadiusMotionBlurPass::CAMERA_ONLY && !orbit)
      {
        continue; // camera motion only: nothing to reproduce for a turning model
      }
      vtkNew<vtkRadiusMotionBlurPass> blur;
      blur->SetDelegatePass(lighting);
      blur->SetMethod(method);
      blur->SetShutter(shutter);
      renderer->SetPass(blur);
      setTime(0.0);
      window->Render();
      setTime(1.0);
      window->Render();
      const double error =
        vtkReferenceMotionBlur::RMSE(reference, vtkReferenceMotionBlur::Capture(window));
      std::printf("%s, method %d: RMSE %.4f against accumulation (sharp frame %.4f)\n",
        orbit ? "camera orbit" : "turning model", method, error, sharp);
      check(blur->GetBlurApplied(), "blur applied");
      check(std::isfinite(error), "finite picture");
      check(error < 0.9 * sharp, "closer to the temporal integral than the sharp frame");
      renderer->SetPass(lighting);
      blur->SetDelegatePass(nullptr);
      blur->ReleaseGraphicsResources(window);
    }
    lighting->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
