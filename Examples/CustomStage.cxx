// CustomStage: a stage of one's own in the deferred frame.
//
//   vtkDeferredCustomStage GEARS.stl OUT.png
//
// vtkDepthFogStage (vtkDepthFogStage.h, beside this file) is defined
// outside the module, as an application would: it declares the G-buffer
// channel it reads (DEPTH), and vtkDeferredPipeline allocates it, runs the
// stage after the lighting and lists it in the frame report. Switched off,
// the report says it was left out, and the G-buffer no longer holds DEPTH
// for it (here the frame is then lit forward: nothing reads the G-buffer).
#include "vtkDepthFogStage.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
void PrintStage(vtkDeferredPipeline* pipeline, const char* name)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const int stage = report->FindStage(name);
  std::cout << name << ": " << (report->GetStageRan(stage) ? "ran" : "left out: ")
            << report->GetStageReason(stage)
            << "; G-buffer channels:" << vtkGBufferChannels::GetNames(report->GetChannels())
            << "\n";
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " MESH.stl OUT.png\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.6, 0.35);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.75, 0.8, 0.85);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(55);
  renderer->GetActiveCamera()->Dolly(1.3);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkDeferredPipeline> pipeline;
  renderer->SetPass(pipeline);
  // The stage: fog from the data's nearest side, thick at its far side.
  double bounds[6];
  actor->GetBounds(bounds);
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double distance = renderer->GetActiveCamera()->GetDistance();
  vtkNew<vtkDepthFogStage> fog;
  fog->SetStart(distance - radius);
  fog->SetDensity(1.5 / radius);
  fog->SetColor(renderer->GetBackground());
  pipeline->AddStage(fog, vtkDeferredStage::AFTER_LIGHTING);

  window->Render();
  PrintStage(pipeline, "Depth fog");
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  capture->ReadFrontBufferOff();
  capture->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[2]);
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();

  fog->EnabledOff(); // left out, and said so
  window->Render();
  PrintStage(pipeline, "Depth fog");
  pipeline->RemoveStage(fog);
  return EXIT_SUCCESS;
}
