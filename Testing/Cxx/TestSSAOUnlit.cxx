// SSAO leaves unlit fragments alone by default (as vtkSSAOPass does): the
// demo scene's unlit outline and cube change by at most 1/255 with SSAO on,
// over deferred and over forward lighting, while lit surfaces darken; with
// OccludeUnlitProps on they darken too (so the check can fail).
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkPlane.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"

namespace
{
struct Change
{
  int UnlitWorst = 0;
  int UnlitPixels = 0;
  int LitDarkened = 0;
};

Change Measure(vtkRenderWindow* window, vtkRenderer* renderer, bool lighting, bool occludeUnlit)
{
  vtkNew<vtkDeferredPipeline> plain;
  plain->SetLighting(lighting);
  plain->SetMaximumForwardLights(0);
  renderer->SetPass(plain);
  window->Render();
  const std::vector<unsigned char> before = vtkDeferredLightingTest::Capture(window);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetLighting(lighting);
  pipeline->SSAOOn();
  pipeline->GetSSAOPass()->SetRadius(0.08);
  pipeline->GetSSAOPass()->SetOccludeUnlitProps(occludeUnlit);
  renderer->SetPass(pipeline);
  window->Render();
  const std::vector<unsigned char> after = vtkDeferredLightingTest::Capture(window);
  // Which pixels are unlit: the G-buffer's material of a deferred frame.
  vtkNew<vtkDeferredPipeline> probe;
  probe->SetMaximumForwardLights(0);
  renderer->SetPass(probe);
  window->Render();
  vtkNew<vtkImageData> material;
  probe->GetGBufferPass()->ReadChannel(vtkGBufferPass::MATERIAL, material);
  vtkNew<vtkImageData> depth;
  probe->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkDataArray* lit = material->GetPointData()->GetArray("Lighting");
  vtkDataArray* windowDepth = depth->GetPointData()->GetArray("WindowDepth");
  Change change;
  for (vtkIdType k = 0; k < lit->GetNumberOfTuples(); ++k)
  {
    if (windowDepth->GetComponent(k, 0) >= 1.0)
    {
      continue;
    }
    int worst = 0;
    bool darker = false;
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(int(after[3 * k + c]) - int(before[3 * k + c])));
      darker = darker || after[3 * k + c] + 4 < before[3 * k + c];
    }
    if (lit->GetComponent(k, 0) < 0.5)
    {
      change.UnlitWorst = std::max(change.UnlitWorst, worst);
      ++change.UnlitPixels;
    }
    else
    {
      change.LitDarkened += darker ? 1 : 0;
    }
  }
  std::printf("%s lighting, OccludeUnlitProps %d: %d unlit pixels change by at most %d/255; %d lit "
              "pixels darkened by more than 4/255\n",
    lighting ? "deferred" : "forward", occludeUnlit ? 1 : 0, change.UnlitPixels, change.UnlitWorst,
    change.LitDarkened);
  plain->ReleaseGraphicsResources(window);
  pipeline->ReleaseGraphicsResources(window);
  probe->ReleaseGraphicsResources(window);
  return change;
}
}

int TestSSAOUnlit(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 200);
  vtkDeferredDemo::AddScene(renderer); // unlit wide outline and unlit cube
  for (bool lighting : { true, false })
  {
    const Change change = Measure(window, renderer, lighting, false);
    check(change.UnlitPixels > 500, "the scene has unlit pixels");
    check(change.UnlitWorst <= 1, "SSAO changes no unlit pixel by more than 1/255");
    check(change.LitDarkened > 500, "SSAO darkens the lit surfaces");
    const Change occluded = Measure(window, renderer, lighting, true);
    check(occluded.UnlitWorst > 8, "with OccludeUnlitProps the unlit pixels darken");
  }

  // Over forward lighting, a prop the G-buffer cannot hold (an image
  // slice of vtkImageResliceMapper, drawn forward) in front of held ones
  // keeps its colour: SSAO darkens only where the target shows what the
  // G-buffer holds. (It was a PBR sphere, which the G-buffer holds now.)
  auto placement = vtkMotionBlurTest::AddFocalSphere(renderer);
  double b[6];
  placement->GetBounds(b);
  renderer->RemoveActor(placement);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double size = b[1] - b[0];
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  wavelet->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(wavelet->GetOutput());
  image->SetSpacing(size / 20, size / 20, size / 20);
  image->SetOrigin(centre);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(centre);
  plane->SetNormal(renderer->GetActiveCamera()->GetViewPlaneNormal());
  vtkNew<vtkImageResliceMapper> resliceMapper;
  resliceMapper->SetInputData(image);
  resliceMapper->SetSlicePlane(plane);
  vtkNew<vtkImageSlice> metal;
  metal->SetMapper(resliceMapper);
  metal->GetProperty()->SetColorWindow(200);
  metal->GetProperty()->SetColorLevel(150);
  renderer->AddViewProp(metal);
  check(!vtkGBufferPass::CanHold(metal), "the slice is a prop the G-buffer cannot hold");
  vtkNew<vtkDeferredPipeline> plain;
  plain->LightingOff();
  vtkNew<vtkDeferredPipeline> occluded;
  occluded->LightingOff();
  occluded->SSAOOn();
  occluded->GetSSAOPass()->SetRadius(0.08);
  metal->VisibilityOff();
  renderer->SetPass(plain);
  window->Render();
  const std::vector<unsigned char> without = vtkDeferredLightingTest::Capture(window);
  metal->VisibilityOn();
  window->Render();
  const std::vector<unsigned char> with = vtkDeferredLightingTest::Capture(window);
  renderer->SetPass(occluded);
  occluded->GlobalWarningDisplayOff(); // (it warns that the slice gets no SSAO)
  window->Render();
  occluded->GlobalWarningDisplayOn();
  const std::vector<unsigned char> darkened = vtkDeferredLightingTest::Capture(window);
  int sphere = 0;
  int worst = 0;
  for (size_t k = 0; k + 2 < with.size(); k += 3)
  {
    bool covered = false;
    for (int c = 0; c < 3; ++c)
    {
      covered = covered || std::abs(int(with[k + c]) - int(without[k + c])) > 8;
    }
    if (covered)
    {
      ++sphere;
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(int(darkened[k + c]) - int(with[k + c])));
      }
    }
  }
  std::printf(
    "a forward slice in front: %d pixels, SSAO changes them by at most %d/255\n", sphere, worst);
  check(sphere > 300, "the slice covers pixels");
  check(worst <= 1, "SSAO over forward lighting leaves a prop it cannot reach alone");
  plain->ReleaseGraphicsResources(window);
  occluded->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
