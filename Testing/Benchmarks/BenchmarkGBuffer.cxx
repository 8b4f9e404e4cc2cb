// BenchmarkGBuffer: frame time of filling the G-buffer against VTK's plain
// opaque render of the same scene, measured side by side in one run.
//
//   BenchmarkGBuffer [--size W H] [--frames N] [--rounds R] [--copies K] [--csv FILE]
//
// The scene is the demo scene, K x K copies of it (default 3x3, 45 actors).
// Each configuration renders in a process of its own, and the processes take
// turns, in a new order each round, in R rounds (default 5) of N/R timed
// frames, after two untimed ones;
// so machine noise hits all configurations alike, and no configuration
// pays for another's textures and contexts (llvmpipe slows down markedly
// when several big windows live in one process). Each frame moves the
// isosurfaces, so velocity is not trivially zero, and is timed until the GPU
// is done (WaitForCompletion). Prints the median per configuration, its
// interquartile range and its ratio to VTK's forward render, and writes the
// same table as CSV. A process that fails makes it exit 1.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGBufferPass.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "vtkDeferredDemoScene.h"

#include "vtkBenchmarkUtilities.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
struct Setup
{
  const char* Name;
  int Channels; // -1: VTK's own forward render, no pass
  bool Display;
};

const int AllChannels = (1 << vtkGBufferPass::NUMBER_OF_CHANNELS) - 1;
const Setup Setups[] = {
  { "vtk_forward", -1, true },
  { "gbuffer_all_channels", AllChannels, true },
  { "gbuffer_all_channels_fill_only", AllChannels, false },
  { "gbuffer_albedo_only", 1 << vtkGBufferPass::ALBEDO, true },
  { "gbuffer_normal_depth", (1 << vtkGBufferPass::NORMAL) | (1 << vtkGBufferPass::DEPTH), true },
  { "gbuffer_depth_attachment_only_fill", 0, false },
};

// The child: render `frames` timed frames of one configuration and print
// their times in milliseconds, one per line.
int RunConfiguration(const Setup& setup, int width, int height, int frames, int copies)
{
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  std::vector<vtkDeferredDemo::Scene> scenes = vtkDeferredDemo::AddSceneGrid(renderer, copies);
  vtkNew<vtkGBufferPass> gbuffer;
  if (setup.Channels >= 0)
  {
    gbuffer->SetChannels(setup.Channels);
    gbuffer->SetDisplayEnabled(setup.Display);
    renderer->SetPass(gbuffer);
  }
  const int settle = 2;
  for (int frame = 0; frame < settle + frames; ++frame)
  {
    for (auto& scene : scenes)
    {
      scene.Isosurface->RotateZ(2.0);
    }
    const double ms = vtkBenchmark::TimedRender(window);
    if (frame >= settle)
    {
      std::printf("%.4f\n", ms);
    }
  }
  gbuffer->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 20, rounds = 5, copies = 3;
  std::string csv = "out/benchmark_gbuffer.csv";
  std::string only;
  for (int i = 1; i < argc; ++i)
  {
    if (vtkBenchmark::ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
      continue;
    }
    if (!std::strcmp(argv[i], "--copies") && i + 1 < argc)
    {
      copies = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
    {
      csv = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--configuration") && i + 1 < argc)
    {
      only = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--copies K] [--csv FILE]\n", argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (!only.empty())
  {
    for (const Setup& setup : Setups)
    {
      if (only == setup.Name)
      {
        return RunConfiguration(setup, width, height, frames, copies);
      }
    }
    std::fprintf(stderr, "unknown configuration %s\n", only.c_str());
    return EXIT_FAILURE;
  }

  rounds = std::min(rounds, frames);
  const size_t count = sizeof(Setups) / sizeof(Setups[0]);
  std::vector<std::vector<double>> milliseconds(count);
  for (int round = 0; round < rounds; ++round)
  {
    const int n = frames / rounds + (round < frames % rounds ? 1 : 0);
    for (size_t c : vtkBenchmark::ShuffledOrder(count, round)) // a new order every round
    {
      const std::string command = std::string("\"") + argv[0] + "\" --configuration " +
        Setups[c].Name + " --frames " + std::to_string(n) + " --copies " + std::to_string(copies) +
        " --size " + std::to_string(width) + " " + std::to_string(height);
      FILE* child = popen(command.c_str(), "r");
      if (!child)
      {
        std::fprintf(stderr, "could not run %s\n", command.c_str());
        return EXIT_FAILURE;
      }
      double value = 0.0;
      while (std::fscanf(child, "%lf", &value) == 1)
      {
        milliseconds[c].push_back(value);
      }
      if (pclose(child) != 0)
      {
        std::fprintf(stderr, "%s failed\n", command.c_str());
        return EXIT_FAILURE;
      }
    }
  }

  const double reference = vtkBenchmark::Median(milliseconds[0]);
  std::ofstream out(csv);
  out << "configuration,width,height,frames,actors,median_ms,min_ms,max_ms,ratio_to_vtk_forward,"
         "q1_ms,q3_ms\n";
  std::printf("%dx%d, %d frames each in %d rounds (shuffled each round; median and "
              "interquartile range), %d actors\n",
    width, height, frames, rounds, 5 * copies * copies);
  std::printf("%-36s %10s %17s %8s\n", "configuration", "median ms", "IQR ms", "ratio");
  for (size_t c = 0; c < count; ++c)
  {
    const vtkBenchmark::Spread spread = vtkBenchmark::Quartiles(milliseconds[c]);
    const double median = spread.Median;
    const auto range = std::minmax_element(milliseconds[c].begin(), milliseconds[c].end());
    std::printf("%-36s %10.2f %8.2f-%-8.2f %8.3f\n", Setups[c].Name, median, spread.Q1, spread.Q3,
      median / reference);
    out << Setups[c].Name << "," << width << "," << height << "," << milliseconds[c].size() << ","
        << 5 * copies * copies << "," << median << "," << *range.first << "," << *range.second
        << "," << median / reference << "," << spread.Q1 << "," << spread.Q3 << "\n";
  }
  std::printf("CSV written to %s\n", csv.c_str());
  return EXIT_SUCCESS;
}
