// Misuse of the pipeline: one pipeline on several renderers, effects (and a
// prop's translucency) toggled between frames, ReleaseGraphicsResources() then more frames, a 1x1
// window, renderer->SetPass() switching between the pipeline and other
// passes. No crash, no GL error, no error or warning printed, and the same
// picture as a fresh pipeline.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkDeferredTestOutput.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"

#include <string>

namespace
{
using vtkDeferredTest::GLErrors;

void Configure(vtkDeferredPipeline* pipeline)
{
  pipeline->SSAOOn();
  pipeline->MotionBlurOn();
  pipeline->GetSSAOPass()->SetRadius(0.08);
}

// Two frames of a fresh pipeline (the picture everything is compared with).
std::vector<unsigned char> Fresh(vtkRenderWindow* window, vtkRenderer* renderer)
{
  vtkNew<vtkDeferredPipeline> fresh;
  Configure(fresh);
  renderer->SetPass(fresh);
  window->Render();
  window->Render();
  std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(window);
  fresh->ReleaseGraphicsResources(window);
  renderer->SetPass(nullptr);
  return picture;
}
}

int TestDeferredPipelineBadInput(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);
  int glErrors = 0;

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);
  window->Render(); // VTK's own frame first: the camera and light settle
  const std::vector<unsigned char> reference = Fresh(window, renderer);
  glErrors += GLErrors(window);

  vtkNew<vtkDeferredPipeline> pipeline;
  Configure(pipeline);
  renderer->SetPass(pipeline);

  // Effects toggled at every frame, while the scene moves now and then.
  for (int frame = 0; frame < 16; ++frame)
  {
    pipeline->SetLighting((frame & 1) == 0);
    pipeline->SetSSAO((frame & 2) != 0);
    pipeline->SetMotionBlur((frame & 4) != 0);
    pipeline->SetMaximumForwardLights(frame & 8 ? 0 : 1);
    if (frame % 3 == 0)
    {
      scene.Isosurface->RotateZ(frame % 2 ? 5.0 : -5.0);
    }
    scene.Cube->GetProperty()->SetOpacity(frame % 4 == 1 ? 0.5 : 1.0); // translucent now and then
    window->Render();
    glErrors += GLErrors(window);
  }
  scene.Isosurface->SetOrientation(0, 0, 0);
  scene.Cube->GetProperty()->SetOpacity(1.0);
  pipeline->SetLighting(true);
  pipeline->SetMaximumForwardLights(1);
  Configure(pipeline);
  window->Render();
  window->Render();
  const std::vector<unsigned char> fresh = Fresh(window, renderer);
  check(vtkMotionBlurTest::MaxDifference(fresh, reference) == 0,
    "the scene put back: a fresh pipeline draws the picture of the one before the toggling");
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  check(vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), fresh) == 0,
    "after toggling effects: the picture of a fresh pipeline");

  // Release, then render again.
  pipeline->ReleaseGraphicsResources(window);
  window->Render();
  window->Render();
  check(vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), fresh) == 0,
    "after ReleaseGraphicsResources: the same picture");
  glErrors += GLErrors(window);

  // A 1x1 window and back.
  window->SetSize(1, 1);
  window->Render();
  window->Render();
  glErrors += GLErrors(window);
  window->SetSize(200, 150);
  window->Render();
  window->Render();
  check(vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), fresh) == 0,
    "after a 1x1 window: the same picture");

  // Other passes in between.
  vtkNew<vtkRenderStepsPass> steps;
  renderer->SetPass(steps);
  window->Render();
  renderer->SetPass(nullptr);
  window->Render();
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  check(vtkMotionBlurTest::MaxDifference(vtkDeferredLightingTest::Capture(window), fresh) == 0,
    "after other passes: the same picture");
  glErrors += GLErrors(window);
  pipeline->ReleaseGraphicsResources(window);
  steps->ReleaseGraphicsResources(window);
  renderer->SetPass(nullptr);

  // One pipeline on two renderers with different cameras: each keeps its
  // own G-buffer and motion tracker, so neither sees the other's camera as
  // motion (no spurious blur) and each looks as with a pipeline of its own.
  {
    vtkNew<vtkRenderer> left;
    vtkNew<vtkRenderer> right;
    left->SetViewport(0, 0, 0.5, 1);
    right->SetViewport(0.5, 0, 1, 1);
    auto twin = vtkGBufferTest::MakeWindow(left, 300, 150);
    twin->AddRenderer(right);
    vtkDeferredDemo::AddScene(left);
    vtkDeferredDemo::AddScene(right);
    right->GetActiveCamera()->Azimuth(40.0);
    right->ResetCameraClippingRange();
    vtkNew<vtkDeferredPipeline> separateLeft;
    vtkNew<vtkDeferredPipeline> separateRight;
    Configure(separateLeft);
    Configure(separateRight);
    left->SetPass(separateLeft);
    right->SetPass(separateRight);
    twin->Render();
    twin->Render();
    const std::vector<unsigned char> separate = vtkDeferredLightingTest::Capture(twin);
    Configure(pipeline);
    left->SetPass(pipeline);
    right->SetPass(pipeline);
    twin->Render();
    twin->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(!report->GetStageRan(report->FindStage("Motion blur")),
      "two renderers' cameras are not motion");
    int differing = 0;
    const int worst = vtkMotionBlurTest::MaxDifference(
      vtkDeferredLightingTest::Capture(twin), separate, &differing);
    std::printf("shared pipeline vs one per renderer: max %d/255, %d values\n", worst, differing);
    check(worst == 0, "a shared pipeline draws what one pipeline per renderer does");
    glErrors += GLErrors(twin);
    pipeline->ReleaseGraphicsResources(twin);
    separateLeft->ReleaseGraphicsResources(twin);
    separateRight->ReleaseGraphicsResources(twin);
  }

  std::printf("GL errors: %d, messages printed: %d\n", glErrors, output->Errors + output->Warnings);
  check(glErrors == 0, "no GL error");
  check(output->Errors + output->Warnings == 0, "no error or warning printed");
  return check.ExitCode();
}
