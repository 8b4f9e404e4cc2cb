// Regression image: the occlusion alone (grey) of the spheres scene next to
// the demo scene lit by deferred lighting with the occlusion applied to its
// ambient and diffuse light.
#include "vtkGBufferTestUtilities.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredSSAOPass.h"

int TestSSAOImages(int argc, char* argv[])
{
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto window = vtkGBufferTest::MakeWindow(left, 500, 200);
  window->AddRenderer(right);
  vtkAmbientOcclusionScenes::AddScene(left, "spheres");
  vtkDeferredDemo::AddScene(right);
  right->GetActiveCamera()->Zoom(0.8);
  vtkNew<vtkDeferredSSAOPass> occlusionOnly;
  left->SetPass(occlusionOnly);
  vtkNew<vtkDeferredSSAOPass> ssao;
  ssao->SetRadius(0.08);
  vtkNew<vtkDeferredLightingPass> lighting;
  lighting->SetAmbientOcclusionPass(ssao);
  right->SetPass(lighting);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  occlusionOnly->ReleaseGraphicsResources(window);
  lighting->ReleaseGraphicsResources(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
