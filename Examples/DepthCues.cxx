// DepthCues: screen-space ambient occlusion as a depth cue on real data, a
// molecule (caffeine, vtkMoleculeMapper) and an isosurface (the carotid's
// blood flow), each without and with SSAO.
//
//   vtkDeferredDepthCues DATA_DIR OUT.png
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourFilter.h"
#include "vtkDeferredPipeline.h"
#include "vtkMoleculeMapper.h"
#include "vtkNew.h"
#include "vtkPDBReader.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR OUT.png\n", argv[0]);
    return EXIT_FAILURE;
  }
  const std::string data = argv[1];
  vtkNew<vtkPDBReader> molecule;
  molecule->SetFileName((data + "/caffeine.pdb").c_str());
  vtkNew<vtkStructuredPointsReader> flow;
  flow->SetFileName((data + "/carotid.vtk").c_str());
  vtkNew<vtkContourFilter> isosurface;
  isosurface->SetInputConnection(flow->GetOutputPort());
  isosurface->SetValue(0, 190);
  molecule->Update(); // (the cameras are reset to the data's bounds)
  isosurface->Update();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  std::vector<vtkSmartPointer<vtkDeferredPipeline>> pipelines;
  for (int k = 0; k < 4; ++k)
  {
    const bool ssao = k % 2 == 1;
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(0.5 * (k % 2), k < 2 ? 0.5 : 0.0, 0.5 * (k % 2) + 0.5, k < 2 ? 1.0 : 0.5);
    renderer->SetBackground(0.32, 0.34, 0.43);
    vtkNew<vtkActor> actor;
    if (k < 2)
    {
      vtkNew<vtkMoleculeMapper> mapper;
      mapper->SetInputConnection(molecule->GetOutputPort(1)); // port 1: the molecule
      mapper->UseBallAndStickSettings();
      actor->SetMapper(mapper);
    }
    else
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(isosurface->GetOutputPort());
      mapper->ScalarVisibilityOff();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.9, 0.5, 0.4);
    }
    renderer->AddActor(actor);
    vtkNew<vtkTextActor> label;
    label->SetInput(ssao ? "SSAO" : "no SSAO");
    label->GetTextProperty()->SetFontSize(16);
    label->SetPosition(8, 8);
    renderer->AddViewProp(label);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Elevation(k < 2 ? 20 : -60);
    renderer->GetActiveCamera()->Zoom(k < 2 ? 1.5 : 1.1);
    renderer->ResetCameraClippingRange();
    auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
    pipeline->SetSSAO(ssao);
    renderer->SetPass(pipeline);
    pipelines.push_back(pipeline);
  }
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(argv[2]);
  writer->Write();
  for (auto& pipeline : pipelines)
  {
    pipeline->ReleaseGraphicsResources(window);
  }
  return EXIT_SUCCESS;
}
