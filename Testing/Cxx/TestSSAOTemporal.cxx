// vtkDeferredSSAOPass's temporal accumulation against the ray-traced
// reference (Embree, 256 rays per pixel) on the four report scenes at test
// size, half resolution: at a quarter of the default samples (1 direction
// of 6 steps, blur radius 1, against 4 x 6, blur 3) the error falls as still
// frames add up and after 16 frames is at most the default's; 16 frames are
// counted, and a motion of the camera restarts the mean. Without
// accumulation every frame counts alone.
#include "vtkGBufferTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkCamera.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkReferenceAmbientOcclusion.h"

namespace
{
std::vector<float> ReadOcclusion(vtkDeferredSSAOPass* ssao)
{
  vtkNew<vtkImageData> estimate;
  ssao->ReadAmbientOcclusion(estimate);
  vtkDataArray* values = estimate->GetPointData()->GetScalars();
  std::vector<float> ours(values ? values->GetNumberOfTuples() : 0);
  for (size_t k = 0; k < ours.size(); ++k)
  {
    ours[k] = static_cast<float>(values->GetComponent(static_cast<vtkIdType>(k), 0));
  }
  return ours;
}
}

int TestSSAOTemporal(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  auto window = vtkGBufferTest::MakeWindow(renderer, 240, 160);
  for (const std::string& name : vtkAmbientOcclusionScenes::Names())
  {
    window->RemoveRenderer(renderer);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    window->AddRenderer(renderer);
    vtkAmbientOcclusionScenes::AddScene(renderer, name);
    vtkNew<vtkDeferredSSAOPass> ssao;
    renderer->SetPass(ssao);
    window->Render();
    check(ssao->GetNumberOfAccumulatedFrames() == 1, "without accumulation a frame counts alone");
    std::vector<float> reference;
    std::vector<unsigned char> covered;
    vtkReferenceAmbientOcclusion::Compute(
      renderer, ssao->GetGBufferPass(), ssao->GetWorldRadius(), 256, reference, covered);
    double rmse[3] = { 0.0, 0.0, 0.0 }, mae = 0.0;
    vtkReferenceAmbientOcclusion::Compare(ReadOcclusion(ssao), reference, covered, rmse[0], mae);

    // A quarter of the samples: one direction (of 4) a frame, turning from
    // frame to frame, and a narrower blur (1 for 3: the frames average what
    // the blur did).
    ssao->SetNumberOfDirections(1);
    ssao->SetBlurRadius(1);
    ssao->TemporalAccumulationOn();
    for (int frame = 1; frame <= 16; ++frame)
    {
      window->Render();
      if (frame == 1)
      {
        vtkReferenceAmbientOcclusion::Compare(
          ReadOcclusion(ssao), reference, covered, rmse[1], mae);
      }
    }
    vtkReferenceAmbientOcclusion::Compare(ReadOcclusion(ssao), reference, covered, rmse[2], mae);
    std::printf("%-11s RMSE: 4x6 %.4f; 1x6 temporal after 1 frame %.4f, after 16 %.4f\n",
      name.c_str(), rmse[0], rmse[1], rmse[2]);
    check(ssao->GetNumberOfAccumulatedFrames() == 16, "16 still frames are accumulated");
    check(rmse[2] < 0.9 * rmse[1], (name + ": 16 frames have less error than one").c_str());
    check(rmse[2] <= rmse[0],
      (name +
        ": 16 frames of a quarter of the samples: no more error "
        "than the default samples")
        .c_str());
    renderer->GetActiveCamera()->Azimuth(1.0);
    window->Render();
    check(ssao->GetNumberOfAccumulatedFrames() == 1, "a camera motion restarts the mean");
    ssao->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
