// Runs the module's injection-point test (Testing/Cxx/TestGBufferShaderInjection.cxx)
// built against ParaView's VTK: the VTK shader tags the G-buffer hangs on
// must be in that VTK's shaders too.
#include "vtkVersion.h"

#include <cstdio>

int TestGBufferShaderInjection(int argc, char* argv[]);

int main(int argc, char* argv[])
{
  std::printf("VTK %s\n", vtkVersion::GetVTKVersion());
  return TestGBufferShaderInjection(argc, argv);
}
