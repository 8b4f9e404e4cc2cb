// vtkGlyph3DMapper (instanced glyphs: arrows oriented and scaled by a
// vector field) goes into the G-buffer: the lit picture matches VTK's
// forward one (specular highlights need each glyph's view position), and
// the view depth agrees with the depth attachment.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkArrowSource.h"
#include "vtkDoubleArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"

int TestGBufferGlyphs(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("flow");
  vectors->SetNumberOfComponents(3);
  for (int i = 0; i < 5; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      points->InsertNextPoint(2.0 * i - 4.0, 2.0 * j - 3.0, 0.3 * i);
      const double v[3] = { std::cos(0.7 * i + j), std::sin(0.5 * j + i), 0.4 };
      vectors->InsertNextTuple(v);
    }
  }
  vtkNew<vtkPolyData> field;
  field->SetPoints(points);
  field->GetPointData()->SetVectors(vectors);
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(16);
  arrow->SetShaftResolution(16);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(field);
  mapper->SetSourceConnection(arrow->GetOutputPort());
  mapper->SetOrientationArray("flow");
  mapper->SetScaleFactor(2.5);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> arrows;
  arrows->SetMapper(mapper);
  arrows->GetProperty()->SetColor(0.9, 0.6, 0.3);
  arrows->GetProperty()->SetSpecular(0.6);
  arrows->GetProperty()->SetSpecularPower(30);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 220);
  renderer->AddActor(arrows);
  renderer->GetActiveCamera()->Elevation(-35);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.6);
  renderer->ResetCameraClippingRange();
  check(vtkGBufferPass::CanHold(arrows), "glyph actors can be held");

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "glyphs");
  check(lighting->GetForwardProps()->GetNumberOfItems() == 0, "the glyphs are in the G-buffer");
  check(d.Covered > 2000, "the glyphs cover the frame");
  check(d.Mean <= 0.5 && d.Max <= 3.0, "the glyphs are lit as VTK lights them");

  // View depth against the depth attachment: the window depth a view
  // position at that linear depth projects to.
  const double worst = vtkDeferredLightingTest::ViewDepthMismatch(lighting->GetGBufferPass());
  std::printf("glyphs: largest window depth from view depth off by %.2e\n", worst);
  check(worst < 1e-4, "the view depth is each glyph's");
  lighting->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
