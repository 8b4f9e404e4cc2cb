// Real data through vtkDataSetMapper: the crushed can (can.vtu, an
// unstructured grid from a crash simulation) coloured by its displacement,
// with edges. The G-buffer holds it (no forward prop), deferred lighting
// matches VTK's forward picture, SSAO darkens its folds, and the regression
// image shows the pipeline with SSAO.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDataSetMapper.h"
#include "vtkDeferredPipeline.h"
#include "vtkExodusIIReader.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"

int TestRealDataCan(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkExodusIIReader::GLOBAL_TEMPORAL_VARIABLE(); // the file's Exodus keys, known to its reader
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/can.vtu");
  reader->Update();
  check(reader->GetOutput()->GetNumberOfCells() > 1000, "can.vtu read");
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("DISPL");
  double range[2];
  reader->GetOutput()->GetPointData()->GetArray("DISPL")->GetRange(range, -1); // magnitude
  vtkNew<vtkLookupTable> lut;
  lut->SetVectorModeToMagnitude();
  lut->SetHueRange(0.66, 0.0);
  lut->SetTableRange(range);
  lut->Build();
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> can;
  can->SetMapper(mapper);
  can->GetProperty()->EdgeVisibilityOn();
  can->GetProperty()->SetEdgeColor(0.2, 0.2, 0.25);
  can->GetProperty()->SetSpecular(0.3);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  renderer->AddActor(can);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->GetActiveCamera()->Elevation(30);
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d = vtkDeferredLightingTest::CompareWithForward(
    window, renderer, lighting, "can.vtu (DataSetMapper)");
  check(lighting->GetForwardProps()->GetNumberOfItems() == 0,
    "the G-buffer holds the vtkDataSetMapper actor");
  check(d.Covered > 20000, "the can covers the frame");
  check(d.Mean <= 0.5 && d.Max <= 3.0, "deferred lighting matches VTK's forward picture");

  vtkNew<vtkDeferredPipeline> plain;
  plain->SetMaximumForwardLights(0);
  renderer->SetPass(plain);
  window->Render();
  const std::vector<unsigned char> unoccluded = vtkDeferredLightingTest::Capture(window);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  window->Render();
  int darkened = 0;
  const std::vector<unsigned char> occluded = vtkDeferredLightingTest::Capture(window);
  for (size_t i = 0; i < occluded.size(); ++i)
  {
    darkened += occluded[i] + 4 < unoccluded[i] ? 1 : 0;
  }
  std::printf("SSAO darkens %d values by more than 4/255\n", darkened);
  check(darkened > 2000, "SSAO darkens the can's folds");
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  lighting->ReleaseGraphicsResources(window);
  plain->ReleaseGraphicsResources(window);
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
