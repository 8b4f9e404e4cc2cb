// Real data: the carotid (carotid.vtk, blood flow in a 76x49x45 volume): an
// isosurface of the speed coloured through a lookup table, the dataset's
// outline, vtkGlyph3DMapper arrows of the flow, and the volume itself.
// Parity, SSAO and motion blur on the geometry (isosurface, arrows), the
// volume reported as drawn forward; regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataCarotid(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddCarotid(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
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
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 6.0, scene.Axis, "carotid", 1000);
  return check.ExitCode();
}
