// ReportMotionBlur: motion blur error against run time, for the four
// methods of vtkRadiusMotionBlurPass and VTK's vtkSimpleMotionBlurPass
// (1 to 32 subframes), against the temporal integral over the shutter
// (256 stratified subframes, transforms interpolated).
//
//   ReportMotionBlur [--size W H] [--frames N] [--rounds R] [--subframes S]
//                    [--out DIR] [--scenes a,b,...] [--quick] [--plot CSV]
//
// --quick measures only radius 32 with 16 samples, 1, 2 and 8 subframes of
// vtkSimpleMotionBlurPass and 1 and 2 of ours (for trying a change; the
// committed results use the full grid). --plot draws the plot of a CSV
// this program wrote, into DIR, without measuring.
//
// Scenes: a model turning in front of a static camera and the camera
// orbiting a focal object (the design notes' two cases), a fast sphere
// crossing a textured background, a thin fast rod, and a near sphere moving
// over a far textured square moving the other way; and nine copies of the
// turning model (45 actors), where a subframe costs more; and four added
// after the default method was chosen, none tuned on: a textured ball that
// spins and moves over a textured floor, a camera dolly, a sheet whose
// points warp (deforming data) and a fine isosurface of 1.5 million
// triangles (the heavy scene). Every method blurs vtkDeferredLightingPass's
// frame (sharing its G-buffer) and, marked "(forward)", VTK's own rendering
// (vtkRenderStepsPass, with a G-buffer of its own for velocity and depth),
// which is what vtkSimpleMotionBlurPass accumulates; the two differ by at
// most 1/255. "METHOD subframes" rows are SetSubFrames(K), K = 1, 2, 4, 8,
// at the default radius and samples: K blurred renders an output frame.
// CAMERA_ONLY (forward) is in the CSV, not the plot. The pictures come
// first, each configuration in turn; then R rounds (default 3), in each
// every configuration of the scene in a new order makes its pass, draws two
// output frames that build its programs, then N timed ones (default 5).
// Milliseconds (all the renders one output frame needs) are the median of
// the R x N output frames, with their interquartile range; RMSE over all
// pixels in [0, 1]. Writes DIR/report_motion_blur.csv, .png
// (VTK charts) and, per scene, the reference and the pictures of each
// method.
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkContourFilter.h"
#include "vtkCylinderSource.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPlot.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSimpleMotionBlurPass.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTextureMapToPlane.h"
#include "vtkTextureMapToSphere.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWarpVector.h"
#include "vtkWindowToImageFilter.h"

#include "vtkDeferredDemoScene.h"
#include "vtkReferenceMotionBlur.h"

#include "vtkBenchmarkUtilities.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> AddActor(vtkRenderer* renderer, vtkAlgorithmOutput* port)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor;
}

vtkSmartPointer<vtkActor> AddTexturedSquare(vtkRenderer* renderer, double size, double z)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-size / 2, -size / 2, z);
  plane->SetPoint1(size / 2, -size / 2, z);
  plane->SetPoint2(-size / 2, size / 2, z);
  auto actor = AddActor(renderer, plane->GetOutputPort());
  actor->SetTexture(vtkDeferredDemo::MakeCheckerTexture(16));
  return actor;
}

