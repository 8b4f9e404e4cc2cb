// Regression image of the design notes' two motion blur cases, side by
// side: a model rotating in front of a static camera (RADIUS), and the
// camera orbiting a focal object (RECONSTRUCTION), which must stay sharp
// without any masking: its pixels barely change while the rest is smeared.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"

int TestMotionBlurSlideCases(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto window = vtkGBufferTest::MakeWindow(left, 600, 240);
  window->AddRenderer(right);
  vtkDeferredDemo::Scene turning = vtkDeferredDemo::AddScene(left);
  vtkDeferredDemo::AddScene(right);
  auto focal = vtkMotionBlurTest::AddFocalSphere(right);

  // Each case: a pipeline with motion blur, and one without for the sharp
  // picture.
  vtkNew<vtkDeferredPipeline> leftLighting;
  vtkNew<vtkDeferredPipeline> leftPipeline;
  leftPipeline->MotionBlurOn();
  vtkRadiusMotionBlurPass* leftBlur = leftPipeline->GetMotionBlurPass();
  leftBlur->SetMethod(vtkRadiusMotionBlurPass::RADIUS);
  vtkNew<vtkDeferredPipeline> rightLighting;
  vtkNew<vtkDeferredPipeline> rightPipeline;
  rightPipeline->MotionBlurOn();
  vtkRadiusMotionBlurPass* rightBlur = rightPipeline->GetMotionBlurPass();
  rightBlur->SetMethod(vtkRadiusMotionBlurPass::RECONSTRUCTION);
  left->SetPass(leftPipeline);
  right->SetPass(rightPipeline);

  // Motion at every frame, so that whichever frame is captured is blurred.
  vtkNew<vtkCallbackCommand> motion;
  motion->SetClientData(&turning);
  motion->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<vtkDeferredDemo::Scene*>(data)->Isosurface->RotateZ(12.0);
  });
  left->AddObserver(vtkCommand::StartEvent, motion);
  vtkNew<vtkCallbackCommand> orbit;
  orbit->SetCallback([](vtkObject* caller, unsigned long, void*, void*) {
    vtkRenderer* ren = static_cast<vtkRenderer*>(caller);
    ren->GetActiveCamera()->Azimuth(2.5);
    ren->ResetCameraClippingRange();
  });
  right->AddObserver(vtkCommand::StartEvent, orbit);
  window->Render();
  window->Render();
  check(leftBlur->GetBlurApplied() && rightBlur->GetBlurApplied(), "both cases blurred");

  // The focal object: compare its pixels with an unblurred frame of the same
  // camera (no motion between the two).
  const std::vector<unsigned char> blurred = vtkDeferredLightingTest::Capture(window);
  right->RemoveObserver(orbit);
  left->RemoveObserver(motion);
  right->SetPass(rightLighting);
  left->SetPass(leftLighting);
  window->Render();
  const std::vector<unsigned char> sharp = vtkDeferredLightingTest::Capture(window);
  // Where the focal sphere is drawn, and how large (its radius in pixels).
  double centre[4];
  focal->GetPosition(centre);
  centre[3] = 1.0;
  right->SetWorldPoint(centre);
  right->WorldToDisplay();
  double display[3];
  right->GetDisplayPoint(display);
  const double pixelRadius = 0.6 * 1.2 * vtkGBufferTest::PixelsPerUnit(right,
    std::sqrt(vtkMath::Distance2BetweenPoints(centre, right->GetActiveCamera()->GetPosition())));
  std::printf("focal sphere at (%.1f, %.1f), inner radius %.1f px\n", display[0], display[1],
    pixelRadius);
  int focalWorst = 0;
  int elsewhere = 0;
  for (int j = 0; j < 240; ++j)
  {
    for (int i = 300; i < 600; ++i)
    {
      const size_t k = 3 * (static_cast<size_t>(j) * 600 + i);
      const double dx = i + 0.5 - display[0];
      const double dy = j + 0.5 - display[1];
      const bool inside = dx * dx + dy * dy < pixelRadius * pixelRadius;
      for (int c = 0; c < 3; ++c)
      {
        const int d = std::abs(int(blurred[k + c]) - int(sharp[k + c]));
        if (inside)
        {
          focalWorst = std::max(focalWorst, d);
        }
        else
        {
          elsewhere += d > 8 ? 1 : 0;
        }
      }
    }
  }
  std::printf("focal object: max change %d/255; %d values elsewhere changed by more than 8\n",
    focalWorst, elsewhere);
  check(focalWorst <= 8, "the focal object stays sharp");
  check(elsewhere > 1000, "the orbiting background is blurred");

  left->SetPass(leftPipeline);
  right->SetPass(rightPipeline);
  left->AddObserver(vtkCommand::StartEvent, motion);
  right->AddObserver(vtkCommand::StartEvent, orbit);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  leftPipeline->ReleaseGraphicsResources(window);
  rightPipeline->ReleaseGraphicsResources(window);
  leftLighting->ReleaseGraphicsResources(window);
  rightLighting->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
