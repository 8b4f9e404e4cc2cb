// BenchmarkRealScenes: the real-data scenes of the tests (bunny, can,
// carotid, Mount St. Helens, the gears/shark/bunny multiblock, caffeine) at
// 1280 x 720: VTK's forward frame, the pipeline with lighting only, with
// SSAO, with motion blur (the turning prop turns every frame, so each frame
// is blurred), and VTK's vtkSSAOPass (kernel 32, radius 0.1 of the scene's
// diagonal as F3D sets it, over VTK's own passes).
//
//   BenchmarkRealScenes [--size W H] [--frames N] [--rounds R] [--out DIR]
//                       [--accuracy RAYS] [--stages SCENE CONFIGURATION]
//                       [--channels SCENE]
//
// Each (scene, configuration) renders in a process of its own, the
// processes taking turns in rounds, in a new order every round; medians of
// the timed frames, each until the GPU is done, with their interquartile
// range. A process that fails makes the benchmark exit 1. Writes
// DIR/benchmark_real_scenes.csv and a bar chart, DIR/benchmark_real_scenes.png.
//
// With --accuracy (no timing), on the scenes whose opaque props are all
// poly data (bunny, St. Helens: the ray tracer takes those), the occlusion
// of both SSAOs against Embree's ray-traced one at each method's own
// radius, RAYS rays a pixel: ours read back, vtkSSAOPass's as its picture
// over VTK's (it multiplies the colour by its occlusion) where VTK's
// picture is not too dark to tell; and how much each changes the frame.
// Writes DIR/benchmark_real_scenes_accuracy.csv.
//
// With --stages (scene and configuration as indices into the lists below),
// one process renders that pipeline configuration with StageTiming on and
// prints its frame report: where the milliseconds go. The main run also
// writes DIR/benchmark_real_scenes_stages.csv: for each scene and pipeline
// configuration, a process that draws it with StageTiming on, and each
// stage that ran with its GPU ms, full-screen passes and bytes read and
// written a pixel (vtkDeferredFrameReport).
//
// With --channels SCENE, the G-buffer stage alone (vtkGBufferPass, no
// display) on that scene with each set of channels, against VTK's forward
// frame, a process each, in a new order every round: what each channel
// costs (Documentation/design.md, "Where the G-buffer's time goes").
#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkFloatArray.h"
#include "vtkGBufferPass.h"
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
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRealDataScenes.h"
#include "vtkReferenceAmbientOcclusion.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const Scenes[] = { "bunny", "can", "carotid", "sthelens", "multiblock", "caffeine" };
const char* const Configurations[] = { "VTK forward", "pipeline, lighting only", "pipeline, SSAO",
  "pipeline, motion blur (moving)", "vtkSSAOPass (kernel 32)" };
constexpr int NumberOfScenes = 6;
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
    case 4:
      return vtkRealDataScenes::AddMultiblock(renderer, data);
    default:
      return vtkRealDataScenes::AddCaffeine(renderer, data);
  }
}

// The scene's diagonal, as F3D takes it for vtkSSAOPass.
double Diagonal(vtkRenderer* renderer)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  return std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
}

// vtkSSAOPass as F3D sets it up: kernel 32, radius 0.1 (or `radius`) and
// bias 0.001 of the diagonal, blurred, over VTK's own passes.
vtkSmartPointer<vtkSSAOPass> NewVTKSSAO(
  vtkRenderer* renderer, vtkRenderPass* delegate, double radius = 0.0)
{
  const double diagonal = Diagonal(renderer);
  auto ssao = vtkSmartPointer<vtkSSAOPass>::New();
  ssao->SetDelegatePass(delegate);
  ssao->SetRadius(radius > 0.0 ? radius : 0.1 * diagonal);
  ssao->SetBias(0.001 * diagonal);
  ssao->SetKernelSize(32);
  ssao->BlurOn();
  return ssao;
}

double MeanChange(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += std::abs(double(a[i]) - double(b[i]));
  }
  return a.empty() ? 0.0 : sum / a.size();
}

