// False occlusion on convex surfaces and contact darkening (issue 24's
// SSAO goal): a convex body occludes none of itself, so any occlusion
// vtkDeferredSSAOPass finds on it is false; where the ray-traced reference
// (Embree) sees a sphere touch a plane, the pass must still darken.
// Measured at full and half resolution (the default), in perspective and
// parallel projection, against issue 24's bounds: false occlusion at most
// 0.005 (before the samples were moved onto their slice: 0.008 to 0.013),
// contact darkening at least 0.02 (measured 0.18 to 0.25).
#include "vtkGBufferTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkReferenceAmbientOcclusion.h"

#include "vtkCubeSource.h"
#include "vtkSphereSource.h"

namespace
{
void AddConvexScene(vtkRenderer* renderer, const std::string& name)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (name == "sphere")
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(2.0);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(48);
    vtkAmbientOcclusionScenes::AddPolyData(renderer, sphere->GetOutputPort());
  }
  else // "box": flat faces and creases
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetXLength(3.0);
    cube->SetYLength(2.0);
    cube->SetZLength(1.5);
    auto actor = vtkAmbientOcclusionScenes::AddPolyData(renderer, cube->GetOutputPort());
    actor->RotateZ(30);
    actor->RotateX(20);
  }
  camera->SetPosition(3, -7, 4);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(35);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
}

// Mean occlusion (1 - visibility) of `values` over the covered pixels
// where `select` holds.
template <typename Select>
double MeanOcclusion(const std::vector<float>& values, const std::vector<unsigned char>& covered,
  Select select, size_t& count)
{
  double sum = 0.0;
  count = 0;
  for (size_t k = 0; k < values.size(); ++k)
  {
    if (covered[k] && select(k))
    {
      sum += 1.0 - values[k];
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

bool Measure(vtkRenderWindow* window, vtkSmartPointer<vtkRenderer>& renderer, bool half,
  bool parallel, const std::string& name, std::vector<float>& ours, std::vector<float>& reference,
  std::vector<unsigned char>& covered, vtkGBufferTest::Checker& check)
{
  window->RemoveRenderer(renderer);
  renderer = vtkSmartPointer<vtkRenderer>::New();
  window->AddRenderer(renderer);
  if (name == "contact")
  {
    vtkAmbientOcclusionScenes::AddScene(renderer, "spheres");
  }
  else
  {
    AddConvexScene(renderer, name);
  }
  renderer->GetActiveCamera()->SetParallelProjection(parallel);
  if (parallel)
  {
    renderer->ResetCamera();
    renderer->ResetCameraClippingRange();
  }
  vtkNew<vtkDeferredSSAOPass> ssao;
  ssao->SetHalfResolution(half);
  renderer->SetPass(ssao);
  window->Render();
  vtkNew<vtkImageData> estimate;
  const bool read = ssao->ReadAmbientOcclusion(estimate);
  check(read, "occlusion reads back");
  vtkDataArray* values = read ? estimate->GetPointData()->GetScalars() : nullptr;
  ours.assign(values ? values->GetNumberOfTuples() : 0, 1.f);
  for (size_t k = 0; k < ours.size(); ++k)
  {
    ours[k] = static_cast<float>(values->GetComponent(static_cast<vtkIdType>(k), 0));
  }
  const bool computed = vtkReferenceAmbientOcclusion::Compute(
    renderer, ssao->GetGBufferPass(), ssao->GetWorldRadius(), 128, reference, covered);
  check(computed, "reference computed");
  ssao->ReleaseGraphicsResources(window);
  return read && computed && ours.size() == covered.size();
}
}

int TestSSAOConvex(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
  for (const bool parallel : { false, true })
  {
    for (const bool half : { false, true })
    {
      const std::string mode =
        std::string(half ? "half" : "full") + (parallel ? ", parallel" : ", perspective");
      for (const std::string name : { "sphere", "box", "contact" })
      {
        std::vector<float> ours, reference;
        std::vector<unsigned char> covered;
        if (!Measure(window, renderer, half, parallel, name, ours, reference, covered, check))
        {
          continue;
        }
        size_t n = 0, all = 0;
        const double referenceMean =
          MeanOcclusion(reference, covered, [](size_t) { return true; }, all);
        if (name != "contact")
        {
          const double falseOcclusion = MeanOcclusion(ours, covered, [](size_t) { return true; }, n);
          std::printf("%-22s %-7s false occlusion %.4f (reference %.4f; %zu px)\n", mode.c_str(),
            name.c_str(), falseOcclusion, referenceMean, n);
          check(n > 3000, (mode + " " + name + ": the body covers the view").c_str());
          check(referenceMean < 1e-3, (mode + " " + name + ": the reference sees none").c_str());
          check(falseOcclusion <= 0.005,
            (mode + " " + name + ": false occlusion at most 0.005").c_str());
        }
        else
        {
          // Where the reference darkens by a tenth or more: the contacts.
          const double darkening = MeanOcclusion(
            ours, covered, [&](size_t k) { return reference[k] <= 0.9f; }, n);
          const double referenceDarkening = MeanOcclusion(
            reference, covered, [&](size_t k) { return reference[k] <= 0.9f; }, n);
          std::printf("%-22s %-7s contact darkening %.4f (reference %.4f; %zu px)\n",
            mode.c_str(), name.c_str(), darkening, referenceDarkening, n);
          check(n > 500, (mode + ": the reference sees contacts").c_str());
          check(darkening >= 0.02, (mode + ": contact darkening at least 0.02").c_str());
        }
      }
    }
  }
  return check.ExitCode();
}
