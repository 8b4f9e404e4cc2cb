// The pipeline in the window users have: VTK's default window, which asks
// for multisampling (the tests elsewhere mostly set SetMultiSamples(0)).
// 1. Every stage, alone and together, on a scene with a forward prop (cube
//    axes, whose labels VTK draws itself), a volume, a translucent prop and
//    a text overlay, moving: no GL error in any frame. (Before, the forward
//    props' depth went through vtkTextureObject::CopyFromFrameBuffer, which
//    in a multisampled window blits into a 24-bit depth: GL_INVALID_OPERATION
//    every frame, and the forward props' depth was lost.)
// 2. Forward props and volumes composite as in VTK's frame: still cube axes
//    and a volume, over their pixels, within a mean of 2/255 of VTK's
//    multisampled frame. (Before, the lighting wrote the forward props'
//    depth into the window first: their own samples then failed the depth
//    test, labels half drawn, 17/255 off.)
// 3. The deferred frame honours the window's samples: temporal
//    anti-aliasing runs by itself (AutomaticAntiAliasing, said in the
//    report), and not in a single-sampled window. On the gears, after 16
//    still frames, its edge error against 64x supersampling is at most that
//    of VTK's own multisampled frame, and the lighting-only picture is
//    within a mean of 0.5/255 of VTK's multisampled frame.
#include "vtkDefaultWindowTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"
#include "vtkMotionBlurTestUtilities.h"
#include "vtkRealDataScenes.h"
#include "vtkReferenceAntiAliasing.h"

#include "vtkColorTransferFunction.h"
#include "vtkCubeAxesActor.h"
#include "vtkDeferredPipeline.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTextActor.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using vtkDefaultWindowTest::DefaultWindow;
using vtkDefaultWindowTest::EdgeRMSE;
using vtkDefaultWindowTest::MeanDifference255;

void EveryStage(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer, 300, 200);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  vtkNew<vtkActor> glass;
  glass->SetMapper(mapper);
  glass->GetProperty()->SetOpacity(0.4);
  glass->SetPosition(-0.8, 0.2, 0.3);
  glass->SetScale(0.5);
  renderer->AddActor(glass);
  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  axes->SetCamera(renderer->GetActiveCamera());
  renderer->AddViewProp(axes);
  vtkSmartPointer<vtkVolume> volume = vtkDeferredTest::WaveletVolume(0.4);
  volume->SetScale(0.03);
  volume->SetPosition(0.8, 0, 0);
  renderer->AddVolume(volume);
  vtkNew<vtkTextActor> text;
  text->SetInput("overlay");
  renderer->AddViewProp(text);
  renderer->ResetCamera();
  window->Render(); // VTK's own frame first
  std::printf("default window: %d samples\n", window->GetMultiSamples());
  check(window->GetMultiSamples() > 0, "VTK's default window is multisampled");
  check(vtkDeferredTest::GLErrors(window) == 0, "VTK's own frame: no GL error");

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  renderer->SetPass(pipeline);
  const char* names[] = { "deferred lighting", "SSAO", "motion blur", "anti-aliasing",
    "eye-dome lighting", "outlines", "forward lighting + SSAO + blur", "everything" };
  for (int config = 0; config < 8; ++config)
  {
    pipeline->SetSSAO(config == 1 || config >= 6);
    pipeline->SetMotionBlur(config == 2 || config >= 6);
    pipeline->SetAntiAliasing(config == 3 || config == 7);
    pipeline->SetEyeDomeLighting(config == 4 || config == 7);
    pipeline->SetOutlines(config == 5 || config == 7);
    pipeline->SetLighting(config != 6);
    int errors = 0;
    bool blurred = true;
    for (int frame = 0; frame < 3; ++frame)
    {
      actor->RotateY(6);
      volume->RotateY(6);
      volume->AddPosition(0, 0.02, 0);
      window->Render();
      errors += vtkDeferredTest::GLErrors(window);
      blurred = blurred && (frame == 0 || pipeline->GetMotionBlurApplied());
    }
    std::printf("%-32s GL errors %d, blur applied %d\n", names[config], errors,
      pipeline->GetMotionBlurApplied() ? 1 : 0);
    check(errors == 0, (std::string(names[config]) + ": no GL error in a default window").c_str());
    if (pipeline->GetMotionBlur())
    {
      check(blurred, (std::string(names[config]) + ": the moving frames are blurred").c_str());
    }
  }
  pipeline->ReleaseGraphicsResources(window);
}