// Occlusion of both SSAOs against Embree's on the poly-data scenes.
int RunAccuracy(int width, int height, int rays, const std::string& out)
{
  std::ofstream csv(out + "/benchmark_real_scenes_accuracy.csv");
  csv << "scene,method,radius,rmse,mae,pixels,mean_frame_change\n";
  std::printf(
    "%dx%d, Embree reference with %d rays a pixel at each method's radius\n", width, height, rays);
  const auto count = [](const std::vector<unsigned char>& mask)
  { return static_cast<long>(std::count(mask.begin(), mask.end(), 1)); };
  for (const int sceneIndex : { 0, 3 })
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkBenchmark::NewOffscreenWindow(width, height);
    window->AddRenderer(renderer);
    if (!AddScene(sceneIndex, renderer).Read)
    {
      return EXIT_FAILURE;
    }
    auto report =
      [&](const char* method, double radius, double rmse, double mae, long pixels, double change)
    {
      std::printf("%-9s %-34s radius %9.4f: RMSE %.4f MAE %.4f (%ld px), frame change %.2f/255\n",
        Scenes[sceneIndex], method, radius, rmse, mae, pixels, change);
      csv << Scenes[sceneIndex] << ",\"" << method << "\"," << radius << "," << rmse << "," << mae
          << "," << pixels << "," << change << "\n";
    };

    // The pipeline: its occlusion read back.
    vtkNew<vtkDeferredPipeline> plain;
    plain->SetMaximumForwardLights(0);
    renderer->SetPass(plain);
    window->Render();
    const std::vector<unsigned char> sharp = vtkBenchmark::Capture(window);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    renderer->SetPass(pipeline);
    window->Render();
    const std::vector<unsigned char> occluded = vtkBenchmark::Capture(window);
    vtkDeferredSSAOPass* ssao = pipeline->GetSSAOPass();
    vtkGBufferPass* gbuffer = pipeline->GetGBufferPass();
    vtkNew<vtkImageData> estimate;
    ssao->ReadAmbientOcclusion(estimate);
    vtkDataArray* values = estimate->GetPointData()->GetScalars();
    std::vector<float> ours(values->GetNumberOfTuples());
    for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
    {
      ours[k] = static_cast<float>(values->GetComponent(k, 0));
    }
    std::vector<float> reference;
    std::vector<unsigned char> covered;
    vtkReferenceAmbientOcclusion::Compute(
      renderer, gbuffer, ssao->GetWorldRadius(), rays, reference, covered);
    double rmse = 0.0, mae = 0.0;
    vtkReferenceAmbientOcclusion::Compare(ours, reference, covered, rmse, mae);
    report("pipeline SSAO", ssao->GetWorldRadius(), rmse, mae, count(covered),
      MeanChange(occluded, sharp));

    // vtkSSAOPass: its picture over VTK's own, at F3D's radius and at ours.
    vtkNew<vtkRenderStepsPass> steps;
    renderer->SetPass(steps);
    window->Render();
    const std::vector<unsigned char> forward = vtkBenchmark::Capture(window);
    const double radii[2] = { 0.1 * Diagonal(renderer), ssao->GetWorldRadius() };
    const char* const methods[2] = { "vtkSSAOPass, F3D's radius",
      "vtkSSAOPass, the pipeline's radius" };
    for (int r = 0; r < 2; ++r)
    {
      std::vector<float> truth;
      std::vector<unsigned char> mask;
      vtkReferenceAmbientOcclusion::Compute(renderer, gbuffer, radii[r], rays, truth, mask);
      vtkSmartPointer<vtkSSAOPass> vtkSSAO = NewVTKSSAO(renderer, steps, radii[r]);
      renderer->SetPass(vtkSSAO);
      window->Render();
      const std::vector<unsigned char> vtkOccluded = vtkBenchmark::Capture(window);
      std::vector<float> theirs(mask.size(), 1.f);
      for (size_t k = 0; k < mask.size(); ++k)
      {
        const double before = forward[3 * k] + forward[3 * k + 1] + forward[3 * k + 2];
        const double after = vtkOccluded[3 * k] + vtkOccluded[3 * k + 1] + vtkOccluded[3 * k + 2];
        if (before < 90.0) // 30/255 a channel: too dark to tell the factor
        {
          mask[k] = 0;
          continue;
        }
        theirs[k] = static_cast<float>(std::min(after / before, 1.0));
      }
      double vtkRMSE = 0.0, vtkMAE = 0.0;
      vtkReferenceAmbientOcclusion::Compare(theirs, truth, mask, vtkRMSE, vtkMAE);
      report(methods[r], radii[r], vtkRMSE, vtkMAE, count(mask), MeanChange(vtkOccluded, forward));
      vtkSSAO->ReleaseGraphicsResources(window);
    }
    plain->ReleaseGraphicsResources(window);
    pipeline->ReleaseGraphicsResources(window);
  }
  return EXIT_SUCCESS;
}