// Build scene `name` into the renderer; returns its time function.
std::function<void(double)> BuildScene(const std::string& name, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (name == "turning_model" || name == "camera_orbit")
  {
    auto scene = std::make_shared<vtkDeferredDemo::Scene>(vtkDeferredDemo::AddScene(renderer));
    auto start = vtkSmartPointer<vtkCamera>::New();
    if (name == "camera_orbit")
    {
      double p[3], f[3];
      camera->GetPosition(p);
      camera->GetFocalPoint(f);
      const double centre[3] = { 0.5 * (p[0] + f[0]), 0.5 * (p[1] + f[1]), 0.5 * (p[2] + f[2]) };
      camera->SetFocalPoint(centre);
      vtkNew<vtkSphereSource> ball;
      ball->SetCenter(centre);
      ball->SetRadius(1.2);
      ball->SetThetaResolution(32);
      ball->SetPhiResolution(16);
      AddActor(renderer, ball->GetOutputPort())->GetProperty()->SetColor(0.9, 0.9, 0.2);
    }
    start->DeepCopy(camera);
    const bool orbit = name == "camera_orbit";
    return [renderer, scene, start, orbit](double t)
    {
      if (orbit)
      {
        renderer->GetActiveCamera()->DeepCopy(start);
        renderer->GetActiveCamera()->Azimuth(8.0 * t);
      }
      else
      {
        scene->Isosurface->SetOrientation(0, 0, 20.0 * t);
      }
      renderer->ResetCameraClippingRange();
    };
  }
  if (name == "fine_isosurface")
  {
    // The heavy scene: a fine isosurface of 1.5 million triangles, whose
    // forward frame costs more than 150 ms at 1280x720 here, turning.
    vtkNew<vtkRTAnalyticSource> wavelet;
    wavelet->SetWholeExtent(-150, 150, -150, 150, -150, 150);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(wavelet->GetOutputPort());
    contour->SetValue(0, 160);
    contour->ComputeScalarsOff();
    auto surface = AddActor(renderer, contour->GetOutputPort());
    surface->GetProperty()->SetColor(0.9, 0.7, 0.4);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Elevation(20);
    return [renderer, surface](double t)
    {
      surface->SetOrientation(0, 0, 6.0 * t);
      renderer->ResetCameraClippingRange();
    };
  }
  if (name == "heavy_scene")
  {
    // Nine copies of the demo scene (45 actors): rendering a subframe costs
    // more, blurring one does not.
    auto scenes = std::make_shared<std::vector<vtkDeferredDemo::Scene>>(
      vtkDeferredDemo::AddSceneGrid(renderer, 3));
    return [renderer, scenes](double t)
    {
      for (auto& scene : *scenes)
      {
        scene.Isosurface->SetOrientation(0, 0, 20.0 * t);
      }
    };
  }
  camera->SetPosition(0, 0, 20);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1, 100);
  renderer->SetBackground(0.15, 0.16, 0.2);
  if (name == "spinning_ball")
  {
    // Not tuned on: a textured ball that spins and moves about 34 pixels a
    // frame at 1280x720... over a textured floor.
    AddTexturedSquare(renderer, 20.0, -2.0);
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(1.6);
    ball->SetThetaResolution(48);
    ball->SetPhiResolution(24);
    vtkNew<vtkTextureMapToSphere> map;
    map->SetInputConnection(ball->GetOutputPort());
    map->PreventSeamOff();
    auto mover = AddActor(renderer, map->GetOutputPort());
    mover->SetTexture(vtkDeferredDemo::MakeCheckerTexture(8));
    return [mover](double t)
    {
      mover->SetOrientation(0, 0, 25.0 * t);
      mover->SetPosition(-1.0 + 0.9 * t, 0.2 * t, 1);
    };
  }
  if (name == "dolly")
  {
    // Not tuned on: the camera moves toward a textured wall and a ball:
    // motion grows from the centre outwards.
    AddTexturedSquare(renderer, 20.0, -2.0);
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(1.5);
    ball->SetThetaResolution(32);
    ball->SetPhiResolution(16);
    auto still = AddActor(renderer, ball->GetOutputPort());
    still->GetProperty()->SetColor(0.3, 0.7, 1.0);
    still->SetPosition(2.0, 1.0, 0);
    return [camera](double t)
    {
      camera->SetPosition(0, 0, 20.0 - 2.5 * t);
      camera->SetFocalPoint(0, 0, 0);
    };
  }
  if (name == "warping_sheet")
  {
    // Not tuned on: deforming data, a sheet warped by a changing vector
    // field (its points move, its actor does not).
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-6, -4, 0);
    plane->SetPoint1(6, -4, 0);
    plane->SetPoint2(-6, 4, 0);
    plane->SetResolution(60, 40);
    vtkNew<vtkTextureMapToPlane> map;
    map->SetInputConnection(plane->GetOutputPort());
    map->Update();
    auto field = vtkSmartPointer<vtkPolyData>::New();
    field->DeepCopy(map->GetOutput());
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("shift");
    vectors->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    {
      double p[3];
      field->GetPoint(i, p);
      const double v[3] = { std::sin(0.8 * p[1]), 0.5 * std::cos(0.6 * p[0]), 0.0 };
      vectors->InsertNextTuple(v);
    }
    field->GetPointData()->SetVectors(vectors);
    auto warp = vtkSmartPointer<vtkWarpVector>::New();
    warp->SetInputData(field);
    auto sheet = AddActor(renderer, warp->GetOutputPort());
    sheet->SetTexture(vtkDeferredDemo::MakeCheckerTexture(16));
    return [warp](double t) { warp->SetScaleFactor(1.2 * t); };
  }
  if (name == "fast_object" || name == "thin_object")
  {
    AddTexturedSquare(renderer, 20.0, -2.0);
    vtkSmartPointer<vtkActor> mover;
    if (name == "fast_object")
    {
      vtkNew<vtkSphereSource> ball;
      ball->SetRadius(1.5);
      ball->SetThetaResolution(32);
      ball->SetPhiResolution(16);
      mover = AddActor(renderer, ball->GetOutputPort());
    }
    else
    {
      vtkNew<vtkCylinderSource> rod;
      rod->SetRadius(0.08);
      rod->SetHeight(6.0);
      rod->SetResolution(16);
      mover = AddActor(renderer, rod->GetOutputPort());
    }
    mover->GetProperty()->SetColor(1.0, 0.55, 0.2);
    return [mover](double t) { mover->SetPosition(-4.0 + 2.0 * t, 0, 1); };
  }
  // opposing: a near sphere right, a far textured square left.
  auto far = AddTexturedSquare(renderer, 8.0, -3.0);
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(1.5);
  ball->SetThetaResolution(32);
  ball->SetPhiResolution(16);
  auto near = AddActor(renderer, ball->GetOutputPort());
  near->GetProperty()->SetColor(1.0, 0.55, 0.2);
  return [near, far](double t)
  {
    near->SetPosition(-1.5 + 1.5 * t, 0, 2);
    far->SetPosition(1.5 - 1.5 * t, 0, 0);
  };
}

