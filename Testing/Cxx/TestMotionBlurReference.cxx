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
// sharp frame on the orbit.) In VTK's default window (ctest's -DefaultWindow
// run) the pipeline anti-aliases the pixels the blur does not smear, so the
// accumulation is over the pixel too (measured 2026-12, RMSE / sharp
// frame's: turning model 0.68, 0.58, 0.52; orbit 0.89, 0.73, 0.88, 0.79;
// fast sphere 0.48, 0.44, 0.38).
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
    // In a default window the pipeline anti-aliases what does not move
    // (and what moves slowly): the ground truth there integrates over the
    // pixel too, each subframe shifted within it (16 x 16 strata, in an
    // order apart from the shutter's).
    int subframe = 0;
    const std::function<void(double)> setTimeAndPixel = [&](double t)
    {
      setTime(t);
      if (vtkGBufferTest::InDefaultWindow())
      {
        const int k = (subframe++ * 97) % 256;
        const int* size = window->GetSize();
        renderer->GetActiveCamera()->SetWindowCenter(
          2.0 * ((k % 16 + 0.5) / 16.0 - 0.5) / size[0],
          2.0 * ((k / 16 + 0.5) / 16.0 - 0.5) / size[1]);
      }
    };
    const std::vector<float> reference =
      vtkReferenceMotionBlur::Accumulate(window, setTimeAndPixel, shutter, 256);
    renderer->GetActiveCamera()->SetWindowCenter(0.0, 0.0);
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
        // (In a default window both carry the still floor's anti-aliasing
        // error against the pixel-integrated truth, which narrows the fast
        // sphere's margin: there COVERAGE is asked to be closer only.)
        const bool fastSphere = sceneIndex == 2 && !vtkGBufferTest::InDefaultWindow();
        check(error < (fastSphere ? 0.75 : 0.97) * reconstruction,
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
