// vtkDeferredSSAOPass against the ray-traced reference (Embree, 256
// stratified cosine rays per pixel, same radius) on the four report scenes
// at test size (240x160), at full and at half resolution (the default).
// The bounds guard what was measured here (RMSE 0.039 to 0.118, mean
// occlusion within 0.054 of the reference); the project's goal of 0.08
// everywhere is tracked at 1280x720 by ReportSSAO, not asserted here.
#include "vtkGBufferTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkReferenceAmbientOcclusion.h"

int TestSSAOReference(int, char*[])
{
  vtkGBufferTest::Checker check;
  // One window for every case: X servers do not like many windows a process.
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
  for (const bool half : { false, true })
  for (const std::string& name : vtkAmbientOcclusionScenes::Names())
  {
    window->RemoveRenderer(renderer);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    window->AddRenderer(renderer);
    vtkAmbientOcclusionScenes::AddScene(renderer, name);
    vtkNew<vtkDeferredSSAOPass> ssao;
    ssao->SetHalfResolution(half);
    renderer->SetPass(ssao);
    window->Render();
    vtkNew<vtkImageData> estimate;
    check(ssao->ReadAmbientOcclusion(estimate), "occlusion reads back");
    vtkDataArray* values = estimate->GetPointData()->GetScalars();
    std::vector<float> ours(values->GetNumberOfTuples());
    for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
    {
      ours[k] = static_cast<float>(values->GetComponent(k, 0));
    }
    std::vector<float> reference;
    std::vector<unsigned char> covered;
    check(vtkReferenceAmbientOcclusion::Compute(
            renderer, ssao->GetGBufferPass(), ssao->GetWorldRadius(), 256, reference, covered),
      "reference computed");
    double rmse = 0.0, mae = 0.0, mean = 0.0, meanOurs = 0.0;
    vtkReferenceAmbientOcclusion::Compare(ours, reference, covered, rmse, mae);
    size_t n = 0;
    for (size_t k = 0; k < covered.size(); ++k)
    {
      mean += covered[k] ? 1.0 - reference[k] : 0.0;
      meanOurs += covered[k] ? 1.0 - ours[k] : 0.0;
      n += covered[k];
    }
    std::printf("%s %-11s radius %.3f: RMSE %.4f  MAE %.4f  (mean occlusion: reference %.3f, "
                "ours %.3f; %zu px)\n",
      half ? "half" : "full", name.c_str(), ssao->GetWorldRadius(), rmse, mae, n ? mean / n : 0.0, n ? meanOurs / n : 0.0,
      n);
    check(n > 5000, (name + ": the scene covers the view").c_str());
    check(mean / n > 0.02, (name + ": the reference sees occlusion").c_str());
    check(rmse <= 0.125, (name + ": RMSE within 0.125 of the reference").c_str());
    check(std::abs(meanOurs - mean) / n <= 0.06,
      (name + ": mean occlusion within 0.06 of the reference").c_str());
    ssao->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
