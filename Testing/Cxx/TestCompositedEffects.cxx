// vtkDeferredCompositedEffects (SSAO and motion blur after compositing, from
// colour and depth alone) against the same effects from a full G-buffer
// (vtkDeferredPipeline over forward lighting, where SSAO darkens the colour
// the same way): on the ambient-occlusion test scenes the occlusion differs
// little (normals from depth differences, not the mappers'), a camera
// orbit's velocity from depth equals the G-buffer's, and anti-aliasing
// with a jittered camera converges as the pipeline's own does. Switched off, the pass
// draws its delegate's picture unchanged and holds nothing; a still camera
// leaves the blur out and says so; 1x1 and empty views draw without error.
// A user's stage (Examples/vtkDepthFogStage.h) runs after compositing and
// matches the CPU's fog from the composited depth.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkDeferredCompositedEffects.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDepthFogStage.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkReferenceAntiAliasing.h"

#include <string>

int TestCompositedEffects(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);
  const int width = 240;
  const int height = 160;

  for (const std::string& name : vtkAmbientOcclusionScenes::Names())
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, width, height);
    vtkAmbientOcclusionScenes::AddScene(renderer, name);
    renderer->SetBackground(0.3, 0.3, 0.35); // (the scenes' own is black)

    // The reference: a full G-buffer, SSAO over VTK's forward lighting.
    vtkNew<vtkDeferredPipeline> full;
    full->LightingOff();
    full->SSAOOn();
    full->GetSSAOPass()->SetOccludeUnlitProps(true);
    renderer->SetPass(full);
    window->Render();
    const std::vector<float> expected =
      vtkDeferredLightingTest::ReadVisibility(full->GetSSAOPass());
    const std::vector<unsigned char> expectedImage = vtkDeferredLightingTest::Capture(window);
    full->ReleaseGraphicsResources(window);

    // Composited: the same forward frame as delegate, the effects after.
    vtkNew<vtkDeferredPipeline> forward;
    forward->LightingOff();
    vtkNew<vtkDeferredCompositedEffects> effects;
    effects->SetDelegatePass(forward);
    effects->SSAOOn();
    effects->GetSSAOPass()->SetRadius(full->GetSSAOPass()->GetRadius());
    renderer->SetPass(effects);
    window->Render();
    const std::vector<float> visibility =
      vtkDeferredLightingTest::ReadVisibility(effects->GetSSAOPass());
    const std::vector<unsigned char> image = vtkDeferredLightingTest::Capture(window);
    double sum = 0.0;
    double occlusion = 0.0;
    int covered = 0;
    for (size_t i = 0; i < visibility.size() && i < expected.size(); ++i)
    {
      if (expected[i] < 1.0f || visibility[i] < 1.0f)
      {
        sum += (visibility[i] - expected[i]) * (visibility[i] - expected[i]);
        occlusion += 1.0 - expected[i];
        ++covered;
      }
    }
    const double rmse = covered ? std::sqrt(sum / covered) : 1.0;
    const double mean = covered ? occlusion / covered : 0.0;
    int differing = 0;
    const int worst = vtkMotionBlurTest::MaxDifference(image, expectedImage, &differing);
    std::printf("%s: occlusion RMSE %.4f against the full G-buffer's (mean occlusion %.4f), "
                "picture max %d/255, %.2f%% of values differ\n",
      name.c_str(), rmse, mean, worst, 100.0 * differing / std::max<size_t>(image.size(), 1));
    check(visibility.size() == expected.size() && covered > 100, "occlusion computed");
    // Measured 0.0039 (spheres) to 0.0625 (the bumpy isosurface, whose
    // mapper normals are smooth where depth differences give facets).
    check(rmse < 0.07, "occlusion from depth alone is close to the full G-buffer's");
    // (Forward lighting leaves some surfaces black in both pictures.)
    const int black = vtkMotionBlurTest::BlackPixels(image);
    const int blackFull = vtkMotionBlurTest::BlackPixels(expectedImage);
    std::printf("  black pixels: %d, with the full G-buffer %d\n", black, blackFull);
    check(
      black <= blackFull + width * height / 1000, "no more black pixels than the full G-buffer's");
    effects->ReleaseGraphicsResources(window);
  }

  // Camera motion: velocity from depth against the G-buffer's.
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, width, height);
  vtkAmbientOcclusionScenes::AddScene(renderer, "spheres");
  renderer->SetBackground(0.3, 0.3, 0.35);
  vtkNew<vtkDeferredPipeline> full;
  full->LightingOff();
  full->MotionBlurOn();
  vtkNew<vtkDeferredPipeline> forward;
  forward->LightingOff();
  vtkNew<vtkDeferredCompositedEffects> effects;
  effects->SetDelegatePass(forward);
  effects->MotionBlurOn();
  double worstVelocity = 0.0;
  double fastest = 0.0;
  for (vtkRenderPass* pass :
    { static_cast<vtkRenderPass*>(full), static_cast<vtkRenderPass*>(effects) })
  {
    renderer->SetPass(pass);
    renderer->GetActiveCamera()->Azimuth(-2.0);
    window->Render();
    renderer->GetActiveCamera()->Azimuth(2.0);
    window->Render();
  }
  // Both saw the same last move (azimuth 2 degrees): compare their velocity.
  vtkNew<vtkImageData> a;
  vtkNew<vtkImageData> b;
  full->GetGBufferPass()->ReadChannel(vtkGBufferPass::VELOCITY, a);
  effects->GetGBufferPass()->ReadChannel(vtkGBufferPass::VELOCITY, b);
  vtkNew<vtkImageData> depth;
  full->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkDataArray* va = a->GetPointData()->GetScalars();
  vtkDataArray* vb = b->GetPointData()->GetScalars();
  vtkDataArray* wd = depth->GetPointData()->GetArray("WindowDepth");
  for (vtkIdType i = 0; va && vb && i < va->GetNumberOfTuples(); ++i)
  {
    if (wd->GetComponent(i, 0) < 1.0)
    {
      const double dx = va->GetComponent(i, 0) - vb->GetComponent(i, 0);
      const double dy = va->GetComponent(i, 1) - vb->GetComponent(i, 1);
      worstVelocity = std::max(worstVelocity, std::sqrt(dx * dx + dy * dy));
      fastest = std::max(fastest, std::abs(va->GetComponent(i, 0)));
    }
  }
  std::printf(
    "camera orbit: fastest %.2f px, worst velocity difference %.2e px\n", fastest, worstVelocity);
  check(fastest > 2.0, "the orbit moves pixels");
  check(worstVelocity < 0.01, "velocity from depth is the G-buffer's (camera motion)");
  check(effects->GetFrameReport()->GetStageRan(effects->GetFrameReport()->FindStage("Motion blur")),
    "the blur ran on the orbit");
  window->Render(); // a still frame
  const int blurStage = effects->GetFrameReport()->FindStage("Motion blur");
  check(!effects->GetFrameReport()->GetStageRan(blurStage) &&
      std::string(effects->GetFrameReport()->GetStageReason(blurStage)) ==
        "the camera did not move",
    "a still frame leaves the blur out and says why");

  // Anti-aliasing after compositing: the delegate drawn with a jittered
  // camera, resolved from depth; a still scene converges as the pipeline's
  // own anti-aliasing does.
  {
    vtkNew<vtkRenderer> aaRenderer;
    auto aaWindow = vtkGBufferTest::MakeWindow(aaRenderer, 200, 150);
    vtkDeferredDemo::AddScene(aaRenderer);
    const std::vector<float> reference =
      vtkReferenceAntiAliasing::Supersample(aaWindow, aaRenderer, 8);
    vtkNew<vtkDeferredPipeline> lit;
    aaRenderer->SetPass(lit);
    aaWindow->Render();
    const double plain =
      vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(aaWindow), reference);
    vtkNew<vtkDeferredCompositedEffects> aa;
    aa->SetDelegatePass(lit);
    aa->AntiAliasingOn();
    aaRenderer->SetPass(aa);
    double first = 0.0;
    double last = 0.0;
    for (int frame = 1; frame <= 16; ++frame)
    {
      aaWindow->Render();
      const double e =
        vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(aaWindow), reference);
      first = frame == 1 ? e : first;
      last = e;
    }
    vtkNew<vtkDeferredPipeline> own;
    own->AntiAliasingOn();
    aaRenderer->SetPass(own);
    double pipelineError = 0.0;
    for (int frame = 1; frame <= 16; ++frame)
    {
      aaWindow->Render();
      pipelineError =
        vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(aaWindow), reference);
    }
    std::printf("anti-aliasing, RMSE against 64x supersampling: none %.4f, composited after 1 / "
                "16 frames %.4f / %.4f, the pipeline's own after 16 %.4f\n",
      plain, first, last, pipelineError);
    check(aa->GetTemporalAntiAliasing()->GetConverged(), "composited anti-aliasing converges");
    check(last < 0.6 * plain, "converged: well under the error without anti-aliasing");
    check(last < 1.25 * pipelineError, "converged: near the pipeline's own anti-aliasing");
    aa->ReleaseGraphicsResources(aaWindow);
    own->ReleaseGraphicsResources(aaWindow);
    lit->ReleaseGraphicsResources(aaWindow);
  }

  // A user's stage after compositing: the depth fog of Examples/ on the
  // composited frame, from the G-buffer made from its depth; checked
  // against the fog computed on the CPU from the read-back DEPTH (three
  // 8-bit roundings apart at most, as in the downstream project).
  {
    effects->MotionBlurOff();
    renderer->SetPass(effects);
    window->Render();
    const std::vector<unsigned char> before = vtkDeferredLightingTest::Capture(window);
    // The composited frame with the stage running and no fog, then the fog.
    vtkNew<vtkDepthFogStage> fog;
    fog->SetColor(0.6, 0.7, 0.8);
    fog->SetDensity(0.0);
    check(effects->AddStage(fog, vtkDeferredStage::AFTER_LIGHTING), "a stage is added");
    window->Render();
    const std::vector<unsigned char> clear = vtkDeferredLightingTest::Capture(window);
    fog->SetStart(renderer->GetActiveCamera()->GetDistance() - 1.0);
    fog->SetDensity(0.5);
    window->Render();
    const std::vector<unsigned char> fogged = vtkDeferredLightingTest::Capture(window);
    vtkDeferredFrameReport* report = effects->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Depth fog")), "it runs after compositing");
    vtkNew<vtkImageData> depth;
    check(effects->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depth), "depth read back");
    vtkDataArray* z = depth->GetPointData()->GetScalars();
    const double colour[3] = { 0.6, 0.7, 0.8 };
    double worst = 0.0, sum = 0.0, fogSum = 0.0;
    int covered = 0;
    for (vtkIdType i = 0; z && i < z->GetNumberOfTuples(); ++i)
    {
      const double f = fog->FogAt(z->GetComponent(i, 0));
      fogSum += f;
      covered += z->GetComponent(i, 0) > 0.0 ? 1 : 0;
      for (int c = 0; c < 3; ++c)
      {
        const double expected = clear[3 * i + c] * (1.0 - f) + 255.0 * colour[c] * f;
        const double error = std::abs(fogged[3 * i + c] - expected);
        worst = std::max(worst, error);
        sum += error;
      }
    }
    const double mean = z ? sum / (3.0 * z->GetNumberOfTuples()) : 0.0;
    std::printf("fog after compositing: %d pixels covered, mean fog %.3f there; against the "
                "CPU's: max %.2f/255, mean %.3f/255\n",
      covered, fogSum / std::max(covered, 1), worst, mean);
    check(covered > 2000 && fogSum / std::max(covered, 1) > 0.1, "the fog is seen");
    check(worst <= 1.5 && mean <= 0.5, "the composited fog is the CPU's (max 1.5/255, mean 0.5/255)");
    check(effects->RemoveStage(fog), "removed");
    window->Render();
    check(vtkMotionBlurTest::MaxDifference(before, vtkDeferredLightingTest::Capture(window)) == 0,
      "removed: the frame is as before");
  }

  // Off: the delegate's picture, nothing held.
  effects->MotionBlurOff();
  renderer->SetPass(forward);
  window->Render();
  const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
  renderer->SetPass(effects);
  window->Render();
  const std::vector<unsigned char> off = vtkDeferredLightingTest::Capture(window);
  check(vtkMotionBlurTest::MaxDifference(plain, off) == 0, "switched off: the delegate's picture");
  check(effects->GetAllocatedBytes() == 0, "switched off: nothing held");

  // 1x1 and an empty viewport: no error, no GL error.
  effects->SSAOOn();
  effects->MotionBlurOn();
  window->SetSize(1, 1);
  renderer->GetActiveCamera()->Azimuth(1.0);
  window->Render();
  window->SetSize(width, height);
  renderer->SetViewport(0.5, 0.5, 0.5, 0.9);
  window->Render();
  renderer->SetViewport(0, 0, 1, 1);
  window->Render();
  check(output->Errors == 0, "no error printed");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  effects->ReleaseGraphicsResources(window);
  full->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
