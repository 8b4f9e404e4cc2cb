// The window system the suite runs on, proved rather than assumed: the
// render window VTK made, and the OpenGL it drives, are printed; where the
// runner names the window class it asked for (VTKDEFERRED_EXPECTED_WINDOW,
// set by scripts/test-vtk.sh next to VTK's own VTK_DEFAULT_OPENGL_WINDOW),
// the window must be of that class. The pipeline then draws a lit sphere
// with SSAO in it: covered pixels, and no GL error.
#include "vtkDeferredTestOutput.h"
#include "vtkGBufferTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <cstring>
#include <string>

int TestRenderWindowSystem(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(true);
  renderer->SetPass(pipeline);
  window->Render();

  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  check(gl != nullptr, "the window is an OpenGL render window");
  const char* version = gl ? reinterpret_cast<const char*>(glGetString(GL_VERSION)) : nullptr;
  const char* renderer_name =
    gl ? reinterpret_cast<const char*>(glGetString(GL_RENDERER)) : nullptr;
  std::printf("window: %s\nOpenGL: %s\nrenderer: %s\n", window->GetClassName(),
    version ? version : "?", renderer_name ? renderer_name : "?");

  const char* expected = std::getenv("VTKDEFERRED_EXPECTED_WINDOW");
  if (expected && *expected)
  {
    std::printf("expected window: %s\n", expected);
    check(std::strcmp(window->GetClassName(), expected) == 0,
      "the window is of the class the runner asked for");
  }
  else
  {
    std::printf("no expected window named (VTKDEFERRED_EXPECTED_WINDOW unset)\n");
  }

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(0, 0, 159, 119, 0, pixels);
  int covered = 0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    covered += pixels->GetValue(4 * i) > 20 ? 1 : 0;
  }
  std::printf("covered pixels: %d of %d\n", covered, 160 * 120);
  check(covered > 2000, "the pipeline drew the sphere");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  check(pipeline->GetFrameReport() != nullptr, "the pipeline has a report");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
