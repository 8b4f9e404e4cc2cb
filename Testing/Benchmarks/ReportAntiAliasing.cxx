// ReportAntiAliasing: anti-aliasing error against run time, for the
// pipeline's temporal anti-aliasing (after 1, 4 and 16 frames), its first
// frame finished in one Render() in the multisampled window, VTK's
// forward rendering without anti-aliasing, with FXAA and on a multisampled
// window (8 samples asked; the CSV says how many the driver gave), and the
// deferred frame without anti-aliasing; against 64x supersampling of the
// same frame (vtkReferenceAntiAliasing: 8 x 8 sub-pixel shifts of the
// projection, box filtered).
//
//   ReportAntiAliasing [--size W H] [--frames N] [--rounds R] [--out DIR] [--scenes a,b,...]
//
// Scenes: the demo scene still, the gears (real data, Testing/Data) still,
// the demo scene with the camera orbiting 0.5 degree a frame, and a red
// ball moving 10 pixels a frame over a floor of green and blue tiles (no
// red anywhere else: "ghost" is the largest red, /255, outside the ball
// and 2 pixels around it, after 16 moving frames). The pictures come
// first, each method in turn; then R rounds (default 3), in each every
// method in a new order draws two frames (that build its shaders) and N
// timed ones (default 10; temporal anti-aliasing on a moving scene keeps
// moving): milliseconds are the median of the R x N frames with their
// interquartile range. The moving scenes are measured at their last frame. Writes
// DIR/report_anti_aliasing.csv, .png (VTK charts) and, per scene, the
// pictures of the reference and each method.
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDeferredPipeline.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "vtkDeferredDemoScene.h"
#include "vtkRealDataScenes.h"
#include "vtkReferenceAntiAliasing.h"

#include "vtkBenchmarkUtilities.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  std::function<void(double)> SetTime;         // t = 0 is the measured frame, one unit a frame
  vtkReferenceAntiAliasing::RedBallScene Ball; // the ghost scene's (no ball elsewhere)
};

// Build scene `name` into the renderer of a w x h viewport.
Scene BuildScene(const std::string& name, vtkRenderer* renderer, int h)
{
  Scene scene;
  scene.SetTime = [](double) {};
  if (name == "still_demo" || name == "camera_orbit")
  {
    vtkDeferredDemo::AddScene(renderer);
    if (name == "camera_orbit")
    {
      auto start = vtkSmartPointer<vtkCamera>::New();
      start->DeepCopy(renderer->GetActiveCamera());
      scene.SetTime = [renderer, start](double t)
      {
        renderer->GetActiveCamera()->DeepCopy(start);
        renderer->GetActiveCamera()->Azimuth(0.5 * t);
        renderer->ResetCameraClippingRange();
      };
    }
    return scene;
  }
  if (name == "still_gears")
  {
    vtkRealDataScenes::AddGears(renderer, VTKDEFERRED_DATA_DIR);
    return scene;
  }
  // moving_object: a red ball over green and blue tiles, 10 pixels a frame.
  scene.Ball = vtkReferenceAntiAliasing::AddRedBallScene(renderer, 8, 5);
  // Pixels per unit at the ball's depth (12): 10 pixels a frame.
  const double perUnit = 0.5 * h / std::tan(15.0 * 3.14159265358979 / 180.0) / 12.0;
  vtkActor* ball = scene.Ball.Ball;
  scene.SetTime = [ball, perUnit](double t) { ball->SetPosition(10.0 * t / perUnit, 0.0, 0); };
  return scene;
}

