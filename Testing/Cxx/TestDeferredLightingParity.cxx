// Deferred lighting against VTK's own forward rendering of the same scene at
// the same size: mean absolute difference at most 0.05/255 and maximum at
// most 1/255 per channel over covered pixels (the whole frame within 1/255
// too), for one light of each kind, mixed lights, lighting off, scalar
// colours and textures (the demo scene has scalar colouring, a texture, a
// two-sided surface, lines and an unlit cube): the README's bounds. Then
// the forward shortcut (one light, no effect: VTK's own shaders) against
// SetPass(nullptr): 0/255 apart. Each scene is checked to the same bounds
// twice: through vtkDeferredLightingPass and through vtkDeferredPipeline's
// deferred path (SetMaximumForwardLights(0): deferred with every light).
//
// In VTK's default window (ctest's -DefaultWindow run) VTK's frame is
// multisampled, which the G-buffer is not: the pipeline, lit deferred,
// finishes its first frame with one jittered subframe at each of the
// window's sample positions and one at the pixel's centre (automatic
// anti-aliasing). The goal for one Render() is a whole-frame mean within
// 0.5/255 of VTK's frame (edges included, so no maximum); it is met on the
// gears (TestMultisampledWindow) and missed on this scene, 0.70-1.02/255
// (2026-12; 0.60-0.94/255 without the centre's subframe): VTK's samples
// share one texture fetch and one shading per pixel, where each subframe samples the checkered floor's texture anew
// (its squares' edges are smooth, VTK's are not), and multisampling draws
// lines as rectangles, where single-sampled subframes draw them with the
// diamond rule. This run guards what it reaches, 1.1/255 on the first frame.
// The still frames after it go on with the jitter sequence, which
// averages the whole pixel (closer to 64x supersampling:
// TestTemporalAntiAliasing-DefaultWindow): after 16 frames the mean is
// guarded at 1.5/255 (0.81-1.21/255 measured).
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkMotionBlurTestUtilities.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPropCollection.h"

namespace
{
vtkSmartPointer<vtkLight> MakeLight(int type, bool positional, double r, double g, double b)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightType(type);
  light->SetPositional(positional);
  light->SetColor(r, g, b);
  return light;
}
}

