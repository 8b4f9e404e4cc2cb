// The scenes the ambient occlusion is measured on (tests and the report):
// an isosurface of vtkRTAnalyticSource, a grid of spheres on a plane, a
// dense cloud of glyphed spheres like a molecule, and a height-field
// terrain. Each adds white actors and sets the camera.
#ifndef vtkAmbientOcclusionScenes_h
#define vtkAmbientOcclusionScenes_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourFilter.h"
#include "vtkGlyph3D.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <string>
#include <vector>

namespace vtkAmbientOcclusionScenes
{
inline const std::vector<std::string>& Names()
{
  static const std::vector<std::string> names = { "isosurface", "spheres", "molecule", "terrain" };
  return names;
}

inline vtkSmartPointer<vtkActor> AddPolyData(vtkRenderer* renderer, vtkAlgorithmOutput* port)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor;
}

/// Add scene `name` to the renderer; returns false for an unknown name.
inline bool AddScene(vtkRenderer* renderer, const std::string& name)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (name == "isosurface")
  {
    vtkNew<vtkRTAnalyticSource> source;
    source->SetWholeExtent(-10, 10, -10, 10, -10, 10);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(source->GetOutputPort());
    contour->SetValue(0, 157.0);
    AddPolyData(renderer, contour->GetOutputPort());
    camera->SetPosition(18, -26, 22);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }
  else if (name == "spheres")
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-8, -8, 0);
    plane->SetPoint1(8, -8, 0);
    plane->SetPoint2(-8, 8, 0);
    AddPolyData(renderer, plane->GetOutputPort());
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(1.2);
        sphere->SetCenter(-5.25 + 3.5 * i, -5.25 + 3.5 * j, 1.2);
        sphere->SetThetaResolution(48);
        sphere->SetPhiResolution(24);
        AddPolyData(renderer, sphere->GetOutputPort());
      }
    }
    camera->SetPosition(0, -17, 14);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }
  else if (name == "molecule")
  {
    vtkNew<vtkPolyData> centres;
    vtkNew<vtkPoints> points;
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(5);
    while (points->GetNumberOfPoints() < 400)
    {
      const double p[3] = { random->GetNextRangeValue(-6, 6), random->GetNextRangeValue(-6, 6),
        random->GetNextRangeValue(-6, 6) };
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 36.0)
      {
        points->InsertNextPoint(p);
      }
    }
    centres->SetPoints(points);
    vtkNew<vtkSphereSource> atom;
    atom->SetRadius(0.9);
    atom->SetThetaResolution(16);
    atom->SetPhiResolution(10);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(centres);
    glyphs->SetSourceConnection(atom->GetOutputPort());
    glyphs->ScalingOff();
    AddPolyData(renderer, glyphs->GetOutputPort());
    camera->SetPosition(0, -22, 6);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }
  else if (name == "terrain")
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20, -20, 0);
    plane->SetPoint1(20, -20, 0);
    plane->SetPoint2(-20, 20, 0);
    plane->SetResolution(160, 160);
    plane->Update();
    vtkNew<vtkPolyData> terrain;
    terrain->DeepCopy(plane->GetOutput());
    vtkPoints* p = terrain->GetPoints();
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
    {
      double x[3];
      p->GetPoint(i, x);
      x[2] = 2.5 * std::sin(0.35 * x[0]) * std::cos(0.3 * x[1]) +
        1.2 * std::sin(0.9 * x[0] + 0.4 * x[1]) + 0.6 * std::cos(1.7 * x[1] - 0.8 * x[0]);
      p->SetPoint(i, x);
    }
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(terrain);
    AddPolyData(renderer, normals->GetOutputPort());
    camera->SetPosition(0, -30, 18);
    camera->SetFocalPoint(0, 0, -2);
    camera->SetViewUp(0, 0, 1);
  }
  else
  {
    return false;
  }
  camera->SetViewAngle(35);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCameraClippingRange();
  return true;
}
}

#endif
