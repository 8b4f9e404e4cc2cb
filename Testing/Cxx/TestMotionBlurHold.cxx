// HoldMotion: a screenshot through vtkWindowToImageFilter's default
// re-render is a still frame, unblurred; with HoldMotion on it shows the
// last frame's blur again (same picture as the blurred frame), until
// something moves; with it off (the default) it shows the sharp picture.
// The blur pass on its own over VTK's passes, and the pipeline.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

namespace
{
// What vtkWindowToImageFilter captures, re-rendering first (its default).
std::vector<unsigned char> Screenshot(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->Update();
  vtkDataArray* pixels = capture->GetOutput()->GetPointData()->GetScalars();
  std::vector<unsigned char> values(pixels->GetNumberOfValues());
  for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
  {
    values[i] = static_cast<unsigned char>(pixels->GetComponent(i / 3, i % 3));
  }
  return values;
}
}

int TestMotionBlurHold(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (const bool pipelineVariant : { false, true })
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    vtkGBufferTest::MakeSquare(0, 0, -1, 12, renderer); // a wall behind
    vtkNew<vtkSphereSource> source;
    source->SetThetaResolution(32);
    source->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> ball; // a unit ball that moves about 20 pixels a frame
    ball->SetMapper(ballMapper);
    ball->GetProperty()->SetColor(0.9, 0.8, 0.2);
    renderer->AddActor(ball);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkRadiusMotionBlurPass> ownBlur;
    ownBlur->SetDelegatePass(steps);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->MotionBlurOn();
    vtkRadiusMotionBlurPass* blur = pipelineVariant ? pipeline->GetMotionBlurPass() : ownBlur;
    vtkRenderPass* pass = pipelineVariant ? static_cast<vtkRenderPass*>(pipeline) : ownBlur;
    const char* label = pipelineVariant ? "pipeline" : "blur pass";
    auto applied = [&]()
    { return pipelineVariant ? pipeline->GetMotionBlurApplied() : ownBlur->GetBlurApplied(); };
    renderer->SetPass(pass);
    window->Render();

    for (const bool hold : { false, true })
    {
      blur->SetHoldMotion(hold);
      ball->AddPosition(1.0, 0, 0);
      window->Render();
      const std::vector<unsigned char> blurred = vtkDeferredLightingTest::Capture(window);
      blur->SetHoldMotion(false);
      window->Render(); // still: the sharp picture at the new place
      const std::vector<unsigned char> sharpHere = vtkDeferredLightingTest::Capture(window);
      blur->SetHoldMotion(hold);
      ball->AddPosition(-1.0, 0, 0);
      window->Render();
      ball->AddPosition(1.0, 0, 0);
      window->Render(); // the same move again, blurred again
      const std::vector<unsigned char> shot = Screenshot(window); // a still re-render
      const std::vector<unsigned char> again = Screenshot(window);
      int blurredValues = 0;
      vtkMotionBlurTest::MaxDifference(blurred, sharpHere, &blurredValues);
      const int fromBlurred = vtkMotionBlurTest::MaxDifference(shot, blurred);
      const int againFromBlurred = vtkMotionBlurTest::MaxDifference(again, blurred);
      int shotBlurred = 0;
      vtkMotionBlurTest::MaxDifference(shot, blurred, &shotBlurred);
      const int shotFromSharp = vtkMotionBlurTest::MaxDifference(shot, sharpHere);
      std::printf("%s, HoldMotion %d: the moving frame differs from the sharp one in %d values; "
                  "the screenshot differs from it by at most %d/255 (%d values), the second by "
                  "%d/255\n",
        label, hold ? 1 : 0, blurredValues, fromBlurred, shotBlurred, againFromBlurred);
      check(blurredValues > 500, "the moving frame is blurred");
      if (hold)
      {
        check(fromBlurred <= 1 && againFromBlurred <= 1,
          "with HoldMotion a re-render shows the blurred frame");
        check(applied(), "and says it blurred");
      }
      else
      {
        check(shotBlurred > 500 && shotFromSharp <= 1, "without it a re-render is the sharp frame");
        check(!applied(), "and says it did not blur");
      }
      ball->AddPosition(-1.0, 0, 0);
      window->Render(); // moving back
    }
    // A move after a held frame counts as the new motion.
    blur->SetHoldMotion(true);
    ball->AddPosition(2.0, 0, 0);
    window->Render();
    const std::vector<unsigned char> farther = vtkDeferredLightingTest::Capture(window);
    ball->AddPosition(-2.0, 0, 0);
    window->Render();
    ball->AddPosition(2.0, 0, 0);
    window->Render();
    check(vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), farther) <= 1,
      "after a held frame, a new move is blurred with its own motion");
    pass->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
