// Real data: a multiblock of the gears, the shark and the bunny (STL and
// PLY scans) through vtkCompositePolyDataMapper2, each block its own
// colour: parity, SSAO at the contacts and creases, motion blur as the
// multiblock turns; regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

int TestRealDataMultiblock(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddMultiblock(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkRealDataTest::CheckScene(argc, argv, check, window, renderer, scene.Turning, 6.0, scene.Axis,
    "gears, shark, bunny", 1000);
  return check.ExitCode();
}
