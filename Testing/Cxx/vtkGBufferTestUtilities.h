// Helpers shared by the vtkDeferred C++ tests.
#ifndef vtkGBufferTestUtilities_h
#define vtkGBufferTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkGBufferPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "vtkDeferredDemoScene.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace vtkGBufferTest
{
/// An offscreen window of the test size, no multisampling.
inline vtkSmartPointer<vtkRenderWindow> MakeWindow(vtkRenderer* renderer, int w = 400, int h = 300)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetMultiSamples(0);
  window->SetSize(w, h);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);
  return window;
}

/// Counts failed checks and prints each one.
struct Checker
{
  int Failures = 0;
  bool operator()(bool ok, const char* what)
  {
    if (!ok)
    {
      ++this->Failures;
      std::printf("FAILED: %s\n", what);
    }
    return ok;
  }
  int ExitCode() const { return this->Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE; }
};

/// Visit every covered pixel (window depth < 1) of the last frame:
/// f(i, j, index) with pixel (i, j) from the bottom left.
inline int ForEachCovered(vtkGBufferPass* pass, const std::function<void(int, int, vtkIdType)>& f)
{
  vtkNew<vtkImageData> depth;
  if (!pass->ReadChannel(vtkGBufferPass::DEPTH, depth))
  {
    return 0;
  }
  vtkDataArray* window = depth->GetPointData()->GetArray("WindowDepth");
  const int w = depth->GetDimensions()[0];
  int count = 0;
  for (vtkIdType k = 0; k < window->GetNumberOfTuples(); ++k)
  {
    if (window->GetComponent(k, 0) < 1.0)
    {
      f(static_cast<int>(k % w), static_cast<int>(k / w), k);
      ++count;
    }
  }
  return count;
}

/// Regression image of one channel's debug display for the demo scene.
/// With `moveBetweenFrames` two frames are drawn, the second after the
/// isosurface turned and the camera orbited, so that velocity is not zero.
inline int RunChannelImageTest(int argc, char* argv[], int channel, bool parallel,
  const std::function<void(vtkRenderer*)>& extra = nullptr)
{
  vtkNew<vtkRenderer> renderer;
  auto window = MakeWindow(renderer);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
  if (parallel)
  {
    renderer->GetActiveCamera()->ParallelProjectionOn();
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.35);
  }
  if (extra)
  {
    extra(renderer);
  }
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->SetDisplayChannel(channel);
  gbuffer->SetVelocityDisplayScale(4.0);
  renderer->SetPass(gbuffer);
  vtkNew<vtkCallbackCommand> motion;
  if (channel == vtkGBufferPass::VELOCITY)
  {
    // Steady motion at every frame (the regression test renders again), so
    // whichever frame is captured shows the same velocities.
    motion->SetClientData(&scene);
    motion->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void*) {
      auto* moving = static_cast<vtkDeferredDemo::Scene*>(clientData);
      auto* ren = static_cast<vtkRenderer*>(caller);
      moving->Isosurface->RotateZ(4.0);
      moving->OpenSphere->AddPosition(0.6, 0.0, 0.0);
      ren->GetActiveCamera()->Azimuth(3.0);
      ren->ResetCameraClippingRange();
    });
    renderer->AddObserver(vtkCommand::StartEvent, motion);
  }
  window->Render();
  window->Render();
  const int result = vtkRegressionTestImage(window);
  gbuffer->ReleaseGraphicsResources(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif
