// Stiff cases for vtkRadiusMotionBlurPass, every method: sub-pixel motion
// (skipped: identical to the sharp frame), a camera jump of thousands of
// pixels (clamped: nothing changes farther than two blur radii from the
// geometry's edges), an actor's first frame, an actor scaled to zero, a
// 180 degree turn in one frame, a blur radius of 1, a 1x1 window; nothing
// crashes and no pixel turns black.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkTestErrorObserver.h"

namespace
{
struct Setup
{
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkActor> Ball;
  vtkSmartPointer<vtkDeferredLightingPass> Lighting;
  vtkSmartPointer<vtkRadiusMotionBlurPass> Blur;
};

Setup MakeSetup(int method, int w, int h)
{
  Setup setup;
  setup.Renderer = vtkSmartPointer<vtkRenderer>::New();
  setup.Window = vtkGBufferTest::MakeWindow(setup.Renderer, w, h);
  vtkGBufferTest::SetCamera(setup.Renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  setup.Renderer->SetBackground(0.2, 0.2, 0.3);
  setup.Ball = vtkGBufferTest::MakeSquare(0, 0, 0, 2.0, setup.Renderer);
  setup.Lighting = vtkSmartPointer<vtkDeferredLightingPass>::New();
  setup.Blur = vtkSmartPointer<vtkRadiusMotionBlurPass>::New();
  setup.Blur->SetDelegatePass(setup.Lighting);
  setup.Blur->SetMethod(method);
  setup.Renderer->SetPass(setup.Blur);
  return setup;
}
}

int TestMotionBlurStability(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (int method = 0; method < 3; ++method)
  {
    std::printf("method %d\n", method);
    Setup setup = MakeSetup(method, 200, 150);
    vtkRenderWindow* window = setup.Window;
    window->Render();
    window->Render();
    const std::vector<unsigned char> sharp = vtkDeferredLightingTest::Capture(window);

    // Sub-pixel motion: below half a pixel of blur, nothing to do.
    setup.Ball->AddPosition(0.002, 0, 0);
    window->Render();
    check(vtkMotionBlurTest::MaxDifference(sharp, vtkDeferredLightingTest::Capture(window)) <= 1,
      "sub-pixel motion leaves the frame as it was");

    // A camera jump of thousands of pixels: clamped to the blur radius.
    vtkCamera* camera = setup.Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 9);
    window->Render();
    camera->SetPosition(300, 0, 10);
    camera->SetFocalPoint(300, 0, 9);
    window->Render();
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 9);
    window->Render(); // jumps back by 300 units: about 16000 pixels
    const std::vector<unsigned char> jumped = vtkDeferredLightingTest::Capture(window);
    // The square covers x in [200 -/+ 56] px: columns beyond two radii of
    // its edges must be untouched background.
    const int radius = setup.Blur->GetMaximumRadius();
    int farChanges = 0;
    for (int j = 0; j < 150; ++j)
    {
      for (int i = 0; i < 200; ++i)
      {
        if (std::abs(i - 100) < 56 + 2 * radius + 2)
        {
          continue;
        }
        const size_t k = 3 * (static_cast<size_t>(j) * 200 + i);
        for (int c = 0; c < 3; ++c)
        {
          farChanges += std::abs(int(jumped[k + c]) - int(sharp[k + c])) > 1 ? 1 : 0;
        }
      }
    }
    check(setup.Blur->GetBlurApplied(), "the jump is blurred");
    check(farChanges == 0, "a camera jump is clamped: no streak across the screen");

    // First frame of a new actor while the camera moves; an actor scaled to
    // zero; a 180 degree turn in one frame.
    auto newcomer = vtkGBufferTest::MakeSquare(1, 1, 1, 0.5, setup.Renderer);
    camera->SetPosition(0.3, 0, 10);
    camera->SetFocalPoint(0.3, 0, 9);
    window->Render();
    newcomer->SetScale(0.0);
    window->Render();
    setup.Ball->RotateZ(180.0);
    window->Render();
    // The background is not black and the square is lit: a black pixel
    // could only come from NaN or a division by zero in the blur.
    auto blackPixels = [](const std::vector<unsigned char>& rgb) {
      int black = 0;
      for (size_t k = 0; k + 2 < rgb.size(); k += 3)
      {
        black += (rgb[k] == 0 && rgb[k + 1] == 0 && rgb[k + 2] == 0) ? 1 : 0;
      }
      return black;
    };
    check(setup.Blur->GetBlurApplied(), "the 180 degree turn is blurred");
    check(blackPixels(vtkDeferredLightingTest::Capture(window)) == 0,
      "no black pixels after a new actor, a zero scale and a 180 degree turn");

    setup.Blur->SetMaximumRadius(1);
    setup.Ball->AddPosition(0.5, 0, 0);
    window->Render();
    check(setup.Blur->GetBlurApplied(), "radius 1 blurs");
    check(blackPixels(vtkDeferredLightingTest::Capture(window)) == 0, "radius 1: no black pixels");
    setup.Blur->ReleaseGraphicsResources(window);

    Setup tiny = MakeSetup(method, 1, 1);
    tiny.Window->Render();
    tiny.Ball->AddPosition(0.5, 0, 0);
    tiny.Window->Render();
    check(vtkDeferredLightingTest::Capture(tiny.Window).size() == 3, "1x1 window renders");
    tiny.Blur->ReleaseGraphicsResources(tiny.Window);
  }

  vtkNew<vtkRadiusMotionBlurPass> blur;
  vtkNew<vtkTest::ErrorObserver> warnings;
  blur->AddObserver(vtkCommand::WarningEvent, warnings);
  blur->SetMethod(7);
  check(warnings->GetWarning() != 0 && blur->GetMethod() == vtkRadiusMotionBlurPass::RADIUS,
    "an unknown method is refused with a warning");
  return check.ExitCode();
}
