// Helpers for the motion blur tests: the slides' scenes and pixel access.
#ifndef vtkMotionBlurTestUtilities_h
#define vtkMotionBlurTestUtilities_h

#include "vtkDeferredLightingTestUtilities.h"
#include "vtkRadiusMotionBlurPass.h"

namespace vtkMotionBlurTest
{
/// Largest per-channel difference of two captures, and how many values differ.
inline int MaxDifference(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int* count = nullptr)
{
  int worst = a.size() == b.size() ? 0 : 255;
  int differing = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    const int d = std::abs(int(a[i]) - int(b[i]));
    worst = std::max(worst, d);
    differing += d > 0 ? 1 : 0;
  }
  if (count)
  {
    *count = differing;
  }
  return worst;
}

/// A small sphere halfway between the camera and the demo scene, made the
/// camera's focal point (the camera then orbits around it).
inline vtkSmartPointer<vtkActor> AddFocalSphere(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double p[3], f[3];
  camera->GetPosition(p);
  camera->GetFocalPoint(f);
  double centre[3] = { 0.5 * (p[0] + f[0]), 0.5 * (p[1] + f[1]), 0.5 * (p[2] + f[2]) };
  camera->SetFocalPoint(centre);
  vtkNew<vtkSphereSource> source;
  source->SetRadius(1.2);
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.9, 0.2);
  actor->SetPosition(centre);
  renderer->AddActor(actor);
  renderer->ResetCameraClippingRange();
  return actor;
}
}

#endif
