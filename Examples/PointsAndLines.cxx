// PointsAndLines: eye-dome lighting as a depth cue where SSAO has nothing
// to darken: a scanned point cloud (the Stanford bunny's 35,947 points, no
// surface) and streamlines of the carotid's blood flow, each without and
// with eye-dome lighting.
//
//   vtkDeferredPointsAndLines DATA_DIR OUT.png
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPointSource.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamTracer.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVertexGlyphFilter.h"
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
  // The scan's points alone, as vertices.
  vtkNew<vtkPLYReader> scan;
  scan->SetFileName((data + "/bunny.ply").c_str());
  vtkNew<vtkVertexGlyphFilter> points;
  points->SetInputConnection(scan->GetOutputPort());
  // Streamlines of the flow, seeded in a ball over the vessel's branching
  // (seeds where the blood stands still give no line).
  vtkNew<vtkStructuredPointsReader> flow;
  flow->SetFileName((data + "/carotid.vtk").c_str());
  vtkNew<vtkPointSource> seeds;
  seeds->SetCenter(137, 104, 23);
  seeds->SetRadius(20);
  seeds->SetNumberOfPoints(400);
  vtkNew<vtkStreamTracer> streamlines;
  streamlines->SetInputConnection(flow->GetOutputPort());
  streamlines->SetSourceConnection(seeds->GetOutputPort());
  streamlines->SetMaximumPropagation(200);
  streamlines->SetIntegrationDirectionToBoth();
  points->Update(); // (the cameras are reset to the data's bounds)
  streamlines->Update();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  std::vector<vtkSmartPointer<vtkDeferredPipeline>> pipelines;
  for (int k = 0; k < 4; ++k)
  {
    const bool edl = k % 2 == 1;
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(0.5 * (k % 2), k < 2 ? 0.5 : 0.0, 0.5 * (k % 2) + 0.5, k < 2 ? 1.0 : 0.5);
    renderer->SetBackground(0.32, 0.34, 0.43);
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    if (k < 2)
    {
      mapper->SetInputConnection(points->GetOutputPort());
      actor->GetProperty()->SetColor(0.9, 0.85, 0.7);
      actor->GetProperty()->SetPointSize(3);
    }
    else
    {
      mapper->SetInputConnection(streamlines->GetOutputPort());
      if (vtkDataArray* scalars = streamlines->GetOutput()->GetPointData()->GetScalars())
      {
        mapper->SetScalarRange(scalars->GetRange()); // coloured by the file's scalars
      }
      actor->GetProperty()->SetLineWidth(1.5);
    }
    renderer->AddActor(actor);
    vtkNew<vtkTextActor> label;
    label->SetInput(edl ? "eye-dome lighting" : "plain");
    label->GetTextProperty()->SetFontSize(16);
    label->SetPosition(8, 8);
    renderer->AddViewProp(label);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(k < 2 ? 1.4 : 1.2);
    renderer->ResetCameraClippingRange();
    auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
    pipeline->SetEyeDomeLighting(edl);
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
