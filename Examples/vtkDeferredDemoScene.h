// vtkDeferredDemoScene.h: the scene shared by the demo and the regression
// tests: a scalar-coloured isosurface of vtkRTAnalyticSource over a
// textured ground plane, a two-sided (cut open) sphere, wide unlit outline
// lines and an unlit cube. Header-only so that examples copy it easily.
#ifndef vtkDeferredDemoScene_h
#define vtkDeferredDemoScene_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourFilter.h"
#include "vtkCubeSource.h"
#include "vtkElevationFilter.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <vector>

namespace vtkDeferredDemo
{
/// The actors of the scene, for callers that move them.
struct Scene
{
  vtkSmartPointer<vtkActor> Isosurface;
  vtkSmartPointer<vtkActor> Ground;
  vtkSmartPointer<vtkActor> OpenSphere;
  vtkSmartPointer<vtkActor> Outline;
  vtkSmartPointer<vtkActor> Cube;
};

/// A checkerboard texture of n x n squares, 8 pixels each.
inline vtkSmartPointer<vtkTexture> MakeCheckerTexture(int n = 8)
{
  const int size = 8 * n;
  vtkNew<vtkImageData> image;
  image->SetDimensions(size, size, 1);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(size) * size);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const bool dark = ((i / 8) + (j / 8)) % 2 == 0;
      const unsigned char rgb[3] = { static_cast<unsigned char>(dark ? 70 : 220),
        static_cast<unsigned char>(dark ? 90 : 220), static_cast<unsigned char>(dark ? 120 : 200) };
      colors->SetTypedTuple(static_cast<vtkIdType>(j) * size + i, rgb);
    }
  }
  image->GetPointData()->SetScalars(colors);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOff();
  return texture;
}

/// Replace the renderer's lights by a dim headlight and `count` coloured
/// point lights with inverse-square fall-off (attenuation (0, 0,
/// `quadratic`)) at `height` above the ground: pools of light. A light is
/// negligible (below 1/512) beyond sqrt(1024 * intensity / quadratic); the
/// defaults give small pools that reach 14 units.
inline void AddColouredLights(vtkRenderer* renderer, int count, double headlight = 0.5,
  double height = 0.5, double quadratic = 8.0, double intensity = 1.5)
{
  renderer->RemoveAllLights();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(headlight);
  renderer->AddLight(head);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(3);
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    const double hue = random->GetNextRangeValue(0, 1);
    double rgb[3];
    vtkMath::HSVToRGB(hue, 0.8, 1.0, rgb, rgb + 1, rgb + 2);
    light->SetColor(rgb);
    light->SetPosition(
      random->GetNextRangeValue(-15, 15), random->GetNextRangeValue(-15, 15), -11.0 + height);
    light->SetAttenuationValues(0.0, 0.0, quadratic);
    light->SetIntensity(intensity);
    renderer->AddLight(light);
  }
}

/// Add the scene to `renderer` and frame the camera on it.
inline Scene AddScene(vtkRenderer* renderer)
{
  Scene scene;

  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(source->GetOutputPort());
  contour->SetValue(0, 157.0);
  contour->ComputeNormalsOn();
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(contour->GetOutputPort());
  elevation->SetLowPoint(0, 0, -10);
  elevation->SetHighPoint(0, 0, 10);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> isoMapper;
  isoMapper->SetInputConnection(elevation->GetOutputPort());
  isoMapper->SetLookupTable(lut);
  isoMapper->SetScalarRange(0.2, 0.8);
  scene.Isosurface = vtkSmartPointer<vtkActor>::New();
  scene.Isosurface->SetMapper(isoMapper);
  scene.Isosurface->GetProperty()->SetSpecular(0.4);
  scene.Isosurface->GetProperty()->SetSpecularPower(40.0);
  scene.Isosurface->GetProperty()->SetInterpolationToPhong();
  renderer->AddActor(scene.Isosurface);

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-16, -16, -11);
  plane->SetPoint1(16, -16, -11);
  plane->SetPoint2(-16, 16, -11);
  plane->SetResolution(4, 4);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  scene.Ground = vtkSmartPointer<vtkActor>::New();
  scene.Ground->SetMapper(planeMapper);
  scene.Ground->SetTexture(MakeCheckerTexture());
  scene.Ground->GetProperty()->SetAmbient(0.1);
  renderer->AddActor(scene.Ground);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(4.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->SetStartTheta(40.0);
  sphere->SetEndTheta(320.0);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  scene.OpenSphere = vtkSmartPointer<vtkActor>::New();
  scene.OpenSphere->SetMapper(sphereMapper);
  scene.OpenSphere->SetPosition(11, -9, -6);
  scene.OpenSphere->RotateZ(-60);
  scene.OpenSphere->GetProperty()->SetColor(1.0, 0.55, 0.2);
  scene.OpenSphere->GetProperty()->SetSpecular(0.8);
  scene.OpenSphere->GetProperty()->SetSpecularColor(1.0, 1.0, 0.6);
  scene.OpenSphere->GetProperty()->SetSpecularPower(90.0);
  renderer->AddActor(scene.OpenSphere);

  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  scene.Outline = vtkSmartPointer<vtkActor>::New();
  scene.Outline->SetMapper(outlineMapper);
  scene.Outline->GetProperty()->SetColor(0.9, 0.9, 0.3);
  scene.Outline->GetProperty()->SetLineWidth(2.0);
  renderer->AddActor(scene.Outline);

  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(4);
  cube->SetYLength(4);
  cube->SetZLength(4);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  scene.Cube = vtkSmartPointer<vtkActor>::New();
  scene.Cube->SetMapper(cubeMapper);
  scene.Cube->SetPosition(-12, -12, -9);
  scene.Cube->GetProperty()->SetColor(0.3, 0.8, 0.4);
  scene.Cube->GetProperty()->LightingOff();
  renderer->AddActor(scene.Cube);

  renderer->SetBackground(0.15, 0.16, 0.2);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Elevation(-55.0);
  camera->Azimuth(25.0);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(1.35);
  renderer->ResetCameraClippingRange();
  return scene;
}

/// copies x copies demo scenes side by side (36 units apart), seen from
/// above at 30 degrees: a heavier scene for the benchmarks.
inline std::vector<Scene> AddSceneGrid(vtkRenderer* renderer, int copies)
{
  std::vector<Scene> scenes;
  for (int k = 0; k < copies * copies; ++k)
  {
    scenes.push_back(AddScene(renderer));
    const Scene& scene = scenes.back();
    for (vtkActor* actor : { scene.Isosurface.Get(), scene.Ground.Get(), scene.OpenSphere.Get(),
           scene.Outline.Get(), scene.Cube.Get() })
    {
      actor->AddPosition(36.0 * (k % copies), 36.0 * (k / copies), 0.0);
    }
  }
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(-30);
  renderer->ResetCameraClippingRange();
  return scenes;
}
}

#endif
