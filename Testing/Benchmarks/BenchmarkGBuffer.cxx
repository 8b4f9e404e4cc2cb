// BenchmarkGBuffer: frame time of filling the G-buffer against VTK's plain
// opaque render of the same scene, measured side by side in one run.
//
//   BenchmarkGBuffer [--size W H] [--frames N] [--copies K] [--csv FILE]
//
// Each configuration has its own window with the demo scene (K copies of it
// in a grid, default 3x3). Frames are taken round-robin, so that machine
// noise hits all configurations alike; each frame moves the isosurfaces so
// velocity is not trivially zero, and is timed until the GPU is done
// (WaitForCompletion). Prints the median per configuration and its ratio to
// VTK's forward render, and writes the same table as CSV.
#include "vtkActor.h"
#include "vtkGBufferPass.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "vtkDeferredDemoScene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
struct Configuration
{
  std::string Name;
  vtkSmartPointer<vtkOpenGLRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkGBufferPass> Pass;
  std::vector<vtkDeferredDemo::Scene> Scenes;
  std::vector<double> Milliseconds;
};

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 20, copies = 3;
  std::string csv = "out/benchmark_gbuffer.csv";
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--copies") && i + 1 < argc)
    {
      copies = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
    {
      csv = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--copies K] [--csv FILE]\n", argv[0]);
      return EXIT_FAILURE;
    }
  }

  const int all = (1 << vtkGBufferPass::NUMBER_OF_CHANNELS) - 1;
  struct Setup
  {
    const char* Name;
    int Channels; // -1: VTK's own forward render, no pass
    bool Display;
  };
  const Setup setups[] = {
    { "vtk_forward", -1, true },
    { "gbuffer_all_channels", all, true },
    { "gbuffer_all_channels_fill_only", all, false },
    { "gbuffer_albedo_only", 1 << vtkGBufferPass::ALBEDO, true },
    { "gbuffer_depth_attachment_only_fill", 0, false },
  };

  std::vector<Configuration> configurations;
  for (const Setup& setup : setups)
  {
    Configuration c;
    c.Name = setup.Name;
    c.Window = vtkSmartPointer<vtkOpenGLRenderWindow>::Take(
      vtkOpenGLRenderWindow::SafeDownCast(vtkRenderWindow::New()));
    c.Window->SetOffScreenRendering(1);
    c.Window->SetMultiSamples(0);
    c.Window->SetSize(width, height);
    c.Renderer = vtkSmartPointer<vtkRenderer>::New();
    c.Window->AddRenderer(c.Renderer);
    for (int k = 0; k < copies * copies; ++k)
    {
      c.Scenes.push_back(vtkDeferredDemo::AddScene(c.Renderer));
      for (vtkActor* actor : { c.Scenes.back().Isosurface.Get(), c.Scenes.back().Ground.Get(),
             c.Scenes.back().OpenSphere.Get(), c.Scenes.back().Outline.Get(),
             c.Scenes.back().Cube.Get() })
      {
        actor->AddPosition(36.0 * (k % copies), 36.0 * (k / copies), 0.0);
      }
    }
    c.Renderer->ResetCamera();
    c.Renderer->GetActiveCamera()->Elevation(-30);
    c.Renderer->ResetCameraClippingRange();
    if (setup.Channels >= 0)
    {
      c.Pass = vtkSmartPointer<vtkGBufferPass>::New();
      c.Pass->SetChannels(setup.Channels);
      c.Pass->SetDisplayEnabled(setup.Display);
      c.Renderer->SetPass(c.Pass);
    }
    configurations.push_back(c);
  }

  const int warmup = 3;
  for (int frame = 0; frame < warmup + frames; ++frame)
  {
    for (Configuration& c : configurations)
    {
      for (auto& scene : c.Scenes)
      {
        scene.Isosurface->RotateZ(2.0);
      }
      const auto start = std::chrono::steady_clock::now();
      c.Window->Render();
      c.Window->WaitForCompletion();
      const auto stop = std::chrono::steady_clock::now();
      if (frame >= warmup)
      {
        c.Milliseconds.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
      }
    }
  }

  const double reference = Median(configurations[0].Milliseconds);
  std::ofstream out(csv);
  out << "configuration,width,height,frames,actors,median_ms,min_ms,max_ms,ratio_to_vtk_forward\n";
  std::printf("%dx%d, %d frames each (median), %d actors\n", width, height, frames,
    5 * copies * copies);
  std::printf("%-34s %10s %10s %10s %8s\n", "configuration", "median ms", "min ms", "max ms",
    "ratio");
  for (Configuration& c : configurations)
  {
    const double median = Median(c.Milliseconds);
    const auto range = std::minmax_element(c.Milliseconds.begin(), c.Milliseconds.end());
    std::printf("%-34s %10.2f %10.2f %10.2f %8.3f\n", c.Name.c_str(), median, *range.first,
      *range.second, median / reference);
    out << c.Name << "," << width << "," << height << "," << frames << "," << 5 * copies * copies
        << "," << median << "," << *range.first << "," << *range.second << ","
        << median / reference << "\n";
    if (c.Pass)
    {
      c.Pass->ReleaseGraphicsResources(c.Window);
    }
  }
  std::printf("CSV written to %s\n", csv.c_str());
  return EXIT_SUCCESS;
}
