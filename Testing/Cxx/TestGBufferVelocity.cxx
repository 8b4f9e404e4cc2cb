// Regression image: the Velocity channel's debug display of the demo scene.
#include "vtkGBufferTestUtilities.h"

int TestGBufferVelocity(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::VELOCITY, false);
}
