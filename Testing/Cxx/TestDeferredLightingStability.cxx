// Stiff cases for the deferred lighting: a light exactly on a surface,
// attenuation (0,0,0), spot cones of 0 and 90 degrees, intensity 0, no
// lights at all, a light 1e7 away, and normals of zero length. Every
// covered pixel stays finite and sensible: the actors have an ambient term,
// so a black pixel can only come from NaN or a broken formula.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkPolyData.h"

namespace
{
int CountBlack(vtkRenderWindow* window, vtkGBufferPass* gbuffer)
{
  const std::vector<unsigned char> pixels = vtkDeferredLightingTest::Capture(window);
  int black = 0;
  vtkGBufferTest::ForEachCovered(gbuffer, [&](int, int, vtkIdType k) {
    black += (pixels[3 * k] == 0 && pixels[3 * k + 1] == 0 && pixels[3 * k + 2] == 0) ? 1 : 0;
  });
  return black;
}
}

int TestDeferredLightingStability(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 8.0, renderer);
  square->GetProperty()->SetAmbient(0.2);
  square->GetProperty()->SetSpecular(0.5);
  square->GetProperty()->SetSpecularPower(20);

  // Zero-length normals on a second square.
  auto flat = vtkGBufferTest::MakeSquare(1.5, 1.5, 0.5, 2.0, renderer);
  flat->GetMapper()->Update();
  vtkNew<vtkPolyData> zeroNormals;
  zeroNormals->DeepCopy(vtkPolyData::SafeDownCast(flat->GetMapper()->GetInputDataObject(0, 0)));
  vtkNew<vtkFloatArray> zeros;
  zeros->SetNumberOfComponents(3);
  zeros->SetNumberOfTuples(zeroNormals->GetNumberOfPoints());
  zeros->Fill(0.0);
  zeroNormals->GetPointData()->SetNormals(zeros);
  vtkNew<vtkPolyDataMapper> zeroMapper;
  zeroMapper->SetInputData(zeroNormals);
  flat->SetMapper(zeroMapper);
  flat->GetProperty()->SetAmbient(0.2);

  vtkNew<vtkDeferredLightingPass> lighting;
  renderer->SetPass(lighting);

  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(180);
  renderer->RemoveAllLights();
  renderer->AddLight(light);

  struct Case
  {
    const char* Name;
    double Position[3];
    double Attenuation[3];
    double Cone;
    double Intensity;
  };
  const Case cases[] = {
    { "light on the surface", { 0, 0, 0 }, { 1, 0, 0 }, 180, 1 },
    { "attenuation (0,0,0)", { 0, 0, 3 }, { 0, 0, 0 }, 180, 1 },
    { "spot cone 0", { 0, 0, 5 }, { 1, 0, 0 }, 0, 1 },
    { "spot cone 90", { 0, 0, 5 }, { 1, 0, 0 }, 90, 1 },
    { "intensity 0", { 0, 0, 5 }, { 1, 0, 0 }, 180, 0 },
    { "light 1e7 away", { 1e7, 1e7, 1e7 }, { 1, 0, 0 }, 180, 1 },
    { "light 1e7 away, attenuated", { 0, 0, 1e7 }, { 1, 1e-3, 1e-6 }, 180, 1 },
  };
  for (const Case& c : cases)
  {
    light->SetPosition(c.Position);
    light->SetFocalPoint(0, 0, -1);
    light->SetAttenuationValues(c.Attenuation);
    light->SetConeAngle(c.Cone);
    light->SetIntensity(c.Intensity);
    window->Render();
    const int black = CountBlack(window, lighting->GetGBufferPass());
    std::printf("%-28s black covered pixels: %d\n", c.Name, black);
    check(black == 0, c.Name);
  }

  // No lights at all (and no automatic light): VTK draws ambient + diffuse.
  renderer->RemoveAllLights();
  renderer->AutomaticLightCreationOff();
  window->Render();
  const int black = CountBlack(window, lighting->GetGBufferPass());
  std::printf("%-28s black covered pixels: %d\n", "no lights", black);
  check(black == 0, "no lights");

  lighting->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
