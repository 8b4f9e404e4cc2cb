// Temporal anti-aliasing in the pipeline (SetAntiAliasing), against 64x
// supersampling (vtkReferenceAntiAliasing): the jitter sequence; a still
// scene converges (and says so) with less error than the frame without
// anti-aliasing and than VTK's FXAA; velocity is the same with and without
// the jitter; behind a red ball moving 10 pixels a frame over a floor
// without red, no pixel keeps more than 4/255 of red after 8 frames (and
// without rejection and clamping it would: the check can fail); a new
// size and a camera cut restart the history; text drawn after the resolve
// is unchanged; NaN and infinite velocities leave no black pixel; a 1x1
// window renders.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkReferenceAntiAliasing.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include "vtkDeferredDemoScene.h"

#include <cmath>

namespace
{
// The deferred lighting pass over a G-buffer, then the anti-aliasing
// resolve of that G-buffer (as the pipeline runs them), for a G-buffer the
// test makes: one with NaN and infinite velocities.
class vtkLightAndResolvePass : public vtkRenderPass
{
public:
  static vtkLightAndResolvePass* New();
  vtkTypeMacro(vtkLightAndResolvePass, vtkRenderPass);
  vtkDeferredLightingPass* Lighting = nullptr;
  vtkGBufferPass* GBuffer = nullptr;
  vtkDeferredTemporalAntiAliasing* AntiAliasing = nullptr;
  bool Resolved = false;
  void Render(const vtkRenderState* s) override
  {
    this->Lighting->Render(s);
    this->Resolved = this->AntiAliasing->Resolve(s, this->GBuffer, true);
  }
};
vtkStandardNewMacro(vtkLightAndResolvePass);
}

