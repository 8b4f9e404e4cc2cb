// One pipeline shared by renderers keeps each renderer's own history, and
// two windows alternating rebuild nothing (issue 30).
// - Sharing: two renderers side by side in one window share one pipeline,
//   with SSAO (temporal accumulation), anti-aliasing and the motion blur's
//   subframes (4) on, and a turning mesh; each half equals the same scene
//   alone in a window of the half's size with a pipeline of its own (mean
//   per channel <= 1/255 on every frame).
// - Two windows, one pipeline each renderer's, alternate for 100 frames:
//   from each window's third frame on, each renderer's G-buffer textures
//   are the same objects and GL names, and the GPU memory of each
//   renderer's frame stays as it was (none released or made again).
// - A pass on its own (vtkDeferredSSAOPass) drawn in two windows in turn
//   equals a pass of the window's own (0/255), with no GL error.
#include "vtkGBufferTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredTestOutput.h"
#include "vtkMotionBlurTestUtilities.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSuperquadricSource.h"
#include "vtkTextureObject.h"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace
{
constexpr int Side = 160;

vtkSmartPointer<vtkActor> AddMesh(vtkRenderer* renderer)
{
  vtkNew<vtkSuperquadricSource> source;
  source->SetToroidal(true);
  source->SetThetaResolution(48);
  source->SetPhiResolution(24);
  source->SetThickness(0.4);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.8, 0.7, 0.5);
  renderer->AddActor(actor);
  vtkGBufferTest::MakeSquare(0.0, 0.0, -0.6, 3.0, renderer); // a floor to occlude
  renderer->SetBackground(0.2, 0.25, 0.3);
  renderer->GetActiveCamera()->SetPosition(0.0, 1.2, 2.4);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->SetClippingRange(0.5, 20.0);
  return actor;
}

void Configure(vtkDeferredPipeline* pipeline)
{
  pipeline->SetSSAO(true);
  pipeline->GetSSAOPass()->TemporalAccumulationOn();
  pipeline->SetAntiAliasing(true);
  pipeline->SetMotionBlur(true);
  pipeline->GetMotionBlurPass()->SetSubFrames(4);
}

// The pixels of a viewport (x0, width) of a window `width` wide, Side high.
std::vector<unsigned char> Half(const std::vector<unsigned char>& rgb, int width, int x0)
{
  std::vector<unsigned char> half;
  for (int y = 0; y < Side; ++y)
  {
    half.insert(
      half.end(), rgb.begin() + 3 * (y * width + x0), rgb.begin() + 3 * (y * width + x0 + Side));
  }
  return half;
}

double MeanDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
  }
  return a.empty() ? 0.0 : sum / a.size();
}

// What a renderer's frame holds: its G-buffer's textures (the objects and
// their GL names) and its GPU memory (every pass's targets).
struct Held
{
  std::vector<const void*> Objects;
  std::vector<unsigned int> Handles;
  vtkTypeInt64 Bytes = 0;
  bool operator==(const Held& other) const
  {
    return this->Objects == other.Objects && this->Handles == other.Handles &&
      this->Bytes == other.Bytes;
  }
};

Held HeldBy(vtkDeferredPipeline* pipeline, vtkRenderer* renderer)
{
  Held held;
  for (int channel : { vtkGBufferPass::DEPTH, vtkGBufferPass::NORMAL, vtkGBufferPass::ALBEDO })
  {
    vtkTextureObject* texture = pipeline->GetGBufferPass()->GetChannelTexture(channel);
    held.Objects.push_back(texture);
    held.Handles.push_back(texture ? texture->GetHandle() : 0);
  }
  held.Bytes = pipeline->GetAllocatedBytes(renderer);
  return held;
}
}

