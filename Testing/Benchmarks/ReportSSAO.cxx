// ReportSSAO: ambient occlusion error against run time, for
// vtkDeferredSSAOPass at several sample counts and VTK's vtkSSAOPass at
// kernel sizes 8 to 256, against ray-traced ambient occlusion (Embree) at
// the same surface points with the same radius.
//
//   ReportSSAO [--size W H] [--frames N] [--rounds R] [--rays R] [--out DIR]
//              [--scenes a,b,...]
//
// For each scene (isosurface, spheres, molecule, terrain) the occlusion is
// rendered alone (AO only: vtkDeferredSSAOPass's grey output; for
// vtkSSAOPass, white ambient-only materials, so the picture is its
// occlusion factor). "vtkDeferredSSAOPass temporal" is its temporal
// accumulation at a quarter of the default samples (1 direction of 6 steps,
// blur radius 1) after 1, 4 and 16 still
// frames (the time: a frame while accumulating; in the plot the three
// points stand at that one time). The errors come first, each configuration
// in turn; then the times: R rounds (default 3), in each every configuration
// of the scene in a new order draws two frames (that build its shaders) and
// N timed frames (default 10), timed until the GPU is done; a configuration's
// time is the median of its R x N frames, with their interquartile range.
// Errors are RMSE and mean absolute error over covered pixels. Writes DIR/report_ssao.csv,
// DIR/report_ssao.png (error against milliseconds, VTK charts) and, per
// scene, the reference, both estimates and their differences as PNGs.
#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkFloatArray.h"
#include "vtkGBufferPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOPass.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "vtkAmbientOcclusionScenes.h"
#include "vtkReferenceAmbientOcclusion.h"

#include "vtkBenchmarkUtilities.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
// Two frames that build the shaders, then `frames` timed ones (appended).
void TimeFrames(vtkRenderWindow* window, int frames, std::vector<double>& times)
{
  for (int frame = 0; frame < frames + 2; ++frame)
  {
    const double ms = vtkBenchmark::TimedRender(window);
    if (frame >= 2)
    {
      times.push_back(ms);
    }
  }
}

void WriteGrey(
  const std::string& path, const std::vector<float>& values, int w, int h, double scale = 1.0)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> grey;
  grey->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (size_t k = 0; k < values.size(); ++k)
  {
    grey->SetValue(static_cast<vtkIdType>(k),
      static_cast<unsigned char>(std::min(255.0, std::max(0.0, values[k] * scale * 255.0 + 0.5))));
  }
  image->GetPointData()->SetScalars(grey);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}

std::vector<float> Difference(const std::vector<float>& a, const std::vector<float>& b)
{
  std::vector<float> d(a.size());
  for (size_t k = 0; k < a.size(); ++k)
  {
    d[k] = std::abs(a[k] - b[k]);
  }
  return d;
}

