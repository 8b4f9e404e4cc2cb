// BenchmarkPipeline: the costs vtkDeferredPipeline promises, at 1280 x 720
// by default, each against its baseline:
//   static   a static scene with every effect on, against the same pipeline
//            with motion blur off (goal: at most 1.05x);
//   bunny    lighting only with one headlight on the Stanford bunny (the
//            real-data test's scene, on a floor), against
//            VTK's forward frame (goal: at most 1.10x, same picture: mean
//            <= 0.5/255, max <= 3/255 off silhouettes);
//   lights   64 ranged lights, against vtkDeferredLightingPass (goal: no
//            slower);
//   stages   a moving scene with every effect on and stage timing on: the
//            report's stage times summed against the frame's time (goal:
//            within 25 %).
//
//   BenchmarkPipeline [--size W H] [--frames N] [--rounds R] [--out DIR]
//                     [--studies static,bunny,lights,stages] [--check]
//
// Each configuration renders in a process of its own, with one window, as
// an application does, and the processes of a study take turns in rounds,
// in a new order every round, so machine noise hits all alike. Times are
// medians with their interquartile range; a ratio comes with the range
// from the optimistic to the pessimistic quartiles. Each goal above is
// printed as met, missed, or "within the noise" (the goal lies inside that
// range); --check exits 1 when one is missed beyond the noise (or a
// picture goal is missed), and any configuration that fails exits 1. (On llvmpipe here VTK's
// forward frame of the bunny takes 54 ms in a process's first window and 23 ms in a window opened
// after a large multisampled one: compare configurations only within one run.) A process renders 2
// untimed frames, then the timed ones, each until the GPU is done. Writes
// DIR/benchmark_pipeline.csv (study, configuration, median ms, ratio to the study's first
// configuration).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include "vtkBenchmarkScenes.h"
#include "vtkBenchmarkUtilities.h"
#include "vtkDeferredDemoScene.h"
#include "vtkRealDataScenes.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const Studies[] = { "static", "bunny", "lights", "stages" };

// The configurations of each study; the first is the baseline.
std::vector<std::string> ConfigurationNames(const std::string& study)
{
  if (study == "static")
  {
    return { "every effect but blur", "every effect on (static scene)" };
  }
  if (study == "bunny")
  {
    return { "VTK forward", "pipeline, lighting only", "pipeline, deferred forced" };
  }
  if (study == "lights")
  {
    return { "vtkDeferredLightingPass", "pipeline, lighting only" };
  }
  return { "every effect on, moving" };
}

vtkSmartPointer<vtkDeferredPipeline> NewPipeline(bool ssao, bool blur)
{
  auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
  pipeline->SetSSAO(ssao);
  pipeline->SetMotionBlur(blur);
  return pipeline;
}

// A study's scene in `renderer`, and the pass of one configuration
// (nullptr: VTK's own frame). `step` is set for scenes that move.
vtkSmartPointer<vtkRenderPass> SetUp(const std::string& study, int configuration,
  vtkRenderer* renderer, std::function<void()>& step, std::vector<vtkDeferredDemo::Scene>& scenes)
{
  if (study == "static" || study == "stages")
  {
    scenes = vtkDeferredDemo::AddSceneGrid(renderer, 3);
    if (study == "stages")
    {
      step = [renderer, &scenes]()
      {
        for (vtkDeferredDemo::Scene& scene : scenes)
        {
          scene.Isosurface->RotateZ(6.0);
        }
        renderer->GetActiveCamera()->Azimuth(1.0);
        renderer->ResetCameraClippingRange();
      };
      auto pipeline = NewPipeline(true, true);
      pipeline->StageTimingOn();
      return pipeline;
    }
    return NewPipeline(true, configuration == 1);
  }
  if (study == "bunny")
  {
    vtkRealDataScenes::AddBunny(renderer, VTKDEFERRED_DATA_DIR); // one automatic headlight
    if (configuration == 0)
    {
      return nullptr;
    }
    auto pipeline = NewPipeline(false, false);
    pipeline->SetMaximumForwardLights(configuration == 2 ? 0 : 1);
    return pipeline;
  }
  vtkBenchmark::AddLightsScene(renderer, 64, 100); // BenchmarkLighting's scene
  if (configuration == 0)
  {
    return vtkSmartPointer<vtkDeferredLightingPass>::New();
  }
  return NewPipeline(false, false);
}