void Edges(vtkGBufferTest::Checker& check)
{
  const int w = 320, h = 200;
  // The ground truth: VTK's forward frame supersampled 8 x 8, in a window
  // of one sample a pixel.
  vtkNew<vtkRenderer> truthRenderer;
  auto truthWindow = vtkGBufferTest::MakeWindow(truthRenderer, w, h);
  truthWindow->SetMultiSamples(0);
  vtkRealDataScenes::AddGears(truthRenderer, VTKDEFERRED_DATA_DIR);
  truthWindow->Render();
  const std::vector<float> aliased = vtkReferenceMotionBlur::Capture(truthWindow);
  const std::vector<float> truth =
    vtkReferenceAntiAliasing::Supersample(truthWindow, truthRenderer, 8);

  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer, w, h);
  vtkRealDataScenes::AddGears(renderer, VTKDEFERRED_DATA_DIR);
  window->Render();
  const std::vector<float> vtkFrame = vtkReferenceMotionBlur::Capture(window);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0); // lit deferred: the case the window's samples miss
  renderer->SetPass(pipeline);
  window->Render();
  const std::vector<float> first = vtkReferenceMotionBlur::Capture(window);
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const int aa = report->FindStage("Anti-aliasing");
  std::printf("anti-aliasing: ran %d, note '%s'\n", report->GetStageRan(aa) ? 1 : 0,
    report->GetStageNote(aa));
  check(report->GetStageRan(aa) && pipeline->GetAntiAliasingApplied(),
    "anti-aliasing runs by itself in a multisampled window");
  check(std::string(report->GetStageNote(aa)).find("automatic") == 0,
    "the report says it is automatic");
  check(std::string(report->GetStageNote(aa)).find("first frame finished") != std::string::npos,
    "the report says the first frame was finished");
  for (int frame = 1; frame < 16; ++frame)
  {
    window->Render();
  }
  const std::vector<float> converged = vtkReferenceMotionBlur::Capture(window);

  int edges = 0;
  const double vtkEdge = EdgeRMSE(vtkFrame, truth, aliased, &edges);
  const double firstEdge = EdgeRMSE(first, truth, aliased);
  const double convergedEdge = EdgeRMSE(converged, truth, aliased);
  std::printf("edge error against 64x supersampling over %d edge pixels (RMSE): VTK's %d-sample "
              "frame %.5f, one sample %.5f, the pipeline's first frame %.5f, after 16 still "
              "frames %.5f\n",
    edges, window->GetMultiSamples(), vtkEdge, EdgeRMSE(aliased, truth, aliased), firstEdge,
    convergedEdge);
  std::printf("whole frame (RMSE): VTK's %.4f, the pipeline's after 16 frames %.4f\n",
    vtkReferenceMotionBlur::RMSE(vtkFrame, truth), vtkReferenceMotionBlur::RMSE(converged, truth));
  check(edges > 500, "the gears have edges");
  check(firstEdge <= vtkEdge,
    "one Render(): the edges are as close to supersampling as VTK's multisampled frame");
  const double firstMean = MeanDifference255(first, vtkFrame);
  std::printf("one Render() against VTK's multisampled frame: mean %.3f/255\n", firstMean);
  check(firstMean <= 0.5, "one Render() is within a mean of 0.5/255 of VTK's multisampled frame");
  check(convergedEdge <= vtkEdge,
    "after 16 still frames the edges are as close to supersampling as VTK's multisampled frame");
  const double mean = MeanDifference255(converged, vtkFrame);
  std::printf("lighting only against VTK's multisampled frame: mean %.3f/255\n", mean);
  check(mean <= 0.5, "the lit picture is within a mean of 0.5/255 of VTK's multisampled frame");

  // Off when asked, and in a single-sampled window.
  pipeline->AutomaticAntiAliasingOff();
  window->Render();
  check(
    !report->GetStageRan(report->FindStage("Anti-aliasing")) && !pipeline->GetAntiAliasingApplied(),
    "AutomaticAntiAliasingOff() leaves it out");
  pipeline->AutomaticAntiAliasingOn();
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);
  truthRenderer->SetPass(pipeline);
  truthWindow->Render();
  const int i = report->FindStage("Anti-aliasing");
  std::printf("single-sampled window: anti-aliasing %s\n", report->GetStageReason(i));
  check(!report->GetStageRan(i) &&
      std::string(report->GetStageReason(i)) == "disabled (the window is single-sampled)",
    "not in a single-sampled window, and the report says why");
  pipeline->ReleaseGraphicsResources(truthWindow);
}

// A still scene with a forward prop (cube axes) and a volume: the
// pipeline's picture, once its anti-aliasing has converged, against VTK's
// own multisampled frame, over the pixels of the axes and of the volume.
void Composite(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer, 300, 200);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetPosition(-0.6, 0, 0);
  renderer->AddActor(actor);
  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(-1.2, 1.6, -0.6, 0.6, -0.6, 0.6);
  axes->SetCamera(renderer->GetActiveCamera());
  renderer->AddViewProp(axes);
  vtkSmartPointer<vtkVolume> volume = vtkDeferredTest::WaveletVolume(0.5);
  volume->SetScale(0.03);
  volume->SetPosition(0.8, 0, 0);
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();

  // Where the axes and the volume are: VTK's frame with and without them.
  window->Render();
  const std::vector<float> vtkFrame = vtkReferenceMotionBlur::Capture(window);
  axes->VisibilityOff();
  volume->VisibilityOff();
  window->Render();
  const std::vector<float> without = vtkReferenceMotionBlur::Capture(window);
  axes->VisibilityOn();
  volume->VisibilityOn();

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  renderer->SetPass(pipeline);
  for (int frame = 0; frame < 16; ++frame)
  {
    window->Render();
  }
  const std::vector<float> deferred = vtkReferenceMotionBlur::Capture(window);
  double sum = 0.0;
  int n = 0;
  for (size_t p = 0; p + 2 < vtkFrame.size(); p += 3)
  {
    bool theirs = false;
    for (int c = 0; c < 3; ++c)
    {
      theirs = theirs || std::abs(vtkFrame[p + c] - without[p + c]) > 2.f / 255.f;
    }
    if (theirs)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum += std::abs(vtkFrame[p + c] - deferred[p + c]);
      }
      ++n;
    }
  }
  const double mean = n ? 255.0 * sum / (3.0 * n) : 0.0;
  std::printf("axes and volume: %d pixels, mean %.2f/255 from VTK's multisampled frame; frame "
              "mean %.3f/255\n",
    n, mean, MeanDifference255(deferred, vtkFrame));
  check(n > 1000, "the axes and the volume cover pixels");
  check(mean <= 2.0, "the axes and the volume composite as in VTK's frame (mean <= 2/255)");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  pipeline->ReleaseGraphicsResources(window);
}
}

int TestMultisampledWindow(int, char*[])
{
  vtkGBufferTest::Checker check;
  EveryStage(check);
  Edges(check);
  Composite(check);
  return check.ExitCode();
}
