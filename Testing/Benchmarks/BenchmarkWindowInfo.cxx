// BenchmarkWindowInfo: one line naming what the benchmarks draw with: the
// VTK they are built against, the render window VTK makes (GLX, OSMesa or
// EGL: VTK_DEFAULT_OPENGL_WINDOW picks it from 9.4 on) and its OpenGL.
// vtkdeferred-bench puts it in every report.
//
//   BenchmarkWindowInfo   ->  VTK 9.7.0; vtkOSOpenGLRenderWindow; OpenGL 4.5 (Core Profile)
//                             Mesa 22.3.6; llvmpipe (LLVM 15.0.6, 256 bits)
#include "vtkBenchmarkUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVersion.h"

#include <cstdio>
#include <sstream>
#include <string>

int main()
{
  auto window = vtkBenchmark::NewOffscreenWindow(16, 16);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->Render();
  std::string version = "?", renderer_name = "?";
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    // "OpenGL vendor string: ...\nOpenGL renderer string: ...\nOpenGL version string: ..."
    std::istringstream capabilities(gl->ReportCapabilities());
    std::string line;
    while (std::getline(capabilities, line))
    {
      const size_t colon = line.find(':');
      const size_t start = colon == std::string::npos ? colon : line.find_first_not_of(' ', colon + 1);
      if (start == std::string::npos)
      {
        continue;
      }
      const std::string value = line.substr(start);
      if (line.find("OpenGL renderer string") != std::string::npos)
      {
        renderer_name = value;
      }
      else if (line.find("OpenGL version string") != std::string::npos)
      {
        version = value;
      }
    }
  }
  std::printf("VTK %s; %s; OpenGL %s; %s\n", vtkVersion::GetVTKVersion(), window->GetClassName(),
    version.c_str(), renderer_name.c_str());
  return 0;
}
