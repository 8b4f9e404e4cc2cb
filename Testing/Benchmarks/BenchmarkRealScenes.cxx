// BenchmarkRealScenes: the real-data scenes of the tests (bunny, can,
// carotid, Mount St. Helens, the gears/shark/bunny multiblock) at 1280 x
// 720: VTK's forward frame, the pipeline with lighting only, with SSAO,
// with motion blur (the turning prop turns every frame, so each frame is
// blurred), and VTK's vtkSSAOPass (kernel 32, radius 0.1 of the scene's
// diagonal as F3D sets it, over VTK's own passes).
//
//   BenchmarkRealScenes [--size W H] [--frames N] [--rounds R] [--out DIR]
//
// Each (scene, configuration) renders in a process of its own, the
// processes taking turns in rounds; medians of the timed frames, each until
// the GPU is done. Writes DIR/benchmark_real_scenes.csv and a bar chart,
// DIR/benchmark_real_scenes.png.
#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDeferredPipeline.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOPass.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTransform.h"
#include "vtkWindowToImageFilter.h"

#include "vtkBenchmarkUtilities.h"
#include "vtkRealDataScenes.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
const char* const Scenes[] = { "bunny", "can", "carotid", "sthelens", "multiblock" };
const char* const Configurations[] = { "VTK forward", "pipeline, lighting only", "pipeline, SSAO",
  "pipeline, motion blur (moving)", "vtkSSAOPass (kernel 32)" };
constexpr int NumberOfScenes = 5;
constexpr int NumberOfConfigurations = 5;

vtkRealDataScenes::Scene AddScene(int scene, vtkRenderer* renderer)
{
  const std::string data = VTKDEFERRED_DATA_DIR;
  switch (scene)
  {
    case 0:
      return vtkRealDataScenes::AddBunny(renderer, data);
    case 1:
      return vtkRealDataScenes::AddCan(renderer, data);
    case 2:
      return vtkRealDataScenes::AddCarotid(renderer, data);
    case 3:
      return vtkRealDataScenes::AddStHelens(renderer, data);
    default:
      return vtkRealDataScenes::AddMultiblock(renderer, data);
  }
}

// One process: one scene and configuration; prints the ms of each frame.
int RunChild(int sceneIndex, int configuration, int width, int height, int frames)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  window->AddRenderer(renderer);
  const vtkRealDataScenes::Scene scene = AddScene(sceneIndex, renderer);
  if (!scene.Read)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkRenderPass> pass;
  vtkNew<vtkRenderStepsPass> steps;
  if (configuration >= 1 && configuration <= 3)
  {
    auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
    pipeline->SetSSAO(configuration == 2);
    pipeline->SetMotionBlur(configuration == 3);
    pass = pipeline;
  }
  else if (configuration == 4)
  {
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const double low[3] = { bounds[0], bounds[2], bounds[4] };
    const double high[3] = { bounds[1], bounds[3], bounds[5] };
    const double diagonal = std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
    auto ssao = vtkSmartPointer<vtkSSAOPass>::New();
    ssao->SetDelegatePass(steps);
    ssao->SetRadius(0.1 * diagonal);
    ssao->SetBias(0.001 * diagonal);
    ssao->SetKernelSize(32);
    ssao->BlurOn();
    pass = ssao;
  }
  renderer->SetPass(pass);
  double centre[3];
  std::copy(scene.Turning->GetCenter(), scene.Turning->GetCenter() + 3, centre);
  vtkNew<vtkTransform> turn;
  turn->PostMultiply();
  for (int frame = 0; frame < 2 + frames; ++frame)
  {
    turn->Translate(-centre[0], -centre[1], -centre[2]);
    turn->RotateWXYZ(2.0, scene.Axis);
    turn->Translate(centre);
    scene.Turning->SetUserTransform(turn);
    const double ms = vtkBenchmark::TimedRender(window);
    if (frame >= 2)
    {
      std::printf("%.4f\n", ms);
    }
  }
  if (pass)
  {
    pass->ReleaseGraphicsResources(window);
  }
  return EXIT_SUCCESS;
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 6, rounds = 3;
  std::string out = ".";
  int childScene = -1;
  int childConfiguration = 0;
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
    else if (!std::strcmp(argv[i], "--child") && i + 2 < argc)
    {
      childScene = std::atoi(argv[++i]);
      childConfiguration = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(
        stderr, "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR]\n", argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (childScene >= 0)
  {
    return RunChild(childScene, childConfiguration, width, height, frames);
  }

  std::vector<std::vector<std::vector<double>>> times(
    NumberOfScenes, std::vector<std::vector<double>>(NumberOfConfigurations));
  for (int round = 0; round < rounds; ++round)
  {
    for (int s = 0; s < NumberOfScenes; ++s)
    {
      for (int c = 0; c < NumberOfConfigurations; ++c)
      {
        const std::string command = std::string("\"") + argv[0] + "\" --child " +
          std::to_string(s) + " " + std::to_string(c) + " --frames " + std::to_string(frames) +
          " --size " + std::to_string(width) + " " + std::to_string(height) + " 2>/dev/null";
        const bool ran = vtkBenchmark::RunProcess(command, [&](FILE* child) {
          double ms = 0.0;
          while (std::fscanf(child, "%lf", &ms) == 1)
          {
            times[s][c].push_back(ms);
          }
        });
        if (!ran)
        {
          std::fprintf(stderr, "%s, %s: failed\n", Scenes[s], Configurations[c]);
        }
      }
    }
  }

  std::ofstream csv(out + "/benchmark_real_scenes.csv");
  csv << "scene,configuration,median_ms,ratio_to_forward\n";
  std::printf(
    "%dx%d, %d rounds of %d frames (a process each), medians\n", width, height, rounds, frames);
  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> index;
  index->SetName("scene");
  table->AddColumn(index);
  for (int c = 0; c < NumberOfConfigurations; ++c)
  {
    vtkNew<vtkFloatArray> column;
    column->SetName(Configurations[c]);
    table->AddColumn(column);
  }
  table->SetNumberOfRows(NumberOfScenes);
  for (int s = 0; s < NumberOfScenes; ++s)
  {
    const double forward = vtkBenchmark::Median(times[s][0]);
    table->SetValue(s, 0, s + 1);
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      const double median = vtkBenchmark::Median(times[s][c]);
      const double ratio = forward > 0.0 ? median / forward : 0.0;
      std::printf("%-11s %-32s %9.2f ms  %6.2fx\n", Scenes[s], Configurations[c], median, ratio);
      csv << Scenes[s] << ",\"" << Configurations[c] << "\"," << median << "," << ratio << "\n";
      table->SetValue(s, c + 1, median);
    }
  }

  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(1000, 500);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  chart->SetTitle("Real scenes, 1280x720: median ms per frame (1 bunny, 2 can, 3 carotid, "
                  "4 St. Helens, 5 multiblock)");
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("scene");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("median ms per frame");
  const unsigned char colors[NumberOfConfigurations][3] = { { 120, 120, 120 }, { 40, 90, 200 },
    { 40, 160, 90 }, { 220, 150, 40 }, { 200, 60, 40 } };
  for (int c = 0; c < NumberOfConfigurations; ++c)
  {
    vtkPlot* bars = chart->AddPlot(vtkChart::BAR);
    bars->SetInputData(table, 0, c + 1);
    bars->SetColor(colors[c][0], colors[c][1], colors[c][2], 255);
  }
  view->GetScene()->AddItem(chart);
  vtkBenchmark::WritePNG(view->GetRenderWindow(), (out + "/benchmark_real_scenes.png"));
  return EXIT_SUCCESS;
}
