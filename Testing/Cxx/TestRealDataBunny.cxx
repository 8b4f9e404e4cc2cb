// Real data: the Stanford bunny (bunny.ply, 69,451 scanned triangles)
// through vtkPolyDataMapper on a floor: parity, SSAO in its creases and
// where it touches the floor, motion blur as it turns; regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataBunny(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddBunny(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 8.0, scene.Axis, "bunny", 1500);
  return check.ExitCode();
}
