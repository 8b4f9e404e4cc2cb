// Regression image: what the G-buffer does not hold is still drawn. Two
// viewports (albedo and normal display) with a translucent sphere crossing
// the isosurface (depth tested against the G-buffer) and a text overlay.
#include "vtkGBufferTestUtilities.h"

#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestGBufferComposite(int argc, char* argv[])
{
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  auto window = vtkGBufferTest::MakeWindow(left, 400, 200);
  window->AddRenderer(right);
  vtkDeferredDemo::AddScene(left);
  vtkDeferredDemo::AddScene(right);
  right->SetActiveCamera(left->GetActiveCamera());

  vtkNew<vtkGBufferPass> leftPass;
  vtkNew<vtkGBufferPass> rightPass;
  rightPass->SetDisplayChannel(vtkGBufferPass::NORMAL);
  left->SetPass(leftPass);
  right->SetPass(rightPass);

  const char* labels[2] = { "albedo", "normal" };
  vtkRenderer* renderers[2] = { left, right };
  for (int r = 0; r < 2; ++r)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(6.0);
    sphere->SetThetaResolution(40);
    sphere->SetPhiResolution(20);
    sphere->SetCenter(-9, -9, 6);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> glass;
    glass->SetMapper(mapper);
    glass->GetProperty()->SetColor(0.3, 0.6, 1.0);
    glass->GetProperty()->SetOpacity(0.35);
    renderers[r]->AddActor(glass);

    vtkNew<vtkTextActor> text;
    text->SetInput(labels[r]);
    text->GetTextProperty()->SetFontSize(18);
    text->GetTextProperty()->SetColor(1, 1, 1);
    text->SetPosition(8, 8);
    renderers[r]->AddViewProp(text);
  }
  left->ResetCameraClippingRange();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  leftPass->ReleaseGraphicsResources(window);
  rightPass->ReleaseGraphicsResources(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
