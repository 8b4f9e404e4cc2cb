// QuickStart: the pipeline in three lines, on real data.
//
//   vtkDeferredQuickStart BUNNY.ply OUT.png
//
// Reads a mesh, switches on SSAO and anti-aliasing, renders offscreen and
// writes the picture; prints what the pipeline ran and left out.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " MESH.ply OUT.png\n";
    return EXIT_FAILURE;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.85, 0.75);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.2, 0.22, 0.28);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(20);

  // The three lines.
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(true);
  pipeline->SetAntiAliasing(true);
  renderer->SetPass(pipeline);

  for (int frame = 0; frame < 16; ++frame) // anti-aliasing converges over still frames
  {
    window->Render();
  }
  pipeline->GetFrameReport()->Print(std::cout);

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