int TestPipelineSharing(int, char*[])
{
  vtkGBufferTest::Checker check;

  // ---- Sharing. ----
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  auto shared = vtkGBufferTest::MakeWindow(left, 2 * Side, Side);
  shared->AddRenderer(right);
  vtkSmartPointer<vtkActor> turning[2] = { AddMesh(left), AddMesh(right) };
  vtkNew<vtkDeferredPipeline> one;
  Configure(one);
  left->SetPass(one);
  right->SetPass(one);

  // The reference: the same two renderers, each with a pipeline of its own.
  vtkNew<vtkRenderer> ownLeft;
  vtkNew<vtkRenderer> ownRight;
  ownLeft->SetViewport(0.0, 0.0, 0.5, 1.0);
  ownRight->SetViewport(0.5, 0.0, 1.0, 1.0);
  auto aloneWindow = vtkGBufferTest::MakeWindow(ownLeft, 2 * Side, Side);
  aloneWindow->AddRenderer(ownRight);
  vtkSmartPointer<vtkActor> ownMeshes[2] = { AddMesh(ownLeft), AddMesh(ownRight) };
  vtkNew<vtkDeferredPipeline> ownPipelines[2];
  Configure(ownPipelines[0]);
  Configure(ownPipelines[1]);
  ownLeft->SetPass(ownPipelines[0]);
  ownRight->SetPass(ownPipelines[1]);

  double worst = 0.0;
  double total = 0.0;
  const int frames = 12;
  for (int frame = 0; frame < frames; ++frame)
  {
    for (vtkActor* actor : { turning[0].GetPointer(), turning[1].GetPointer(),
           ownMeshes[0].GetPointer(), ownMeshes[1].GetPointer() })
    {
      actor->SetOrientation(0.0, 25.0 * frame, 0.0);
    }
    shared->Render();
    aloneWindow->Render();
    const std::vector<unsigned char> both = vtkDeferredLightingTest::Capture(shared);
    const std::vector<unsigned char> single = vtkDeferredLightingTest::Capture(aloneWindow);
    for (int half = 0; half < 2; ++half)
    {
      const double mean =
        MeanDifference(Half(both, 2 * Side, half * Side), Half(single, 2 * Side, half * Side));
      worst = std::max(worst, mean);
      total += mean / (2 * frames);
    }
  }
  std::printf(
    "shared against alone: mean per channel %.3f/255 over the frames, worst frame %.3f/255\n",
    total, worst);
  check(worst <= 1.0, "each renderer sharing the pipeline equals the scene alone (mean <= 1/255)");
  one->ReleaseGraphicsResources(shared);
  ownPipelines[0]->ReleaseGraphicsResources(aloneWindow);
  ownPipelines[1]->ReleaseGraphicsResources(aloneWindow);

  // ---- Two windows alternating. ----
  vtkNew<vtkRenderer> first;
  vtkNew<vtkRenderer> second;
  auto firstWindow = vtkGBufferTest::MakeWindow(first, Side, Side);
  auto secondWindow = vtkGBufferTest::MakeWindow(second, Side, Side);
  vtkSmartPointer<vtkActor> meshes[2] = { AddMesh(first), AddMesh(second) };
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(true);
  pipeline->SetAntiAliasing(true);
  first->SetPass(pipeline);
  second->SetPass(pipeline);
  // After each frame: what the renderer just drawn holds, and that the
  // other still holds what it held (a window's frame releases nothing of
  // the other's).
  Held held[2];
  vtkRenderer* renderers[2] = { first, second };
  int changes = 0;
  for (int frame = 0; frame < 100; ++frame)
  {
    const int w = frame % 2;
    meshes[w]->SetOrientation(0.0, 3.0 * frame, 0.0);
    (w == 0 ? firstWindow : secondWindow)->Render();
    const Held now = HeldBy(pipeline, renderers[w]);
    // (The first two frames of each window make what it holds.)
    const bool warm = frame >= 4;
    const bool otherKept =
      !warm || pipeline->GetAllocatedBytes(renderers[1 - w]) == held[1 - w].Bytes;
    if (warm && (!(now == held[w]) || !otherKept))
    {
      ++changes;
      std::printf("frame %d: %lld -> %lld bytes\n", frame, static_cast<long long>(held[w].Bytes),
        static_cast<long long>(now.Bytes));
    }
    held[w] = now;
  }
  std::printf("two windows alternating: %lld and %lld bytes held\n",
    static_cast<long long>(held[0].Bytes), static_cast<long long>(held[1].Bytes));
  std::printf("two windows alternating: %d of 96 frames released or made a texture\n", changes);
  check(changes == 0 && held[0].Bytes > 0 && held[1].Bytes > 0,
    "two windows alternating rebuild nothing after their first frames");
  check(vtkDeferredTest::GLErrors(firstWindow) == 0 && vtkDeferredTest::GLErrors(secondWindow) == 0,
    "no GL error");
  pipeline->ReleaseGraphicsResources(firstWindow);
  pipeline->ReleaseGraphicsResources(secondWindow);
  first->SetPass(nullptr);
  second->SetPass(nullptr);

  // ---- A pass on its own drawn in two windows in turn: it gives back in
  // one window what it made there before it draws in the other (textures
  // and shaders belong to a window's context), so each frame is that of a
  // pass of the window's own, with no GL error. ----
  vtkNew<vtkDeferredSSAOPass> wandering;
  first->SetPass(wandering);
  second->SetPass(wandering);
  vtkNew<vtkRenderer> reference;
  auto referenceWindow = vtkGBufferTest::MakeWindow(reference, Side, Side);
  vtkSmartPointer<vtkActor> referenceMesh = AddMesh(reference);
  vtkNew<vtkDeferredSSAOPass> settled;
  reference->SetPass(settled);
  int worstWandering = 0;
  for (int frame = 0; frame < 6; ++frame)
  {
    const int w = frame % 2;
    meshes[w]->SetOrientation(0.0, 10.0 * frame, 0.0);
    referenceMesh->SetOrientation(0.0, 10.0 * frame, 0.0);
    vtkRenderWindow* window = w == 0 ? firstWindow : secondWindow;
    window->Render();
    referenceWindow->Render();
    const int d = vtkMotionBlurTest::MaxDifference(
      vtkDeferredLightingTest::Capture(window), vtkDeferredLightingTest::Capture(referenceWindow));
    worstWandering = std::max(worstWandering, d);
  }
  std::printf("a pass on its own in two windows in turn: %d/255 from a pass of the window's own\n",
    worstWandering);
  check(worstWandering == 0, "a pass moved between windows draws as one of the window's own");
  check(vtkDeferredTest::GLErrors(firstWindow) == 0 && vtkDeferredTest::GLErrors(secondWindow) == 0,
    "no GL error when a pass moves between windows");
  wandering->ReleaseGraphicsResources(secondWindow);
  settled->ReleaseGraphicsResources(referenceWindow);
  first->SetPass(nullptr);
  second->SetPass(nullptr);
  reference->SetPass(nullptr);
  return check.ExitCode();
}