struct Row
{
  std::string Scene;
  std::string Method;
  std::string Setting;
  double Milliseconds; // the median
  double Q1;           // and the quartiles, ms
  double Q3;
  double RMSE;
};

// The plot: per scene, RMSE against ms per output frame, one series per
// method (lines for subframe counts).
void Plot(
  const std::vector<Row>& rows, const std::vector<std::string>& scenes, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  const int gridRows = static_cast<int>((scenes.size() + 2) / 3);
  view->GetRenderWindow()->SetSize(1500, 400 * gridRows);
  view->GetRenderer()->SetBackground(1, 1, 1);
  const int series = 13;
  const char* methods[series] = { "RADIUS", "CAMERA_ONLY", "RECONSTRUCTION",
    "vtkSimpleMotionBlurPass", "sharp frame", "RADIUS (forward)", "RECONSTRUCTION (forward)",
    "sharp frame (forward)", "COVERAGE", "COVERAGE (forward)", "RADIUS subframes",
    "RECONSTRUCTION subframes", "COVERAGE subframes" };
  const unsigned char colors[series][3] = { { 40, 90, 200 }, { 60, 160, 60 }, { 130, 50, 170 },
    { 220, 30, 30 }, { 90, 90, 90 }, { 120, 170, 240 }, { 200, 140, 230 }, { 170, 170, 170 },
    { 230, 150, 0 }, { 250, 210, 90 }, { 20, 50, 140 }, { 90, 20, 120 }, { 170, 100, 0 } };
  for (size_t s = 0; s < scenes.size(); ++s)
  {
    vtkNew<vtkChartXY> chart;
    chart->SetTitle(scenes[s].c_str());
    chart->SetShowLegend(s == 0);
    chart->SetAutoSize(false);
    chart->SetSize(vtkRectf(10.f + 495.f * (s % 3),
      10.f + 400.f * static_cast<float>(gridRows - 1 - static_cast<int>(s / 3)), 480, 380));
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per output frame");
    chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE against accumulation");
    for (int m = 0; m < series; ++m)
    {
      std::vector<std::pair<double, double>> points;
      for (const Row& row : rows)
      {
        if (row.Scene == scenes[s] && row.Method == methods[m])
        {
          points.emplace_back(row.Milliseconds, row.RMSE);
        }
      }
      std::sort(points.begin(), points.end());
      vtkNew<vtkTable> table;
      vtkNew<vtkFloatArray> x;
      x->SetName("ms");
      vtkNew<vtkFloatArray> y;
      y->SetName(methods[m]);
      for (const auto& point : points)
      {
        x->InsertNextValue(static_cast<float>(point.first));
        y->InsertNextValue(static_cast<float>(point.second));
      }
      table->AddColumn(x);
      table->AddColumn(y);
      // Settings of one method (radius x samples) do not lie on one curve:
      // points; subframe counts (vtkSimpleMotionBlurPass's, ours) do: lines.
      const bool curve = m == 3 || m >= 10;
      vtkPlot* plot = chart->AddPlot(curve ? vtkChart::LINE : vtkChart::POINTS);
      plot->SetInputData(table, 0, 1);
      plot->SetColor(colors[m][0], colors[m][1], colors[m][2], 255);
      plot->SetWidth(2.0);
    }
    view->GetScene()->AddItem(chart);
  }
  vtkBenchmark::WritePNG(view->GetRenderWindow(), path);
}