// The child process: one configuration; prints "ms stage-sum-ms" a frame.
int RunChild(const std::string& study, int configuration, int width, int height, int frames,
  const std::string& picture)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkBenchmark::NewOffscreenWindow(width, height);
  window->AddRenderer(renderer);
  std::function<void()> step;
  std::vector<vtkDeferredDemo::Scene> scenes;
  vtkSmartPointer<vtkRenderPass> pass = SetUp(study, configuration, renderer, step, scenes);
  renderer->SetPass(pass);
  vtkDeferredPipeline* pipeline = vtkDeferredPipeline::SafeDownCast(pass);
  for (int frame = 0; frame < 2 + frames; ++frame)
  {
    if (step)
    {
      step();
    }
    const double ms = vtkBenchmark::TimedRender(window);
    if (frame >= 2)
    {
      const double stages = pipeline ? pipeline->GetFrameReport()->GetTotalMilliseconds() : 0.0;
      std::printf("%.4f %.4f\n", ms, stages);
    }
  }
  if (!picture.empty())
  {
    // The last frame's pixels, raw, for the parent to compare.
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels);
    std::ofstream file(picture, std::ios::binary);
    file.write(reinterpret_cast<const char*>(pixels->GetPointer(0)), pixels->GetNumberOfValues());
  }
  if (pipeline && study == "stages")
  {
    pipeline->GetFrameReport()->Print(std::cerr);
  }
  if (pass)
  {
    pass->ReleaseGraphicsResources(window);
  }
  return EXIT_SUCCESS;
}

std::vector<unsigned char> ReadPicture(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return std::vector<unsigned char>(
    std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}
}

