// Regression image: the Normal channel's debug display of the demo scene.
#include "vtkGBufferTestUtilities.h"

int TestGBufferNormal(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::NORMAL, false);
}
