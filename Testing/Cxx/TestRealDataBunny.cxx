// Real data: the Stanford bunny (bunny.ply, 69,451 scanned triangles)
// through vtkPolyDataMapper on a floor: parity, SSAO in its creases and
// where it touches the floor, motion blur as it turns; regression image.
#include "vtkRealDataTestUtilities.h"

#include "vtkPLYReader.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"

int TestRealDataBunny(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->Update();
  check(normals->GetOutput()->GetNumberOfPolys() > 60000, "bunny.ply read");
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> bunny;
  bunny->SetMapper(mapper);
  bunny->GetProperty()->SetColor(0.85, 0.75, 0.6);
  bunny->GetProperty()->SetSpecular(0.3);
  bunny->GetProperty()->SetSpecularPower(20);
  const double* b = normals->GetOutput()->GetBounds();
  auto floor = vtkGBufferTest::MakeSquare(0, 0, 0, 1.0, nullptr);
  floor->SetScale(0.4, 0.4, 1.0);
  floor->RotateX(-90.0);
  floor->SetPosition(0.5 * (b[0] + b[1]), b[2], 0.5 * (b[4] + b[5]));
  floor->GetProperty()->SetColor(0.6, 0.65, 0.7);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(bunny);
  renderer->AddActor(floor);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
  const double up[3] = { 0, 1, 0 };
  vtkRealDataTest::CheckScene(argc, argv, check, window, renderer, bunny, 8.0, up, "bunny", 1500);
  return check.ExitCode();
}
