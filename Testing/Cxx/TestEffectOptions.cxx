// The effects' options no other test touches, each with what it must do:
// - SSAO DarkenWholeColor: the whole colour darkens (specular light too), so
//   the picture is nowhere lighter and somewhere darker than with the
//   default, which darkens ambient and diffuse light only;
// - SSAO RadiusRelativeToScene off: the radius is in world units (the world
//   radius is the radius), and the relative radius's world value given
//   absolutely draws the same picture;
// - SSAO NumberOfSteps: fewer steps along each direction give another
//   occlusion;
// - SSAO MaximumAccumulatedFrames: temporal accumulation stops counting at
//   it;
// - motion blur BlurNonOpaqueProps: the blur runs after the translucent
//   props (the report's order) and smears them;
// - anti-aliasing MaximumMovingHistoryFrames: moving pixels only, so a
//   still scene draws the same picture with any value and a moving one
//   does not.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkProperty.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace
{
// Move the camera sideways by `distance` (world units), looking the same way.
void Pan(vtkCamera* camera, double distance)
{
  double direction[3], up[3], right[3], position[3], focal[3];
  camera->GetDirectionOfProjection(direction);
  camera->GetViewUp(up);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  for (int i = 0; i < 3; ++i)
  {
    position[i] += distance * right[i];
    focal[i] += distance * right[i];
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
}
}

int TestEffectOptions(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
  scene.Isosurface->GetProperty()->SetSpecular(0.8);
  scene.Isosurface->GetProperty()->SetSpecularPower(20.0);
  window->Render(); // VTK's own frame first: the camera and light settle
  vtkCamera* camera = renderer->GetActiveCamera();

  // A fresh pipeline, set up, rendered `frames` times (with `between`
  // before each but the first), captured and released.
  auto picture = [&](const std::function<void(vtkDeferredPipeline*)>& setup, int frames,
                   const std::function<void()>& between = nullptr)
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    setup(pipeline);
    renderer->SetPass(pipeline);
    for (int frame = 0; frame < frames; ++frame)
    {
      if (frame > 0 && between)
      {
        between();
      }
      window->Render();
    }
    std::vector<unsigned char> image = vtkDeferredLightingTest::Capture(window);
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
    return image;
  };

  // DarkenWholeColor.
  {
    const auto ambientDiffuse = picture([](vtkDeferredPipeline* p) { p->SSAOOn(); }, 1);
    const auto whole = picture(
      [](vtkDeferredPipeline* p)
      {
        p->SSAOOn();
        p->GetSSAOPass()->DarkenWholeColorOn();
      },
      1);
    int lighter = 0;
    for (size_t i = 0; i < whole.size(); ++i)
    {
      lighter += whole[i] > ambientDiffuse[i] + 1 ? 1 : 0;
    }
    const int darker = vtkDeferredLightingTest::CountDarker(whole, ambientDiffuse);
    std::printf("DarkenWholeColor: %d values darker by more than 4/255, %d lighter by more than "
                "1/255, than ambient and diffuse darkened\n",
      darker, lighter);
    check(lighter == 0, "DarkenWholeColor: nowhere lighter");
    check(darker > 100, "DarkenWholeColor: the specular light darkens too");
  }

  // RadiusRelativeToScene off.
  {
    double worldRadius = 0.0;
    const auto relative = picture([](vtkDeferredPipeline* p) { p->SSAOOn(); }, 1);
    {
      vtkNew<vtkDeferredPipeline> probe;
      probe->SetMaximumForwardLights(0);
      probe->SSAOOn();
      renderer->SetPass(probe);
      window->Render();
      worldRadius = probe->GetSSAOPass()->GetWorldRadius();
      renderer->SetPass(nullptr);
      probe->ReleaseGraphicsResources(window);
    }
    const auto absolute = picture(
      [&](vtkDeferredPipeline* p)
      {
        p->SSAOOn();
        p->GetSSAOPass()->RadiusRelativeToSceneOff();
        p->GetSSAOPass()->SetRadius(worldRadius);
      },
      1);
    const auto wider = picture(
      [&](vtkDeferredPipeline* p)
      {
        p->SSAOOn();
        p->GetSSAOPass()->RadiusRelativeToSceneOff();
        p->GetSSAOPass()->SetRadius(3.0 * worldRadius);
      },
      1);
    int differing = 0;
    const int same = vtkMotionBlurTest::MaxDifference(relative, absolute);
    const int widerWorst = vtkMotionBlurTest::MaxDifference(relative, wider, &differing);
    std::printf("RadiusRelativeToScene off: the relative radius's world value (%g) given "
                "absolutely: max %d/255 apart; three times it: max %d/255, %d values\n",
      worldRadius, same, widerWorst, differing);
    check(worldRadius > 0.0, "a relative radius has a world value");
    check(same == 0, "RadiusRelativeToScene off: the same world radius, the same picture");
    check(widerWorst > 8 && differing > 100, "RadiusRelativeToScene off: the radius is used");
  }

  // RadiusRelativeToScene off: the world radius is the radius.
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->SSAOOn();
    pipeline->GetSSAOPass()->RadiusRelativeToSceneOff();
    pipeline->GetSSAOPass()->SetRadius(0.75);
    renderer->SetPass(pipeline);
    window->Render();
    check(pipeline->GetSSAOPass()->GetWorldRadius() == 0.75,
      "RadiusRelativeToScene off: the world radius is the radius");
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }

  // NumberOfSteps.
  {
    std::vector<float> occlusion[2];
    const int steps[2] = { 1, 12 };
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->SetMaximumForwardLights(0);
      pipeline->SSAOOn();
      pipeline->GetSSAOPass()->SetNumberOfSteps(steps[k]);
      renderer->SetPass(pipeline);
      window->Render();
      occlusion[k] = vtkDeferredLightingTest::ReadVisibility(pipeline->GetSSAOPass());
      renderer->SetPass(nullptr);
      pipeline->ReleaseGraphicsResources(window);
    }
    double sum = 0.0;
    for (size_t i = 0; i < occlusion[0].size() && i < occlusion[1].size(); ++i)
    {
      sum += std::abs(occlusion[0][i] - occlusion[1][i]);
    }
    const double mean = occlusion[0].empty() ? 0.0 : sum / occlusion[0].size();
    std::printf("NumberOfSteps 1 against 12: mean visibility difference %.4f\n", mean);
    check(!occlusion[0].empty() && occlusion[0].size() == occlusion[1].size(),
      "NumberOfSteps: both occlusions read");
    check(mean > 0.002, "NumberOfSteps: fewer steps, another occlusion");
  }

  // MaximumAccumulatedFrames.
  for (int maximum : { 4, 16 })
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->SSAOOn();
    pipeline->GetSSAOPass()->TemporalAccumulationOn();
    pipeline->GetSSAOPass()->SetMaximumAccumulatedFrames(maximum);
    renderer->SetPass(pipeline);
    for (int frame = 0; frame < 10; ++frame)
    {
      window->Render();
    }
    const int accumulated = pipeline->GetSSAOPass()->GetNumberOfAccumulatedFrames();
    std::printf("MaximumAccumulatedFrames %d: %d frames accumulated after 10 still ones\n", maximum,
      accumulated);
    check(accumulated == std::min(maximum, 10),
      "MaximumAccumulatedFrames: accumulation stops counting at it");
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }

  // BlurNonOpaqueProps: a translucent cube, the camera turning.
  scene.Cube->GetProperty()->SetOpacity(0.5);
  {
    std::vector<unsigned char> images[2];
    int blurIndex[2] = { -1, -1 };
    int translucentIndex[2] = { -1, -1 };
    for (int on = 0; on < 2; ++on)
    {
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->MotionBlurOn();
      pipeline->GetMotionBlurPass()->SetBlurNonOpaqueProps(on == 1);
      renderer->SetPass(pipeline);
      window->Render();
      Pan(camera, 1.5); // everything moves on screen, the same way
      window->Render();
      images[on] = vtkDeferredLightingTest::Capture(window);
      vtkDeferredFrameReport* report = pipeline->GetFrameReport();
      blurIndex[on] = report->FindStage("Motion blur");
      translucentIndex[on] = report->FindStage("Translucent");
      check(report->GetStageRan(blurIndex[on]) && report->GetStageRan(translucentIndex[on]),
        "BlurNonOpaqueProps: the blur and the translucent props ran");
      Pan(camera, -1.5);
      renderer->SetPass(nullptr);
      pipeline->ReleaseGraphicsResources(window);
    }
    int differing = 0;
    const int worst = vtkMotionBlurTest::MaxDifference(images[0], images[1], &differing);
    std::printf("BlurNonOpaqueProps: blur stage %d then %d (translucent %d then %d); off against "
                "on: max %d/255, %d values\n",
      blurIndex[0], blurIndex[1], translucentIndex[0], translucentIndex[1], worst, differing);
    check(blurIndex[0] < translucentIndex[0], "BlurNonOpaqueProps off: the blur before them");
    check(blurIndex[1] > translucentIndex[1], "BlurNonOpaqueProps on: the blur after them");
    check(worst > 8 && differing > 100, "BlurNonOpaqueProps on: the translucent cube is smeared");
  }
  scene.Cube->GetProperty()->SetOpacity(1.0);

  // MaximumMovingHistoryFrames: still frames, then a turning camera.
  {
    auto antiAliased = [&](int moving, bool turn)
    {
      return picture(
        [&](vtkDeferredPipeline* p)
        {
          p->AntiAliasingOn();
          p->GetTemporalAntiAliasing()->SetMaximumMovingHistoryFrames(moving);
        },
        10, turn ? std::function<void()>([&]() { camera->Azimuth(1.5); }) : nullptr);
    };
    const auto stillOne = antiAliased(1, false);
    const auto stillEight = antiAliased(8, false);
    const auto movingOne = antiAliased(1, true);
    camera->Azimuth(-13.5);
    const auto movingEight = antiAliased(8, true);
    camera->Azimuth(-13.5);
    int differing = 0;
    const int still = vtkMotionBlurTest::MaxDifference(stillOne, stillEight);
    const int moving = vtkMotionBlurTest::MaxDifference(movingOne, movingEight, &differing);
    std::printf("MaximumMovingHistoryFrames 1 against 8: still scene max %d/255; turning camera "
                "max %d/255, %d values\n",
      still, moving, differing);
    check(still == 0, "MaximumMovingHistoryFrames: still pixels do not see it");
    check(moving > 4 && differing > 100, "MaximumMovingHistoryFrames: moving pixels do");
  }
  return check.ExitCode();
}
