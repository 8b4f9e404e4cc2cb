// The GL-error check of the tests (vtkDeferredTest::GLErrors() of a window
// that vtkGBufferTest::MakeWindow() made, read from its GLErrorWatch) fails
// when it should. A stage of the pipeline makes a known GL error in the middle
// of a frame (glEnable of an invalid enum, GL_INVALID_ENUM):
// - then the frame is captured: VTK 9.1's ReadPixels drains glGetError()
//   before it reads, so the old check after a capture sees nothing; the watch
//   must see the error;
// - then the stage drains glGetError() itself, as VTK's own code does in
//   places: the watch must still see it (KHR_debug's callback);
// - clean frames before and after: the watch sees none.
#include "vtkDeferredTestOutput.h"
#include "vtkGBufferTestUtilities.h"

#include "vtkDeferredFrameContext.h"
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredStage.h"
#include "vtkGBufferChannels.h"
#include "vtkObjectFactory.h"
#include "vtkSphereSource.h"

#include <cstdio>

namespace
{
/// Makes one GL_INVALID_ENUM when armed, and drains glGetError() after it
/// when asked.
class vtkGLErrorStage : public vtkDeferredStage
{
public:
  static vtkGLErrorStage* New() { VTK_STANDARD_NEW_BODY(vtkGLErrorStage); }
  vtkTypeMacro(vtkGLErrorStage, vtkDeferredStage);
  bool Armed = false;
  bool Drain = false;
  bool Render(vtkDeferredFrameContext*) override
  {
    if (this->Armed)
    {
      glEnable(0x1234); // not a capability: GL_INVALID_ENUM
      while (this->Drain && glGetError() != GL_NO_ERROR)
      {
      }
    }
    return true;
  }

protected:
  vtkGLErrorStage()
  {
    this->SetStageName("GL error");
    this->ReadChannel(vtkGBufferChannels::DEPTH);
  }
};
}

int TestGLErrorWatch(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 120, 90);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  vtkNew<vtkDeferredPipeline> pipeline;
  vtkNew<vtkGLErrorStage> stage;
  pipeline->AddStage(stage, vtkDeferredStage::AFTER_LIGHTING);
  renderer->SetPass(pipeline);

  window->Render();
  const vtkDeferredTest::GLErrorWatch& watch = *vtkDeferredTest::Watches().at(window);
  vtkDeferredLightingTest::Capture(window);
  check(vtkDeferredTest::GLErrors(window) == 0, "a clean frame: no error");
  std::printf("debug output: %s\n", watch.GetDebugOutput() ? "yes" : "no (glGetError only)");

  // The error, then a capture; what the check after a capture sees is
  // printed (0 where ReadPixels drains first, as VTK 9.1's does).
  stage->Armed = true;
  window->Render();
  vtkDeferredLightingTest::Capture(window);
  stage->Armed = false;
  window->MakeCurrent();
  int afterCapture = 0;
  while (glGetError() != GL_NO_ERROR)
  {
    ++afterCapture;
  }
  const int errors = vtkDeferredTest::GLErrors(window);
  std::printf("error then capture: glGetError() after the capture saw %d, the check %d (%s)\n",
    afterCapture, errors, watch.GetLast().c_str());
  check(errors >= 1, "the check sees an error made before a capture");

  // The error drained in the frame itself: only the debug callback sees it.
  stage->Armed = true;
  stage->Drain = true;
  window->Render();
  stage->Armed = false;
  const int drained = vtkDeferredTest::GLErrors(window);
  std::printf("error drained in the frame: the check saw %d\n", drained);
  check(watch.GetDebugOutput(), "the context gives debug output");
  check(drained >= 1, "the check sees an error drained in the frame");

  // Between frames, outside any render: seen on asking.
  window->MakeCurrent();
  glEnable(0x1234);
  check(vtkDeferredTest::GLErrors(window) >= 1, "the check sees an error made between frames");

  window->Render();
  vtkDeferredLightingTest::Capture(window);
  check(vtkDeferredTest::GLErrors(window) == 0, "clean frames after: no error");
  return check.ExitCode();
}
