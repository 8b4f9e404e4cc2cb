// Helpers for the motion blur tests: the slides' scenes, pixel access and a
// G-buffer with NaN velocities.
#ifndef vtkMotionBlurTestUtilities_h
#define vtkMotionBlurTestUtilities_h

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkGBufferPass.h"
#include "vtkObjectFactory.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkTextureObject.h"

#include <limits>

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

namespace
{
/// A G-buffer whose velocity channel gets NaN and infinities written into
/// it after it is filled, as a broken matrix upstream would leave it: rows
/// [Begin, End) get NaN, +inf and -inf in turn (all rows when Begin = 0 and
/// End = the height).
class vtkPoisonedGBufferPass : public vtkGBufferPass
{
public:
  static vtkPoisonedGBufferPass* New();
  vtkTypeMacro(vtkPoisonedGBufferPass, vtkGBufferPass);
  int Begin = 0;
  int End = 0;
  void Render(const vtkRenderState* s) override
  {
    this->Superclass::Render(s);
    vtkTextureObject* velocity = this->GetChannelTexture(VELOCITY);
    if (!velocity || this->End <= this->Begin)
    {
      return;
    }
    const float bad[3] = { std::numeric_limits<float>::quiet_NaN(),
      std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity() };
    const int w = static_cast<int>(velocity->GetWidth());
    const int rows = this->End - this->Begin;
    std::vector<float> values(2 * static_cast<size_t>(w) * rows);
    for (size_t k = 0; k < values.size(); ++k)
    {
      values[k] = bad[(k / (2 * w)) % 3];
    }
    velocity->Activate();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, this->Begin, w, rows, GL_RG, GL_FLOAT, values.data());
    velocity->Deactivate();
  }
};
vtkStandardNewMacro(vtkPoisonedGBufferPass);
}

/// How many pixels of an RGB capture are pure black.
inline int BlackPixels(const std::vector<unsigned char>& rgb)
{
  int black = 0;
  for (size_t k = 0; k + 2 < rgb.size(); k += 3)
  {
    black += (rgb[k] == 0 && rgb[k + 1] == 0 && rgb[k + 2] == 0) ? 1 : 0;
  }
  return black;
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
