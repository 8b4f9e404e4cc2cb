// ReportEyeDomeLighting: vtkDeferredPipeline's eye-dome lighting against
// VTK's vtkEDLShading, on point clouds and line sets from real data:
// cost and shading stability.
//
//   ReportEyeDomeLighting [--size W H] [--frames N] [--rounds R] [--out DIR]
//                         [--scenes a,b,...]
//
// Scenes: "bunny_points" (the 35,947 scanned points of bunny.ply),
// "sthelens_points" (Mount St. Helens' elevation model as points, every
// second sample), "carotid_streamlines" (streamlines of carotid.vtk's
// flow) and "can_edges" (the crushed can's mesh edges, can.vtu).
// Configurations: VTK's own frame ("vtk"), vtkEDLShading over VTK's render
// steps ("vtkEDLShading"), and the pipeline with eye-dome lighting
// ("pipeline EDL"). Cost: R rounds (default 3), in each every
// configuration of the scene in a new order draws two frames (that build
// its shaders) and N timed frames (default 10), timed until the GPU is
// done; a configuration's time is the median of its R x N frames, with
// the interquartile range; an effect's added cost is its median minus
// VTK's. Stability: the picture before and after a speck far behind the
// scene, off screen, is added and the clipping range reset (the far plane
// moves out, the near plane with it): the largest and mean change of a
// colour value, over the whole picture. Then one frame of the pipeline
// with stage timing, printed. Writes DIR/report_edl.csv, DIR/report_edl.png
// (each effect's added ms against its largest change, a point a scene)
// and, per scene, both effects' pictures before and after the speck.
#include "vtkBenchmarkUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkAxis.h"
#include "vtkCellArray.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDEMReader.h"
#include "vtkDataArray.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkEDLShading.h"
#include "vtkExtractEdges.h"
#include "vtkFloatArray.h"
#include "vtkImageDataGeometryFilter.h"
#include "vtkImageShrink3D.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPLYReader.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPointSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamTracer.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVertexGlyphFilter.h"
#include "vtkWarpScalar.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
const char* const Configurations[] = { "vtk", "vtkEDLShading", "pipeline EDL" };
constexpr int NumberOfConfigurations = 3;

// The scene's geometry (points or lines); empty when nothing was read.
vtkSmartPointer<vtkPolyData> Geometry(const std::string& name, const std::string& data)
{
  vtkSmartPointer<vtkPolyData> result;
  if (name == "bunny_points")
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName((data + "/bunny.ply").c_str());
    vtkNew<vtkVertexGlyphFilter> points;
    points->SetInputConnection(reader->GetOutputPort());
    points->Update();
    result = points->GetOutput();
  }
  else if (name == "sthelens_points")
  {
    vtkNew<vtkDEMReader> reader;
    reader->SetFileName((data + "/SainteHelens.dem").c_str());
    vtkNew<vtkImageShrink3D> shrink;
    shrink->SetInputConnection(reader->GetOutputPort());
    shrink->SetShrinkFactors(2, 2, 1);
    vtkNew<vtkImageDataGeometryFilter> surface;
    surface->SetInputConnection(shrink->GetOutputPort());
    vtkNew<vtkWarpScalar> warp;
    warp->SetInputConnection(surface->GetOutputPort());
    warp->SetScaleFactor(2.0);
    vtkNew<vtkVertexGlyphFilter> points;
    points->SetInputConnection(warp->GetOutputPort());
    points->Update();
    result = points->GetOutput();
  }
  else if (name == "carotid_streamlines")
  {
    vtkNew<vtkStructuredPointsReader> flow;
    flow->SetFileName((data + "/carotid.vtk").c_str());
    vtkNew<vtkPointSource> seeds;
    seeds->SetCenter(137, 104, 23);
    seeds->SetRadius(20);
    seeds->SetNumberOfPoints(400);
    vtkNew<vtkStreamTracer> streamlines;
    streamlines->SetInputConnection(flow->GetOutputPort());
    streamlines->SetSourceConnection(seeds->GetOutputPort());
    streamlines->SetMaximumPropagation(200);
    streamlines->SetIntegrationDirectionToBoth();
    streamlines->Update();
    result = streamlines->GetOutput();
  }
  else if (name == "can_edges")
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((data + "/can.vtu").c_str());
    vtkNew<vtkExtractEdges> edges;
    edges->SetInputConnection(reader->GetOutputPort());
    edges->Update();
    result = edges->GetOutput();
  }
  return result;
}

void WriteCapture(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h)
{
  std::vector<float> values(rgb.size());
  for (size_t k = 0; k < rgb.size(); ++k)
  {
    values[k] = rgb[k] / 255.f;
  }
  vtkBenchmark::WritePicture(path, values, w, h);
}