// Turn the scene's turning prop 2 degrees a frame: 2 untimed frames, then
// `frames` timed ones, each printed in ms.
void TurnAndTime(const vtkRealDataScenes::Scene& scene, vtkRenderWindow* window, int frames)
{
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
}

// The channel sets --channels times (G-buffer channel masks; -1: VTK's
// forward frame).
struct ChannelSet
{
  const char* Name;
  int Mask;
};
const ChannelSet ChannelSets[] = {
  { "VTK forward", -1 },
  { "G-buffer: depth", 1 << vtkGBufferPass::DEPTH },
  { "G-buffer: normal", 1 << vtkGBufferPass::NORMAL },
  { "G-buffer: albedo (diffuse, ambient)", 1 << vtkGBufferPass::ALBEDO },
  { "G-buffer: material", 1 << vtkGBufferPass::MATERIAL },
  { "G-buffer: velocity", 1 << vtkGBufferPass::VELOCITY },
  { "G-buffer: lighting's four",
    (1 << vtkGBufferPass::ALBEDO) | (1 << vtkGBufferPass::NORMAL) | (1 << vtkGBufferPass::DEPTH) |
      (1 << vtkGBufferPass::MATERIAL) },
  { "G-buffer: all five", (1 << vtkGBufferPass::NUMBER_OF_CHANNELS) - 1 },
};
constexpr int NumberOfChannelSets = sizeof(ChannelSets) / sizeof(ChannelSets[0]);

// One process: the G-buffer alone with a channel set (or VTK's frame) on a
// scene that turns; prints the ms of each frame.
int RunChannelsChild(int sceneIndex, int set, int width, int height, int frames)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  window->AddRenderer(renderer);
  const vtkRealDataScenes::Scene scene = AddScene(sceneIndex, renderer);
  if (!scene.Read || set < 0 || set >= NumberOfChannelSets)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->DisplayEnabledOff();
  if (ChannelSets[set].Mask >= 0)
  {
    gbuffer->SetChannels(ChannelSets[set].Mask);
    renderer->SetPass(gbuffer);
  }
  TurnAndTime(scene, window, frames);
  gbuffer->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}

