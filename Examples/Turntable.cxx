// Turntable: a motion-blurred turntable of real data saved to PNG files.
//
//   vtkDeferredTurntable MESH.stl OUT_PREFIX [FRAMES]
//
// The camera turns 360 / FRAMES degrees a frame; the pipeline blurs each
// frame by the motion since the one before (COVERAGE, the default method).
// The capture does not re-render (a re-render of an unchanged scene would be
// a still, sharp frame).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s MESH.stl OUT_PREFIX [FRAMES]\n", argv[0]);
    return EXIT_FAILURE;
  }
  const int frames = argc > 3 ? std::max(1, std::atoi(argv[3])) : 12;
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.8, 0.7);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.15, 0.16, 0.2);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMotionBlur(true);
  renderer->SetPass(pipeline);
  window->Render(); // the frame before the first: the blur needs a previous one

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  for (int frame = 0; frame < frames; ++frame)
  {
    renderer->GetActiveCamera()->Azimuth(360.0 / frames);
    renderer->ResetCameraClippingRange();
    window->Render();
    char name[32];
    std::snprintf(name, sizeof(name), "_%04d.png", frame);
    capture->Modified();
    writer->SetFileName((std::string(argv[2]) + name).c_str());
    writer->Write();
    std::printf(
      "%s%s blurred: %s\n", argv[2], name, pipeline->GetMotionBlurApplied() ? "yes" : "no");
  }
  pipeline->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}
