// Helpers shared by the vtkDeferred C++ tests.
#ifndef vtkGBufferTestUtilities_h
#define vtkGBufferTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkDataArray.h"
#include "vtkGBufferPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "vtkDeferredDemoScene.h"
#include "vtkDeferredTestOutput.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <string>

namespace vtkGBufferTest
{
/// An offscreen window of the test size, no multisampling.
/// Whether the test runs in VTK's default window (multisampled), as ctest's
/// "-DefaultWindow" runs of some tests ask (VTKDEFERRED_TEST_WINDOW=default),
/// instead of a single-sampled one.
inline bool InDefaultWindow()
{
  const char* window = std::getenv("VTKDEFERRED_TEST_WINDOW");
  return window && std::string(window) == "default";
}

/// An offscreen window: single-sampled, or VTK's default (InDefaultWindow()),
/// whose GL errors are watched (vtkDeferredTest::GLErrors()).
inline vtkSmartPointer<vtkRenderWindow> MakeWindow(vtkRenderer* renderer, int w = 400, int h = 300)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  // VTK's default (VTK 9.7 makes it 0 under VTK_TESTING, which ctest sets).
  window->SetMultiSamples(
    InDefaultWindow() ? vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples() : 0);
  window->SetSize(w, h);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);
  vtkDeferredTest::WatchGLErrors(window); // every GL error, however VTK drains them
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

/// A square facing +z of side `size` centred at `center`, with double
/// precision points (so that huge offsets survive in the data).
inline vtkSmartPointer<vtkActor> MakeSquare(
  double cx, double cy, double cz, double size, vtkRenderer* renderer)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  plane->SetOrigin(cx - size / 2, cy - size / 2, cz);
  plane->SetPoint1(cx + size / 2, cy - size / 2, cz);
  plane->SetPoint2(cx - size / 2, cy + size / 2, cz);
  plane->SetResolution(2, 2);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (renderer)
  {
    renderer->AddActor(actor);
  }
  return actor;
}

/// Perspective camera at `eye` looking down -z with a vertical view angle,
/// fixed clipping range.
inline void SetCamera(vtkRenderer* renderer, double ex, double ey, double ez, double viewAngle,
  double nearPlane, double farPlane)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(ex, ey, ez);
  camera->SetFocalPoint(ex, ey, ez - 1.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(viewAngle);
  camera->SetClippingRange(nearPlane, farPlane);
}

/// Pixels per world unit at view distance z for a perspective camera.
inline double PixelsPerUnit(vtkRenderer* renderer, double z)
{
  int w = 0, h = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    return 0.5 * h / camera->GetParallelScale();
  }
  return 0.5 * h / (z * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0));
}

/// Largest difference between the velocity channel and `expected(x, y)` over
/// covered pixels (pixel centres x = i + 0.5, y = j + 0.5); also counts them.
inline double MaxVelocityError(vtkGBufferPass* pass,
  const std::function<void(double, double, double[2])>& expected, int* covered = nullptr)
{
  vtkNew<vtkImageData> velocity;
  pass->ReadChannel(vtkGBufferPass::VELOCITY, velocity);
  vtkDataArray* v = velocity->GetPointData()->GetScalars();
  double worst = 0.0;
  const int count = ForEachCovered(pass, [&](int i, int j, vtkIdType k) {
    double e[2];
    expected(i + 0.5, j + 0.5, e);
    const double dx = v->GetComponent(k, 0) - e[0];
    const double dy = v->GetComponent(k, 1) - e[1];
    const double d = std::sqrt(dx * dx + dy * dy);
    worst = (d > worst || std::isnan(d)) ? (std::isnan(d) ? 1e30 : d) : worst;
  });
  if (covered)
  {
    *covered = count;
  }
  return worst;
}

/// Regression image of one channel's debug display for the demo scene.
/// For VELOCITY the isosurface turns, the sphere slides and the camera
/// orbits at every frame, so that velocity is not zero.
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
