// BenchmarkLighting: frame time of deferred lighting against VTK's forward
// lighting, against the number of lights and the number of objects.
//
//   BenchmarkLighting [--size W H] [--frames N] [--rounds R] [--out DIR]
//                     [--forward-lights L1,L2,...] [--deferred-lights L1,L2,...]
//                     [--objects N1,N2,...] [--fixed-lights L]
//                     [--culling screen,bounds,mask,clusters] [--tile-sizes T1,T2,...]
//                     [--scene spheres|terrain]
//
// The scene: a ground plane of 120 x 120 units carrying a grid of spheres
// (as many as asked for, 100 by default), lit by a dim headlight plus
// coloured point lights with inverse-square fall-off spread over the ground
// (ranged: each reaches about 5 units before its contribution drops below
// 1/512). --scene terrain lights real data instead: Mount St. Helens
// (SainteHelens.dem), its lights just above the surface, each reaching
// about 4 % of the terrain's width. Each deferred light count is run with
// each light culling of --culling (default: clusters only; see
// vtkDeferredLightingPass::SetLightCulling()) and tile size of --tile-sizes
// (default: the pass's), and prints the lights a covered
// pixel loops over (mean and maximum, the pass's
// GetMeanLightsPerPixel()). Each configuration renders in a process of its own and the
// processes take turns in rounds, in a new order each round, so machine
// noise hits all alike (medians with their interquartile range); frames
// are timed until the GPU is done. VTK's forward path compiles one shader
// with every light unrolled, so it is measured only up to the light counts
// given for it. Writes DIR/benchmark_lighting.csv and
// DIR/benchmark_lighting.png (VTK charts: time against lights, time against
// objects).
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkMapper.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDeferredLightingPass.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlaneSource.h"
#include "vtkPlot.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include "vtkBenchmarkScenes.h"
#include "vtkBenchmarkUtilities.h"
#include "vtkRealDataScenes.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
std::vector<int> ParseList(const char* text)
{
  std::vector<int> values;
  for (const std::string& item : vtkBenchmark::SplitList(text))
  {
    values.push_back(std::max(1, std::atoi(item.c_str())));
  }
  return values;
}

const char* const CullingNames[] = { "screen", "bounds", "mask", "clusters" };

// Mount St. Helens lit by a dim headlight and lights - 1 coloured point
// lights a little above random points of its surface.
void AddTerrainLights(vtkRenderer* renderer, int lights)
{
  vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddStHelens(renderer, VTKDEFERRED_DATA_DIR);
  vtkDataSet* surface = vtkActor::SafeDownCast(scene.Turning)->GetMapper()->GetInput();
  const double* bounds = surface->GetBounds();
  const double width = bounds[1] - bounds[0];
  const double range = 0.04 * width;
  const vtkIdType points = surface->GetNumberOfPoints();
  vtkBenchmark::AddPointLights(renderer, points > 0 ? lights : 1,
    [surface, points, range](vtkMinimalStandardRandomSequence* random, vtkLight* light)
    {
      const vtkIdType id =
        std::min(points - 1, static_cast<vtkIdType>(random->GetNextRangeValue(0, points)));
      double p[3];
      surface->GetPoint(id, p);
      p[2] += random->GetNextRangeValue(0.05, 0.3) * range;
      light->SetPosition(p);
      // Full colour falls to 1/512 at the range (see GetLightRange()).
      light->SetAttenuationValues(0.0, 0.0, 1024.0 / (range * range));
    });
}

