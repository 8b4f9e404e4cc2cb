// Outlines (vtkDeferredPipeline::SetOutlines):
// - a known silhouette: a near square over a far one, the far one's sides
//   against the background; every changed pixel is the line colour, within
//   half the width of a depth boundary, and their count is the boundaries'
//   length times the width (1 and 3 pixels) within 15 %;
// - smooth surfaces draw no line inside: a finely tessellated sphere (its
//   facets turn by less than the crease angle) changes only at its
//   silhouette; a cube's creases do draw;
// - still frames with the anti-aliasing's jitter: the converged lines do
//   not crawl (frames 32 and 33 at most 8/255 apart; measured 7, and 4
//   for the anti-aliasing without outlines);
// - unlit points (no normals) get no outline;
// - left out, and why, when off or with nothing in the G-buffer.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCubeSource.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredOutlines.h"
#include "vtkDeferredPipeline.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
// A unit cube turned so that three faces (and their creases) show.
void AddTurnedCube(vtkRenderer* renderer)
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->RotateX(30);
  actor->RotateY(40);
  renderer->AddActor(actor);
  renderer->ResetCamera();
}

bool Ran(vtkDeferredPipeline* pipeline)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageRan(report->FindStage("Outlines"));
}

// Pixels that differ between two pictures, and whether each is pure black.
std::vector<int> Changed(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
  bool& allBlack)
{
  std::vector<int> changed;
  allBlack = true;
  for (size_t k = 0; k + 2 < a.size(); k += 3)
  {
    if (a[k] != b[k] || a[k + 1] != b[k + 1] || a[k + 2] != b[k + 2])
    {
      changed.push_back(static_cast<int>(k / 3));
      allBlack = allBlack && b[k] == 0 && b[k + 1] == 0 && b[k + 2] == 0;
    }
  }
  return changed;
}
// The pixels the outlines change in the renderer's scene: a frame of
// `pipeline` (lit deferred, with and without them alike) without, then with.
std::vector<int> OutlineChanges(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkDeferredPipeline* pipeline, bool& allBlack)
{
  pipeline->SetMaximumForwardLights(0);
  renderer->SetPass(pipeline);
  window->Render();
  const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
  pipeline->OutlinesOn();
  window->Render();
  return Changed(plain, vtkDeferredLightingTest::Capture(window), allBlack);
}

}

