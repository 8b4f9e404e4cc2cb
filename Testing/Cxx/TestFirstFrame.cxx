// The first frame finished: one Render() in VTK's default window
// (multisampled), as a screenshot or an offscreen regression test takes it.
// 1. On the demo scene and the real-data scenes (240 x 160, lit deferred),
//    the edge error of one Render() against 64x supersampling is at most
//    that of VTK's own multisampled frame, and the report says the first
//    frame was finished. (The molecule's atoms and bonds are imposters,
//    placed by VTK's geometry shader: the jitter is added there.)
// 2. Stiff cases on the gears: a camera jump (a cut: the next frame is
//    finished again, and as smooth as VTK's at the new view), a resize
//    (finished again), a 1x1 window and a 1e7 offset (finite, anti-aliased),
//    and thin lines and points, whose coverage does not flicker over still
//    frames (within 3 % of the first frame's) and stays within 10 % of
//    VTK's multisampled frame's.
// 3. A time-step animation that changes only scalars (each step new points
//    of the same values, as a reader gives them, and new scalars), with the
//    motion blur on: no step is blurred, each restarts the history ("colours
//    or data changed"), and each step's edge error is at most VTK's.
// 4. SetFinishFirstFrame() in a single-sampled window: one Render() is
//    closer to supersampling than the one-sample frame, and says so.
// 5. Still props keep their smoothing while another moves (motion blur on,
//    camera still): after 4 moving frames the still sphere's half of the
//    frame has an edge error at most that of VTK's multisampled frame, the
//    moving ball is blurred, and the report says the fast pixels are left
//    to the blur. (Before, the anti-aliasing yielded on every moving frame:
//    the still half went back to one sample a pixel.)
#include "vtkDefaultWindowTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkMotionBlurTestUtilities.h"
#include "vtkRealDataScenes.h"
#include "vtkReferenceAntiAliasing.h"

#include "vtkCellArray.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace
{
using vtkDefaultWindowTest::DefaultWindow;
using vtkDefaultWindowTest::EdgeRMSE;
const int W = 240, H = 160;

std::string Note(vtkDeferredPipeline* pipeline)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const int aa = report->FindStage("Anti-aliasing");
  return aa >= 0 && report->GetStageRan(aa) ? report->GetStageNote(aa) : "(not run)";
}

bool Finished(vtkDeferredPipeline* pipeline)
{
  return Note(pipeline).find("first frame finished") != std::string::npos;
}

// The truth (8 x 8 supersampling) and the one-sample frame of a scene.
struct Truth
{
  std::vector<float> Aliased;
  std::vector<float> Supersampled;
};

Truth MakeTruth(const std::function<void(vtkRenderer*)>& add, int w, int h)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
  window->SetMultiSamples(0);
  add(renderer);
  window->Render();
  Truth truth;
  truth.Aliased = vtkReferenceMotionBlur::Capture(window);
  truth.Supersampled = vtkReferenceAntiAliasing::Supersample(window, renderer, 8);
  return truth;
}