// The child process: one configuration, prints one time (ms) per line, then
// "lights-a-pixel MEAN MAX" for the deferred path.
int RunConfiguration(bool deferred, int lights, int objects, int width, int height, int frames,
  int culling, int tileSize, bool terrain)
{
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  window->AddRenderer(renderer);

  if (terrain)
  {
    AddTerrainLights(renderer, lights);
  }
  else
  {
    vtkBenchmark::AddLightsScene(renderer, lights, objects);
  }
  vtkCamera* camera = renderer->GetActiveCamera();

  vtkNew<vtkDeferredLightingPass> lighting;
  lighting->SetLightCulling(culling);
  if (tileSize > 0)
  {
    lighting->SetTileSize(tileSize);
  }
  if (deferred)
  {
    renderer->SetPass(lighting);
  }

  const int settle = 2; // the first frames compile shaders
  for (int frame = 0; frame < settle + frames; ++frame)
  {
    camera->Azimuth(0.5);
    renderer->ResetCameraClippingRange();
    const double ms = vtkBenchmark::TimedRender(window);
    if (frame >= settle)
    {
      std::printf("%.4f\n", ms);
    }
  }
  if (deferred)
  {
    std::printf("lights-a-pixel %.3f %d\n", lighting->GetMeanLightsPerPixel(),
      lighting->GetMaximumLightsPerPixel());
  }
  lighting->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}

struct Series
{
  std::string Name;
  std::vector<double> X;
  std::vector<double> Y;
};

