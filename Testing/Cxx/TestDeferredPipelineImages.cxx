// Regression image: the pipeline with every combination of deferred
// lighting, SSAO and motion blur on the demo scene, one cell each:
//   top row:    lighting off (VTK's forward lighting) x SSAO x blur
//   bottom row: deferred lighting                      x SSAO x blur
// columns: nothing, SSAO, blur, SSAO and blur. The isosurface turns and
// the camera orbits at every frame, so the blurred cells show motion.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"

#include <vector>

int TestDeferredPipelineImages(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  const int columns = 4;
  const int rows = 2;
  const int cell = 120;
  vtkSmartPointer<vtkRenderWindow> window;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  std::vector<vtkSmartPointer<vtkDeferredPipeline>> pipelines;
  std::vector<vtkDeferredDemo::Scene> scenes;
  vtkNew<vtkCallbackCommand> motion;
  motion->SetClientData(&scenes);
  motion->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      vtkRenderer* ren = static_cast<vtkRenderer*>(caller);
      auto* all = static_cast<std::vector<vtkDeferredDemo::Scene>*>(data);
      for (vtkDeferredDemo::Scene& scene : *all)
      {
        if (scene.Isosurface->GetMapper() && ren->HasViewProp(scene.Isosurface))
        {
          scene.Isosurface->RotateZ(20.0);
        }
      }
      ren->GetActiveCamera()->Azimuth(3.0);
      ren->ResetCameraClippingRange();
    });
  scenes.reserve(columns * rows);
  for (int row = 0; row < rows; ++row)
  {
    for (int column = 0; column < columns; ++column)
    {
      auto renderer = vtkSmartPointer<vtkRenderer>::New();
      renderer->SetViewport(double(column) / columns, double(row) / rows,
        double(column + 1) / columns, double(row + 1) / rows);
      if (!window)
      {
        window = vtkGBufferTest::MakeWindow(renderer, columns * cell, rows * cell);
      }
      else
      {
        window->AddRenderer(renderer);
      }
      scenes.push_back(vtkDeferredDemo::AddScene(renderer));
      renderer->GetActiveCamera()->Zoom(0.9);
      auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
      pipeline->SetLighting(row == 1);
      pipeline->SetMaximumForwardLights(0); // the bottom row really lights deferred
      pipeline->SetSSAO(column % 2 == 1);
      pipeline->SetMotionBlur(column >= 2);
      pipeline->GetSSAOPass()->SetRadius(0.08);
      pipeline->GetMotionBlurPass()->SetMethod(vtkRadiusMotionBlurPass::COVERAGE);
      renderer->SetPass(pipeline);
      renderer->AddObserver(vtkCommand::StartEvent, motion);
      renderers.push_back(renderer);
      pipelines.push_back(pipeline);
    }
  }
  window->Render();
  window->Render();
  for (size_t i = 0; i < pipelines.size(); ++i)
  {
    vtkDeferredFrameReport* report = pipelines[i]->GetFrameReport();
    const bool lighting = pipelines[i]->GetLighting();
    check(report->GetStageRan(report->FindStage("Deferred lighting")) == lighting,
      "deferred lighting runs where it is on");
    check(report->GetStageRan(report->FindStage("Forward lighting")) == !lighting,
      "forward lighting runs where deferred is off");
    check(report->GetStageRan(report->FindStage("SSAO")) == pipelines[i]->GetSSAO(),
      "SSAO runs where it is on");
    check(report->GetStageRan(report->FindStage("Motion blur")) == pipelines[i]->GetMotionBlur(),
      "motion blur runs where it is on (every frame moves)");
  }
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  for (auto& pipeline : pipelines)
  {
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
