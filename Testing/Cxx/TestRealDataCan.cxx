// Real data through vtkDataSetMapper: the crushed can (can.vtu, an
// unstructured grid from a crash simulation) coloured by its displacement,
// with edges: parity, SSAO in its folds, motion blur as it turns;
// regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataCan(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene = vtkRealDataScenes::AddCan(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 6.0, scene.Axis, "can.vtu", 2000);
  return check.ExitCode();
}