// Edge error of VTK's multisampled frame and of the pipeline's first frame.
void Scenes(vtkGBufferTest::Checker& check)
{
  const std::string data = VTKDEFERRED_DATA_DIR;
  using Add = std::function<void(vtkRenderer*)>;
  const std::vector<std::pair<std::string, Add>> scenes = {
    { "demo", [](vtkRenderer* r) { vtkDeferredDemo::AddScene(r); } },
    { "gears", [data](vtkRenderer* r) { vtkRealDataScenes::AddGears(r, data); } },
    { "bunny", [data](vtkRenderer* r) { vtkRealDataScenes::AddBunny(r, data); } },
    { "can", [data](vtkRenderer* r) { vtkRealDataScenes::AddCan(r, data); } },
    { "St Helens", [data](vtkRenderer* r) { vtkRealDataScenes::AddStHelens(r, data); } },
    { "multiblock", [data](vtkRenderer* r) { vtkRealDataScenes::AddMultiblock(r, data); } },
    { "caffeine", [data](vtkRenderer* r) { vtkRealDataScenes::AddCaffeine(r, data); } },
  };
  for (const auto& scene : scenes)
  {
    const Truth truth = MakeTruth(scene.second, W, H);
    vtkNew<vtkRenderer> renderer;
    auto window = DefaultWindow(renderer, W, H);
    scene.second(renderer);
    window->Render();
    const std::vector<float> vtkFrame = vtkReferenceMotionBlur::Capture(window);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0); // lit deferred: the case the window's samples miss
    renderer->SetPass(pipeline);
    window->Render();
    const std::vector<float> first = vtkReferenceMotionBlur::Capture(window);
    int edges = 0;
    const double vtkEdge = EdgeRMSE(vtkFrame, truth.Supersampled, truth.Aliased, &edges);
    const double firstEdge = EdgeRMSE(first, truth.Supersampled, truth.Aliased);
    std::printf("%-10s %d edge pixels, edge RMSE against 64x supersampling: VTK's %d-sample "
                "frame %.5f, one sample %.5f, the pipeline's one Render() %.5f (%.2fx)\n",
      scene.first.c_str(), edges, window->GetMultiSamples(), vtkEdge,
      EdgeRMSE(truth.Aliased, truth.Supersampled, truth.Aliased), firstEdge,
      vtkEdge > 0 ? firstEdge / vtkEdge : 0.0);
    check(edges > 100, (scene.first + ": the scene has edges").c_str());
    check(Finished(pipeline),
      (scene.first + ": the report says the first frame is finished").c_str());
    check(firstEdge <= vtkEdge,
      (scene.first + ": one Render() is as smooth as VTK's multisampled frame").c_str());
    check(vtkDeferredTest::GLErrors(window) == 0, (scene.first + ": no GL error").c_str());
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }
}

// Coverage of bright pixels: the sum of the picture's values.
double Coverage(const std::vector<float>& picture)
{
  double sum = 0.0;
  for (float v : picture)
  {
    sum += v;
  }
  return sum;
}

bool AllFinite(const std::vector<float>& picture)
{
  for (float v : picture)
  {
    if (!std::isfinite(v))
    {
      return false;
    }
  }
  return !picture.empty();
}

