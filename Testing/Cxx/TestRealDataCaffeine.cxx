// Real data: caffeine (caffeine.pdb) through vtkMoleculeMapper, ball and
// stick. Its atoms and bonds are sphere and stick imposters whose fragment
// shaders compute the surface point and normal; the G-buffer takes them
// from there: parity, SSAO where bonds meet atoms, motion blur as it turns;
// regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataCaffeine(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddCaffeine(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 6.0, scene.Axis, "caffeine", 500);
  return check.ExitCode();
}
