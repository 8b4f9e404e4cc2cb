// Regression image: the gears (real data, gears.stl) after 16 still frames
// of the pipeline's temporal anti-aliasing, converged, with a text overlay
// drawn after the resolve (sharp).
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkSTLReader.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestTemporalAntiAliasingImage(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/gears.stl");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SetFeatureAngle(40);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> gears;
  gears->SetMapper(mapper);
  gears->GetProperty()->SetColor(0.85, 0.8, 0.7);
  gears->GetProperty()->SetSpecular(0.3);
  gears->GetProperty()->SetSpecularPower(30);
  renderer->AddActor(gears);
  renderer->SetBackground(0.15, 0.16, 0.2);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();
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
