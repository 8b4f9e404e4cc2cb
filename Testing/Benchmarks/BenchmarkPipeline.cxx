// BenchmarkPipeline: the costs vtkDeferredPipeline promises, each measured
// side by side in one run (the configurations take turns in rounds on the
// same window; medians of the timed frames, each timed until the GPU is
// done), at 1280 x 720 by default:
//   static   a static scene with every effect on, against the same pipeline
//            with motion blur off (goal: at most 1.05x);
//   bunny    lighting only with one headlight on the Stanford bunny, against
//            VTK's forward frame (goal: at most 1.10x, same picture: mean
//            <= 0.5/255, max <= 3/255 off silhouettes);
//   lights   64 ranged lights, against vtkDeferredLightingPass (goal: no
//            slower);
//   stages   a moving scene with every effect on: the report's stage times
//            summed against the frame's time (goal: within 25 %).
//
//   BenchmarkPipeline [--size W H] [--frames N] [--rounds R] [--out DIR]
//                     [--studies static,bunny,lights,stages]
//
// Writes DIR/benchmark_pipeline.csv (study, configuration, median ms, ratio).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "vtkBenchmarkScenes.h"
#include "vtkBenchmarkUtilities.h"
#include "vtkDeferredDemoScene.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
struct Configuration
{
  std::string Name;
  vtkSmartPointer<vtkRenderPass> Pass; // nullptr: VTK's own frame
  std::vector<double> Times;
  std::vector<double> StageSums;
};

