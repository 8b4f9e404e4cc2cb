// Camera motion driven by vtkRenderWindowInteractor events with the trackball
// camera style, offscreen, in VTK's default (multisampled) window, as a user
// drags the mouse (issue 31, item 3):
// - the effects follow the camera with no lag: each frame of a drag (SSAO,
//   eye-dome lighting, outlines) is nearer to a fresh pipeline's frame at that
//   frame's camera than to one at the camera of the frame before;
// - the anti-aliasing history: each frame of a drag is a moving frame (no
//   still frame counted), and a jump of the camera restarts the history (a
//   camera cut);
// - a vtkLODActor draws a lower level during the drag, its full level when
//   the drag ends;
// - still frames converge again after the drag: converged after
//   MaximumHistoryFrames still frames, and the edge error against an 8x8
//   supersampled picture falls below the first still frame's.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkReferenceAntiAliasing.h"
#include "vtkReferenceMotionBlur.h"

#include "vtkDeferredPipeline.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLODActor.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const int W = 240;
const int H = 160;

vtkSmartPointer<vtkRenderWindow> DefaultWindow(vtkRenderer* renderer)
{
  auto window = vtkGBufferTest::MakeWindow(renderer, W, H);
  window->SetMultiSamples(vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples());
  return window;
}

/// An interactor for `window` with the trackball camera style, driven by
/// events (no event loop).
struct Mouse
{
  vtkNew<vtkGenericRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  int X = W / 2;
  int Y = H / 2;
  explicit Mouse(vtkRenderWindow* window)
  {
    this->Interactor->SetRenderWindow(window);
    this->Interactor->SetInteractorStyle(this->Style);
    this->Interactor->Initialize();
  }
  void Press()
  {
    this->Interactor->SetEventInformation(this->X, this->Y, 0, 0);
    this->Interactor->LeftButtonPressEvent();
  }
  void MoveBy(int dx, int dy) // one frame of the drag
  {
    this->X += dx;
    this->Y += dy;
    this->Interactor->SetEventInformation(this->X, this->Y, 0, 0);
    this->Interactor->MouseMoveEvent();
  }
  void Release()
  {
    this->Interactor->SetEventInformation(this->X, this->Y, 0, 0);
    this->Interactor->LeftButtonReleaseEvent();
  }
};

double MeanDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0.0;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
  {
    sum += std::abs(int(a[k]) - int(b[k]));
  }
  return sum / static_cast<double>(a.size());
}

/// The picture a fresh pipeline with `effects` draws at `camera`, in a
/// window and scene of its own.
std::vector<unsigned char> Fresh(vtkCamera* camera, void (*effects)(vtkDeferredPipeline*))
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, W, H);
  window->SetMultiSamples(0);
  vtkDeferredDemo::AddScene(renderer);
  renderer->GetActiveCamera()->DeepCopy(camera);
  vtkNew<vtkDeferredPipeline> pipeline;
  effects(pipeline);
  renderer->SetPass(pipeline);
  window->Render();
  return vtkDeferredLightingTest::Capture(window);
}

void DepthCues(vtkDeferredPipeline* pipeline)
{
  pipeline->SSAOOn();
  pipeline->EyeDomeLightingOn();
  pipeline->OutlinesOn();
  pipeline->AutomaticAntiAliasingOff();
}

void FollowTheCamera(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer);
  vtkDeferredDemo::AddScene(renderer);
  vtkNew<vtkDeferredPipeline> pipeline;
  DepthCues(pipeline);
  renderer->SetPass(pipeline);
  window->Render();
  Mouse mouse(window);
  vtkNew<vtkCamera> before;
  before->DeepCopy(renderer->GetActiveCamera());
  mouse.Press();
  int lagging = 0;
  double worstRatio = 0.0;
  for (int frame = 0; frame < 6; ++frame)
  {
    mouse.MoveBy(6, 2);
    const std::vector<unsigned char> dragged = vtkDeferredLightingTest::Capture(window);
    const double now = MeanDifference(dragged, Fresh(renderer->GetActiveCamera(), DepthCues));
    const double last = MeanDifference(dragged, Fresh(before, DepthCues));
    worstRatio = std::max(worstRatio, now / last);
    lagging += now < 0.5 * last ? 0 : 1;
    before->DeepCopy(renderer->GetActiveCamera());
  }
  mouse.Release();
  std::printf("a drag with SSAO, eye-dome lighting and outlines: %d of 6 frames lag; the "
              "frame is at most %.3f as far from the fresh frame at its camera as from the one "
              "at the camera before\n",
    lagging, worstRatio);
  check(lagging == 0, "the effects follow the camera with no lag");
  check(vtkDeferredTest::GLErrors(window) == 0, "the drag: no GL error");
}

