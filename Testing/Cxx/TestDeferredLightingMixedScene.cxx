// Regression image: a mixed scene lit by coloured lights through the
// deferred lighting pass, with a PBR sphere (held pre-lit: VTK's own
// shader lights it) and what the G-buffer does not hold drawn by VTK: a
// translucent sphere, a scalar bar and text overlays, and a second renderer in another layer (axes,
// VTK's own passes).
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkAxesActor.h"
#include "vtkLight.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

int TestDeferredLightingMixedScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);

  renderer->RemoveAllLights();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.35);
  renderer->AddLight(head);
  const double colors[3][3] = { { 1.0, 0.35, 0.3 }, { 0.3, 1.0, 0.4 }, { 0.35, 0.5, 1.0 } };
  const double positions[3][3] = { { 14, -10, 6 }, { -12, -12, 4 }, { 0, 14, 8 } };
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    light->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    light->SetPosition(positions[i][0], positions[i][1], positions[i][2]);
    light->SetAttenuationValues(0.2, 0.02, 0.002);
    renderer->AddLight(light);
  }

  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(-13, 2, -7);
  ball->SetRadius(3.5);
  ball->SetThetaResolution(32);
  ball->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(ball->GetOutputPort());
  vtkNew<vtkActor> pbr;
  pbr->SetMapper(ballMapper);
  pbr->GetProperty()->SetInterpolationToPBR();
  pbr->GetProperty()->SetColor(0.9, 0.8, 0.3);
  pbr->GetProperty()->SetMetallic(0.8);
  pbr->GetProperty()->SetRoughness(0.3);
  renderer->AddActor(pbr);

  vtkNew<vtkSphereSource> glassSource;
  glassSource->SetCenter(-9, -9, 6);
  glassSource->SetRadius(6);
  glassSource->SetThetaResolution(40);
  glassSource->SetPhiResolution(20);
  vtkNew<vtkPolyDataMapper> glassMapper;
  glassMapper->SetInputConnection(glassSource->GetOutputPort());
  vtkNew<vtkActor> glass;
  glass->SetMapper(glassMapper);
  glass->GetProperty()->SetColor(0.3, 0.6, 1.0);
  glass->GetProperty()->SetOpacity(0.35);
  renderer->AddActor(glass);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(scene.Isosurface->GetMapper()->GetLookupTable());
  bar->SetNumberOfLabels(3);
  bar->SetPosition(0.86, 0.1);
  bar->SetWidth(0.12);
  bar->SetHeight(0.8);
  renderer->AddViewProp(bar);
  vtkNew<vtkTextActor> text;
  text->SetInput("deferred lighting");
  text->GetTextProperty()->SetFontSize(16);
  text->SetPosition(8, 8);
  renderer->AddViewProp(text);

  // A second layer drawn by VTK's own passes over the deferred one.
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->SetViewport(0.0, 0.7, 0.25, 1.0);
  overlay->InteractiveOff();
  vtkNew<vtkAxesActor> axes;
  axes->SetShaftTypeToCylinder();
  axes->AxisLabelsOff();
  overlay->AddActor(axes);
  overlay->GetActiveCamera()->DeepCopy(renderer->GetActiveCamera());
  overlay->ResetCamera();
  window->SetNumberOfLayers(2);
  window->AddRenderer(overlay);

  vtkNew<vtkDeferredLightingPass> lighting;
  renderer->SetPass(lighting);
  renderer->ResetCameraClippingRange();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  lighting->ReleaseGraphicsResources(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
