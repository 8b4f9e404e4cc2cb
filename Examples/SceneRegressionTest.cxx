// SceneRegressionTest: how an application tests its own scene, drawn by the
// pipeline, with VTK's testing framework: render offscreen, compare with a
// baseline image that was looked at before it was committed.
//
//   vtkDeferredSceneRegressionTest DATA_DIR -V BASELINE.png [-T TEMP_DIR]
//
// vtkTesting reads -V (the baseline) and -T (where the difference image
// goes when the test fails); the first run with a missing baseline writes
// it (look at it before committing it). Exit 0 when the picture matches.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"

#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName((std::string(argv[1]) + "/bunny.ply").c_str());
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
  window->SetMultiSamples(0); // the same picture on every machine
  window->SetSize(300, 240);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(20);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(true);
  renderer->SetPass(pipeline);
  window->Render();

  vtkNew<vtkTesting> testing;
  for (int i = 0; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  testing->SetRenderWindow(window);
  const int result = testing->RegressionTest(0.05); // VTK's image difference threshold
  pipeline->ReleaseGraphicsResources(window);
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