int TestTemporalAntiAliasing(int, char*[])
{
  vtkGBufferTest::Checker check;

  // The jitter: 16 distinct offsets in [-0.5, 0.5) whose mean is near 0.
  {
    double mean[2] = { 0.0, 0.0 };
    bool inside = true, distinct = true;
    for (int k = 0; k < 16; ++k)
    {
      double a[2];
      vtkDeferredTemporalAntiAliasing::GetJitterOf(k, a);
      inside = inside && a[0] >= -0.5 && a[0] < 0.5 && a[1] >= -0.5 && a[1] < 0.5;
      mean[0] += a[0] / 16;
      mean[1] += a[1] / 16;
      for (int m = 0; m < k; ++m)
      {
        double b[2];
        vtkDeferredTemporalAntiAliasing::GetJitterOf(m, b);
        distinct = distinct && (a[0] != b[0] || a[1] != b[1]);
      }
    }
    check(inside && distinct, "16 distinct jitters inside the pixel");
    check(std::abs(mean[0]) < 0.04 && std::abs(mean[1]) < 0.04, "the jitters centre on the pixel");
  }

  // A still scene converges.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkDeferredDemo::AddScene(renderer);
    const std::vector<float> reference = vtkReferenceAntiAliasing::Supersample(window, renderer, 8);
    window->Render();
    const double plain =
      vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference);
    // VTK's FXAA over a multisampled frame is VTK 9.1's own trouble (a depth
    // blit of mismatched formats, GL_INVALID_OPERATION): single-sampled only.
    double fxaa = -1.0;
    if (!vtkGBufferTest::InDefaultWindow())
    {
      renderer->UseFXAAOn();
      window->Render();
      fxaa = vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference);
      renderer->UseFXAAOff();
    }
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->AntiAliasingOn();
    renderer->SetPass(pipeline);
    std::vector<double> errors;
    for (int frame = 1; frame <= 16; ++frame)
    {
      window->Render();
      errors.push_back(
        vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference));
    }
    vtkDeferredTemporalAntiAliasing* taa = pipeline->GetTemporalAntiAliasing();
    std::printf("still scene, RMSE against 64x supersampling: no anti-aliasing %.4f, FXAA %.4f, "
                "temporal after 1 / 4 / 16 frames %.4f / %.4f / %.4f\n",
      plain, fxaa, errors[0], errors[3], errors[15]);
    check(taa->GetConverged() && taa->GetStillFrames() == 16, "16 still frames: converged");
    if (vtkGBufferTest::InDefaultWindow())
    {
      // VTK's frame is multisampled there: the goal is its error.
      check(errors[15] < plain, "converged: under the error of VTK's multisampled frame");
    }
    else
    {
      check(errors[15] < 0.6 * plain, "converged: well under the error without anti-aliasing");
      check(errors[15] < fxaa, "converged: under FXAA's error");
    }
    check(errors[15] < errors[3] && errors[3] < errors[0], "the error falls as frames add up");
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    const int stage = report->FindStage("Anti-aliasing");
    check(stage >= 0 && report->GetStageRan(stage), "the stage is reported as run");
    pipeline->ReleaseGraphicsResources(window);
  }

  // Velocity is that of the motion, without the jitter: a square sliding
  // 0.3 units a frame has the same velocity everywhere, with or without it.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 3, renderer);
    double worst[2] = { 0.0, 0.0 };
    int covered[2] = { 0, 0 };
    for (int aa = 0; aa < 2; ++aa)
    {
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->SetAntiAliasing(aa == 1);
      pipeline->MotionBlurOn();
      renderer->SetPass(pipeline);
      for (int frame = 0; frame < 3; ++frame)
      {
        square->SetPosition(0.3 * frame, 0, 0);
        window->Render();
      }
      const double expected = 0.3 * vtkGBufferTest::PixelsPerUnit(renderer, 10.0);
      worst[aa] = vtkGBufferTest::MaxVelocityError(
        pipeline->GetGBufferPass(),
        [&](double, double, double v[2])
        {
          v[0] = expected;
          v[1] = 0.0;
        },
        &covered[aa]);
      pipeline->ReleaseGraphicsResources(window);
    }
    std::printf("sliding square, largest velocity error: %.2e px without jitter, %.2e px with "
                "(%d and %d pixels)\n",
      worst[0], worst[1], covered[0], covered[1]);
    check(covered[1] > 1000 && worst[1] < 1e-3, "the jitter is not in the velocity");
  }

  // Ghosts: behind the moving ball, no red.
  for (int rejection = 1; rejection >= 0; --rejection)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkReferenceAntiAliasing::RedBallScene scene =
      vtkReferenceAntiAliasing::AddRedBallScene(renderer, 5, 4);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->AntiAliasingOn();
    vtkDeferredTemporalAntiAliasing* taa = pipeline->GetTemporalAntiAliasing();
    if (!rejection)
    {
      taa->SetVelocityTolerance(1e6);
      taa->SetDepthTolerance(1e6);
      taa->NeighborhoodClampingOff();
    }
    renderer->SetPass(pipeline);
    // 0.4 units a frame: 10 pixels at the ball's depth.
    for (int frame = 0; frame < 12; ++frame)
    {
      scene.Ball->SetPosition(-2.0 + 0.4 * frame, 0.1 * frame, 0);
      window->Render();
    }
    const std::vector<float> picture = vtkReferenceMotionBlur::Capture(window);
    pipeline->AntiAliasingOff(); // the footprint is a plain frame
    const int red = vtkReferenceAntiAliasing::GhostRed(
      picture, vtkReferenceAntiAliasing::Footprint(window, scene), 200, 150, 2);
    std::printf("%s: largest red behind the ball after 12 moving frames: %d/255\n",
      rejection ? "with rejection and clamping" : "without them", red);
    if (rejection)
    {
      check(red <= 4, "no ghost: at most 4/255 of the ball's colour behind it");
    }
    else
    {
      check(red > 4, "without rejection and clamping there is a ghost (the check can fail)");
    }
    pipeline->ReleaseGraphicsResources(window);
  }

  // A new size and a camera cut restart the history; text is drawn after.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkDeferredDemo::AddScene(renderer);
    vtkNew<vtkTextActor> text;
    text->SetInput("VTK");
    text->GetTextProperty()->SetFontSize(24);
    text->GetTextProperty()->SetColor(1, 1, 1);
    text->SetPosition(4, 4); // over the background (bottom left)
    renderer->AddViewProp(text);
    vtkNew<vtkDeferredPipeline> pipeline;
    renderer->SetPass(pipeline);
    window->Render();
    const std::vector<unsigned char> sharp = vtkDeferredLightingTest::Capture(window);
    pipeline->AntiAliasingOn();
    for (int frame = 0; frame < 8; ++frame)
    {
      window->Render();
    }
    const std::vector<unsigned char> resolved = vtkDeferredLightingTest::Capture(window);
    int textDifference = 0;
    for (int j = 0; j < 32; ++j)
    {
      for (int i = 0; i < 56; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          const size_t k = 3 * (static_cast<size_t>(j) * 200 + i) + c;
          textDifference = std::max(textDifference, std::abs(int(sharp[k]) - int(resolved[k])));
        }
      }
    }
    check(textDifference <= 1, "text over the background is drawn after the resolve: unchanged");
    vtkDeferredTemporalAntiAliasing* taa = pipeline->GetTemporalAntiAliasing();
    const int resets = taa->GetNumberOfHistoryResets();
    window->SetSize(160, 120);
    window->Render();
    check(taa->GetNumberOfHistoryResets() == resets + 1 && taa->GetStillFrames() == 1,
      "a new size restarts the history");
    renderer->GetActiveCamera()->Azimuth(180);
    window->Render();
    check(taa->GetCameraCut() && taa->GetNumberOfHistoryResets() == resets + 2,
      "a camera cut restarts the history");
    renderer->GetActiveCamera()->Azimuth(2);
    window->Render();
    check(!taa->GetCameraCut(), "a small turn is not a cut");
    pipeline->AntiAliasingOff();
    window->Render();
    check(taa->GetAllocatedBytes() == 0, "switched off, the stage holds nothing");
    pipeline->ReleaseGraphicsResources(window);
  }

  // NaN and infinite velocities in a band of rows: no history there, no
  // black pixel anywhere.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    renderer->SetBackground(0.2, 0.2, 0.3);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 2, renderer);
    vtkNew<vtkMotionBlurTest::vtkPoisonedGBufferPass> gbuffer;
    gbuffer->Begin = 40;
    gbuffer->End = 110;
    gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
    vtkNew<vtkDeferredLightingPass> lighting;
    lighting->SetGBufferPass(gbuffer);
    vtkNew<vtkDeferredTemporalAntiAliasing> taa;
    vtkNew<vtkLightAndResolvePass> pass;
    pass->Lighting = lighting;
    pass->GBuffer = gbuffer;
    pass->AntiAliasing = taa;
    renderer->SetPass(pass);
    int black = 0;
    for (int frame = 0; frame < 6; ++frame)
    {
      square->AddPosition(0.1, 0, 0);
      window->Render();
      black += vtkMotionBlurTest::BlackPixels(vtkDeferredLightingTest::Capture(window));
    }
    check(pass->Resolved, "NaN velocities: resolved");
    check(black == 0, "NaN and infinite velocities: no black pixels");
    taa->ReleaseGraphicsResources(window);
    lighting->ReleaseGraphicsResources(window);
    gbuffer->ReleaseGraphicsResources(window);
  }

  // A 1x1 window.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 1, 1);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 2, renderer);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->AntiAliasingOn();
    renderer->SetPass(pipeline);
    for (int frame = 0; frame < 4; ++frame)
    {
      square->AddPosition(0.3, 0, 0);
      window->Render();
    }
    check(vtkDeferredLightingTest::Capture(window).size() == 3, "a 1x1 window renders");
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
