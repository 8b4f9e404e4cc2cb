// Real data: Mount St. Helens (SainteHelens.dem, a USGS elevation model)
// warped by its elevation and coloured through a lookup table, with a
// scalar bar and a text overlay: parity, SSAO in its valleys, motion blur
// as it turns, the overlays drawn over the effects; regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataStHelens(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddStHelens(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 4.0, scene.Axis, "Mount St. Helens", 1500);
  return check.ExitCode();
}
