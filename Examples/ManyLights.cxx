// ManyLights: hundreds of coloured point lights on real data, lit once per
// pixel by the deferred lighting (tiled light culling).
//
//   vtkDeferredManyLights MESH.ply OUT.png [LIGHTS]
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s MESH.ply OUT.png [LIGHTS]\n", argv[0]);
    return EXIT_FAILURE;
  }
  const int lights = argc > 3 ? std::max(0, std::atoi(argv[3])) : 256;
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> model;
  model->SetMapper(mapper);
  vtkNew<vtkPlaneSource> floor;
  const double size = 3.0 * (bounds[1] - bounds[0]);
  const double cx = 0.5 * (bounds[0] + bounds[1]), cz = 0.5 * (bounds[4] + bounds[5]);
  floor->SetOrigin(cx - size / 2, bounds[2], cz - size / 2);
  floor->SetPoint1(cx + size / 2, bounds[2], cz - size / 2);
  floor->SetPoint2(cx - size / 2, bounds[2], cz + size / 2);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(floor->GetOutputPort());
  vtkNew<vtkActor> ground;
  ground->SetMapper(floorMapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(model);
  renderer->AddActor(ground);
  renderer->SetBackground(0.02, 0.02, 0.04);

  // Point lights of random hues just above the floor, each reaching a
  // fraction of the scene (quadratic attenuation).
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.2);
  renderer->AddLight(head);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  for (int i = 0; i < lights; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    double rgb[3];
    vtkMath::HSVToRGB(random->GetNextRangeValue(0, 1), 0.8, 1.0, rgb, rgb + 1, rgb + 2);
    light->SetColor(rgb);
    const double x = cx + random->GetNextRangeValue(-0.5, 0.5) * size;
    const double z = cz + random->GetNextRangeValue(-0.5, 0.5) * size;
    light->SetPosition(x, bounds[2] + 0.02 * size, z);
    light->SetAttenuationValues(0.0, 0.0, 3000.0 / (size * size));
    light->SetIntensity(0.6);
    renderer->AddLight(light);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(25);
  renderer->GetActiveCamera()->Zoom(1.6);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkDeferredPipeline> pipeline; // more lights than MaximumForwardLights: deferred
  renderer->SetPass(pipeline);
  window->Render();
  std::printf("%d lights, %d of them culled to screen tiles\n", lights,
    pipeline->GetLightingPass()->GetNumberOfTiledLights());

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(argv[2]);
  writer->Write();
  pipeline->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}