void History(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer);
  vtkDeferredDemo::AddScene(renderer);
  vtkNew<vtkDeferredPipeline> pipeline; // SSAO: the default window's automatic anti-aliasing
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  vtkDeferredTemporalAntiAliasing* taa = pipeline->GetTemporalAntiAliasing();
  for (int frame = 0; frame < 4; ++frame)
  {
    window->Render();
  }
  const int stillBefore = taa->GetStillFrames();
  Mouse mouse(window);
  mouse.Press();
  int counted = 0;
  for (int frame = 0; frame < 5; ++frame)
  {
    mouse.MoveBy(4, 0);
    counted += taa->GetStillFrames() != 0 || !pipeline->GetAntiAliasingApplied() ? 1 : 0;
  }
  mouse.MoveBy(W / 2, H / 3); // a jump
  const bool cut = taa->GetCameraCut();
  mouse.Release();
  std::printf("anti-aliasing: %d still frames before the drag, %d of 5 drag frames counted "
              "still or not anti-aliased, a jump %s a camera cut\n",
    stillBefore, counted, cut ? "is" : "is not");
  check(stillBefore == 4, "still frames before the drag are counted");
  check(counted == 0, "each frame of the drag is anti-aliased, as a moving frame");
  check(cut, "a jump of the camera restarts the history");

  // Still frames converge again.
  const std::vector<float> truth = vtkReferenceAntiAliasing::Supersample(window, renderer, 8);
  std::vector<double> errors;
  // (The first frame after the supersampled ones, drawn with no pipeline,
  // starts the history again.)
  for (int frame = 0; frame <= taa->GetMaximumHistoryFrames(); ++frame)
  {
    window->Render();
    errors.push_back(vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), truth));
  }
  std::printf("still frames after the drag: RMSE against 8x8 supersampling %.4f (first) to "
              "%.4f (frame %d), converged %d\n",
    errors.front(), errors.back(), taa->GetMaximumHistoryFrames() + 1, taa->GetConverged() ? 1 : 0);
  check(taa->GetConverged(), "still frames after the drag: converged");
  check(errors.back() < errors.front(), "still frames after the drag: the error falls");
  check(vtkDeferredTest::GLErrors(window) == 0, "the history: no GL error");
}

void LevelOfDetail(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(400);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkLODActor> actor;
  actor->SetMapper(mapper);
  actor->SetNumberOfCloudPoints(200);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  Mouse mouse(window);
  // A drag must be drawn within 1 ms (the sphere's 160,000 triangles take
  // longer), a still frame in any time.
  mouse.Interactor->SetDesiredUpdateRate(1000.0);
  mouse.Interactor->SetStillUpdateRate(0.0001);
  const auto covered = [&]()
  {
    const std::vector<unsigned char> pixels = vtkDeferredLightingTest::Capture(window);
    int n = 0;
    for (size_t k = 0; k + 2 < pixels.size(); k += 3)
    {
      n += pixels[k] + pixels[k + 1] + pixels[k + 2] > 30 ? 1 : 0;
    }
    return n;
  };
  window->SetDesiredUpdateRate(0.0001);
  for (int frame = 0; frame < 12; ++frame) // VTK's mappers time their draws every few frames
  {
    window->Render();
  }
  const int still = covered();
  mouse.Press();
  int dragged = still;
  for (int frame = 0; frame < 3; ++frame)
  {
    mouse.MoveBy(3, 0);
    dragged = std::min(dragged, covered());
  }
  mouse.Release(); // the style renders the still frame
  const int after = covered();
  std::printf("vtkLODActor: %d pixels covered still, %d during the drag, %d after it\n", still,
    dragged, after);
  check(dragged < still / 2, "the LOD actor draws a lower level during the drag");
  check(std::abs(after - still) < still / 50, "and its full level when the drag ends");
  check(vtkDeferredTest::GLErrors(window) == 0, "level of detail: no GL error");
}
}

int TestPipelineInteraction(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scoped(output);
  FollowTheCamera(check);
  History(check);
  LevelOfDetail(check);
  std::printf("VTK errors %d\n", output->Errors);
  check(output->Errors == 0, "no VTK error");
  return check.ExitCode();
}
