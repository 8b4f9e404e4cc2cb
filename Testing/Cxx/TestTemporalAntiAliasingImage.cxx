// Regression image: the gears (real data, gears.stl) after 16 still frames
// of the pipeline's temporal anti-aliasing, converged, with a text overlay
// drawn after the resolve (sharp).
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkRealDataScenes.h"

#include "vtkDeferredPipeline.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestTemporalAntiAliasingImage(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  check(vtkRealDataScenes::AddGears(renderer, VTKDEFERRED_DATA_DIR).Read, "the gears were read");
  vtkNew<vtkTextActor> text;
  text->SetInput("temporal anti-aliasing, 16 frames");
  text->GetTextProperty()->SetFontSize(16);
  text->SetPosition(8, 8);
  renderer->AddViewProp(text);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->AntiAliasingOn();
  renderer->SetPass(pipeline);
  for (int frame = 0; frame < 16; ++frame)
  {
    window->Render();
  }
  check(pipeline->GetTemporalAntiAliasing()->GetConverged(), "converged");
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
