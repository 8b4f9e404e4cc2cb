// A pick through vtkDeferredPipeline against VTK's own pick (issue 31's goal:
// a pick costs at most 1.2x VTK's own).
//
//   BenchmarkPicking [--size W H] [--frames N] [--rounds R] [--out DIR]
//
// The bunny scene of the real-data tests (69,451 triangles on a floor) in
// VTK's default window (multisampled), in two configurations:
// - "VTK": no pass;
// - "pipeline": vtkDeferredPipeline with SSAO, anti-aliasing, motion blur,
//   eye-dome lighting and outlines on.
// After a warm-up of each (frames and picks, not timed: shaders are made
// once), each round runs both in a shuffled order: two frames, then N picks
// with vtkPropPicker in a row at points over the window, N/4 picks each
// after a frame (the camera turning), and N/4 cell selections of the whole
// window with vtkHardwareSelector, each timed on its own. Medians and
// quartiles are over every timed query of every round. Writes
// DIR/benchmark_picking.csv and prints a table.
#include "vtkBenchmarkUtilities.h"
#include "vtkRealDataScenes.h"

#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkDeferredPipeline.h"
#include "vtkHardwareSelector.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPropPicker.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSelection.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
double Milliseconds(const std::chrono::steady_clock::time_point& start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}
}

int main(int argc, char* argv[])
{
  int width = 640, height = 480, picks = 40, rounds = 5;
  std::string out = ".";
  if (!vtkBenchmark::ParseTimingArguments(argc, argv, width, height, picks, rounds, out))
  {
    return 2;
  }
  vtkNew<vtkRenderer> renderer;
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples());
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  vtkRealDataScenes::AddBunny(renderer, VTKDEFERRED_DATA_DIR);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  pipeline->AntiAliasingOn();
  pipeline->MotionBlurOn();
  pipeline->EyeDomeLightingOn();
  pipeline->OutlinesOn();

  const char* names[2] = { "VTK", "pipeline" };
  // [query][configuration]: picks in a row, a pick after each frame, cell
  // selections of the whole window.
  std::vector<double> times[3][2];
  int hits[2] = { 0, 0 };
  vtkNew<vtkPropPicker> picker;
  const auto pickAt = [&](size_t c, int k, std::vector<double>* into)
  {
    const double x = (0.5 + (k * 7) % picks) * width / picks;
    const double y = (0.5 + (k * 13) % picks) * height / picks;
    const auto start = std::chrono::steady_clock::now();
    picker->Pick(x, y, 0.0, renderer);
    if (into)
    {
      into->push_back(Milliseconds(start));
      hits[c] += picker->GetViewProp() ? 1 : 0;
    }
  };
  const auto selectAll = [&](std::vector<double>* into)
  {
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(renderer);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    selector->SetArea(0, 0, width - 1, height - 1);
    const auto start = std::chrono::steady_clock::now();
    vtkSmartPointer<vtkSelection> selection;
    selection.TakeReference(selector->Select());
    if (into)
    {
      into->push_back(Milliseconds(start));
    }
  };
  // Warm-up, not timed: each configuration's shaders (VTK's, the pipeline's,
  // and the mappers' for picking) are made once.
  for (size_t c = 0; c < 2; ++c)
  {
    renderer->SetPass(c == 0 ? nullptr : pipeline.GetPointer());
    for (int k = 0; k < 4; ++k)
    {
      window->Render();
      pickAt(c, k, nullptr);
    }
    selectAll(nullptr);
  }
  for (int round = 0; round < rounds; ++round)
  {
    for (size_t c : vtkBenchmark::ShuffledOrder(2, static_cast<unsigned>(round)))
    {
      renderer->SetPass(c == 0 ? nullptr : pipeline.GetPointer());
      window->Render();
      window->Render();
      for (int k = 0; k < picks; ++k)
      {
        pickAt(c, k, &times[0][c]);
      }
      for (int k = 0; k < picks / 4; ++k)
      {
        renderer->GetActiveCamera()->Azimuth(0.5);
        window->Render();
        pickAt(c, k, &times[1][c]);
      }
      renderer->GetActiveCamera()->Azimuth(-0.5 * (picks / 4)); // the next one sees the same
      for (int k = 0; k < picks / 4; ++k)
      {
        selectAll(&times[2][c]);
      }
    }
  }
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);

  std::ofstream csv(out + "/benchmark_picking.csv");
  csv << "query,configuration,count,q1_ms,median_ms,q3_ms\n";
  std::printf("%dx%d default window (%d samples), the bunny, %d rounds in shuffled order\n",
    width, height, window->GetMultiSamples(), rounds);
  const char* queries[3] = { "vtkPropPicker in a row", "vtkPropPicker after a frame",
    "vtkHardwareSelector cells" };
  for (int q = 0; q < 3; ++q)
  {
    vtkBenchmark::Spread spread[2];
    for (int c = 0; c < 2; ++c)
    {
      spread[c] = vtkBenchmark::Quartiles(times[q][c]);
      std::printf("%-30s %-9s median %7.2f ms (quartiles %.2f - %.2f) over %zu\n", queries[q],
        names[c], spread[c].Median, spread[c].Q1, spread[c].Q3, times[q][c].size());
      csv << queries[q] << "," << names[c] << "," << times[q][c].size() << "," << spread[c].Q1
          << "," << spread[c].Median << "," << spread[c].Q3 << "\n";
    }
    const double ratio = spread[1].Median / spread[0].Median;
    std::printf("%-30s pipeline / VTK: %.3fx (goal <= 1.2x: %s)\n", queries[q], ratio,
      ratio <= 1.2 ? "met" : "missed");
    csv << queries[q] << ",ratio,,," << ratio << ",\n";
  }
  std::printf("picks that hit a prop: VTK %d, pipeline %d\n", hits[0], hits[1]);
  return hits[0] == hits[1] ? 0 : 1;
}