void StiffCases(vtkGBufferTest::Checker& check)
{
  const std::string data = VTKDEFERRED_DATA_DIR;
  // A camera jump: the twin window draws VTK's frame at the same view.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = DefaultWindow(renderer, W, H);
    vtkRealDataScenes::AddGears(renderer, data);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    renderer->SetPass(pipeline);
    for (int frame = 0; frame < 3; ++frame)
    {
      window->Render();
    }
    const bool stillFinished = Finished(pipeline);
    renderer->GetActiveCamera()->Azimuth(120);
    renderer->ResetCameraClippingRange();
    window->Render();
    const std::vector<float> jumped = vtkReferenceMotionBlur::Capture(window);
    const bool cut = pipeline->GetTemporalAntiAliasing()->GetCameraCut();
    vtkCamera* camera = renderer->GetActiveCamera();
    const Truth truth = MakeTruth(
      [&](vtkRenderer* r)
      {
        vtkRealDataScenes::AddGears(r, data);
        r->GetActiveCamera()->DeepCopy(camera);
      },
      W, H);
    vtkNew<vtkRenderer> twin;
    auto twinWindow = DefaultWindow(twin, W, H);
    vtkRealDataScenes::AddGears(twin, data);
    twin->GetActiveCamera()->DeepCopy(camera);
    twinWindow->Render();
    const double vtkEdge = EdgeRMSE(
      vtkReferenceMotionBlur::Capture(twinWindow), truth.Supersampled, truth.Aliased);
    const double jumpEdge = EdgeRMSE(jumped, truth.Supersampled, truth.Aliased);
    std::printf("camera jump: a cut %d, finished %d (still frames before: %d), edge RMSE %.5f "
                "against VTK's %.5f\n",
      cut ? 1 : 0, Finished(pipeline) ? 1 : 0, stillFinished ? 1 : 0, jumpEdge, vtkEdge);
    check(!stillFinished, "still frames after the first are not finished again");
    check(cut && Finished(pipeline), "a camera jump: the next frame is finished again");
    check(jumpEdge <= vtkEdge, "a camera jump: as smooth as VTK's frame at the new view");
    // A resize.
    window->SetSize(W / 2 + 1, H / 2 + 3);
    window->Render();
    const std::vector<float> resized = vtkReferenceMotionBlur::Capture(window);
    check(Finished(pipeline) && AllFinite(resized), "a resize: the next frame is finished again");
    // A 1x1 window.
    window->SetSize(1, 1);
    window->Render();
    const std::vector<float> tiny = vtkReferenceMotionBlur::Capture(window);
    check(AllFinite(tiny) && tiny.size() == 3, "a 1x1 window: a finite pixel");
    check(vtkDeferredTest::GLErrors(window) == 0, "jump, resize, 1x1: no GL error");
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }
  // A 1e7 offset: the gears and the camera moved by 1e7 along x.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = DefaultWindow(renderer, W, H);
    vtkRealDataScenes::Scene scene = vtkRealDataScenes::AddGears(renderer, data);
    scene.Turning->AddPosition(1e7, 0, 0);
    vtkCamera* camera = renderer->GetActiveCamera();
    double p[3], f[3];
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
    camera->SetPosition(p[0] + 1e7, p[1], p[2]);
    camera->SetFocalPoint(f[0] + 1e7, f[1], f[2]);
    renderer->ResetCameraClippingRange();
    window->Render();
    const double vtkCoverage = Coverage(vtkReferenceMotionBlur::Capture(window));
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    renderer->SetPass(pipeline);
    window->Render();
    const std::vector<float> first = vtkReferenceMotionBlur::Capture(window);
    const double ratio = Coverage(first) / vtkCoverage;
    std::printf("1e7 offset: finished %d, brightness %.4f of VTK's frame\n",
      Finished(pipeline) ? 1 : 0, ratio);
    check(Finished(pipeline) && AllFinite(first), "a 1e7 offset: finished and finite");
    check(std::abs(ratio - 1.0) < 0.02, "a 1e7 offset: the picture VTK draws (within 2 %)");
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }
  // Thin lines and points: the coverage of still frames does not flicker.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = DefaultWindow(renderer, W, H);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkCellArray> vertices;
    for (int i = 0; i < 24; ++i)
    {
      const double a = 0.13 * i;
      const vtkIdType start = points->InsertNextPoint(0, 0, 0);
      const vtkIdType end = points->InsertNextPoint(std::cos(a), std::sin(a) * 0.7, 0.01 * i);
      const vtkIdType line[2] = { start, end };
      lines->InsertNextCell(2, line);
      const vtkIdType dot = points->InsertNextPoint(0.9 * std::cos(a + 0.05), -0.5 + 0.02 * i, 0);
      vertices->InsertNextCell(1, &dot);
    }
    vtkNew<vtkPolyData> wires;
    wires->SetPoints(points);
    wires->SetLines(lines);
    wires->SetVerts(vertices);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(wires);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1, 1, 0.8);
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    renderer->AddActor(actor);
    renderer->SetBackground(0, 0, 0);
    renderer->ResetCamera();
    window->Render();
    const double vtkCoverage = Coverage(vtkReferenceMotionBlur::Capture(window));
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    renderer->SetPass(pipeline);
    double first = 0.0, worst = 0.0;
    for (int frame = 0; frame < 8; ++frame)
    {
      window->Render();
      const double coverage = Coverage(vtkReferenceMotionBlur::Capture(window));
      first = frame == 0 ? coverage : first;
      worst = std::max(worst, std::abs(coverage / first - 1.0));
    }
    std::printf("thin lines and points: first frame's coverage %.4f of VTK's multisampled "
                "frame's, still frames within %.2f %% of the first\n",
      first / vtkCoverage, 100.0 * worst);
    check(std::abs(first / vtkCoverage - 1.0) < 0.10,
      "thin lines and points: coverage within 10 % of VTK's multisampled frame's");
    check(worst < 0.03, "thin lines and points: still frames' coverage within 3 % of the first");
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }
}

