// Regression image: the Albedo channel's debug display of the demo scene.
#include "vtkGBufferTestUtilities.h"

int TestGBufferAlbedo(int argc, char* argv[])
{
  return vtkGBufferTest::RunChannelImageTest(argc, argv, vtkGBufferPass::ALBEDO, false);
}
