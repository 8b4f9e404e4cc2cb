// Regression image: outlines on real data, the gears (gears.stl):
// silhouettes and the teeth's creases, 1 pixel wide, over SSAO; a text
// overlay drawn after the stage (untouched).
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkRealDataScenes.h"

#include "vtkDeferredPipeline.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestOutlinesImage(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  check(vtkRealDataScenes::AddGears(renderer, VTKDEFERRED_DATA_DIR).Read, "the gears were read");
  vtkNew<vtkTextActor> text;
  text->SetInput("outlines + SSAO");
  text->GetTextProperty()->SetFontSize(16);
  text->SetPosition(8, 8);
  renderer->AddViewProp(text);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->OutlinesOn();
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  window->Render();
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  check(report->GetStageRan(report->FindStage("Outlines")), "outlines ran");
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