// A sphere whose scalars change each step, with new points of the same values.
void ScalarSteps(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(48);
  source->SetPhiResolution(24);
  source->Update();
  auto step = [&](int k)
  {
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->DeepCopy(source->GetOutput()); // new points, the same values
    vtkNew<vtkFloatArray> scalars;
    scalars->SetName("temperature");
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    {
      double x[3];
      data->GetPoint(i, x);
      scalars->InsertNextValue(static_cast<float>(std::sin(6.0 * x[0] + 0.9 * k) + x[2]));
    }
    data->GetPointData()->SetScalars(scalars);
    return data;
  };
  auto addSphere = [](vtkRenderer* r, vtkPolyData* data)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetScalarRange(-2, 2);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    r->AddActor(actor);
    r->SetBackground(0.2, 0.22, 0.3);
    r->ResetCamera();
    return mapper.GetPointer();
  };
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer, W, H);
  vtkPolyDataMapper* mapper = addSphere(renderer, step(0));
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  pipeline->MotionBlurOn();
  renderer->SetPass(pipeline);
  window->Render();
  int blurred = 0, restarted = 0, smooth = 0;
  const int steps = 5;
  for (int k = 1; k <= steps; ++k)
  {
    vtkSmartPointer<vtkPolyData> data = step(k);
    mapper->SetInputData(data);
    window->Render();
    const std::vector<float> frame = vtkReferenceMotionBlur::Capture(window);
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    blurred += report->GetStageRan(report->FindStage("Motion blur")) ? 1 : 0;
    restarted += Note(pipeline).find("colours or data changed") != std::string::npos ? 1 : 0;
    const Truth truth = MakeTruth([&](vtkRenderer* r) { addSphere(r, data); }, W, H);
    vtkNew<vtkRenderer> twin;
    auto twinWindow = DefaultWindow(twin, W, H);
    addSphere(twin, data);
    twinWindow->Render();
    const double vtkEdge = EdgeRMSE(
      vtkReferenceMotionBlur::Capture(twinWindow), truth.Supersampled, truth.Aliased);
    const double edge = EdgeRMSE(frame, truth.Supersampled, truth.Aliased);
    smooth += edge <= vtkEdge ? 1 : 0;
    std::printf("scalar step %d: blurred %d, note '%s', edge RMSE %.5f against VTK's %.5f\n", k,
      report->GetStageRan(report->FindStage("Motion blur")) ? 1 : 0, Note(pipeline).c_str(), edge,
      vtkEdge);
  }
  check(blurred == 0, "scalar steps: no step is blurred (nothing moved)");
  check(restarted == steps, "scalar steps: each restarts the anti-aliasing's history");
  check(smooth == steps, "scalar steps: each is as smooth as VTK's multisampled frame");
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);
}

void SingleSampled(vtkGBufferTest::Checker& check)
{
  const std::string data = VTKDEFERRED_DATA_DIR;
  const Truth truth =
    MakeTruth([&](vtkRenderer* r) { vtkRealDataScenes::AddGears(r, data); }, W, H);
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, W, H);
  window->SetMultiSamples(0);
  vtkRealDataScenes::AddGears(renderer, data);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  pipeline->AntiAliasingOn();
  pipeline->FinishFirstFrameOn();
  renderer->SetPass(pipeline);
  window->Render();
  const double edge =
    EdgeRMSE(vtkReferenceMotionBlur::Capture(window), truth.Supersampled, truth.Aliased);
  const double aliased = EdgeRMSE(truth.Aliased, truth.Supersampled, truth.Aliased);
  std::printf("single-sampled window, FinishFirstFrame: note '%s', edge RMSE %.5f (one sample "
              "%.5f)\n",
    Note(pipeline).c_str(), edge, aliased);
  check(Finished(pipeline), "FinishFirstFrame: the report says the first frame is finished");
  check(edge < 0.6 * aliased, "FinishFirstFrame: one Render() is smoothed");
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);
}

