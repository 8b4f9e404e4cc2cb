// Stiff cases for vtkRadiusMotionBlurPass, every method: sub-pixel motion
// (skipped: identical to the sharp frame), a camera jump of thousands of
// pixels (clamped: nothing changes farther than two blur radii from the
// geometry's edges), an actor's first frame, an actor scaled to zero, a
// 180 degree turn in one frame, a blur radius of 1, a 1x1 window, NaN and
// infinite velocities; and with 3 subframes a frame, a still frame (sharp),
// a 1e7 jump, a 180 degree turn, a removed and a new prop, NaN and infinite
// velocities, a 1x1 window. Nothing crashes and no pixel turns black.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCullerCollection.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkObjectFactory.h"
#include "vtkRenderStepsPass.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureObject.h"

#include <limits>

namespace
{

using vtkMotionBlurTest::BlackPixels;
using vtkMotionBlurTest::vtkPoisonedGBufferPass;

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
  for (int method = 0; method <= vtkRadiusMotionBlurPass::COVERAGE; ++method)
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
    // (Without its frustum culler the renderer draws the square while the
    // camera looks away, so it is tracked there and has that velocity;
    // culled, it would come back with none, and no blur.)
    setup.Renderer->GetCullers()->RemoveAllItems();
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
    check(setup.Blur->GetBlurApplied(), "the 180 degree turn is blurred");
    check(BlackPixels(vtkDeferredLightingTest::Capture(window)) == 0,
      "no black pixels after a new actor, a zero scale and a 180 degree turn");

    setup.Blur->SetMaximumRadius(1);
    setup.Ball->AddPosition(0.5, 0, 0);
    window->Render();
    check(setup.Blur->GetBlurApplied(), "radius 1 blurs");
    check(BlackPixels(vtkDeferredLightingTest::Capture(window)) == 0, "radius 1: no black pixels");
    setup.Blur->ReleaseGraphicsResources(window);

    Setup tiny = MakeSetup(method, 1, 1);
    tiny.Window->Render();
    tiny.Ball->AddPosition(0.5, 0, 0);
    tiny.Window->Render();
    check(vtkDeferredLightingTest::Capture(tiny.Window).size() == 3, "1x1 window renders");
    tiny.Blur->ReleaseGraphicsResources(tiny.Window);

    // NaN and infinite velocities, in a plain delegate's G-buffer: every
    // pixel of the moving square (rows 40 to 110 of 150) but a band of
    // rows 60 to 90, then the whole frame.
    Setup poisoned = MakeSetup(method, 200, 150);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPoisonedGBufferPass> gbuffer;
    poisoned.Blur->SetDelegatePass(steps);
    poisoned.Blur->SetGBufferPass(gbuffer);
    poisoned.Window->Render();
    for (int whole = 0; whole < 2; ++whole)
    {
      gbuffer->Begin = whole ? 0 : 60;
      gbuffer->End = whole ? 150 : 90;
      poisoned.Renderer->SetPass(poisoned.Blur);
      poisoned.Renderer->GetActiveCamera()->Azimuth(whole ? -4.0 : 2.0);
      poisoned.Ball->AddPosition(whole ? -0.4 : 0.2, 0, 0);
      poisoned.Window->Render();
      const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(poisoned.Window);
      check(poisoned.Blur->GetBlurApplied(), "motion with NaN velocities goes through the blur");
      check(BlackPixels(picture) == 0, "NaN and infinite velocities: no black pixels");
      // The same frame unblurred: where velocities are usable the blur
      // changes it; where none is, nothing may be smeared at all.
      poisoned.Renderer->SetPass(steps);
      poisoned.Window->Render();
      const int difference = vtkMotionBlurTest::MaxDifference(
        picture, vtkDeferredLightingTest::Capture(poisoned.Window));
      check(whole ? difference == 0 : difference > 0,
        whole ? "only NaN and infinite velocities: the frame stays sharp"
              : "the pixels with usable velocities still blur");
    }
    poisoned.Blur->ReleaseGraphicsResources(poisoned.Window);
    steps->ReleaseGraphicsResources(poisoned.Window);
  }

  // Subframes (3 an output frame), every method: a still output frame is
  // the sharp one (zero velocity); motion, a jump of 1e7 and back, a 180
  // degree turn, a removed and a new prop; NaN and infinite velocities; and
  // a 1x1 window.
  for (int method = 0; method <= vtkRadiusMotionBlurPass::COVERAGE; ++method)
  {
    Setup sub = MakeSetup(method, 200, 150);
    sub.Blur->SetSubFrames(3);
    for (int render = 0; render < 6; ++render)
    {
      sub.Window->Render();
    }
    const std::vector<unsigned char> still = vtkDeferredLightingTest::Capture(sub.Window);
    sub.Renderer->SetPass(sub.Lighting);
    sub.Window->Render();
    check(
      vtkMotionBlurTest::MaxDifference(still, vtkDeferredLightingTest::Capture(sub.Window)) <= 1,
      "subframes of a still scene: the sharp frame");
    sub.Renderer->SetPass(sub.Blur);
    int black = 0;
    for (int render = 0; render < 9; ++render)
    {
      sub.Ball->AddPosition(render == 3 ? 1e7 : (render == 4 ? -1e7 : 0.3), 0, 0);
      if (render == 5)
      {
        sub.Renderer->RemoveActor(sub.Ball);
      }
      if (render == 6)
      {
        sub.Renderer->AddActor(sub.Ball);
      }
      if (render == 8)
      {
        sub.Ball->RotateZ(180.0);
      }
      sub.Window->Render();
      black += BlackPixels(vtkDeferredLightingTest::Capture(sub.Window));
    }
    check(black == 0, "subframes through stiff motion: no black pixels");
    sub.Blur->ReleaseGraphicsResources(sub.Window);

    Setup poisoned = MakeSetup(method, 200, 150);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPoisonedGBufferPass> gbuffer;
    gbuffer->Begin = 60;
    gbuffer->End = 90;
    poisoned.Blur->SetDelegatePass(steps);
    poisoned.Blur->SetGBufferPass(gbuffer);
    poisoned.Blur->SetSubFrames(3);
    black = 0;
    for (int render = 0; render < 7; ++render)
    {
      poisoned.Ball->AddPosition(0.2, 0, 0);
      poisoned.Window->Render();
      black += BlackPixels(vtkDeferredLightingTest::Capture(poisoned.Window));
    }
    check(poisoned.Blur->GetBlurApplied(), "subframes with NaN velocities go through the blur");
    check(black == 0, "subframes with NaN and infinite velocities: no black pixels");
    poisoned.Blur->ReleaseGraphicsResources(poisoned.Window);
    steps->ReleaseGraphicsResources(poisoned.Window);
    Setup tiny = MakeSetup(method, 1, 1);
    tiny.Blur->SetSubFrames(3);
    for (int render = 0; render < 4; ++render)
    {
      tiny.Ball->AddPosition(0.5, 0, 0);
      tiny.Window->Render();
    }
    check(vtkDeferredLightingTest::Capture(tiny.Window).size() == 3, "subframes in a 1x1 window");
    tiny.Blur->ReleaseGraphicsResources(tiny.Window);
  }

  vtkNew<vtkRadiusMotionBlurPass> blur;
  vtkNew<vtkTest::ErrorObserver> warnings;
  blur->AddObserver(vtkCommand::WarningEvent, warnings);
  const int method = blur->GetMethod();
  blur->SetMethod(7);
  check(warnings->GetWarning() != 0 && blur->GetMethod() == method,
    "an unknown method is refused with a warning");
  return check.ExitCode();
}
