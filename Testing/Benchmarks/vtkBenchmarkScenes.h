// vtkBenchmarkScenes.h: scenes the benchmark programs share.
#ifndef vtkBenchmarkScenes_h
#define vtkBenchmarkScenes_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <functional>

namespace vtkBenchmark
{
/// The renderer's lights replaced by a dim headlight plus `lights` - 1
/// coloured point lights (no cone), each placed, and given its fall-off, by
/// `place` from the same random sequence that chose its hue.
inline void AddPointLights(vtkRenderer* renderer, int lights,
  const std::function<void(vtkMinimalStandardRandomSequence*, vtkLight*)>& place)
{
  renderer->RemoveAllLights();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.2);
  renderer->AddLight(head);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(11);
  for (int i = 1; i < lights; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    double rgb[3];
    vtkMath::HSVToRGB(random->GetNextRangeValue(0, 1), 0.7, 1.0, rgb, rgb + 1, rgb + 2);
    light->SetColor(rgb);
    place(random, light);
    renderer->AddLight(light);
  }
}

/// A ground of 120 x 120 units carrying a grid of `objects` spheres, lit
/// by a dim headlight plus `lights` - 1 coloured point lights with
/// inverse-square fall-off spread over the ground (each reaches about 5
/// units before its contribution drops below 1/512), seen from above.
inline void AddLightsScene(vtkRenderer* renderer, int lights, int objects)
{
  const double extent = 60.0;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-extent, -extent, 0);
  plane->SetPoint1(extent, -extent, 0);
  plane->SetPoint2(-extent, extent, 0);
  plane->SetResolution(16, 16);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> ground;
  ground->SetMapper(planeMapper);
  ground->GetProperty()->SetColor(0.8, 0.8, 0.8);
  renderer->AddActor(ground);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(objects))));
  for (int k = 0; k < objects; ++k)
  {
    vtkNew<vtkActor> ball;
    ball->SetMapper(sphereMapper);
    const double step = 2.0 * extent / (side + 1);
    ball->SetPosition(-extent + step * (1 + k % side), -extent + step * (1 + k / side), 1.0);
    ball->GetProperty()->SetSpecular(0.4);
    ball->GetProperty()->SetSpecularPower(30);
    renderer->AddActor(ball);
  }

  AddPointLights(renderer, lights,
    [extent](vtkMinimalStandardRandomSequence* random, vtkLight* light)
    {
      light->SetPosition(random->GetNextRangeValue(-extent, extent),
        random->GetNextRangeValue(-extent, extent), random->GetNextRangeValue(1.5, 4.0));
      light->SetAttenuationValues(0.0, 0.0, 40.0);
    });

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -1.25 * extent, 1.0 * extent);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(50);
  renderer->ResetCameraClippingRange();
}
}

#endif