// Rows of a CSV this program wrote (for --plot).
std::vector<Row> ReadRows(const std::string& path, std::vector<std::string>& scenes)
{
  std::vector<Row> rows;
  std::ifstream csv(path);
  std::string line;
  std::getline(csv, line); // header
  while (std::getline(csv, line))
  {
    // scene,method,"setting",width,height,median_ms,rmse,q1_ms,q3_ms
    const size_t q0 = line.find('"');
    const size_t q1 = line.find('"', q0 + 1);
    if (q0 == std::string::npos || q1 == std::string::npos)
    {
      continue;
    }
    const std::vector<std::string> head = vtkBenchmark::SplitList(line.substr(0, q0));
    const std::vector<std::string> tail = vtkBenchmark::SplitList(line.substr(q1 + 2));
    if (head.size() < 2 || tail.size() < 4)
    {
      continue;
    }
    // (q1_ms and q3_ms, last, are missing in CSVs written before them)
    const double median = std::atof(tail[2].c_str());
    rows.push_back({ head[0], head[1], line.substr(q0 + 1, q1 - q0 - 1), median,
      tail.size() > 5 ? std::atof(tail[4].c_str()) : median,
      tail.size() > 5 ? std::atof(tail[5].c_str()) : median, std::atof(tail[3].c_str()) });
    if (std::find(scenes.begin(), scenes.end(), head[0]) == scenes.end())
    {
      scenes.push_back(head[0]);
    }
  }
  return rows;
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 5, rounds = 3, subframes = 256;
  std::string out = "out/motion_blur";
  const std::vector<std::string> allScenes = { "turning_model", "camera_orbit", "fast_object",
    "thin_object", "opposing", "heavy_scene", "spinning_ball", "dolly", "warping_sheet",
    "fine_isosurface" };
  std::vector<std::string> chosen = allScenes;
  bool quick = false;
  std::string plotOnly; // a CSV to plot, measuring nothing
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (vtkBenchmark::ParseTimingArgument(argc, argv, i, width, height, frames, rounds))
    {
    }
    else if (arg == "--subframes" && i + 1 < argc)
    {
      subframes = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--out" && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (arg == "--scenes" && i + 1 < argc)
    {
      chosen = vtkBenchmark::SplitList(argv[++i]);
    }
    else if (arg == "--quick")
    {
      quick = true;
    }
    else if (arg == "--plot" && i + 1 < argc)
    {
      plotOnly = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--subframes S] [--out DIR] "
        "[--scenes a,b,...] [--quick] [--plot CSV]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }
  if (!plotOnly.empty())
  {
    std::vector<std::string> plotted;
    const std::vector<Row> read = ReadRows(plotOnly, plotted);
    if (read.empty())
    {
      std::fprintf(stderr, "no rows in %s\n", plotOnly.c_str());
      return EXIT_FAILURE;
    }
    Plot(read, plotted, out + "/report_motion_blur.png");
    std::printf("plot: %s/report_motion_blur.png\n", out.c_str());
    return EXIT_SUCCESS;
  }
  const double shutter = 0.5;
  std::vector<std::string> scenes;
  for (const std::string& name : chosen)
  {
    if (std::find(allScenes.begin(), allScenes.end(), name) == allScenes.end())
    {
      std::fprintf(stderr, "unknown scene %s\n", name.c_str());
      return EXIT_FAILURE;
    }
    scenes.push_back(name);
  }
  const std::vector<int> radii = quick ? std::vector<int>{ 32 } : std::vector<int>{ 16, 32 };
  const std::vector<int> sampleCounts =
    quick ? std::vector<int>{ 16 } : std::vector<int>{ 8, 16, 32 };
  const std::vector<int> subframeCounts =
    quick ? std::vector<int>{ 1, 2, 8 } : std::vector<int>{ 1, 2, 4, 8, 16, 32 };
  // Our blurred subframes: the curve.
  const std::vector<int> subframeCurve =
    quick ? std::vector<int>{ 1, 2 } : std::vector<int>{ 1, 2, 4, 8 };
  const char* methodNames[4] = { "RADIUS", "CAMERA_ONLY", "RECONSTRUCTION", "COVERAGE" };
  std::vector<Row> rows;

  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  for (const std::string& name : scenes)
  {
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    const std::function<void(double)> setTime = BuildScene(name, renderer);
    vtkNew<vtkDeferredLightingPass> lighting;
    renderer->SetPass(lighting);
    const std::vector<float> reference =
      vtkReferenceMotionBlur::Accumulate(window, setTime, shutter, subframes);
    vtkBenchmark::WritePicture(out + "/" + name + "_reference.png", reference, width, height);
    // The configurations. Each makes its pass and draws output frame
    // `frame` (0 is the measured one, those before lead up to it),
    // returning the milliseconds of what an output frame costs.
    struct Configuration
    {
      std::string Method;
      std::string Setting;
      std::function<vtkSmartPointer<vtkRenderPass>()> Make;
      std::function<double(int)> OutputFrame;
      std::string Picture; // written as DIR/<scene>_<Picture>.png, if not empty
    };
    std::vector<Configuration> configurations;
    // One render at the measured time (the sharp frame, a still frame).
    auto sharpFrame = [&](int)
    {
      setTime(1.0);
      return vtkBenchmark::TimedRender(window);
    };
    // The sharp frame, drawn by the lighting pass and by VTK's own
    // rendering (the delegate vtkSimpleMotionBlurPass is given).
    configurations.push_back({ "sharp frame", "-",
      [&]() { return vtkSmartPointer<vtkRenderPass>(lighting.Get()); }, sharpFrame, "" });
    configurations.push_back({ "sharp frame (forward)", "-",
      []() { return vtkSmartPointer<vtkRenderPass>(vtkSmartPointer<vtkRenderStepsPass>::New()); },
      sharpFrame, "" });
    // A still frame through the pipeline with blur: no blur, no velocity
    // written; it should cost what the lighting pass alone does.
    configurations.push_back({ "static frame (blur pass)", "-",
      []()
      {
        auto blur = vtkSmartPointer<vtkDeferredPipeline>::New();
        blur->SetMaximumForwardLights(0); // deferred, as the lighting pass
        blur->MotionBlurOn();
        return vtkSmartPointer<vtkRenderPass>(blur);
      },
      sharpFrame, "" });

    // Each method in the pipeline over deferred lighting (sharing its
    // G-buffer) and over VTK's forward lighting (a G-buffer of depth and
    // velocity only): a render before the measured time, then the timed one.
    for (int variant = 0; variant < 8; ++variant)
    {
      const int method = variant % 4;
      const bool forward = variant >= 4;
      for (int radius : radii)
      {
        for (int samples : sampleCounts)
        {
          configurations.push_back(
            { std::string(methodNames[method]) + (forward ? " (forward)" : ""),
              "radius " + std::to_string(radius) + ", " + std::to_string(samples) + " samples",
              [=]()
              {
                auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
                pipeline->SetLighting(!forward);
                pipeline->SetMaximumForwardLights(0);
                pipeline->MotionBlurOn();
                vtkRadiusMotionBlurPass* blur = pipeline->GetMotionBlurPass();
                blur->SetMethod(method);
                blur->SetShutter(shutter);
                blur->SetMaximumRadius(radius);
                blur->SetNumberOfSamples(samples);
                return vtkSmartPointer<vtkRenderPass>(pipeline);
              },
              [&](int)
              {
                setTime(0.0);
                window->Render();
                setTime(1.0);
                return vtkBenchmark::TimedRender(window);
              },
              radius == 32 && samples == 16 && !forward ? methodNames[method] : "" });
        }
      }
    }

    // Blurred subframes (SetSubFrames(K), default radius and samples): K
    // renders an output frame at K evenly spaced times that tile the
    // shutter, each blurred over the motion since the render before
    // (Shutter 1). Output frames follow each other without a gap, so that
    // the first render of a frame moves from the last of the one before.
    for (const int method : { 0, 2, 3 })
    {
      for (int k : subframeCurve)
      {
        vtkNew<vtkRadiusMotionBlurPass> defaults;
        configurations.push_back({ std::string(methodNames[method]) + " subframes",
          std::to_string(k) + " subframes, radius " + std::to_string(defaults->GetMaximumRadius()) +
            ", " + std::to_string(defaults->GetNumberOfSamples()) + " samples",
          [=]()
          {
            auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
            pipeline->SetMaximumForwardLights(0);
            pipeline->MotionBlurOn();
            vtkRadiusMotionBlurPass* blur = pipeline->GetMotionBlurPass();
            blur->SetMethod(method);
            blur->SetShutter(1.0);
            blur->SetSubFrames(k);
            return vtkSmartPointer<vtkRenderPass>(pipeline);
          },
          [&, k](int frame)
          {
            double total = 0.0;
            for (int i = 0; i < k; ++i)
            {
              setTime(1.0 + shutter * (frame + (i + 0.5) / k - 0.5));
              total += vtkBenchmark::TimedRender(window);
            }
            return total;
          },
          k == 4 && method == 3 ? "COVERAGE_4_subframes" : "" });
      }
    }

    // vtkSimpleMotionBlurPass hands its delegate no framebuffer in the
    // render state, which VTK's own passes expect (the lighting pass draws
    // nothing there); VTK's forward rendering differs from the deferred
    // lighting by at most 1/255.
    for (int k : subframeCounts)
    {
      configurations.push_back({ "vtkSimpleMotionBlurPass", std::to_string(k) + " subframes",
        [k]()
        {
          auto simple = vtkSmartPointer<vtkSimpleMotionBlurPass>::New();
          simple->SetDelegatePass(vtkSmartPointer<vtkRenderStepsPass>::New());
          simple->SetSubFrames(k);
          return vtkSmartPointer<vtkRenderPass>(simple);
        },
        [&, k](int)
        {
          double total = 0.0;
          for (int i = 0; i < k; ++i)
          {
            setTime(1.0 + shutter * ((i + 0.5) / k - 0.5));
            total += vtkBenchmark::TimedRender(window);
          }
          return total;
        },
        k == 8 ? "vtkSimpleMotionBlurPass" : "" });
    }

    // Run a configuration: its pass made and set, `warm` output frames
    // that build the programs and set up the tracking, then `timed` ones
    // (their milliseconds appended to `times`, if given), the last being
    // frame 0; the pass released after.
    auto run =
      [&](Configuration& c, int timed, std::vector<double>* times, std::vector<float>* picture)
    {
      vtkSmartPointer<vtkRenderPass> pass = c.Make();
      renderer->SetPass(pass);
      const int warm = 2;
      for (int frame = 1 - warm - timed; frame <= 0; ++frame)
      {
        const double ms = c.OutputFrame(frame);
        if (times && frame > -timed)
        {
          times->push_back(ms);
        }
      }
      if (picture)
      {
        *picture = vtkReferenceMotionBlur::Capture(window);
      }
      renderer->SetPass(lighting);
      if (pass != lighting.Get())
      {
        if (auto* simple = vtkSimpleMotionBlurPass::SafeDownCast(pass))
        {
          simple->GetDelegatePass()->ReleaseGraphicsResources(window);
        }
        pass->ReleaseGraphicsResources(window);
      }
    };
    // The pictures and errors first, each configuration in turn; the times
    // after, in rounds that take the configurations in a new order.
    const size_t firstRow = rows.size();
    for (Configuration& c : configurations)
    {
      std::vector<float> picture;
      run(c, 1, nullptr, &picture);
      rows.push_back(
        { name, c.Method, c.Setting, 0, 0, 0, vtkReferenceMotionBlur::RMSE(reference, picture) });
      if (!c.Picture.empty())
      {
        vtkBenchmark::WritePicture(
          out + "/" + name + "_" + c.Picture + ".png", picture, width, height);
      }
    }
    std::vector<std::vector<double>> times(configurations.size());
    for (int round = 0; round < rounds; ++round)
    {
      for (size_t c : vtkBenchmark::ShuffledOrder(configurations.size(), round))
      {
        run(configurations[c], frames, &times[c], nullptr);
      }
    }
    for (size_t c = 0; c < configurations.size(); ++c)
    {
      const vtkBenchmark::Spread ms = vtkBenchmark::Quartiles(times[c]);
      rows[firstRow + c].Milliseconds = ms.Median;
      rows[firstRow + c].Q1 = ms.Q1;
      rows[firstRow + c].Q3 = ms.Q3;
    }
    lighting->ReleaseGraphicsResources(window);
    window->RemoveRenderer(renderer);
  }

  std::ofstream csv(out + "/report_motion_blur.csv");
  csv << "scene,method,setting,width,height,median_ms,rmse,q1_ms,q3_ms\n";
  std::printf("%dx%d, reference %d subframes, shutter %.2f; median and quartiles of %d rounds x "
              "%d output frames\n",
    width, height, subframes, shutter, rounds, frames);
  std::printf("%-14s %-24s %-26s %10s %15s %8s\n", "scene", "method", "setting", "median ms",
    "IQR ms", "RMSE");
  for (const Row& row : rows)
  {
    std::printf("%-14s %-24s %-26s %10.2f %7.2f-%-7.2f %8.4f\n", row.Scene.c_str(),
      row.Method.c_str(), row.Setting.c_str(), row.Milliseconds, row.Q1, row.Q3, row.RMSE);
    // Settings hold commas ("radius 16, 8 samples"): quoted.
    csv << row.Scene << "," << row.Method << ",\"" << row.Setting << "\"," << width << "," << height
        << "," << row.Milliseconds << "," << row.RMSE << "," << row.Q1 << "," << row.Q3 << "\n";
  }

  Plot(rows, scenes, out + "/report_motion_blur.png");
  std::printf(
    "CSV: %s/report_motion_blur.csv\nplot: %s/report_motion_blur.png\n", out.c_str(), out.c_str());
  return EXIT_SUCCESS;
}
