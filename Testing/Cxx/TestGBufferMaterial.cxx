// Regression image: the Material channel's debug display of the demo scene.
#include "vtkGBufferTestUtilities.h"

int TestGBufferMaterial(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::MATERIAL, false);
}