void StillPropsWhileOthersMove(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(48);
  source->SetPhiResolution(24);
  vtkNew<vtkActor> ball; // moves, in the main window
  auto addScene = [&source](vtkRenderer* r, vtkActor* moving, double y)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkActor> still;
    still->SetMapper(mapper);
    still->SetPosition(-1.2, 0, 0);
    moving->SetMapper(mapper);
    moving->SetScale(0.5);
    moving->SetPosition(1.0, y, 0);
    moving->GetProperty()->SetColor(1.0, 0.55, 0.2);
    r->AddActor(still);
    r->AddActor(moving);
    r->SetBackground(0.2, 0.22, 0.3);
    r->ResetCamera();
    r->GetActiveCamera()->SetPosition(0, 0, 7);
    r->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    r->ResetCameraClippingRange();
  };
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer, W, H);
  addScene(renderer, ball, 0.0);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  pipeline->MotionBlurOn();
  renderer->SetPass(pipeline);
  window->Render();
  int blurred = 0, leftToBlur = 0;
  const int frames = 4;
  for (int frame = 1; frame <= frames; ++frame)
  {
    ball->SetPosition(1.0, 0.15 * frame, 0); // about 8 pixels a frame
    window->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    blurred += report->GetStageRan(report->FindStage("Motion blur")) ? 1 : 0;
    leftToBlur += Note(pipeline).find("left to the motion blur") != std::string::npos ? 1 : 0;
  }
  // The still half (left of the middle, away from the ball and its blur)
  // against the truth and VTK's multisampled frame of the last frame.
  const std::vector<float> last = vtkReferenceMotionBlur::Capture(window);
  vtkNew<vtkActor> twinBall;
  const Truth truth =
    MakeTruth([&](vtkRenderer* r) { addScene(r, twinBall, 0.15 * frames); }, W, H);
  vtkNew<vtkRenderer> twin;
  vtkNew<vtkActor> twinBall2;
  auto twinWindow = DefaultWindow(twin, W, H);
  addScene(twin, twinBall2, 0.15 * frames);
  twinWindow->Render();
  const std::vector<float> vtkFrame = vtkReferenceMotionBlur::Capture(twinWindow);
  auto left = [](const std::vector<float>& picture)
  {
    std::vector<float> half;
    for (int y = 0; y < H; ++y)
    {
      half.insert(half.end(), picture.begin() + 3 * y * W, picture.begin() + 3 * (y * W + W / 2));
    }
    return half;
  };
  const double stillEdge = EdgeRMSE(left(last), left(truth.Supersampled), left(truth.Aliased));
  const double vtkEdge = EdgeRMSE(left(vtkFrame), left(truth.Supersampled), left(truth.Aliased));
  std::printf("still props while another moves: the still half's edge RMSE %.5f after %d moving "
              "frames, VTK's multisampled frame's %.5f, one sample %.5f; %d of %d frames blurred, "
              "%d with the fast pixels left to the blur\n",
    stillEdge, frames, vtkEdge,
    EdgeRMSE(left(truth.Aliased), left(truth.Supersampled), left(truth.Aliased)), blurred, frames,
    leftToBlur);
  check(stillEdge <= vtkEdge, "still props keep their smoothing while another moves");
  check(blurred == frames, "the moving ball is blurred");
  check(leftToBlur == frames, "the report says the fast pixels are left to the blur");
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);
}
}

int TestFirstFrame(int, char*[])
{
  vtkGBufferTest::Checker check;
  Scenes(check);
  StiffCases(check);
  ScalarSteps(check);
  SingleSampled(check);
  StillPropsWhileOthersMove(check);
  return check.ExitCode();
}