struct Row
{
  std::string Scene;
  std::string Method;
  std::string Setting;
  int Samples;
  size_t Configuration; // whose times: an index into the scene's configurations
  double RMSE;
  double MAE;
  vtkBenchmark::Spread Milliseconds;
};
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 10, rounds = 3, rays = 512;
  std::string out = "out/ssao";
  std::vector<std::string> scenes = vtkAmbientOcclusionScenes::Names();
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (vtkBenchmark::ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
    }
    else if (arg == "--rays" && i + 1 < argc)
    {
      rays = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--out" && i + 1 < argc)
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
        "usage: %s [--size W H] [--frames N] [--rounds R] [--rays R] [--out DIR] "
        "[--scenes a,b,...]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }

  // Directions, steps, half resolution.
  const int settings[][3] = { { 2, 3, 1 }, { 4, 6, 1 }, { 2, 3, 0 }, { 3, 4, 0 }, { 4, 6, 0 },
    { 8, 8, 0 }, { 12, 12, 0 } };
  const int kernels[] = { 8, 16, 32, 64, 128, 256 };
  std::vector<Row> rows;
  for (const std::string& name : scenes)
  {
    auto window = vtkBenchmark::NewOffscreenWindow(width, height);
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    if (!vtkAmbientOcclusionScenes::AddScene(renderer, name))
    {
      std::fprintf(stderr, "unknown scene %s\n", name.c_str());
      return EXIT_FAILURE;
    }
    // White, ambient-only materials: vtkSSAOPass's picture is then its
    // occlusion factor (vtkDeferredSSAOPass ignores materials in AO mode).
    vtkActorCollection* actors = renderer->GetActors();
    vtkCollectionSimpleIterator it;
    actors->InitTraversal(it);
    while (vtkActor* actor = actors->GetNextActor(it))
    {
      actor->GetProperty()->SetColor(1, 1, 1);
      actor->GetProperty()->SetAmbient(1.0);
      actor->GetProperty()->SetDiffuse(0.0);
      actor->GetProperty()->SetSpecular(0.0);
    }

    vtkNew<vtkDeferredSSAOPass> ssao;
    renderer->SetPass(ssao);
    window->Render();
    const double radius = ssao->GetWorldRadius();
    std::vector<float> reference;
    std::vector<unsigned char> covered;
    const auto start = std::chrono::steady_clock::now();
    vtkReferenceAmbientOcclusion::Compute(
      renderer, ssao->GetGBufferPass(), radius, rays, reference, covered);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: radius %g, reference with %d rays per pixel in %.1f s\n", name.c_str(), radius,
      rays, seconds);
    WriteGrey(out + "/" + name + "_reference.png", reference, width, height);

    auto readOurs = [&]()
    {
      vtkNew<vtkImageData> image;
      ssao->ReadAmbientOcclusion(image);
      vtkDataArray* values = image->GetPointData()->GetScalars();
      std::vector<float> v(values->GetNumberOfTuples());
      for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
      {
        v[k] = static_cast<float>(values->GetComponent(k, 0));
      }
      return v;
    };
    auto readTheirs = [&]()
    {
      vtkNew<vtkUnsignedCharArray> pixels;
      window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels);
      std::vector<float> theirs(static_cast<size_t>(width) * height);
      for (size_t k = 0; k < theirs.size(); ++k)
      {
        theirs[k] = pixels->GetValue(static_cast<vtkIdType>(3 * k)) / 255.f;
      }
      return theirs;
    };

    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkSSAOPass> vtkssao;
    vtkssao->SetDelegatePass(steps);
    vtkssao->SetRadius(radius);
    vtkssao->SetBias(0.01 * radius);
    vtkssao->BlurOn();

    // The scene's configurations: each sets the renderer's pass and its
    // settings, so that the timing rounds can take them in any order.
    std::vector<std::function<void()>> configurations;
    for (const auto& setting : settings)
    {
      configurations.push_back(
        [&, setting]()
        {
          renderer->SetPass(ssao);
          ssao->TemporalAccumulationOff();
          ssao->SetBlurRadius(3);
          ssao->SetNumberOfDirections(setting[0]);
          ssao->SetNumberOfSteps(setting[1]);
          ssao->SetHalfResolution(setting[2] != 0);
        });
    }
    // Temporal accumulation at a quarter of the default samples (1 x 6 at
    // half resolution, blur radius 1, against 4 x 6, blur 3).
    const size_t temporal = configurations.size();
    configurations.push_back(
      [&]()
      {
        renderer->SetPass(ssao);
        ssao->SetNumberOfDirections(1);
        ssao->SetNumberOfSteps(6);
        ssao->SetHalfResolution(true);
        ssao->SetBlurRadius(1);
        ssao->TemporalAccumulationOn();
      });
    const size_t firstKernel = configurations.size();
    for (int kernel : kernels)
    {
      configurations.push_back(
        [&, kernel]()
        {
          renderer->SetPass(vtkssao);
          vtkssao->SetKernelSize(kernel);
        });
    }

    // The errors, each configuration in turn.
    const size_t firstRow = rows.size();
    for (size_t c = 0; c < temporal; ++c)
    {
      const int* setting = settings[c];
      configurations[c]();
      window->Render();
      window->Render();
      const std::vector<float> ours = readOurs();
      Row row{ name, "vtkDeferredSSAOPass",
        std::to_string(setting[0]) + "x" + std::to_string(setting[1]) + (setting[2] ? " half" : ""),
        2 * setting[0] * setting[1], c, 0, 0, {} };
      vtkReferenceAmbientOcclusion::Compare(ours, reference, covered, row.RMSE, row.MAE);
      rows.push_back(row);
      if (setting[0] == 4 && setting[1] == 6 && !setting[2])
      {
        WriteGrey(out + "/" + name + "_deferred_ssao.png", ours, width, height);
        WriteGrey(out + "/" + name + "_deferred_ssao_difference_x4.png",
          Difference(ours, reference), width, height, 4.0);
      }
    }
    // The temporal error after 1, 4 and 16 still frames; its time is that
    // of a frame once accumulating.
    configurations[temporal]();
    for (int frame = 1; frame <= 16; ++frame)
    {
      window->Render();
      if (frame == 1 || frame == 4 || frame == 16)
      {
        Row row{ name, "vtkDeferredSSAOPass temporal",
          "1x6 half blur 1 / " + std::to_string(ssao->GetNumberOfAccumulatedFrames()) + " frames",
          12, temporal, 0, 0, {} };
        vtkReferenceAmbientOcclusion::Compare(readOurs(), reference, covered, row.RMSE, row.MAE);
        rows.push_back(row);
      }
    }
    for (size_t c = firstKernel; c < configurations.size(); ++c)
    {
      const int kernel = kernels[c - firstKernel];
      configurations[c]();
      window->Render();
      const std::vector<float> theirs = readTheirs();
      Row row{ name, "vtkSSAOPass", "kernel " + std::to_string(kernel), kernel, c, 0, 0, {} };
      vtkReferenceAmbientOcclusion::Compare(theirs, reference, covered, row.RMSE, row.MAE);
      rows.push_back(row);
      if (kernel == 32)
      {
        WriteGrey(out + "/" + name + "_vtkssaopass.png", theirs, width, height);
        WriteGrey(out + "/" + name + "_vtkssaopass_difference_x4.png",
          Difference(theirs, reference), width, height, 4.0);
      }
    }

    // The times: every round takes the configurations in a new order.
    std::vector<std::vector<double>> times(configurations.size());
    for (int round = 0; round < rounds; ++round)
    {
      for (size_t c : vtkBenchmark::ShuffledOrder(configurations.size(), round))
      {
        configurations[c]();
        TimeFrames(window, frames, times[c]);
      }
    }
    for (size_t r = firstRow; r < rows.size(); ++r)
    {
      rows[r].Milliseconds = vtkBenchmark::Quartiles(times[rows[r].Configuration]);
    }
    renderer->SetPass(nullptr);
    ssao->ReleaseGraphicsResources(window);
    vtkssao->ReleaseGraphicsResources(window);
  }

  std::ofstream csv(out + "/report_ssao.csv");
  csv << "scene,method,setting,samples,width,height,median_ms,q1_ms,q3_ms,rmse,mae\n";
  std::printf("%dx%d, median and quartiles of %d rounds x %d frames, reference %d rays per pixel\n",
    width, height, rounds, frames, rays);
  std::printf("%-11s %-28s %-24s %7s %9s %15s %8s %8s\n", "scene", "method", "setting", "samples",
    "median ms", "IQR ms", "RMSE", "MAE");
  for (const Row& row : rows)
  {
    const vtkBenchmark::Spread& ms = row.Milliseconds;
    std::printf("%-11s %-28s %-24s %7d %9.2f %7.2f-%-7.2f %8.4f %8.4f\n", row.Scene.c_str(),
      row.Method.c_str(), row.Setting.c_str(), row.Samples, ms.Median, ms.Q1, ms.Q3, row.RMSE,
      row.MAE);
    csv << row.Scene << "," << row.Method << "," << row.Setting << "," << row.Samples << ","
        << width << "," << height << "," << ms.Median << "," << ms.Q1 << "," << ms.Q3 << ","
        << row.RMSE << "," << row.MAE << "\n";
  }

  // Error against milliseconds, one chart per scene.
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  const int columns = 2;
  const int chartRows = static_cast<int>((scenes.size() + 1) / 2);
  view->GetRenderWindow()->SetSize(1200, 450 * chartRows);
  view->GetRenderer()->SetBackground(1, 1, 1);
  for (size_t s = 0; s < scenes.size(); ++s)
  {
    vtkNew<vtkChartXY> chart;
    chart->SetTitle(("Ambient occlusion error against time: " + scenes[s]).c_str());
    chart->SetShowLegend(true);
    chart->SetAutoSize(false);
    const float x0 = 10.f + 595.f * (s % columns);
    const float y0 = 10.f + 450.f * (chartRows - 1 - static_cast<int>(s / columns));
    chart->SetSize(vtkRectf(x0, y0, 580, 430));
    chart->GetAxis(vtkAxis::BOTTOM)
      ->SetTitle(
        ("median ms per frame (" + std::to_string(width) + "x" + std::to_string(height) + ")")
          .c_str());
    chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE against ray-traced AO");
    const char* methods[3] = { "vtkDeferredSSAOPass", "vtkSSAOPass",
      "vtkDeferredSSAOPass temporal" };
    const unsigned char colors[3][3] = { { 40, 90, 200 }, { 200, 60, 40 }, { 60, 160, 60 } };
    for (int m = 0; m < 3; ++m)
    {
      vtkNew<vtkTable> table;
      vtkNew<vtkFloatArray> x;
      x->SetName("ms");
      vtkNew<vtkFloatArray> y;
      y->SetName(methods[m]);
      std::vector<std::pair<double, double>> points; // (ms, RMSE), drawn in time order
      for (const Row& row : rows)
      {
        if (row.Scene == scenes[s] && row.Method == methods[m])
        {
          points.emplace_back(row.Milliseconds.Median, row.RMSE);
        }
      }
      std::sort(points.begin(), points.end());
      for (const auto& point : points)
      {
        x->InsertNextValue(static_cast<float>(point.first));
        y->InsertNextValue(static_cast<float>(point.second));
      }
      table->AddColumn(x);
      table->AddColumn(y);
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      vtkPlot* marks = chart->AddPlot(vtkChart::POINTS);
      marks->SetInputData(table, 0, 1);
      marks->SetColor(colors[m][0], colors[m][1], colors[m][2], 255);
      marks->SetLegendVisibility(false);
      line->SetInputData(table, 0, 1);
      line->SetColor(colors[m][0], colors[m][1], colors[m][2], 255);
      line->SetWidth(2.5);
    }
    view->GetScene()->AddItem(chart);
  }
  vtkBenchmark::WritePNG(view->GetRenderWindow(), (out + "/report_ssao.png"));
  std::printf("CSV: %s/report_ssao.csv\nplot: %s/report_ssao.png\n", out.c_str(), out.c_str());
  return EXIT_SUCCESS;
}
