// Stiff cases for vtkDeferredSSAOPass: radius 0 gives exactly no
// occlusion; a radius 1000 times the scene stays finite and in [0, 1]; the
// same scene scaled by 1e-6 and 1e6 and offset by 1e7 gives the same
// occlusion within 1/255; parallel projection works; a 1x1 window works;
// a negative radius is refused with a warning.
#include "vtkGBufferTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkTestErrorObserver.h"

namespace
{
// One window for every case (X servers do not like many windows a process),
// let go before the test returns: a window destroyed among the static
// destructors at exit may outlive the GL library's own (OSMesa crashed
// there, by link order).
vtkSmartPointer<vtkRenderWindow>& SharedWindowPointer()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  return window;
}

vtkRenderWindow* SharedWindow()
{
  vtkSmartPointer<vtkRenderWindow>& window = SharedWindowPointer();
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetMultiSamples(0);
    window->OffScreenRenderingOn();
  }
  return window;
}

std::vector<float> Occlusion(double scale, double offset, double radius, bool parallel,
  int width = 200, int height = 150, bool* finite = nullptr)
{
  vtkNew<vtkRenderer> renderer;
  vtkRenderWindow* window = SharedWindow();
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  vtkAmbientOcclusionScenes::AddScene(renderer, "spheres");
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    actor->SetScale(scale);
    actor->SetPosition(offset, offset, offset);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(offset, offset - 17 * scale, offset + 14 * scale);
  camera->SetFocalPoint(offset, offset, offset);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(9 * scale);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkDeferredSSAOPass> ssao;
  ssao->SetRadius(radius);
  renderer->SetPass(ssao);
  window->Render();
  vtkNew<vtkImageData> image;
  ssao->ReadAmbientOcclusion(image);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  std::vector<float> result(values->GetNumberOfTuples());
  bool allFinite = true;
  for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
  {
    result[k] = static_cast<float>(values->GetComponent(k, 0));
    allFinite = allFinite && std::isfinite(result[k]) && result[k] >= 0.f && result[k] <= 1.f;
  }
  if (finite)
  {
    *finite = allFinite;
  }
  ssao->ReleaseGraphicsResources(window);
  window->RemoveRenderer(renderer);
  return result;
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double worst = a.size() == b.size() ? 0.0 : 1e30;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
  {
    worst = std::max(worst, std::abs(double(a[k]) - double(b[k])));
  }
  return worst;
}
}

int TestSSAOStability(int, char*[])
{
  vtkGBufferTest::Checker check;

  bool finite = false;
  const std::vector<float> none = Occlusion(1.0, 0.0, 0.0, false, 200, 150, &finite);
  check(std::all_of(none.begin(), none.end(), [](float v) { return v == 1.f; }),
    "radius 0 gives exactly no occlusion");

  const std::vector<float> base = Occlusion(1.0, 0.0, 0.05, false, 200, 150, &finite);
  check(finite, "default radius: finite values in [0, 1]");
  double occluded = 0.0;
  for (float v : base)
  {
    occluded += 1.0 - v;
  }
  check(occluded / base.size() > 0.01, "the scene shows occlusion");

  Occlusion(1.0, 0.0, 1000.0, false, 200, 150, &finite);
  check(finite, "a radius 1000 times the scene: finite values in [0, 1]");

  for (const auto& variant :
    { std::make_pair(1e-6, 0.0), std::make_pair(1e6, 0.0), std::make_pair(1.0, 1e7) })
  {
    const std::vector<float> other =
      Occlusion(variant.first, variant.second, 0.05, false, 200, 150, &finite);
    const double difference = MaxDifference(base, other);
    std::printf(
      "scale %g, offset %g: max difference %g\n", variant.first, variant.second, difference);
    check(finite, "scaled or offset scene: finite values");
    check(difference <= 1.0 / 255.0, "scaled or offset scene: same occlusion within 1/255");
  }

  const std::vector<float> parallel = Occlusion(1.0, 0.0, 0.05, true, 200, 150, &finite);
  double parallelOccluded = 0.0;
  for (float v : parallel)
  {
    parallelOccluded += 1.0 - v;
  }
  check(finite, "parallel projection: finite values");
  check(parallelOccluded / parallel.size() > 0.01, "parallel projection shows occlusion");

  const std::vector<float> tiny = Occlusion(1.0, 0.0, 0.05, false, 1, 1, &finite);
  check(tiny.size() == 1 && finite, "1x1 window");

  vtkNew<vtkDeferredSSAOPass> ssao;
  vtkNew<vtkTest::ErrorObserver> warnings;
  ssao->AddObserver(vtkCommand::WarningEvent, warnings);
  ssao->SetRadius(-1.0);
  check(warnings->GetWarning() != 0 && ssao->GetRadius() == 0.05, "negative radius refused");
  SharedWindowPointer() = nullptr;
  return check.ExitCode();
}
