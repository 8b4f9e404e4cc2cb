// Eye-dome lighting (vtkDeferredPipeline::SetEyeDomeLighting):
// - at a depth step it darkens the far side only: the far square next to a
//   near one by at least a third, the near square and every pixel whose
//   neighbourhood is flat stay within 1/255; the background next to a
//   silhouette is darkened by half or more, the rest of it is unchanged;
// - the shade does not follow the clipping range: a far-away speck that
//   moves only the far plane changes no pixel by more than 1/255;
// - left out, and why, when off or when nothing is in the G-buffer; it
//   holds no memory;
// - stiff cases, with outlines on too: a 1x1 window, points on the near
//   plane, depths of 1e7, a NaN point, one and two points: the stages run,
//   the points are drawn, no error or warning.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDeferredEyeDomeLighting.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
std::string Reason(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageReason(report->FindStage(stage));
}

bool Ran(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageRan(report->FindStage(stage));
}

// A cloud of points on a sphere of radius r at c (a ring of rings), as
// vertices VTK draws as points of `size` pixels.
vtkSmartPointer<vtkActor> MakeCloud(
  const double c[3], double r, int n, double size, vtkRenderer* renderer, bool withNaN = false)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  if (n < 0) // -1: one point at c; -2: two, one behind the other, side by side on screen
  {
    for (int k = 0; k < -n; ++k)
    {
      verts->InsertNextCell(1);
      verts->InsertCellPoint(points->InsertNextPoint(c[0] + 0.05 * r * k, c[1], c[2] - r * k));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < 2 * n; ++j)
    {
      const double theta = vtkMath::Pi() * (i + 0.5) / n;
      const double phi = vtkMath::Pi() * j / n;
      verts->InsertNextCell(1);
      verts->InsertCellPoint(points->InsertNextPoint(c[0] + r * std::sin(theta) * std::cos(phi),
        c[1] + r * std::sin(theta) * std::sin(phi), c[2] + r * std::cos(theta)));
    }
  }
  if (withNaN)
  {
    const double nan = std::nan("");
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(nan, c[1], c[2]));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(size);
  renderer->AddActor(actor);
  return actor;
}
}

