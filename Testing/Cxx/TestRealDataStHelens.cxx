// Real data: Mount St. Helens (SainteHelens.dem, a USGS elevation model)
// warped by its elevation and coloured through a lookup table, with a
// scalar bar and a text overlay: parity, SSAO in its valleys, motion blur
// as it turns, the overlays drawn over the effects; regression image.
#include "vtkRealDataTestUtilities.h"

#include "vtkDEMReader.h"
#include "vtkImageDataGeometryFilter.h"
#include "vtkLookupTable.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWarpScalar.h"

int TestRealDataStHelens(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDEMReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/SainteHelens.dem");
  reader->Update();
  double range[2];
  reader->GetOutput()->GetScalarRange(range);
  check(range[1] > range[0], "SainteHelens.dem read");
  vtkNew<vtkImageDataGeometryFilter> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkWarpScalar> warp;
  warp->SetInputConnection(surface->GetOutputPort());
  warp->SetScaleFactor(2.0);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(warp->GetOutputPort());
  normals->SetFeatureAngle(60.0);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.6, 0.0);
  lut->SetSaturationRange(1.0, 0.0);
  lut->SetValueRange(0.5, 1.0);
  lut->SetTableRange(range);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(range);
  vtkNew<vtkActor> terrain;
  terrain->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(terrain);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("m");
  bar->SetNumberOfLabels(3);
  bar->SetPosition(0.86, 0.1);
  bar->SetWidth(0.12);
  bar->SetHeight(0.8);
  renderer->AddActor2D(bar);
  vtkNew<vtkTextActor> text;
  text->SetInput("Mount St. Helens");
  text->GetTextProperty()->SetFontSize(16);
  text->SetPosition(8, 8);
  renderer->AddActor2D(text);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Elevation(-55);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  const double up[3] = { 0, 0, 1 };
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, terrain, 4.0, up, "Mount St. Helens", 1500);
  return check.ExitCode();
}
