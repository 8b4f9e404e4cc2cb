// Real data: the carotid (carotid.vtk, blood flow in a 76x49x45 volume): an
// isosurface of the speed coloured through a lookup table, the dataset's
// outline, vtkGlyph3DMapper arrows of the flow, and the volume itself.
// Parity, SSAO and motion blur on the geometry (isosurface, arrows), the
// volume reported as drawn forward; regression image.
#include "vtkRealDataTestUtilities.h"

#include "vtkArrowSource.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourFilter.h"
#include "vtkDeferredFrameReport.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkMaskPoints.h"
#include "vtkOutlineFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProperty.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRealDataCarotid(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkStructuredPointsReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/carotid.vtk");
  reader->Update();
  double range[2];
  reader->GetOutput()->GetScalarRange(range);
  check(reader->GetOutput()->GetNumberOfPoints() == 76 * 49 * 45, "carotid.vtk read");

  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(reader->GetOutputPort());
  contour->SetValue(0, range[0] + 0.35 * (range[1] - range[0]));
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> isoMapper;
  isoMapper->SetInputConnection(contour->GetOutputPort());
  isoMapper->SetLookupTable(lut);
  isoMapper->SetScalarRange(range);
  vtkNew<vtkActor> isosurface;
  isosurface->SetMapper(isoMapper);
  isosurface->GetProperty()->SetOpacity(1.0);

  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> box;
  box->SetMapper(outlineMapper);
  box->GetProperty()->SetColor(1, 1, 1);

  vtkNew<vtkMaskPoints> mask;
  mask->SetInputConnection(reader->GetOutputPort());
  mask->SetOnRatio(331);
  mask->RandomModeOff();
  vtkNew<vtkArrowSource> arrow;
  vtkNew<vtkGlyph3DMapper> glyphMapper;
  glyphMapper->SetInputConnection(mask->GetOutputPort());
  glyphMapper->SetSourceConnection(arrow->GetOutputPort());
  glyphMapper->SetOrientationArray("vectors");
  glyphMapper->SetScaleFactor(7.0);
  glyphMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> arrows;
  arrows->SetMapper(glyphMapper);
  arrows->GetProperty()->SetColor(0.95, 0.85, 0.5);

  vtkNew<vtkSmartVolumeMapper> volumeMapper;
  volumeMapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.08);
  vtkNew<vtkColorTransferFunction> colors;
  colors->AddRGBPoint(range[0], 0.2, 0.2, 0.8);
  colors->AddRGBPoint(range[1], 1.0, 0.3, 0.2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(volumeMapper);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->SetColor(colors);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  renderer->SetBackground(0.32, 0.34, 0.43);
  for (vtkActor* actor : { isosurface.Get(), box.Get(), arrows.Get() })
  {
    renderer->AddActor(actor);
  }
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->Elevation(-60);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();

  // The volume is listed as drawn forward when an effect is on.
  {
    vtkNew<vtkDeferredPipeline> probe;
    probe->SSAOOn();
    renderer->SetPass(probe);
    window->Render(); // (warns once that the volume gets no SSAO or blur)
    vtkDeferredFrameReport* report = probe->GetFrameReport();
    check(report->GetNumberOfForwardProps() == 1 &&
        std::string(report->GetForwardProp(0)).find("vtkSmartVolumeMapper") != std::string::npos,
      "the volume, and only it, is reported as drawn forward");
    check(report->GetStageRan(report->FindStage("Volumes")), "the volume is drawn");
    probe->ReleaseGraphicsResources(window);
  }
  const double axis[3] = { 0, 0, 1 };
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, isosurface, 6.0, axis, "carotid", 1000);
  return check.ExitCode();
}
