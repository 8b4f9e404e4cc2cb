// Regression image: the normal channel with a parallel projection.
#include "vtkGBufferTestUtilities.h"

int TestGBufferParallel(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::NORMAL, true);
}
