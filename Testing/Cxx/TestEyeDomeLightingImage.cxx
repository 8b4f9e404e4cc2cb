// Regression image: eye-dome lighting on real data. Left, the bunny's
// surface (bunny.ply) with SSAO and eye-dome lighting together; right, its
// 35,947 scanned points alone, with eye-dome lighting only; a text overlay
// on each, drawn after the stage (untouched).
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkRealDataScenes.h"

#include "vtkDeferredPipeline.h"
#include "vtkPLYReader.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVertexGlyphFilter.h"

int TestEyeDomeLightingImage(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> surface;
  auto window = vtkGBufferTest::MakeWindow(surface, 400, 300);
  surface->SetViewport(0.0, 0.0, 0.5, 1.0);
  check(vtkRealDataScenes::AddBunny(surface, VTKDEFERRED_DATA_DIR).Read, "the bunny was read");

  vtkNew<vtkRenderer> cloud;
  cloud->SetViewport(0.5, 0.0, 1.0, 1.0);
  cloud->SetBackground(0.32, 0.34, 0.43);
  window->AddRenderer(cloud);
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
  vtkNew<vtkVertexGlyphFilter> points;
  points->SetInputConnection(reader->GetOutputPort());
  points->Update();
  check(points->GetOutput()->GetNumberOfVerts() > 35000, "the scan's points");
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(points->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.85, 0.7);
  actor->GetProperty()->SetPointSize(2);
  cloud->AddActor(actor);
  cloud->GetActiveCamera()->Elevation(20);
  cloud->ResetCamera();
  cloud->GetActiveCamera()->Zoom(1.4);

  vtkNew<vtkDeferredPipeline> surfacePipeline;
  surfacePipeline->SSAOOn();
  surfacePipeline->EyeDomeLightingOn();
  surface->SetPass(surfacePipeline);
  vtkNew<vtkDeferredPipeline> cloudPipeline;
  cloudPipeline->EyeDomeLightingOn();
  cloud->SetPass(cloudPipeline);
  for (vtkRenderer* renderer : { surface.GetPointer(), cloud.GetPointer() })
  {
    vtkNew<vtkTextActor> text;
    text->SetInput(renderer == surface ? "SSAO + eye-dome lighting" : "eye-dome lighting, points");
    text->GetTextProperty()->SetFontSize(14);
    text->SetPosition(6, 6);
    renderer->AddViewProp(text);
  }
  window->Render();
  for (vtkDeferredPipeline* pipeline : { surfacePipeline.GetPointer(), cloudPipeline.GetPointer() })
  {
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Eye-dome lighting")), "eye-dome lighting ran");
  }
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  surfacePipeline->ReleaseGraphicsResources(window);
  cloudPipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