int TestEyeDomeLighting(int, char*[])
{
  vtkGBufferTest::Checker check;

  // A depth step: a near square (view depth 7) over a far one (10).
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
    renderer->SetBackground(0.32, 0.34, 0.43); // (a black one would hide the rim)
    vtkGBufferTest::MakeSquare(0, 0, 0, 6, renderer);
    vtkGBufferTest::MakeSquare(0, 0, 3, 2, renderer);
    vtkNew<vtkDeferredPipeline> pipeline;
    renderer->SetPass(pipeline);
    window->Render();
    check(Reason(pipeline, "Eye-dome lighting") == "disabled", "off by default, and why");
    const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
    pipeline->EyeDomeLightingOn();
    window->Render();
    check(Ran(pipeline, "Eye-dome lighting"), "on: it runs");
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    const int stage = report->FindStage("Eye-dome lighting");
    check(report->GetStageFullScreenPasses(stage) == 1, "one full-screen pass");
    check(report->HasChannel(vtkGBufferPass::DEPTH), "it reads the view depth");
    const std::vector<unsigned char> shaded = vtkDeferredLightingTest::Capture(window);

    // Classify the pixels by view depth: 0 background, 1 near, 2 far.
    vtkNew<vtkImageData> depthImage;
    check(pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depthImage),
      "the depth reads back");
    vtkDataArray* depth = depthImage->GetPointData()->GetScalars();
    const int w = 200, h = 150;
    std::vector<int> kind(w * h);
    for (int k = 0; k < w * h; ++k)
    {
      const double z = depth->GetComponent(k, 0);
      kind[k] = z <= 0.0 ? 0 : (z < 8.5 ? 1 : 2);
    }
    const auto nearestOther = [&](int i, int j, int want)
    {
      int best = 1000;
      for (int dj = -4; dj <= 4; ++dj)
      {
        for (int di = -4; di <= 4; ++di)
        {
          const int x = i + di, y = j + dj;
          if (x >= 0 && y >= 0 && x < w && y < h && kind[y * w + x] == want)
          {
            best = std::min(best, std::max(std::abs(di), std::abs(dj)));
          }
        }
      }
      return best;
    };
    int rim = 0, rimDark = 0, flat = 0, flatKept = 0, nearPixels = 0, nearKept = 0;
    int halo = 0, haloDark = 0, away = 0, awayKept = 0;
    double worstRim = 0.0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const int k = j * w + i;
        int diff = 0;
        double before = 0.0, after = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          diff = std::max(diff, std::abs(int(plain[3 * k + c]) - int(shaded[3 * k + c])));
          before += plain[3 * k + c];
          after += shaded[3 * k + c];
        }
        if (kind[k] == 0)
        {
          const int d = std::min(nearestOther(i, j, 1), nearestOther(i, j, 2));
          if (d == 1)
          {
            ++halo;
            haloDark += before > 0.0 && after / before <= 0.5 ? 1 : 0;
          }
          else if (d > 4)
          {
            ++away;
            awayKept += diff == 0 ? 1 : 0;
          }
        }
        else if (kind[k] == 1)
        {
          ++nearPixels;
          nearKept += diff <= 1 ? 1 : 0;
        }
        else if (kind[k] == 2 && nearestOther(i, j, 1) == 1)
        {
          ++rim;
          const double ratio = before > 0.0 ? after / before : 1.0;
          worstRim = std::max(worstRim, ratio);
          rimDark += ratio <= 2.0 / 3.0 ? 1 : 0;
        }
        else if (kind[k] == 2 && nearestOther(i, j, 1) > 4 && nearestOther(i, j, 0) > 4)
        {
          ++flat;
          flatKept += diff <= 1 ? 1 : 0;
        }
      }
    }
    std::printf("depth step: %d rim pixels, %d darkened by a third or more (lightest %.3f); "
                "%d of %d flat far pixels and %d of %d near ones within 1/255\n",
      rim, rimDark, worstRim, flatKept, flat, nearKept, nearPixels);
    std::printf("background: %d silhouette pixels, %d darkened by half or more; %d of %d away "
                "from it unchanged\n",
      halo, haloDark, awayKept, away);
    check(rim > 200 && rimDark == rim, "the far side of the step is darkened by a third or more");
    check(halo > 200 && haloDark == halo, "the background next to a silhouette: a dark rim");
    check(away > 1000 && awayKept == away, "the background away from it keeps its colour");
    check(flat > 2000 && flatKept == flat, "a flat neighbourhood keeps its colour");
    check(nearPixels > 4000 && nearKept == nearPixels, "the near side keeps its colour");
    pipeline->ReleaseGraphicsResources(window);
  }

  // The clipping range: a speck far behind, off screen, moves the far plane
  // only; the shading must not change.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    const double centre[3] = { 0, 0, 0 };
    const double inner[3] = { 0.3, 0.2, 0.5 };
    MakeCloud(centre, 2.0, 24, 3.0, renderer);
    MakeCloud(inner, 1.0, 16, 3.0, renderer);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 9);
    camera->SetFocalPoint(0, 0, 0);
    renderer->ResetCameraClippingRange();
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->EyeDomeLightingOn();
    renderer->SetPass(pipeline);
    window->Render();
    check(Ran(pipeline, "Eye-dome lighting"), "points: it runs");
    const std::vector<unsigned char> before = vtkDeferredLightingTest::Capture(window);
    double range[2];
    camera->GetClippingRange(range);
    const double speck[3] = { 500, 0, -1000 };
    MakeCloud(speck, 0.01, 1, 1.0, renderer);
    renderer->ResetCameraClippingRange();
    double moved[2];
    camera->GetClippingRange(moved);
    window->Render();
    const std::vector<unsigned char> after = vtkDeferredLightingTest::Capture(window);
    int differing = 0;
    const int worst = vtkMotionBlurTest::MaxDifference(before, after, &differing);
    std::printf("clipping range %g..%g -> %g..%g: largest change %d/255 (%d values differ)\n",
      range[0], range[1], moved[0], moved[1], worst, differing);
    check(moved[1] > 10 * range[1], "the speck moves the far plane");
    check(worst <= 1, "the shading does not follow the clipping range (within 1/255)");
    pipeline->ReleaseGraphicsResources(window);
  }

  // Leave-out: nothing in the G-buffer; memory.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 64, 48);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->EyeDomeLightingOn();
    renderer->SetPass(pipeline);
    window->Render();
    const std::string why = Reason(pipeline, "Eye-dome lighting");
    std::printf("empty scene: \"%s\"\n", why.c_str());
    check(!Ran(pipeline, "Eye-dome lighting") && !why.empty(), "nothing drawn: left out, and why");
    check(pipeline->GetNumberOfStageStates() == 0, "it keeps nothing for the renderer");
    // Drawn, it keeps its shader for this window and renderer; left out
    // (switched off) it gives the shader back.
    vtkGBufferTest::MakeSquare(0.0, 0.0, 0.0, 1.0, renderer);
    renderer->ResetCamera();
    window->Render();
    check(pipeline->GetNumberOfStageStates() == 1, "drawn: its shader is kept for the renderer");
    pipeline->SetEyeDomeLighting(false);
    window->Render();
    check(pipeline->GetNumberOfStageStates() == 0, "switched off: it keeps nothing");
    pipeline->SetEyeDomeLighting(true);
    pipeline->ReleaseGraphicsResources(window);
  }

  // Stiff cases: every one renders, runs the stage, stays finite.
  {
    vtkNew<vtkTest::ErrorObserver> errors;
    struct Case
    {
      const char* Name;
      int Size;
      double Distance; // of the camera from the cloud
      double Near;     // clipping range (0: reset)
      double Far;
      bool NaN;
      int Points; // the cloud's rings (-1, -2: one or two points)
    };
    const Case cases[] = {
      { "1x1 window", 1, 9.0, 0.0, 0.0, false, 12 },
      { "points on the near plane", 80, 9.0, 7.0, 20.0, false, 12 },
      { "depth 1e7", 80, 1e7, 0.0, 0.0, false, 12 },
      { "a NaN point", 80, 9.0, 1.0, 30.0, true, 12 },
      { "one point", 80, 9.0, 1.0, 30.0, false, -1 },
      { "two points", 80, 9.0, 1.0, 30.0, false, -2 },
    };
    for (const Case& c : cases)
    {
      vtkNew<vtkRenderer> renderer;
      auto window = vtkGBufferTest::MakeWindow(renderer, c.Size, c.Size);
      const double centre[3] = { 0, 0, 0 };
      const double scale = c.Distance / 9.0;
      MakeCloud(centre, 2.0 * scale, c.Points, 3.0, renderer, c.NaN);
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(0, 0, c.Distance);
      camera->SetFocalPoint(0, 0, 0);
      if (c.Near > 0.0)
      {
        camera->SetClippingRange(c.Near, c.Far);
      }
      else
      {
        renderer->ResetCameraClippingRange();
      }
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->EyeDomeLightingOn();
      pipeline->OutlinesOn(); // (the other depth cue, through the same cases)
      renderer->SetPass(pipeline);
      pipeline->AddObserver(vtkCommand::ErrorEvent, errors);
      pipeline->AddObserver(vtkCommand::WarningEvent, errors);
      window->Render();
      const std::vector<unsigned char> image = vtkDeferredLightingTest::Capture(window);
      int lit = 0;
      for (size_t k = 0; k + 2 < image.size(); k += 3)
      {
        lit += (image[k] + image[k + 1] + image[k + 2]) > 0 ? 1 : 0;
      }
      std::printf("%s: stage %s, %d non-black pixels of %d\n", c.Name,
        Ran(pipeline, "Eye-dome lighting") ? "ran" : Reason(pipeline, "Eye-dome lighting").c_str(),
        lit, c.Size * c.Size);
      check(Ran(pipeline, "Eye-dome lighting") && Ran(pipeline, "Outlines"),
        (std::string(c.Name) + ": both stages run").c_str());
      check(c.Size == 1 || lit > 0, (std::string(c.Name) + ": the points are drawn").c_str());
      pipeline->ReleaseGraphicsResources(window);
    }
    check(!errors->GetError() && !errors->GetWarning(), "no error or warning in the stiff cases");
  }

  // Bad values are refused or clamped, with a warning.
  {
    vtkNew<vtkDeferredEyeDomeLighting> edl;
    vtkNew<vtkTest::ErrorObserver> warnings;
    edl->AddObserver(vtkCommand::WarningEvent, warnings);
    edl->SetStrength(std::nan(""));
    check(warnings->GetWarning() && edl->GetStrength() == 20.0, "a NaN strength is refused");
    edl->SetRadius(-3.0);
    check(edl->GetRadius() == 0.5, "a negative radius is clamped");
  }
  return check.ExitCode();
}
