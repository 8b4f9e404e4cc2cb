// Light lists culled by depth, on the GPU's own depths: each culling's
// picture against every light at every pixel (tile size 0) on stiff cases,
// a light whose range covers the scene and the eye, one of zero range, one
// behind the camera, one inside a ball, 60 small ranged lights over a
// slanted floor with background around it, through a perspective and a
// parallel projection, 1e7 away from the origin, and in a 1x1 window. The
// pictures agree within the range cut's bound (3/255 at most, as
// TestDeferredLightingManyLights), no covered pixel is black (the props
// have an ambient term), and depth culling loops over fewer lights a pixel
// than screen tiles.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkLight.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkSphereSource.h"

#include <cstring>

namespace
{
struct Result
{
  double Max = 0.0;
  double Mean = 0.0;
  int Black = 0;
  double LightsPerPixel = 0.0;
};

Result Compare(vtkRenderWindow* window, vtkDeferredLightingPass* lighting, int culling)
{
  Result result;
  lighting->SetTileSize(8);
  lighting->SetLightCulling(culling);
  window->Render();
  const std::vector<unsigned char> culled = vtkDeferredLightingTest::Capture(window);
  result.LightsPerPixel = lighting->GetMeanLightsPerPixel();
  vtkGBufferTest::ForEachCovered(lighting->GetGBufferPass(), [&](int, int, vtkIdType k) {
    result.Black += (culled[3 * k] == 0 && culled[3 * k + 1] == 0 && culled[3 * k + 2] == 0);
  });
  lighting->SetTileSize(0);
  window->Render();
  const std::vector<unsigned char> everywhere = vtkDeferredLightingTest::Capture(window);
  for (size_t i = 0; i < culled.size(); ++i)
  {
    const double d = std::abs(double(culled[i]) - double(everywhere[i]));
    result.Max = std::max(result.Max, d);
    result.Mean += d / culled.size();
  }
  return result;
}
}

int TestDeferredLightingCulling(int, char*[])
{
  vtkGBufferTest::Checker check;
  const char* names[4] = { "screen tiles", "tile depth bounds", "tile depth mask", "clusters" };
  for (int scene = 0; scene < 4; ++scene)
  {
    const bool parallel = scene == 1;
    const double offset = scene == 2 ? 1e7 : 0.0;
    const bool tiny = scene == 3;
    const char* sceneName[4] = { "perspective", "parallel", "1e7 offset", "1x1 window" };
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.1, 0.1, 0.2);
    auto window = vtkGBufferTest::MakeWindow(renderer, tiny ? 1 : 200, tiny ? 1 : 150);
    auto floor = vtkGBufferTest::MakeSquare(0, 0, 0, 10.0, renderer);
    floor->GetProperty()->SetAmbient(0.15);
    floor->GetProperty()->SetSpecular(0.4);
    floor->GetProperty()->SetSpecularPower(20);
    vtkNew<vtkSphereSource> ballSource;
    ballSource->SetCenter(1.0, 1.0, 1.0);
    ballSource->SetRadius(1.0);
    ballSource->SetThetaResolution(32);
    ballSource->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ballSource->GetOutputPort());
    vtkNew<vtkActor> ball;
    ball->SetMapper(ballMapper);
    ball->GetProperty()->SetAmbient(0.15);
    renderer->AddActor(ball);
    floor->AddPosition(offset, 0, 0);
    ball->AddPosition(offset, 0, 0);

    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(offset, -12.0, 8.0);
    camera->SetFocalPoint(offset, 0, 0);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(40);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(5.0);
    camera->SetClippingRange(2.0, 40.0);

    renderer->RemoveAllLights();
    vtkNew<vtkLight> head;
    head->SetLightTypeToHeadlight();
    head->SetIntensity(0.3);
    renderer->AddLight(head);
    auto addLight = [&](double x, double y, double z, double a0, double a2)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetConeAngle(180);
      light->SetPosition(x + offset, y, z);
      light->SetAttenuationValues(a0, 0.0, a2);
      renderer->AddLight(light);
      return light.Get();
    };
    addLight(0, -2, 3, 1.0, 1e-4)->SetIntensity(0.3); // its range covers the scene and the eye
    addLight(-2, 2, 1, 2000.0, 0.0);                   // zero range: negligible everywhere
    addLight(0, -16, 11, 0.0, 40.0);                   // behind the camera
    addLight(1, 1, 1, 0.0, 40.0)->SetColor(1, 0.3, 0.3); // inside the ball
    vtkNew<vtkMinimalStandardRandomSequence> random;
    random->SetSeed(3);
    for (int i = 0; i < 60; ++i)
    {
      const double x = random->GetNextRangeValue(-5, 5);
      const double y = random->GetNextRangeValue(-5, 5);
      const double z = random->GetNextRangeValue(0.2, 1.2);
      vtkLight* light = addLight(x, y, z, 0.0, 200.0);
      double rgb[3];
      vtkMath::HSVToRGB(random->GetNextRangeValue(0, 1), 0.7, 1.0, rgb, rgb + 1, rgb + 2);
      light->SetColor(rgb);
    }

    vtkNew<vtkDeferredLightingPass> lighting;
    renderer->SetPass(lighting);
    double screen = 0.0;
    for (int culling = 0; culling < 4; ++culling)
    {
      const Result r = Compare(window, lighting, culling);
      std::printf("%-11s %-18s lights a pixel %6.2f, against every light everywhere: max "
                  "%g/255, mean %.3f/255, black %d\n",
        sceneName[scene], names[culling], r.LightsPerPixel, r.Max, r.Mean, r.Black);
      const std::string what = std::string(sceneName[scene]) + ", " + names[culling];
      check(r.Max <= 3.0 && r.Mean <= 0.5,
        (what + ": the picture of every light everywhere").c_str());
      check(r.Black == 0, (what + ": no black covered pixel").c_str());
      if (culling == 0)
      {
        screen = r.LightsPerPixel;
      }
      else if (!tiny && offset == 0.0)
      {
        check(r.LightsPerPixel < screen,
          (what + ": fewer lights a pixel than screen tiles").c_str());
      }
      check(r.LightsPerPixel >= 1.0, (what + ": the headlight reaches every pixel").c_str());
    }
    lighting->SetTileSize(8);
    lighting->SetLightCullingToTileDepthBounds();
    window->Render();
    const std::string summary = lighting->GetLightsSummary();
    std::printf("  %s\n", summary.c_str());
    check(summary.find("culled by tile depth bounds of 8 pixels") != std::string::npos &&
        summary.find("lights a covered pixel: mean") != std::string::npos,
      "the lights' summary says the culling and the lights a pixel");
    lighting->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