int TestOutlines(int, char*[])
{
  vtkGBufferTest::Checker check;
  const int w = 200, h = 150;

  // The known silhouette.
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    vtkGBufferTest::MakeSquare(0, 0, 0, 6, renderer);
    vtkGBufferTest::MakeSquare(0, 0, 3, 2, renderer);
    vtkNew<vtkDeferredPipeline> pipeline;
    renderer->SetPass(pipeline);
    pipeline->SetMaximumForwardLights(0); // (the same lighting with and without)
    window->Render();
    check(!Ran(pipeline) && pipeline->GetFrameReport()->GetStageReason(
                              pipeline->GetFrameReport()->FindStage("Outlines")) ==
        std::string("disabled"),
      "off by default, and why");
    const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
    vtkNew<vtkImageData> depthImage;
    pipeline->GetGBufferPass()->RequestChannel(vtkGBufferPass::DEPTH);
    pipeline->OutlinesOn();
    for (int width : { 1, 3 })
    {
      pipeline->GetOutlinesPass()->SetWidth(width);
      window->Render();
      check(Ran(pipeline), "on: it runs");
      check(pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depthImage),
        "the depth reads back");
      vtkDataArray* depth = depthImage->GetPointData()->GetScalars();
      // 0 background, 1 near square, 2 far square; a boundary pixel has a
      // neighbour of another kind.
      std::vector<int> kind(w * h);
      for (int k = 0; k < w * h; ++k)
      {
        const double z = depth->GetComponent(k, 0);
        kind[k] = z <= 0.0 ? 0 : (z < 8.5 ? 1 : 2);
      }
      const auto nearBoundary = [&](int k, int reach)
      {
        const int i = k % w, j = k / w;
        for (int dj = -reach; dj <= reach; ++dj)
        {
          for (int di = -reach; di <= reach; ++di)
          {
            const int x = i + di, y = j + dj;
            if (x >= 0 && y >= 0 && x < w && y < h && kind[y * w + x] != kind[k])
            {
              return true;
            }
          }
        }
        return false;
      };
      bool allBlack = false;
      const std::vector<int> changed = Changed(plain, vtkDeferredLightingTest::Capture(window), allBlack);
      int onBoundary = 0;
      for (int k : changed)
      {
        onBoundary += nearBoundary(k, width / 2 + 1) ? 1 : 0;
      }
      // The near square's four sides (80 px each at depth 7) and the far
      // square's two sides in view (150 px each), times the width.
      const double expected = width * (4 * 80 + 2 * 150);
      std::printf("width %d: %zu outline pixels (about %.0f expected), %d at a depth boundary, "
                  "all black: %d\n",
        width, changed.size(), expected, onBoundary, allBlack ? 1 : 0);
      check(allBlack, "every changed pixel is the line colour");
      check(onBoundary == static_cast<int>(changed.size()),
        "every line pixel is within half the width of a depth boundary");
      check(changed.size() > 0.85 * expected && changed.size() < 1.15 * expected,
        "the lines are as long as the boundaries and as wide as asked");
    }
    pipeline->ReleaseGraphicsResources(window);
  }

  // Smooth and creased surfaces.
  for (int shape = 0; shape < 2; ++shape)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
    if (shape == 0)
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetThetaResolution(128);
      sphere->SetPhiResolution(64);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      renderer->AddActor(actor);
      renderer->ResetCamera();
    }
    else
    {
      AddTurnedCube(renderer);
    }
    vtkNew<vtkDeferredPipeline> pipeline;
    bool allBlack = false;
    const std::vector<int> changed = OutlineChanges(window, renderer, pipeline, allBlack);
    vtkNew<vtkImageData> depthImage;
    pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depthImage);
    vtkDataArray* depth = depthImage->GetPointData()->GetScalars();
    int inside = 0; // changed pixels farther than 2 px from the background
    for (int k : changed)
    {
      bool nearBackground = false;
      for (int dj = -2; dj <= 2 && !nearBackground; ++dj)
      {
        for (int di = -2; di <= 2 && !nearBackground; ++di)
        {
          const int x = k % w + di, y = k / w + dj;
          nearBackground = x < 0 || y < 0 || x >= w || y >= h || depth->GetComponent(y * w + x, 0) <= 0.0;
        }
      }
      inside += nearBackground ? 0 : 1;
    }
    std::printf("%s: %zu outline pixels, %d inside the silhouette\n", shape == 0 ? "sphere" : "cube",
      changed.size(), inside);
    if (shape == 0)
    {
      check(changed.size() > 100 && inside == 0, "a smooth sphere: its silhouette only");
    }
    else
    {
      check(inside > 100, "a cube: its creases draw lines inside the silhouette");
    }
    pipeline->ReleaseGraphicsResources(window);
  }

  // Still frames under the jitter: converged lines do not crawl.
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
    AddTurnedCube(renderer);
    int above[2] = { 0, 0 };
    int worst[2] = { 0, 0 };
    for (int outlines = 0; outlines < 2; ++outlines)
    {
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->SetOutlines(outlines == 1);
      pipeline->AntiAliasingOn();
      renderer->SetPass(pipeline);
      for (int frame = 0; frame < 32; ++frame)
      {
        window->Render();
      }
      const std::vector<unsigned char> a = vtkDeferredLightingTest::Capture(window);
      window->Render();
      const std::vector<unsigned char> b = vtkDeferredLightingTest::Capture(window);
      worst[outlines] = vtkMotionBlurTest::MaxDifference(a, b, nullptr);
      for (size_t k = 0; k < a.size(); ++k)
      {
        above[outlines] += std::abs(int(a[k]) - int(b[k])) > 1 ? 1 : 0;
      }
      check(outlines == 0 || Ran(pipeline), "outlines run with the anti-aliasing");
      pipeline->ReleaseGraphicsResources(window);
    }
    std::printf("jittered still frames 32 and 33: largest change %d/255 with outlines (%d "
                "without), %d values above 1/255 (%d without)\n",
      worst[1], worst[0], above[1], above[0]);
    // A line that moved by a pixel would change it by the surface's whole
    // brightness; the history keeps what is left to a shimmer.
    check(worst[1] <= 8, "converged lines do not crawl: at most 8/255 from frame to frame");
  }

  // Unlit points (no normals) get no outline: eye-dome lighting is their cue.
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(40);
    sphere->SetPhiResolution(20);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetRepresentationToPoints();
    actor->GetProperty()->SetPointSize(3);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    renderer->ResetCamera();
    vtkNew<vtkDeferredPipeline> pipeline;
    bool allBlack = false;
    const std::vector<int> changed = OutlineChanges(window, renderer, pipeline, allBlack);
    std::printf("unlit points: %zu pixels changed by the outlines\n", changed.size());
    check(Ran(pipeline) && changed.empty(), "unlit points get no outline");
    pipeline->ReleaseGraphicsResources(window);
  }

  // Nothing in the G-buffer; bad values.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 64, 48);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->OutlinesOn();
    renderer->SetPass(pipeline);
    window->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    const std::string why = report->GetStageReason(report->FindStage("Outlines"));
    std::printf("empty scene: \"%s\"\n", why.c_str());
    check(!Ran(pipeline) && !why.empty(), "nothing drawn: left out, and why");
    check(pipeline->GetNumberOfStageStates() == 0, "it keeps nothing for the renderer");
    // Drawn, it keeps its shader for this window and renderer; left out
    // (switched off) it gives the shader back.
    vtkGBufferTest::MakeSquare(0.0, 0.0, 0.0, 1.0, renderer);
    renderer->ResetCamera();
    window->Render();
    check(pipeline->GetNumberOfStageStates() == 1, "drawn: its shader is kept for the renderer");
    pipeline->SetOutlines(false);
    window->Render();
    check(pipeline->GetNumberOfStageStates() == 0, "switched off: it keeps nothing");
    pipeline->SetOutlines(true);
    pipeline->GetOutlinesPass()->SetDepthThreshold(std::nan(""));
    check(pipeline->GetOutlinesPass()->GetDepthThreshold() == 0.02, "a NaN threshold is refused");
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