// One chart of lines, drawn with VTK's charts into a PNG.
void AddChart(vtkContextView* view, const char* title, const char* xTitle,
  const std::vector<Series>& series, float x0, float y0, float x1, float y1)
{
  vtkNew<vtkChartXY> chart;
  chart->SetTitle(title);
  chart->SetShowLegend(true);
  chart->SetAutoSize(false);
  chart->SetSize(vtkRectf(x0, y0, x1 - x0, y1 - y0));
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(xTitle);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("median ms per frame");
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  const unsigned char colors[2][3] = { { 200, 60, 40 }, { 40, 90, 200 } };
  int index = 0;
  for (const Series& s : series)
  {
    if (s.X.empty())
    {
      continue;
    }
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> x;
    x->SetName(xTitle);
    vtkNew<vtkFloatArray> y;
    y->SetName(s.Name.c_str());
    for (size_t i = 0; i < s.X.size(); ++i)
    {
      x->InsertNextValue(static_cast<float>(s.X[i]));
      y->InsertNextValue(static_cast<float>(s.Y[i]));
    }
    table->AddColumn(x);
    table->AddColumn(y);
    // One point is no line (VTK's charts print an error for it).
    vtkPlot* line = chart->AddPlot(s.X.size() < 2 ? vtkChart::POINTS : vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(colors[index % 2][0], colors[index % 2][1], colors[index % 2][2], 255);
    line->SetWidth(2.5);
    ++index;
  }
  view->GetScene()->AddItem(chart);
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 10, rounds = 2, fixedLights = 64;
  std::string out = "out";
  std::vector<int> forwardLights = { 1, 8, 64, 256, 512 };
  std::vector<int> deferredLights = { 1, 8, 64, 512, 1024, 4096 };
  std::vector<int> objects = { 10, 100, 1000 };
  int childMode = -1, childLights = 0, childObjects = 100, childCulling = 0, childTile = 0;
  vtkNew<vtkDeferredLightingPass> defaults;
  std::vector<int> cullings = { defaults->GetLightCulling() };
  std::vector<int> tileSizes = { defaults->GetTileSize() };
  bool terrain = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool more = i + 1 < argc;
    if (arg == "--size" && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    }
    else if (arg == "--frames" && more)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--rounds" && more)
    {
      rounds = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--out" && more)
    {
      out = argv[++i];
    }
    else if (arg == "--forward-lights" && more)
    {
      forwardLights = ParseList(argv[++i]);
    }
    else if (arg == "--deferred-lights" && more)
    {
      deferredLights = ParseList(argv[++i]);
    }
    else if (arg == "--objects" && more)
    {
      objects = ParseList(argv[++i]);
    }
    else if (arg == "--fixed-lights" && more)
    {
      fixedLights = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--culling" && more)
    {
      cullings.clear();
      for (const std::string& item : vtkBenchmark::SplitList(argv[++i]))
      {
        const auto* found = std::find(std::begin(CullingNames), std::end(CullingNames), item);
        if (found == std::end(CullingNames))
        {
          std::fprintf(stderr, "unknown culling %s (screen, bounds, mask, clusters)\n",
            item.c_str());
          return EXIT_FAILURE;
        }
        cullings.push_back(static_cast<int>(found - std::begin(CullingNames)));
      }
    }
    else if (arg == "--scene" && more)
    {
      const std::string scene = argv[++i];
      if (scene != "spheres" && scene != "terrain")
      {
        std::fprintf(stderr, "unknown scene %s (spheres, terrain)\n", scene.c_str());
        return EXIT_FAILURE;
      }
      terrain = scene == "terrain";
    }
    else if (arg == "--tile-sizes" && more)
    {
      tileSizes = ParseList(argv[++i]);
    }
    else if (arg == "--child" && i + 5 < argc)
    {
      childMode = std::atoi(argv[++i]);
      childLights = std::atoi(argv[++i]);
      childObjects = std::atoi(argv[++i]);
      childCulling = std::atoi(argv[++i]);
      childTile = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR] [--forward-lights "
        "L,...] [--deferred-lights L,...] [--objects N,...] [--fixed-lights L] [--culling "
        "screen,bounds,mask,clusters] [--tile-sizes T,...] [--scene spheres|terrain]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (childMode >= 0)
  {
    return RunConfiguration(
      childMode == 1, childLights, childObjects, width, height, frames, childCulling, childTile,
      terrain);
  }
  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }

  struct Run
  {
    std::string Study; // "lights" or "objects"
    bool Deferred;
    int Lights;
    int Objects;
    int Culling;
    int TileSize;
    std::vector<double> Milliseconds;
    double MeanLightsPerPixel = 0.0;
    int MaximumLightsPerPixel = 0;
    bool Failed = false;
  };
  std::vector<Run> runs;
  // The chart shows the last culling and tile size given.
  const int defaultCulling = cullings.back();
  const int defaultTile = tileSizes.back();
  for (int l : forwardLights)
  {
    runs.push_back({ "lights", false, l, 100, defaultCulling, defaultTile, {} });
  }
  for (int l : deferredLights)
  {
    for (int tile : tileSizes)
    {
      for (int culling : cullings)
      {
        runs.push_back({ "lights", true, l, 100, culling, tile, {} });
      }
    }
  }
  for (int n : terrain ? std::vector<int>() : objects)
  {
    runs.push_back({ "objects", false, fixedLights, n, defaultCulling, defaultTile, {} });
    runs.push_back({ "objects", true, fixedLights, n, defaultCulling, defaultTile, {} });
  }

  rounds = std::min(rounds, frames);
  for (int round = 0; round < rounds; ++round)
  {
    const int n = frames / rounds + (round < frames % rounds ? 1 : 0);
    for (size_t k : vtkBenchmark::ShuffledOrder(runs.size(), round)) // a new order every round
    {
      Run& run = runs[k];
      if (run.Failed)
      {
        continue;
      }
      const std::string command = std::string("\"") + argv[0] + "\" --child " +
        (run.Deferred ? "1 " : "0 ") + std::to_string(run.Lights) + " " +
        std::to_string(run.Objects) + " " + std::to_string(run.Culling) + " " +
        std::to_string(run.TileSize) + " --frames " +
        std::to_string(n) + " --size " + std::to_string(width) + " " + std::to_string(height) +
        (terrain ? " --scene terrain" : "") + " 2>/dev/null";
      FILE* child = popen(command.c_str(), "r");
      double value = 0.0;
      while (child && std::fscanf(child, "%lf", &value) == 1)
      {
        run.Milliseconds.push_back(value);
      }
      if (child && run.Deferred)
      {
        if (std::fscanf(child, " lights-a-pixel %lf %d", &run.MeanLightsPerPixel,
              &run.MaximumLightsPerPixel) != 2)
        {
          run.MeanLightsPerPixel = -1.0;
        }
      }
      if (!child || pclose(child) != 0 || run.Milliseconds.empty())
      {
        run.Failed = true; // e.g. VTK's forward shader did not compile
      }
    }
  }

  const std::string csvPath = out + "/benchmark_lighting.csv";
  std::ofstream csv(csvPath);
  csv << "scene,study,method,culling,tile_size,lights,objects,width,height,frames,median_ms,"
         "min_ms,max_ms,q1_ms,q3_ms,lights_a_pixel_mean,lights_a_pixel_max\n";
  const char* sceneName = terrain ? "terrain" : "spheres";
  std::printf("%s scene, %dx%d, median (interquartile range) of %d frames in %d rounds, shuffled "
              "each round\n",
    sceneName, width, height, frames, rounds);
  std::printf("%-8s %-9s %-9s %4s %7s %8s %10s %17s %22s\n", "study", "method", "culling", "tile",
    "lights", "objects", "median ms", "IQR ms", "lights a pixel mean/max");
  bool deferredFailed = false;
  std::map<std::string, Series> series;
  for (const Run& run : runs)
  {
    const char* method = run.Deferred ? "deferred" : "forward";
    const char* culling = run.Deferred ? CullingNames[run.Culling] : "-";
    const std::string tile = run.Deferred ? std::to_string(run.TileSize) : std::string("-");
    if (run.Failed)
    {
      std::printf("%-8s %-9s %-9s %4s %7d %8d %10s\n", run.Study.c_str(), method, culling,
        tile.c_str(), run.Lights, run.Objects, "failed");
      csv << sceneName << "," << run.Study << "," << method << "," << culling << "," << tile << ","
          << run.Lights
          << "," << run.Objects << "," << width << "," << height << ",0,,,,,,,\n";
      // (VTK's forward shader may not compile with many lights: a result.
      // The deferred path has no such limit: its failure is the benchmark's.)
      deferredFailed = deferredFailed || run.Deferred;
      continue;
    }
    const vtkBenchmark::Spread spread = vtkBenchmark::Quartiles(run.Milliseconds);
    const double median = spread.Median;
    const auto range = std::minmax_element(run.Milliseconds.begin(), run.Milliseconds.end());
    std::printf("%-8s %-9s %-9s %4s %7d %8d %10.2f %8.2f-%-8.2f", run.Study.c_str(), method,
      culling, tile.c_str(), run.Lights, run.Objects, median, spread.Q1, spread.Q3);
    if (run.Deferred)
    {
      std::printf(" %14.2f / %d", run.MeanLightsPerPixel, run.MaximumLightsPerPixel);
    }
    std::printf("\n");
    csv << sceneName << "," << run.Study << "," << method << "," << culling << "," << tile << ","
        << run.Lights << "," << run.Objects << "," << width << "," << height << ","
        << run.Milliseconds.size()
        << "," << median << "," << *range.first << "," << *range.second << "," << spread.Q1 << ","
        << spread.Q3 << ",";
    if (run.Deferred)
    {
      csv << run.MeanLightsPerPixel << "," << run.MaximumLightsPerPixel;
    }
    else
    {
      csv << ",";
    }
    csv << "\n";
    if (run.Deferred && (run.Culling != defaultCulling || run.TileSize != defaultTile))
    {
      continue; // the chart shows the default culling
    }
    Series& s = series[run.Study + method];
    s.Name = method;
    s.X.push_back(run.Study == "lights" ? run.Lights : run.Objects);
    s.Y.push_back(median);
  }

  // The plot.
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(1200, 500);
  view->GetRenderer()->SetBackground(1, 1, 1);
  AddChart(view, "Frame time against lights (100 objects)", "lights",
    { series["lightsforward"], series["lightsdeferred"] }, 10, 10, 595, 490);
  AddChart(view,
    ("Frame time against objects (" + std::to_string(fixedLights) + " lights)").c_str(), "objects",
    { series["objectsforward"], series["objectsdeferred"] }, 605, 10, 1190, 490);
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(view->GetRenderWindow());
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  const std::string pngPath = out + "/benchmark_lighting.png";
  writer->SetFileName(pngPath.c_str());
  writer->Write();
  std::printf("CSV: %s\nplot: %s\n", csvPath.c_str(), pngPath.c_str());
  if (deferredFailed)
  {
    std::fprintf(stderr, "BenchmarkLighting: a deferred configuration failed\n");
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
