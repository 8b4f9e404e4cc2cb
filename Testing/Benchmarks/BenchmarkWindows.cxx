// Two windows alternating against one window alone (issue 30's goal: a
// frame of two windows alternating costs at most 1.1x a frame of one window
// alone).
//
//   BenchmarkWindows [--size W H] [--frames N] [--rounds R] [--out DIR]
//
// The same scene (the lights benchmark's ground, 64 spheres, 8 lights) with
// SSAO and anti-aliasing, drawn by vtkDeferredPipeline:
// - "one window": one window, one renderer, its own pipeline;
// - "two windows": two windows of the same size, a renderer each, one
//   pipeline shared by both, rendered in turn (each Render() is a frame).
// Each round runs both configurations in a shuffled order (2 frames of
// warm-up, then N timed frames each, a quarter turn of the camera over
// them); the medians and quartiles are over every timed frame of every
// round. Writes DIR/benchmark_windows.csv and prints a table.
#include "vtkBenchmarkScenes.h"
#include "vtkBenchmarkUtilities.h"

#include "vtkCamera.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
struct View
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
};

View MakeView(int width, int height, vtkDeferredPipeline* pipeline)
{
  View view;
  view.Window = vtkBenchmark::NewOffscreenWindow(width, height);
  view.Renderer = vtkSmartPointer<vtkRenderer>::New();
  view.Window->AddRenderer(view.Renderer);
  vtkBenchmark::AddLightsScene(view.Renderer, 8, 64);
  view.Renderer->SetPass(pipeline);
  return view;
}

void Configure(vtkDeferredPipeline* pipeline)
{
  pipeline->SetSSAO(true);
  pipeline->SetAntiAliasing(true);
}
}

int main(int argc, char* argv[])
{
  int width = 640, height = 480, frames = 20, rounds = 5;
  std::string out = ".";
  if (!vtkBenchmark::ParseTimingArguments(argc, argv, width, height, frames, rounds, out))
  {
    return 2;
  }
  vtkNew<vtkDeferredPipeline> alone;
  Configure(alone);
  View single = MakeView(width, height, alone);
  vtkNew<vtkDeferredPipeline> shared;
  Configure(shared);
  View pair[2] = { MakeView(width, height, shared), MakeView(width, height, shared) };

  const char* names[2] = { "one window", "two windows" };
  std::vector<double> times[2];
  for (int round = 0; round < rounds; ++round)
  {
    for (size_t c : vtkBenchmark::ShuffledOrder(2, static_cast<unsigned>(round)))
    {
      for (int frame = -2; frame < frames; ++frame)
      {
        const int w = frame & 1; // the window whose turn it is (two windows)
        View& view = c == 0 ? single : pair[w];
        view.Renderer->GetActiveCamera()->Azimuth(90.0 / frames);
        const double ms = vtkBenchmark::TimedRender(view.Window);
        if (frame >= 0)
        {
          times[c].push_back(ms);
        }
      }
    }
  }
  std::ofstream csv(out + "/benchmark_windows.csv");
  csv << "configuration,frames,q1_ms,median_ms,q3_ms\n";
  std::printf("%dx%d, SSAO and anti-aliasing, %d rounds of %d frames in shuffled order\n", width,
    height, rounds, frames);
  vtkBenchmark::Spread spread[2];
  for (int c = 0; c < 2; ++c)
  {
    spread[c] = vtkBenchmark::Quartiles(times[c]);
    std::printf("%-12s median %7.2f ms (quartiles %.2f - %.2f) over %zu frames\n", names[c],
      spread[c].Median, spread[c].Q1, spread[c].Q3, times[c].size());
    csv << names[c] << "," << times[c].size() << "," << spread[c].Q1 << "," << spread[c].Median
        << "," << spread[c].Q3 << "\n";
  }
  const double ratio = spread[1].Median / spread[0].Median;
  std::printf("two windows alternating / one window alone: %.3fx (goal <= 1.1x: %s)\n", ratio,
    ratio <= 1.1 ? "met" : "missed");
  csv << "ratio,,"
      << "," << ratio << ",\n";
  for (View* view : { &single, &pair[0], &pair[1] })
  {
    view->Renderer->SetPass(nullptr);
  }
  alone->ReleaseGraphicsResources(single.Window);
  shared->ReleaseGraphicsResources(pair[0].Window);
  shared->ReleaseGraphicsResources(pair[1].Window);
  return 0;
}
