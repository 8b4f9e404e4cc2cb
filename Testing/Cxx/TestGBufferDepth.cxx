// Regression image: the Depth channel's debug display of the demo scene.
#include "vtkGBufferTestUtilities.h"

int TestGBufferDepth(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::DEPTH, false);
}