struct Row
{
  std::string Scene;
  std::string Method;
  int Frames;
  vtkBenchmark::Spread Milliseconds;
  double RMSE;
  int Ghost;
};
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 10, rounds = 3;
  std::string out = "out/anti_aliasing";
  const std::vector<std::string> allScenes = { "still_demo", "still_gears", "camera_orbit",
    "moving_object" };
  std::vector<std::string> scenes = allScenes;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (vtkBenchmark::ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
      continue;
    }
    if (arg == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (arg == "--scenes" && i + 1 < argc)
    {
      scenes = vtkBenchmark::SplitList(argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR] [--scenes a,b,...]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  for (const std::string& name : scenes)
  {
    if (std::find(allScenes.begin(), allScenes.end(), name) == allScenes.end())
    {
      std::fprintf(stderr, "unknown scene %s\n", name.c_str());
      return EXIT_FAILURE;
    }
  }
  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }
  std::vector<Row> rows;
  int samplesGiven = 0;
  for (const std::string& name : scenes)
  {
    const std::string prefix = out + "/" + name;
    auto window = vtkBenchmark::NewOffscreenWindow(width, height);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    Scene scene = BuildScene(name, renderer, height);
    scene.SetTime(0.0);
    const std::vector<float> reference = vtkReferenceAntiAliasing::Supersample(window, renderer, 8);
    vtkBenchmark::WritePicture(prefix + "_reference.png", reference, width, height);
    const std::vector<float> footprint = scene.Ball.Ball
      ? vtkReferenceAntiAliasing::Footprint(window, scene.Ball)
      : std::vector<float>();
    auto ghost = [&](const std::vector<float>& picture)
    {
      return footprint.empty()
        ? -1
        : vtkReferenceAntiAliasing::GhostRed(picture, footprint, width, height, 2);
    };
    // The configurations: each makes its window draw the measured frame
    // its way. The pictures come first, each in turn; the times after, in
    // rounds that take the configurations in a new order.
    struct Configuration
    {
      vtkRenderWindow* Window;
      std::function<void()> Set;
      bool Moves; // the timed frames keep the scene moving (temporal AA)
      std::function<void()> BeforeFrame = nullptr; // before each frame (a history reset)
    };
    std::vector<Configuration> configurations;
    std::vector<size_t> rowConfiguration; // the configuration whose time each row gets
    auto capture = [&](size_t c, const std::string& method, int frame, const std::string& file)
    {
      vtkRenderWindow* win = configurations[c].Window;
      const std::vector<float> picture = vtkReferenceMotionBlur::Capture(win);
      rows.push_back({ name, method, frame, {}, vtkReferenceMotionBlur::RMSE(reference, picture),
        ghost(picture) });
      rowConfiguration.push_back(c);
      if (!file.empty())
      {
        vtkBenchmark::WritePicture(prefix + "_" + file + ".png", picture, width, height);
      }
    };
    auto still = [&](size_t c, const std::string& method, const std::string& file)
    {
      configurations[c].Set();
      configurations[c].Window->Render();
      configurations[c].Window->Render();
      capture(c, method, 1, file);
    };

    configurations.push_back({ window,
      [&]()
      {
        renderer->SetPass(nullptr);
        renderer->UseFXAAOff();
      },
      false });
    still(0, "forward", "forward");
    configurations.push_back({ window,
      [&]()
      {
        renderer->SetPass(nullptr);
        renderer->UseFXAAOn();
      },
      false });
    still(1, "forward FXAA", "fxaa");

    vtkNew<vtkRenderWindow> msaa;
    msaa->SetOffScreenRendering(1);
    msaa->SetMultiSamples(8);
    msaa->SetSize(width, height);
    vtkNew<vtkRenderer> msaaRenderer;
    msaa->AddRenderer(msaaRenderer);
    Scene copy = BuildScene(name, msaaRenderer, height);
    copy.SetTime(0.0);
    msaa->Render();
    samplesGiven = msaa->GetMultiSamples();
    configurations.push_back({ msaa, [&]() { msaaRenderer->SetPass(nullptr); }, false });
    still(2, "forward MSAA " + std::to_string(samplesGiven) + "x", "msaa");
    // The pipeline's first frame in that multisampled window: every timed
    // frame is a first one (the history reset before it), finished in one
    // Render() (the window's sample positions and the pixel's centre).
    vtkNew<vtkDeferredPipeline> firstFrame;
    firstFrame->SetMaximumForwardLights(0);
    configurations.push_back({ msaa, [&]() { msaaRenderer->SetPass(firstFrame); }, false,
      [&]() { firstFrame->GetTemporalAntiAliasing()->ResetHistory(); } });
    configurations.back().Set();
    msaa->Render();
    capture(configurations.size() - 1, "first frame, MSAA window", 1, "first_frame");

    vtkNew<vtkDeferredPipeline> deferred;
    deferred->SetMaximumForwardLights(0); // deferred, as with anti-aliasing
    configurations.push_back({ window,
      [&]()
      {
        renderer->UseFXAAOff();
        renderer->SetPass(deferred);
      },
      false });
    still(configurations.size() - 1, "deferred", "deferred");

    // Temporal anti-aliasing: 16 frames up to the measured one (moving
    // scenes move through them); moving scenes are measured at their last
    // frame only.
    vtkNew<vtkDeferredPipeline> temporal;
    temporal->AntiAliasingOn();
    const bool moving = name == "camera_orbit" || name == "moving_object";
    configurations.push_back({ window,
      [&]()
      {
        renderer->UseFXAAOff();
        renderer->SetPass(temporal);
      },
      moving });
    const size_t temporalIndex = configurations.size() - 1;
    configurations[temporalIndex].Set();
    for (int frame = 1; frame <= 16; ++frame)
    {
      scene.SetTime(frame - 16.0);
      window->Render();
      if (frame == 16 || (!moving && (frame == 1 || frame == 4)))
      {
        capture(temporalIndex, "temporal AA", frame, frame == 16 ? "temporal_16" : "");
      }
    }
    scene.SetTime(0.0);

    // The times: two frames that build the shaders, then N timed ones of
    // the measured frame; temporal anti-aliasing on a moving scene keeps
    // moving (at the frame rate of the frames before), still ones stay.
    std::vector<std::vector<double>> times(configurations.size());
    for (int round = 0; round < rounds; ++round)
    {
      for (size_t c : vtkBenchmark::ShuffledOrder(configurations.size(), round))
      {
        configurations[c].Set();
        for (int frame = -2; frame < frames; ++frame)
        {
          scene.SetTime(configurations[c].Moves ? frame + 3.0 : 0.0);
          if (configurations[c].BeforeFrame)
          {
            configurations[c].BeforeFrame();
          }
          const double ms = vtkBenchmark::TimedRender(configurations[c].Window);
          if (frame >= 0)
          {
            times[c].push_back(ms);
          }
        }
        scene.SetTime(0.0);
      }
    }
    for (size_t r = 0; r < rowConfiguration.size(); ++r)
    {
      rows[rows.size() - rowConfiguration.size() + r].Milliseconds =
        vtkBenchmark::Quartiles(times[rowConfiguration[r]]);
    }
    renderer->SetPass(nullptr);
    renderer->UseFXAAOff();
    deferred->ReleaseGraphicsResources(window);
    temporal->ReleaseGraphicsResources(window);
    msaaRenderer->SetPass(nullptr);
    firstFrame->ReleaseGraphicsResources(msaa);
    window->RemoveRenderer(renderer);
  }

  std::ofstream csv(out + "/report_anti_aliasing.csv");
  csv << "scene,method,frames,width,height,median_ms,q1_ms,q3_ms,rmse,ghost\n";
  std::printf("%dx%d, reference 64x supersampling, MSAA: %d samples given for 8 asked; "
              "median and quartiles of %d rounds x %d frames\n",
    width, height, samplesGiven, rounds, frames);
  std::printf("%-14s %-20s %6s %10s %15s %8s %6s\n", "scene", "method", "frames", "median ms",
    "IQR ms", "RMSE", "ghost");
  for (const Row& row : rows)
  {
    const vtkBenchmark::Spread& ms = row.Milliseconds;
    std::printf("%-14s %-20s %6d %10.2f %7.2f-%-7.2f %8.4f %6d\n", row.Scene.c_str(),
      row.Method.c_str(), row.Frames, ms.Median, ms.Q1, ms.Q3, row.RMSE, row.Ghost);
    csv << row.Scene << "," << row.Method << "," << row.Frames << "," << width << "," << height
        << "," << ms.Median << "," << ms.Q1 << "," << ms.Q3 << "," << row.RMSE << "," << row.Ghost
        << "\n";
  }

  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(1000, 800);
  view->GetRenderer()->SetBackground(1, 1, 1);
  const unsigned char colors[5][3] = { { 90, 90, 90 }, { 40, 90, 200 }, { 220, 30, 30 },
    { 60, 160, 60 }, { 230, 150, 0 } };
  for (size_t s = 0; s < scenes.size(); ++s)
  {
    vtkNew<vtkChartXY> chart;
    chart->SetTitle(scenes[s].c_str());
    chart->SetShowLegend(s == 0);
    chart->SetAutoSize(false);
    chart->SetSize(vtkRectf(10.f + 495.f * (s % 2), 10.f + 395.f * (1 - s / 2), 480, 380));
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame");
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE against 64x supersampling");
    std::vector<std::string> methods;
    for (const Row& row : rows)
    {
      if (row.Scene == scenes[s] &&
        std::find(methods.begin(), methods.end(), row.Method) == methods.end())
      {
        methods.push_back(row.Method);
      }
    }
    for (size_t m = 0; m < methods.size(); ++m)
    {
      vtkNew<vtkTable> table;
      vtkNew<vtkFloatArray> x;
      x->SetName("ms");
      vtkNew<vtkFloatArray> y;
      const std::string label =
        methods[m] + (methods[m] == "temporal AA" ? " (1, 4, 16 frames)" : "");
      y->SetName(label.c_str());
      for (const Row& row : rows)
      {
        if (row.Scene == scenes[s] && row.Method == methods[m])
        {
          x->InsertNextValue(static_cast<float>(row.Milliseconds.Median));
          y->InsertNextValue(static_cast<float>(row.RMSE));
        }
      }
      table->AddColumn(x);
      table->AddColumn(y);
      vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
      plot->SetInputData(table, 0, 1);
      const unsigned char* c = colors[m % 5];
      plot->SetColor(c[0], c[1], c[2], 255);
      plot->SetWidth(2.0);
    }
    view->GetScene()->AddItem(chart);
  }
  vtkBenchmark::WritePNG(view->GetRenderWindow(), out + "/report_anti_aliasing.png");
  std::printf("CSV: %s/report_anti_aliasing.csv\nplot: %s/report_anti_aliasing.png\n", out.c_str(),
    out.c_str());
  return EXIT_SUCCESS;
}