// --channels: every channel set of a scene, a process each, shuffled rounds.
int RunChannels(const char* program, int sceneIndex, int width, int height, int frames, int rounds)
{
  std::vector<std::vector<double>> times(NumberOfChannelSets);
  bool failed = false;
  for (int round = 0; round < rounds; ++round)
  {
    for (size_t set : vtkBenchmark::ShuffledOrder(NumberOfChannelSets, round))
    {
      const std::string command = std::string("\"") + program + "\" --channels-child " +
        std::to_string(sceneIndex) + " " + std::to_string(set) + " --frames " +
        std::to_string(frames) + " --size " + std::to_string(width) + " " + std::to_string(height) +
        " 2>/dev/null";
      failed = !vtkBenchmark::RunProcess(command,
                 [&](FILE* child)
                 {
                   double ms = 0.0;
                   while (std::fscanf(child, "%lf", &ms) == 1)
                   {
                     times[set].push_back(ms);
                   }
                 }) ||
        failed;
    }
  }
  std::printf("%s, %dx%d, %d rounds of %d frames (a process each, shuffled each round): the "
              "G-buffer stage alone, medians (interquartile range)\n",
    Scenes[sceneIndex], width, height, rounds, frames);
  const double forward = vtkBenchmark::Median(times[0]);
  for (int set = 0; set < NumberOfChannelSets; ++set)
  {
    const vtkBenchmark::Spread spread = vtkBenchmark::Quartiles(times[set]);
    std::printf("%-38s %9.2f ms (%.2f-%.2f)  %5.2fx VTK's frame\n", ChannelSets[set].Name,
      spread.Median, spread.Q1, spread.Q3, forward > 0.0 ? spread.Median / forward : 0.0);
  }
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

// How a child reports its pipeline's stages: not at all, its frame report,
// or one tab-separated row a stage that ran ("stage", name, ms, full-screen
// passes, bytes read and written a pixel) for the parent's stages CSV.
enum StageOutput
{
  NO_STAGES,
  STAGE_REPORT,
  STAGE_ROWS
};

// One process: one scene and configuration; prints the ms of each frame.
int RunChild(int sceneIndex, int configuration, int width, int height, int frames,
  StageOutput stages = NO_STAGES)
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
    pipeline->SetStageTiming(stages != NO_STAGES);
    pass = pipeline;
  }
  else if (configuration == 4)
  {
    pass = NewVTKSSAO(renderer, steps);
  }
  renderer->SetPass(pass);
  TurnAndTime(scene, window, frames);
  // (The report of the last frame timed.)
  auto* pipeline = vtkDeferredPipeline::SafeDownCast(pass);
  if (stages == STAGE_REPORT && pipeline)
  {
    pipeline->GetFrameReport()->Print(std::cout);
  }
  else if (stages == STAGE_ROWS && pipeline)
  {
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    for (int i = 0; i < report->GetNumberOfStages(); ++i)
    {
      if (report->GetStageRan(i))
      {
        std::printf("stage\t%s\t%.3f\t%d\t%.2f\t%.2f\n", report->GetStageName(i),
          report->GetStageMilliseconds(i), report->GetStageFullScreenPasses(i),
          report->GetStageBytesRead(i), report->GetStageBytesWritten(i));
      }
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
  int accuracyRays = 0;
  StageOutput stages = NO_STAGES;
  int channelsScene = -1;
  int channelsChildSet = -1;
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
    else if (!std::strcmp(argv[i], "--accuracy") && i + 1 < argc)
    {
      accuracyRays = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--channels") && i + 1 < argc)
    {
      channelsScene = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--channels-child") && i + 2 < argc)
    {
      channelsScene = std::atoi(argv[++i]);
      channelsChildSet = std::atoi(argv[++i]);
    }
    else if ((!std::strcmp(argv[i], "--child") || !std::strcmp(argv[i], "--stages") ||
               !std::strcmp(argv[i], "--stage-rows")) &&
      i + 2 < argc)
    {
      stages = !std::strcmp(argv[i], "--stages")
        ? STAGE_REPORT
        : (!std::strcmp(argv[i], "--stage-rows") ? STAGE_ROWS : NO_STAGES);
      childScene = std::atoi(argv[++i]);
      childConfiguration = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR] [--accuracy RAYS] "
        "[--stages SCENE CONFIGURATION] [--stage-rows SCENE CONFIGURATION] [--channels SCENE]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (childScene >= 0)
  {
    return RunChild(childScene, childConfiguration, width, height, frames, stages);
  }
  if (channelsScene >= 0 && channelsScene < NumberOfScenes)
  {
    return channelsChildSet >= 0
      ? RunChannelsChild(channelsScene, channelsChildSet, width, height, frames)
      : RunChannels(argv[0], channelsScene, width, height, frames, rounds);
  }
  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }
  if (accuracyRays > 0)
  {
    return RunAccuracy(width, height, accuracyRays, out);
  }

  std::vector<std::vector<std::vector<double>>> times(
    NumberOfScenes, std::vector<std::vector<double>>(NumberOfConfigurations));
  bool failed = false;
  for (int round = 0; round < rounds; ++round)
  {
    // Every scene and configuration once a round, in a new order each round.
    for (size_t k : vtkBenchmark::ShuffledOrder(NumberOfScenes * NumberOfConfigurations, round))
    {
      const int s = static_cast<int>(k) / NumberOfConfigurations;
      const int c = static_cast<int>(k) % NumberOfConfigurations;
      {
        const std::string command = std::string("\"") + argv[0] + "\" --child " +
          std::to_string(s) + " " + std::to_string(c) + " --frames " + std::to_string(frames) +
          " --size " + std::to_string(width) + " " + std::to_string(height) + " 2>/dev/null";
        const bool ran = vtkBenchmark::RunProcess(command,
          [&](FILE* child)
          {
            double ms = 0.0;
            while (std::fscanf(child, "%lf", &ms) == 1)
            {
              times[s][c].push_back(ms);
            }
          });
        if (!ran)
        {
          std::fprintf(stderr, "%s, %s: failed\n", Scenes[s], Configurations[c]);
          failed = true;
        }
      }
    }
  }

  std::ofstream csv(out + "/benchmark_real_scenes.csv");
  csv << "scene,configuration,median_ms,ratio_to_forward,q1_ms,q3_ms\n";
  std::printf("%dx%d, %d rounds of %d frames (a process each, shuffled each round), medians "
              "(interquartile range)\n",
    width, height, rounds, frames);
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
      const vtkBenchmark::Spread spread = vtkBenchmark::Quartiles(times[s][c]);
      const double median = spread.Median;
      const double ratio = forward > 0.0 ? median / forward : 0.0;
      std::printf("%-11s %-32s %9.2f ms (%.2f-%.2f)  %6.2fx\n", Scenes[s], Configurations[c],
        median, spread.Q1, spread.Q3, ratio);
      csv << Scenes[s] << ",\"" << Configurations[c] << "\"," << median << "," << ratio << ","
          << spread.Q1 << "," << spread.Q3 << "\n";
      table->SetValue(s, c + 1, median);
    }
  }

  // Where each pipeline configuration's frame goes, stage by stage: a
  // process each, with StageTiming on (its GL timer queries are not in the
  // times above).
  std::ofstream stageCsv(out + "/benchmark_real_scenes_stages.csv");
  stageCsv << "scene,configuration,stage,ms,full_screen_passes,bytes_read,bytes_written\n";
  std::printf("Stages (one frame, StageTiming on; passes, bytes read and written a pixel):\n");
  std::vector<double> ssaoStage(NumberOfScenes, -1.0);
  for (int s = 0; s < NumberOfScenes; ++s)
  {
    for (int c = 1; c <= 3; ++c)
    {
      const std::string command = std::string("\"") + argv[0] + "\" --stage-rows " +
        std::to_string(s) + " " + std::to_string(c) + " --frames 2 --size " +
        std::to_string(width) + " " + std::to_string(height) + " 2>/dev/null";
      const bool ran = vtkBenchmark::RunProcess(command,
        [&](FILE* child)
        {
          char line[512];
          while (std::fgets(line, sizeof(line), child))
          {
            char name[128];
            double ms = 0.0, read = 0.0, written = 0.0;
            int passes = 0;
            if (std::sscanf(line, "stage\t%127[^\t]\t%lf\t%d\t%lf\t%lf", name, &ms, &passes, &read,
                  &written) == 5)
            {
              std::printf("%-11s %-32s %-18s %8.2f ms %3d %8.1f %8.1f\n", Scenes[s],
                Configurations[c], name, ms, passes, read, written);
              stageCsv << Scenes[s] << ",\"" << Configurations[c] << "\"," << name << "," << ms
                       << "," << passes << "," << read << "," << written << "\n";
              if (c == 2 && std::string(name) == "SSAO")
              {
                ssaoStage[s] = ms;
              }
            }
          }
        });
      if (!ran)
      {
        std::fprintf(stderr, "%s, %s: the stages failed\n", Scenes[s], Configurations[c]);
        failed = true;
      }
    }
  }

  // Issue 24's SSAO goal: the SSAO stage against what vtkSSAOPass adds to
  // VTK's frame (its frame minus VTK's; negative where vtkSSAOPass's frame
  // is the cheaper one, which no stage can beat).
  std::printf("SSAO stage against vtkSSAOPass's added cost (its frame minus VTK's):\n");
  for (int s = 0; s < NumberOfScenes; ++s)
  {
    const double added = vtkBenchmark::Median(times[s][4]) - vtkBenchmark::Median(times[s][0]);
    std::printf("%-11s SSAO stage %8.2f ms, vtkSSAOPass adds %8.2f ms: %s\n", Scenes[s],
      ssaoStage[s], added,
      ssaoStage[s] < 0.0 ? "not measured" : (ssaoStage[s] < added ? "cheaper" : "not cheaper"));
  }

  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(1000, 500);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  chart->SetTitle(("Real scenes, " + std::to_string(width) + "x" + std::to_string(height) +
    ": median ms per frame (1 bunny, 2 can, 3 carotid, 4 St. Helens, 5 multiblock, 6 caffeine)")
                    .c_str());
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
  if (failed)
  {
    std::fprintf(stderr, "BenchmarkRealScenes: a configuration failed\n");
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
