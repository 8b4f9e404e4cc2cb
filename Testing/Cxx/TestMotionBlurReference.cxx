// Motion blur against accumulated subframes (256, stratified over the
// shutter) on a model turning 20 degrees a frame, a camera orbiting 8
// degrees a frame, and a sphere crossing a checkered square fast. Every
// method (CAMERA_ONLY on the orbit only) must come 10 % closer to the
// temporal integral than the sharp frame, and COVERAGE closer than
// RECONSTRUCTION (by a quarter on the fast sphere, whose see-through edges
// RECONSTRUCTION leaves opaque). Measured when this was written (RMSE /
// sharp frame's, 200 x 140): turning model RADIUS 0.77, RECONSTRUCTION
// 0.64, COVERAGE 0.58; orbit RADIUS 0.86, CAMERA_ONLY 0.70, RECONSTRUCTION
// 0.85, COVERAGE 0.75; fast sphere RADIUS 0.67, RECONSTRUCTION 0.56,
// COVERAGE 0.34. (RADIUS with the notes' plain average was farther than the
// sharp frame on the orbit.)
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"

#include "vtkReferenceMotionBlur.h"
#include "vtkSphereSource.h"

int TestMotionBlurReference(int, char*[])
{
  vtkGBufferTest::Checker check;
  const char* names[3] = { "turning model", "camera orbit", "fast sphere" };
  for (int sceneIndex = 0; sceneIndex < 3; ++sceneIndex)
  {
    const bool orbit = sceneIndex == 1;
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 140);
    vtkDeferredDemo::Scene scene;
    vtkNew<vtkActor> ball;
    if (sceneIndex < 2)
    {
      scene = vtkDeferredDemo::AddScene(renderer);
    }
    else
    {
      vtkGBufferTest::SetCamera(renderer, 0, 0, 20.0, 30.0, 1.0, 100.0);
      auto square = vtkGBufferTest::MakeSquare(0, 0, -2.0, 20.0, renderer);
      square->SetTexture(vtkDeferredDemo::MakeCheckerTexture(16));
      vtkNew<vtkSphereSource> source;
      source->SetRadius(1.5);
      source->SetThetaResolution(32);
      source->SetPhiResolution(16);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      ball->SetMapper(mapper);
      ball->GetProperty()->SetColor(1.0, 0.55, 0.2);
      renderer->AddActor(ball);
    }
    vtkNew<vtkCamera> start;
    start->DeepCopy(renderer->GetActiveCamera());
    auto setTime = [&](double t) {
      if (sceneIndex == 2)
      {
        ball->SetPosition(-4.0 + 2.0 * t, 0, 1);
        return;
      }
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
    double reconstruction = 0.0;
    vtkNew<vtkDeferredLightingPass> lighting;
    renderer->SetPass(lighting);
    const double shutter = 0.5;
    const std::vector<float> reference =
      vtkReferenceMotionBlur::Accumulate(window, setTime, shutter, 256);
    setTime(1.0);
    window->Render();
    const double sharp = vtkReferenceMotionBlur::RMSE(reference, vtkReferenceMotionBlur::Capture(window));
    for (int method = 0; method <= vtkRadiusMotionBlurPass::COVERAGE; ++method)
    {
      if (method == vtkRadiusMotionBlurPass::CAMERA_ONLY && !orbit)
      {
        continue; // camera motion only: nothing to reproduce for a turning model
      }
      vtkNew<vtkDeferredPipeline> pipeline; // deferred lighting, as the reference
      pipeline->SetMaximumForwardLights(0);
      pipeline->MotionBlurOn();
      vtkRadiusMotionBlurPass* blur = pipeline->GetMotionBlurPass();
      blur->SetMethod(method);
      blur->SetShutter(shutter);
      renderer->SetPass(pipeline);
      setTime(0.0);
      window->Render();
      setTime(1.0);
      window->Render();
      const double error =
        vtkReferenceMotionBlur::RMSE(reference, vtkReferenceMotionBlur::Capture(window));
      std::printf("%s, method %d: RMSE %.4f against accumulation (sharp frame %.4f)\n",
        names[sceneIndex], method, error, sharp);
      if (method == vtkRadiusMotionBlurPass::RECONSTRUCTION)
      {
        reconstruction = error;
      }
      if (method == vtkRadiusMotionBlurPass::COVERAGE)
      {
        check(error < (sceneIndex == 2 ? 0.75 : 0.97) * reconstruction,
          "COVERAGE closer to the temporal integral than RECONSTRUCTION");
      }
      vtkDeferredFrameReport* report = pipeline->GetFrameReport();
      check(report->GetStageRan(report->FindStage("Motion blur")), "blur applied");
      check(std::isfinite(error), "finite picture");
      check(error < 0.9 * sharp, "closer to the temporal integral than the sharp frame");
      renderer->SetPass(lighting);
      pipeline->ReleaseGraphicsResources(window);
    }
    lighting->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