int TestDeferredLightingParity(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 200);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
  vtkNew<vtkDeferredLightingPass> lighting;

  auto run = [&](const char* label)
  {
    if (vtkGBufferTest::InDefaultWindow())
    {
      renderer->SetPass(nullptr);
      window->Render();
      const std::vector<unsigned char> forward = vtkDeferredLightingTest::Capture(window);
      vtkNew<vtkDeferredPipeline> pipeline;
      pipeline->SetMaximumForwardLights(0); // lit deferred
      renderer->SetPass(pipeline);
      auto meanFromForward = [&]()
      {
        const std::vector<unsigned char> deferred = vtkDeferredLightingTest::Capture(window);
        double sum = 0.0;
        for (size_t k = 0; k < forward.size(); ++k)
        {
          sum += std::abs(int(forward[k]) - int(deferred[k]));
        }
        return sum / forward.size();
      };
      window->Render();
      const double first = meanFromForward();
      for (int frame = 1; frame < 16; ++frame)
      {
        window->Render();
      }
      const double mean = meanFromForward();
      std::printf("%-28s default window (%d samples), frame mean: first frame %.3f/255, after "
                  "16 frames %.3f/255\n",
        label, window->GetMultiSamples(), first, mean);
      check(pipeline->GetAntiAliasingApplied(), (std::string(label) + ": anti-aliased").c_str());
      check(first <= 1.1,
        (std::string(label) + ": first frame mean <= 1.1/255 (the goal, 0.5/255, is missed here)")
          .c_str());
      check(mean <= 1.5, (std::string(label) + ": after 16 frames, mean <= 1.5/255").c_str());
      check(pipeline->GetGBufferPass()->GetNumberOfGBufferDraws() >= 5,
        (std::string(label) + ": props drawn into the G-buffer").c_str());
      renderer->SetPass(nullptr);
      pipeline->ReleaseGraphicsResources(window);
      return;
    }
    const vtkDeferredLightingTest::Difference d =
      vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, label);
    check(d.Covered > 10000, (std::string(label) + ": scene covers the view").c_str());
    check(d.Mean <= 0.05, (std::string(label) + ": mean difference <= 0.05/255").c_str());
    check(d.Max <= 1.0, (std::string(label) + ": max difference <= 1/255").c_str());
    check(d.FrameMax <= 1.0, (std::string(label) + ": whole frame within 1/255").c_str());
    // The picture must come from the G-buffer, not from a forward fallback.
    check(lighting->GetGBufferPass()->GetNumberOfGBufferDraws() >= 5,
      (std::string(label) + ": props drawn into the G-buffer").c_str());
    check(lighting->GetForwardProps()->GetNumberOfItems() == 0,
      (std::string(label) + ": no forward props").c_str());
    // The same bounds on the pipeline's deferred path, with every light.
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0); // lit deferred whatever the lights
    const std::string name = std::string(label) + " (pipeline)";
    const vtkDeferredLightingTest::Difference p = vtkDeferredLightingTest::CompareWithForward(
      window, renderer, pipeline, pipeline->GetGBufferPass(), name.c_str());
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Deferred lighting")),
      (name + ": lit deferred").c_str());
    check(p.Covered == d.Covered, (name + ": the same pixels covered").c_str());
    check(p.Mean <= 0.05, (name + ": mean difference <= 0.05/255").c_str());
    check(p.Max <= 1.0, (name + ": max difference <= 1/255").c_str());
    check(p.FrameMax <= 1.0, (name + ": whole frame within 1/255").c_str());
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  };

  // VTK's automatic headlight (light complexity 1).
  run("automatic headlight");

  // One light of each kind.
  renderer->RemoveAllLights();
  auto camera = MakeLight(VTK_LIGHT_TYPE_CAMERA_LIGHT, false, 1.0, 0.9, 0.8);
  camera->SetPosition(0.3, 0.5, 1.0);
  camera->SetFocalPoint(0, 0, 0);
  renderer->AddLight(camera);
  run("camera light");

  renderer->RemoveAllLights();
  auto sun = MakeLight(VTK_LIGHT_TYPE_SCENE_LIGHT, false, 1.0, 1.0, 0.9);
  sun->SetPosition(-20, -30, 40);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetIntensity(0.9);
  renderer->AddLight(sun);
  run("scene directional");

  renderer->RemoveAllLights();
  auto bulb = MakeLight(VTK_LIGHT_TYPE_SCENE_LIGHT, true, 1.0, 0.8, 0.6);
  bulb->SetPosition(5, -8, 14);
  bulb->SetFocalPoint(0, 0, 0);
  bulb->SetConeAngle(180.0);
  bulb->SetAttenuationValues(0.5, 0.01, 0.002);
  renderer->AddLight(bulb);
  run("positional, attenuated");

  renderer->RemoveAllLights();
  auto spot = MakeLight(VTK_LIGHT_TYPE_SCENE_LIGHT, true, 0.9, 0.9, 1.0);
  spot->SetPosition(-6, 6, 30);
  spot->SetFocalPoint(0, 0, -5);
  spot->SetConeAngle(25.0);
  spot->SetExponent(4.0);
  renderer->AddLight(spot);
  run("spot light");

  // Mixed: headlight, coloured scene lights, positional, spot, one off.
  renderer->RemoveAllLights();
  auto head = MakeLight(VTK_LIGHT_TYPE_HEADLIGHT, false, 1, 1, 1);
  head->SetIntensity(0.4);
  renderer->AddLight(head);
  auto red = MakeLight(VTK_LIGHT_TYPE_SCENE_LIGHT, false, 1.0, 0.2, 0.2);
  red->SetPosition(30, 0, 10);
  red->SetIntensity(0.6);
  renderer->AddLight(red);
  auto off = MakeLight(VTK_LIGHT_TYPE_SCENE_LIGHT, false, 0, 1, 0);
  off->SwitchOff();
  renderer->AddLight(off);
  renderer->AddLight(bulb);
  renderer->AddLight(spot);
  run("mixed lights");

  // A PBR actor is held pre-lit: VTK's own shader lights it into the G-buffer.
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(-8, -12, 0);
  ball->SetRadius(4);
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(ball->GetOutputPort());
  vtkNew<vtkActor> pbr;
  pbr->SetMapper(ballMapper);
  pbr->GetProperty()->SetInterpolationToPBR();
  pbr->GetProperty()->SetMetallic(0.5);
  pbr->GetProperty()->SetRoughness(0.4);
  renderer->AddActor(pbr);
  run("mixed lights + PBR actor");
  check(lighting->GetForwardProps()->IsItemPresent(pbr) == 0, "the PBR actor is held");

  // Lighting off on every actor.
  renderer->RemoveActor(pbr);
  for (vtkActor* actor : { scene.Isosurface.Get(), scene.Ground.Get(), scene.OpenSphere.Get(),
         scene.Outline.Get(), scene.Cube.Get() })
  {
    actor->GetProperty()->LightingOff();
  }
  run("lighting off");

  lighting->ReleaseGraphicsResources(window);

  // The forward shortcut: lighting on, no effect, one light (the default
  // MaximumForwardLights): VTK's own frame, to the value.
  for (vtkActor* actor : { scene.Isosurface.Get(), scene.Ground.Get(), scene.OpenSphere.Get(),
         scene.Outline.Get(), scene.Cube.Get() })
  {
    actor->GetProperty()->LightingOn();
  }
  renderer->RemoveAllLights();
  renderer->SetPass(nullptr);
  window->Render();
  const std::vector<unsigned char> own = vtkDeferredLightingTest::Capture(window);
  vtkNew<vtkDeferredPipeline> shortcut;
  renderer->SetPass(shortcut);
  window->Render();
  const std::vector<unsigned char> viaPipeline = vtkDeferredLightingTest::Capture(window);
  int differing = 0;
  const int worst = vtkMotionBlurTest::MaxDifference(own, viaPipeline, &differing);
  vtkDeferredFrameReport* report = shortcut->GetFrameReport();
  const int deferredStage = report->FindStage("Deferred lighting");
  std::printf("forward shortcut against SetPass(nullptr): max %d/255, %d values differ (%s)\n",
    worst, differing, report->GetStageReason(deferredStage));
  check(worst == 0, "the forward shortcut is VTK's own frame: 0/255 apart");
  check(!report->GetStageRan(deferredStage) &&
      std::string(report->GetStageReason(deferredStage)) == "1 light: forward shading is cheaper",
    "and the report says it lit forward, and why");
  renderer->SetPass(nullptr);
  shortcut->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