int main(int argc, char* argv[])
{
  int width = 1280, height = 720, frames = 6, rounds = 5;
  std::string out = ".";
  std::vector<std::string> studies(std::begin(Studies), std::end(Studies));
  std::string childStudy;
  std::string picture;
  int childConfiguration = 0;
  bool checkGoals = false;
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
    else if (!std::strcmp(argv[i], "--studies") && i + 1 < argc)
    {
      studies = vtkBenchmark::SplitList(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--child") && i + 2 < argc)
    {
      childStudy = argv[++i];
      childConfiguration = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--picture") && i + 1 < argc)
    {
      picture = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--check"))
    {
      checkGoals = true;
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size W H] [--frames N] [--rounds R] [--out DIR] "
        "[--studies static,bunny,lights,stages] [--check]\n",
        argv[0]);
      return EXIT_FAILURE;
    }
  }
  if (!childStudy.empty())
  {
    return RunChild(childStudy, childConfiguration, width, height, frames, picture);
  }

  if (!vtkBenchmark::MakeOutputDirectory(out))
  {
    return EXIT_FAILURE;
  }
  std::ofstream csv(out + "/benchmark_pipeline.csv");
  csv << "study,configuration,median_ms,ratio,q1_ms,q3_ms,ratio_low,ratio_high\n";
  std::printf("%dx%d, %d rounds of %d frames (a process each, shuffled each round), medians "
              "(interquartile range)\n",
    width, height, rounds, frames);
  bool failed = false;
  int missed = 0;
  // A timing goal: the ratio (median over median) against `goal`, with the
  // range of the quartile ratios; missed beyond the noise when even the
  // optimistic ratio exceeds it.
  auto timingGoal = [&](const std::string& what, const vtkBenchmark::Spread& time,
                      const vtkBenchmark::Spread& base, double goal)
  {
    const double ratio = base.Median > 0.0 ? time.Median / base.Median : 0.0;
    const double low = base.Q3 > 0.0 ? time.Q1 / base.Q3 : 0.0;
    const double high = base.Q1 > 0.0 ? time.Q3 / base.Q1 : 0.0;
    const char* verdict = ratio <= goal ? (high <= goal ? "met" : "met, within the noise")
                                        : (low <= goal ? "missed, within the noise" : "MISSED");
    std::printf("goal     %-52s %.3fx (%.3f-%.3f) <= %.2fx: %s\n", what.c_str(), ratio, low, high,
      goal, verdict);
    missed += low > goal ? 1 : 0;
  };
  for (const std::string& study : studies)
  {
    const std::vector<std::string> names = ConfigurationNames(study);
    std::vector<std::vector<double>> times(names.size());
    std::vector<double> stageSums;
    for (int round = 0; round < rounds; ++round)
    {
      for (size_t c : vtkBenchmark::ShuffledOrder(names.size(), round))
      {
        const std::string picturePath =
          round == 0 && study == "bunny" ? out + "/bunny_" + std::to_string(c) + ".rgb" : "";
        const std::string command = std::string("\"") + argv[0] + "\" --child " + study + " " +
          std::to_string(c) + " --frames " + std::to_string(frames) + " --size " +
          std::to_string(width) + " " + std::to_string(height) +
          (picturePath.empty() ? "" : " --picture \"" + picturePath + "\"") + " 2>/dev/null";
        const bool ran = vtkBenchmark::RunProcess(command,
          [&](FILE* child)
          {
            double ms = 0.0;
            double sum = 0.0;
            while (std::fscanf(child, "%lf %lf", &ms, &sum) == 2)
            {
              times[c].push_back(ms);
              if (study == "stages")
              {
                stageSums.push_back(sum);
              }
            }
          });
        if (!ran)
        {
          std::fprintf(stderr, "%s: configuration '%s' failed\n", study.c_str(), names[c].c_str());
          failed = true;
        }
      }
    }
    std::vector<vtkBenchmark::Spread> spreads;
    for (const std::vector<double>& t : times)
    {
      spreads.push_back(vtkBenchmark::Quartiles(t));
    }
    const vtkBenchmark::Spread& base = spreads[0];
    for (size_t c = 0; c < names.size(); ++c)
    {
      const vtkBenchmark::Spread& s = spreads[c];
      const double ratio = base.Median > 0.0 ? s.Median / base.Median : 0.0;
      const double low = base.Q3 > 0.0 ? s.Q1 / base.Q3 : 0.0;
      const double high = base.Q1 > 0.0 ? s.Q3 / base.Q1 : 0.0;
      std::printf("%-8s %-34s %9.2f ms (%.2f-%.2f)  %6.3fx (%.3f-%.3f)\n", study.c_str(),
        names[c].c_str(), s.Median, s.Q1, s.Q3, ratio, low, high);
      csv << study << ",\"" << names[c] << "\"," << s.Median << "," << ratio << "," << s.Q1 << ","
          << s.Q3 << "," << low << "," << high << "\n";
    }
    if (study == "static" && spreads.size() == 2)
    {
      timingGoal("static: every effect on against blur off", spreads[1], base, 1.05);
    }
    else if (study == "bunny" && spreads.size() == 3)
    {
      timingGoal("bunny: lighting only against VTK's frame", spreads[1], base, 1.10);
    }
    else if (study == "lights" && spreads.size() == 2)
    {
      timingGoal("lights: pipeline against vtkDeferredLightingPass", spreads[1], base, 1.0);
    }
    if (study == "bunny")
    {
      const std::vector<unsigned char> reference = ReadPicture(out + "/bunny_0.rgb");
      for (size_t c = 1; c < names.size(); ++c)
      {
        const std::vector<unsigned char> pixels =
          ReadPicture(out + "/bunny_" + std::to_string(c) + ".rgb");
        double sum = 0.0;
        int worst = pixels.size() == reference.size() ? 0 : 255;
        for (size_t i = 0; i < reference.size() && i < pixels.size(); ++i)
        {
          const int d = std::abs(int(reference[i]) - int(pixels[i]));
          sum += d;
          worst = std::max(worst, d);
        }
        const double mean = reference.empty() ? 0.0 : sum / reference.size();
        std::printf("%-8s %-34s picture vs VTK: mean %.4f/255, max %d/255\n", study.c_str(),
          names[c].c_str(), mean, worst);
        csv << "bunny_picture,\"" << names[c] << "\"," << mean << "," << worst << ",,,,\n";
        // The forward shortcut is VTK's frame; deferred lighting is within
        // the parity test's bounds (README).
        const bool shortcut = c == 1;
        const bool met = shortcut ? worst == 0 : (mean <= 0.05 && worst <= 1);
        std::printf("goal     bunny: %-46s %s: %s\n", names[c].c_str(),
          shortcut ? "0/255 from VTK's frame" : "mean <= 0.05/255, max <= 1/255",
          met ? "met" : "MISSED");
        missed += met ? 0 : 1;
      }
      for (size_t c = 0; c < names.size(); ++c)
      {
        std::remove((out + "/bunny_" + std::to_string(c) + ".rgb").c_str());
      }
    }
    if (study == "stages")
    {
      const double frame = vtkBenchmark::Median(times[0]);
      const double sum = vtkBenchmark::Median(stageSums);
      const double gap = frame > 0.0 ? 100.0 * (sum - frame) / frame : 0.0;
      std::printf("stages   frame (glFinish) %.2f ms, report's stages summed %.2f ms: %+.1f %%\n",
        frame, sum, gap);
      csv << "stages,\"sum of stage times\"," << sum << "," << (frame > 0.0 ? sum / frame : 0.0)
          << ",,,,\n";
      const bool met = std::abs(gap) <= 25.0;
      std::printf(
        "goal     stages: summed within 25 %% of the frame: %s\n", met ? "met" : "MISSED");
      missed += met ? 0 : 1;
    }
  }
  if (failed)
  {
    std::fprintf(stderr, "BenchmarkPipeline: a configuration failed\n");
    return EXIT_FAILURE;
  }
  return checkGoals && missed > 0 ? EXIT_FAILURE : EXIT_SUCCESS;
}