struct Setup
{
  vtkSmartPointer<vtkRenderPass> Pass; // nullptr: VTK's own frame
  vtkSmartPointer<vtkDeferredPipeline> Pipeline;
};

Setup MakeSetup(int configuration)
{
  Setup setup;
  if (configuration == 1)
  {
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkEDLShading> edl;
    edl->SetDelegatePass(steps);
    setup.Pass = edl;
  }
  else if (configuration == 2)
  {
    setup.Pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
    setup.Pipeline->EyeDomeLightingOn();
    setup.Pass = setup.Pipeline;
  }
  return setup;
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 10, rounds = 3;
  std::string out = "out/eye_dome_lighting";
  const std::vector<std::string> allScenes = { "bunny_points", "sthelens_points",
    "carotid_streamlines", "can_edges" };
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
  std::ofstream csv(out + "/report_edl.csv");
  csv << "scene,config,primitives,width,height,median_ms,q1_ms,q3_ms,added_ms,"
         "added_vs_vtkedlshading,far_plane_max_change,far_plane_mean_change\n";
  std::printf("%-20s %-14s %10s %16s %9s %8s %9s %9s\n", "scene", "configuration", "median ms",
    "IQR", "added ms", "vs EDL", "far: max", "far: mean");

  // For the plot: each effect's added ms and largest far-plane change, per scene.
  std::vector<float> plotted[2][2];
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  for (const std::string& name : scenes)
  {
    vtkSmartPointer<vtkPolyData> geometry = Geometry(name, VTKDEFERRED_DATA_DIR);
    const vtkIdType primitives = geometry ? geometry->GetNumberOfCells() : 0;
    if (primitives == 0)
    {
      std::fprintf(stderr, "%s: nothing read\n", name.c_str());
      return EXIT_FAILURE;
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.32, 0.34, 0.43);
    window->AddRenderer(renderer);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(geometry);
    if (vtkDataArray* scalars = geometry->GetPointData()->GetScalars())
    {
      mapper->SetScalarRange(scalars->GetRange());
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.85, 0.7);
    actor->GetProperty()->SetPointSize(2);
    renderer->AddActor(actor);
    renderer->GetActiveCamera()->Elevation(name == "sthelens_points" ? -50 : 20);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.3);
    renderer->ResetCameraClippingRange();

    // Stability first (each configuration alone), then the timed rounds.
    double maxChange[NumberOfConfigurations] = { 0, 0, 0 };
    double meanChange[NumberOfConfigurations] = { 0, 0, 0 };
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      Setup setup = MakeSetup(c);
      renderer->SetPass(setup.Pass);
      renderer->ResetCameraClippingRange();
      window->Render();
      const std::vector<unsigned char> before = vtkBenchmark::Capture(window);
      // A speck far behind, off screen: only the clipping range moves.
      double bounds[6];
      geometry->GetBounds(bounds);
      const double extent = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], 1e-30 });
      vtkNew<vtkPoints> speckPoints;
      vtkCamera* camera = renderer->GetActiveCamera();
      double direction[3];
      camera->GetDirectionOfProjection(direction);
      const double* focal = camera->GetFocalPoint();
      double up[3];
      camera->GetViewUp(up);
      speckPoints->InsertNextPoint(focal[0] + 200 * extent * direction[0] + 100 * extent * up[0],
        focal[1] + 200 * extent * direction[1] + 100 * extent * up[1],
        focal[2] + 200 * extent * direction[2] + 100 * extent * up[2]);
      vtkNew<vtkCellArray> speckVerts;
      speckVerts->InsertNextCell(1);
      speckVerts->InsertCellPoint(0);
      vtkNew<vtkPolyData> speck;
      speck->SetPoints(speckPoints);
      speck->SetVerts(speckVerts);
      vtkNew<vtkPolyDataMapper> speckMapper;
      speckMapper->SetInputData(speck);
      vtkNew<vtkActor> speckActor;
      speckActor->SetMapper(speckMapper);
      renderer->AddActor(speckActor);
      renderer->ResetCameraClippingRange();
      window->Render();
      const std::vector<unsigned char> after = vtkBenchmark::Capture(window);
      renderer->RemoveActor(speckActor);
      renderer->ResetCameraClippingRange();
      double sum = 0.0;
      for (size_t k = 0; k < before.size(); ++k)
      {
        const double d = std::abs(int(before[k]) - int(after[k]));
        maxChange[c] = std::max(maxChange[c], d);
        sum += d;
      }
      meanChange[c] = before.empty() ? 0.0 : sum / before.size();
      if (c > 0)
      {
        const std::string stem = out + "/" + name + (c == 1 ? "_vtkedlshading" : "_pipeline_edl");
        WriteCapture(stem + ".png", before, width, height);
        WriteCapture(stem + "_far_plane_moved.png", after, width, height);
      }
      if (setup.Pipeline)
      {
        vtkDeferredFrameReport* report = setup.Pipeline->GetFrameReport();
        if (!report->GetStageRan(report->FindStage("Eye-dome lighting")))
        {
          std::fprintf(stderr, "%s: the pipeline's eye-dome lighting did not run\n", name.c_str());
          return EXIT_FAILURE;
        }
        setup.Pipeline->ReleaseGraphicsResources(window);
      }
      else if (setup.Pass)
      {
        setup.Pass->ReleaseGraphicsResources(window);
      }
      renderer->SetPass(nullptr);
    }

    std::vector<double> times[NumberOfConfigurations];
    Setup setups[NumberOfConfigurations];
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      setups[c] = MakeSetup(c);
    }
    for (int round = 0; round < rounds; ++round)
    {
      for (size_t c : vtkBenchmark::ShuffledOrder(NumberOfConfigurations, round))
      {
        renderer->SetPass(setups[c].Pass);
        window->Render();
        window->Render();
        for (int frame = 0; frame < frames; ++frame)
        {
          times[c].push_back(vtkBenchmark::TimedRender(window));
        }
      }
    }
    vtkBenchmark::Spread spread[NumberOfConfigurations];
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      spread[c] = vtkBenchmark::Quartiles(times[c]);
    }
    const double edlAdded = spread[1].Median - spread[0].Median;
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      const double added = spread[c].Median - spread[0].Median;
      const double ratio = c > 0 && edlAdded != 0.0 ? added / edlAdded : std::nan("");
      std::printf("%-20s %-14s %10.1f %7.1f-%-8.1f %9.1f %8.2f %9.0f %9.4f\n", name.c_str(),
        Configurations[c], spread[c].Median, spread[c].Q1, spread[c].Q3, added, ratio,
        maxChange[c], meanChange[c]);
      if (c > 0)
      {
        plotted[c - 1][0].push_back(static_cast<float>(added));
        plotted[c - 1][1].push_back(static_cast<float>(maxChange[c]));
      }
      csv << name << "," << Configurations[c] << "," << primitives << "," << width << ","
          << height << "," << spread[c].Median << "," << spread[c].Q1 << "," << spread[c].Q3
          << "," << added << "," << (c > 0 ? std::to_string(ratio) : std::string()) << ","
          << maxChange[c] << "," << meanChange[c] << "\n";
    }
    // Where the pipeline's time goes: one frame with stage timing.
    {
      vtkDeferredPipeline* pipeline = setups[2].Pipeline;
      renderer->SetPass(pipeline);
      pipeline->StageTimingOn();
      window->Render();
      window->Render();
      vtkDeferredFrameReport* report = pipeline->GetFrameReport();
      std::printf("%-20s stages (ms):", name.c_str());
      for (int i = 0; i < report->GetNumberOfStages(); ++i)
      {
        if (report->GetStageRan(i) && report->GetStageMilliseconds(i) >= 0.0)
        {
          std::printf(" %s %.1f;", report->GetStageName(i), report->GetStageMilliseconds(i));
        }
      }
      std::printf("\n");
      pipeline->StageTimingOff();
    }
    std::fflush(stdout);
    for (int c = 0; c < NumberOfConfigurations; ++c)
    {
      if (setups[c].Pass)
      {
        setups[c].Pass->ReleaseGraphicsResources(window);
      }
    }
    renderer->SetPass(nullptr);
    window->RemoveRenderer(renderer);
  }
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(700, 500);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  chart->SetTitle("eye-dome lighting: added ms against the change when the far plane moves "
                  "(one point a scene)");
  chart->SetShowLegend(true);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::CENTER); // (the corners hold points)
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms added to VTK's frame");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("largest change of a colour value (/255)");
  const unsigned char colors[2][3] = { { 220, 30, 30 }, { 40, 90, 200 } };
  for (int e = 0; e < 2; ++e)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkFloatArray> x;
    x->SetName("ms");
    vtkNew<vtkFloatArray> y;
    y->SetName(Configurations[e + 1]);
    for (size_t k = 0; k < plotted[e][0].size(); ++k)
    {
      x->InsertNextValue(plotted[e][0][k]);
      y->InsertNextValue(plotted[e][1][k]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* plot = chart->AddPlot(vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(colors[e][0], colors[e][1], colors[e][2], 255);
    plot->SetWidth(3.0);
  }
  view->GetScene()->AddItem(chart);
  vtkBenchmark::WritePNG(view->GetRenderWindow(), out + "/report_edl.png");
  std::printf("CSV: %s/report_edl.csv\nplot: %s/report_edl.png\n", out.c_str(), out.c_str());
  return EXIT_SUCCESS;
}