std::vector<unsigned char> Capture(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

// Configurations take turns: each round, each renders 2 untimed frames
// (a change of pass rebuilds shader sources) and `frames` timed ones.
// `step` runs before every frame (motion); `stages` reads the report.
void Measure(vtkRenderWindow* window, vtkRenderer* renderer, std::vector<Configuration>& configs,
  int frames, int rounds, const std::function<void()>& step, bool stages)
{
  for (int round = 0; round < rounds; ++round)
  {
    for (Configuration& config : configs)
    {
      renderer->SetPass(config.Pass);
      for (int frame = 0; frame < 2 + frames; ++frame)
      {
        if (step)
        {
          step();
        }
        const double ms = vtkBenchmark::TimedRender(window);
        if (frame < 2)
        {
          continue;
        }
        config.Times.push_back(ms);
        vtkDeferredPipeline* pipeline = vtkDeferredPipeline::SafeDownCast(config.Pass);
        if (stages && pipeline)
        {
          config.StageSums.push_back(pipeline->GetFrameReport()->GetTotalMilliseconds());
        }
      }
    }
  }
  renderer->SetPass(nullptr);
}

void Print(std::ofstream& csv, const char* study, std::vector<Configuration>& configs)
{
  const double base = vtkBenchmark::Median(configs[0].Times);
  for (Configuration& config : configs)
  {
    const double median = vtkBenchmark::Median(config.Times);
    std::printf("%-8s %-34s %9.2f ms  %6.3fx\n", study, config.Name.c_str(), median,
      base > 0.0 ? median / base : 0.0);
    csv << study << ",\"" << config.Name << "\"," << median << ","
        << (base > 0.0 ? median / base : 0.0) << "\n";
  }
}

void Release(vtkRenderWindow* window, std::vector<Configuration>& configs)
{
  for (Configuration& config : configs)
  {
    if (config.Pass)
    {
      config.Pass->ReleaseGraphicsResources(window);
    }
  }
}

// A window of the benchmark's size with one renderer.
vtkSmartPointer<vtkRenderWindow> NewWindow(int width, int height, vtkRenderer* renderer)
{
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  window->AddRenderer(renderer);
  return window;
}

vtkSmartPointer<vtkDeferredPipeline> NewPipeline(bool ssao, bool blur)
{
  auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
  pipeline->SetSSAO(ssao);
  pipeline->SetMotionBlur(blur);
  return pipeline;
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 6, rounds = 5;
  std::string out = ".";
  std::vector<std::string> studies = { "static", "bunny", "lights", "stages" };
  for (int i = 1; i < argc; ++i)
  {
    if (vtkBenchmark::ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
      continue;
    }
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--studies") && i + 1 < argc)
    {
      studies = vtkBenchmark::SplitList(argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR] "
        "[--studies static,bunny,lights,stages]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  auto wants = [&](const char* study)
  { return std::find(studies.begin(), studies.end(), study) != studies.end(); };
  {
    // The first window of a process draws VTK's forward frames about 2.7x
    // slower here than later ones (the bunny: 60 against 22 ms, measured
    // with and without this window), whatever pass is set: a window that
    // goes first keeps that out of the comparisons.
    vtkNew<vtkRenderer> renderer;
    auto window = NewWindow(64, 64, renderer);
    window->Render();
  }
  std::ofstream csv(out + "/benchmark_pipeline.csv");
  csv << "study,configuration,median_ms,ratio\n";
  std::printf("%dx%d, %d rounds of %d frames, medians\n", width, height, rounds, frames);

  if (wants("static"))
  {
    vtkNew<vtkRenderer> renderer;
    auto window = NewWindow(width, height, renderer);
    vtkDeferredDemo::AddSceneGrid(renderer, 3);
    std::vector<Configuration> configs = { { "every effect but blur", NewPipeline(true, false), {},
                                             {} },
      { "every effect on (static scene)", NewPipeline(true, true), {}, {} } };
    Measure(window, renderer, configs, frames, rounds, nullptr, false);
    Print(csv, "static", configs);
    Release(window, configs);
  }

  if (wants("bunny"))
  {
    vtkNew<vtkRenderer> renderer;
    auto window = NewWindow(width, height, renderer);
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(reader->GetOutputPort());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    vtkNew<vtkActor> bunny;
    bunny->SetMapper(mapper);
    bunny->GetProperty()->SetColor(0.85, 0.75, 0.6);
    bunny->GetProperty()->SetSpecular(0.3);
    bunny->GetProperty()->SetSpecularPower(20);
    renderer->AddActor(bunny);
    renderer->ResetCamera(); // one automatic headlight
    auto deferred = NewPipeline(false, false);
    deferred->SetMaximumForwardLights(0);
    std::vector<Configuration> configs = { { "VTK forward", nullptr, {}, {} },
      { "pipeline, lighting only", NewPipeline(false, false), {}, {} },
      { "pipeline, deferred forced", deferred, {}, {} } };
    Measure(window, renderer, configs, frames, rounds, nullptr, false);
    Print(csv, "bunny", configs);
    // The pictures: VTK's, and the pipeline's (forward, then deferred).
    std::vector<std::vector<unsigned char>> pictures;
    for (Configuration& config : configs)
    {
      renderer->SetPass(config.Pass);
      window->Render();
      window->Render();
      pictures.push_back(Capture(window));
    }
    renderer->SetPass(nullptr);
    for (size_t c = 1; c < pictures.size(); ++c)
    {
      double sum = 0.0;
      int worst = 0;
      for (size_t i = 0; i < pictures[0].size(); ++i)
      {
        const int d = std::abs(int(pictures[0][i]) - int(pictures[c][i]));
        sum += d;
        worst = std::max(worst, d);
      }
      std::printf("bunny    %-34s picture vs VTK: mean %.4f/255, max %d/255\n",
        configs[c].Name.c_str(), sum / pictures[0].size(), worst);
      csv << "bunny_picture,\"" << configs[c].Name << "\"," << sum / pictures[0].size() << ","
          << worst << "\n";
    }
    Release(window, configs);
  }

  if (wants("lights"))
  {
    vtkNew<vtkRenderer> renderer;
    auto window = NewWindow(width, height, renderer);
    vtkBenchmark::AddLightsScene(renderer, 64, 100); // BenchmarkLighting's scene
    std::vector<Configuration> configs = {
      { "vtkDeferredLightingPass", vtkSmartPointer<vtkDeferredLightingPass>::New(), {}, {} },
      { "pipeline, lighting only", NewPipeline(false, false), {}, {} }
    };
    Measure(window, renderer, configs, frames, rounds, nullptr, false);
    Print(csv, "lights", configs);
    Release(window, configs);
  }

  if (wants("stages"))
  {
    vtkNew<vtkRenderer> renderer;
    auto window = NewWindow(width, height, renderer);
    std::vector<vtkDeferredDemo::Scene> scenes = vtkDeferredDemo::AddSceneGrid(renderer, 3);
    auto pipeline = NewPipeline(true, true);
    std::vector<Configuration> configs = { { "every effect on, moving", pipeline, {}, {} } };
    Measure(
      window, renderer, configs, frames, rounds,
      [&]()
      {
        for (vtkDeferredDemo::Scene& scene : scenes)
        {
          scene.Isosurface->RotateZ(6.0);
        }
        renderer->GetActiveCamera()->Azimuth(1.0);
        renderer->ResetCameraClippingRange();
      },
      true);
    const double frame = vtkBenchmark::Median(configs[0].Times);
    const double sum = vtkBenchmark::Median(configs[0].StageSums);
    std::printf("stages   frame (glFinish) %.2f ms, report's stages summed %.2f ms: %+.1f %%\n",
      frame, sum, frame > 0.0 ? 100.0 * (sum - frame) / frame : 0.0);
    csv << "stages,\"frame with glFinish\"," << frame << ",1\n";
    csv << "stages,\"sum of stage times\"," << sum << "," << (frame > 0.0 ? sum / frame : 0.0)
        << "\n";
    // The last frame's report, for the record.
    renderer->SetPass(pipeline);
    window->Render();
    pipeline->GetFrameReport()->Print(cout);
    renderer->SetPass(nullptr);
    Release(window, configs);
  }
  return EXIT_SUCCESS;
}
