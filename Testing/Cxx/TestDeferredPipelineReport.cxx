// The pipeline's report and its leave-out decisions: the stages that run
// and the reasons of those left out on a static, a moving, a translucent
// scene and one with a volume and a 2D overlay; the G-buffer channels and
// the GPU memory follow the enabled stages (a disabled effect holds
// nothing, a static scene has no velocity); lighting forward where it is
// cheaper gives the deferred picture; stage times are measured.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointGaussianMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextActor.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <iostream>
#include <sstream>
#include <string>

namespace
{
bool Ran(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageRan(report->FindStage(stage));
}

std::string Reason(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageReason(report->FindStage(stage));
}

int Mask(std::initializer_list<int> channels)
{
  int mask = 0;
  for (int c : channels)
  {
    mask |= 1 << c;
  }
  return mask;
}
}

int TestDeferredPipelineReport(int, char*[])
{
  vtkGBufferTest::Checker check;
  const int w = 240;
  const int h = 160;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
  vtkDeferredDemo::Scene scene = vtkDeferredDemo::AddScene(renderer);

  // Static, then moving, with every effect on.
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    pipeline->MotionBlurOn();
    pipeline->StageTimingOn();
    renderer->SetPass(pipeline);
    window->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    report->Print(std::cout);
    check(report->GetNumberOfStages() == 14, "fourteen stages reported");
    // Printing leaves the caller's stream as it was (its timings and costs
    // are formatted apart): a number printed after it keeps its digits.
    {
      std::ostringstream stream;
      stream << 875.16 << " ";
      report->Print(stream);
      stream << 875.16;
      const std::string text = stream.str();
      check(text.substr(text.size() - 6) == "875.16" && text.rfind("e+") == std::string::npos,
        "Print() leaves the stream's flags and precision as they were");
    }
    check(Reason(pipeline, "Anti-aliasing") == "disabled (the window is single-sampled)",
      "anti-aliasing off: left out, and why");
    check(Reason(pipeline, "Subframes") == "one subframe a frame", "one subframe: no accumulation");
    check(Reason(pipeline, "Volume front") == "no volume with VTK's GPU ray-cast mapper",
      "no volume: no volume front");
    check(Ran(pipeline, "G-buffer") && Ran(pipeline, "SSAO") && Ran(pipeline, "Deferred lighting"),
      "G-buffer, SSAO and deferred lighting run");
    check(Reason(pipeline, "Motion blur") == "first frame: nothing to compare with",
      "first frame: no blur, and why");
    check(Reason(pipeline, "Forward lighting") == "deferred lighting draws the opaque props",
      "forward lighting left out, and why");
    check(Reason(pipeline, "Translucent") == "no translucent props", "no translucent stage");
    check(Reason(pipeline, "Volumes") == "no volumes", "no volume stage");
    check(Reason(pipeline, "Overlays") == "no 2D props", "no overlay stage");
    window->Render();
    check(Reason(pipeline, "Motion blur") == "nothing moved since the last frame",
      "static frame: no blur, and why");
    const int lit = Mask({ vtkGBufferPass::ALBEDO, vtkGBufferPass::NORMAL, vtkGBufferPass::DEPTH,
      vtkGBufferPass::MATERIAL });
    check(report->GetChannels() == lit, "static: the lighting channels, no velocity");
    const vtkTypeInt64 staticBytes = report->GetAllocatedBytes();
    // Counts: the G-buffer writes albedo (16), normal (4), view depth (4),
    // material (8) and depth (4) bytes a pixel; lighting is one pass that
    // reads them and the AO (2).
    const int gbufferStage = report->FindStage("G-buffer");
    const int lighting = report->FindStage("Deferred lighting");
    std::printf("G-buffer %g B written a pixel; lighting %d pass(es), %g B read\n",
      report->GetStageBytesWritten(gbufferStage), report->GetStageFullScreenPasses(lighting),
      report->GetStageBytesRead(lighting));
    check(report->GetStageFullScreenPasses(gbufferStage) == 0 &&
        report->GetStageBytesWritten(gbufferStage) == 36.0,
      "G-buffer: no full-screen pass, 36 bytes a pixel written");
    check(report->GetStageFullScreenPasses(lighting) == 1 &&
        report->GetStageBytesRead(lighting) >= 38.0,
      "lighting: one pass that reads the G-buffer and the AO");
    check(report->GetStageFullScreenPasses(report->FindStage("SSAO")) >= 1, "SSAO: counted");
    check(report->GetStageFullScreenPasses(report->FindStage("Motion blur")) == -1 &&
        report->GetStageBytesRead(report->FindStage("Motion blur")) == -1.0,
      "a stage left out has no counts");
    // Timing: each stage that ran has a time, the others -1.
    if (report->GetTimingAvailable())
    {
      bool timed = true;
      for (int i = 0; i < report->GetNumberOfStages(); ++i)
      {
        timed = timed &&
          (report->GetStageRan(i) ? report->GetStageMilliseconds(i) >= 0.0
                                  : report->GetStageMilliseconds(i) == -1.0);
      }
      check(timed && report->GetTotalMilliseconds() > 0.0, "stages that ran are timed");
    }
    else
    {
      std::printf("no GL timer queries: stage times are -1\n");
    }

    scene.Isosurface->RotateZ(10.0);
    window->Render();
    report = pipeline->GetFrameReport();
    check(Ran(pipeline, "Motion blur"), "moving: motion blur runs");
    check(report->GetChannels() == (lit | Mask({ vtkGBufferPass::VELOCITY })),
      "moving: velocity is added");
    check(report->GetStageBytesWritten(report->FindStage("G-buffer")) == 44.0,
      "moving: every channel, 44 bytes a pixel written");
    check(report->GetStageFullScreenPasses(report->FindStage("Motion blur")) >= 1,
      "motion blur: counted");
    const vtkTypeInt64 movingBytes = report->GetAllocatedBytes();
    std::printf("bytes: static %lld, moving %lld\n", static_cast<long long>(staticBytes),
      static_cast<long long>(movingBytes));
    check(movingBytes >= staticBytes + 8LL * w * h, "moving: velocity and blur targets allocated");
    for (int frame = 0; frame < 8; ++frame)
    {
      window->Render();
    }
    check(report->GetChannels() == lit && report->GetAllocatedBytes() == staticBytes,
      "still again for 8 frames: velocity and blur targets released");
    check(std::string(report->GetStageNote(gbufferStage)).empty(),
      "the ground's ambient term keeps the ambient target");

    // Without an ambient term anywhere (VTK's default) the ambient target is
    // left out, and the report says so: 28 bytes a pixel, 36 moving.
    scene.Ground->GetProperty()->SetAmbient(0.0);
    window->Render();
    check(report->GetStageBytesWritten(gbufferStage) == 28.0 &&
        std::string(report->GetStageNote(gbufferStage)) ==
          "ambient colour left out: no prop has an ambient term",
      "no ambient term: 28 bytes a pixel written, and the report says why");
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    check(report->GetStageBytesWritten(gbufferStage) == 36.0, "moving without it: 36 bytes");
    scene.Ground->GetProperty()->SetAmbient(0.1);
    for (int frame = 0; frame < 9; ++frame)
    {
      window->Render();
    }
    check(report->GetStageBytesWritten(gbufferStage) == 36.0 &&
        report->GetAllocatedBytes() == staticBytes,
      "the ambient term back: its target too");

    // A disabled effect holds nothing.
    pipeline->SSAOOff();
    pipeline->SetMaximumForwardLights(0);
    window->Render();
    check(!Ran(pipeline, "SSAO") && Reason(pipeline, "SSAO") == "disabled", "SSAO disabled");
    check(pipeline->GetSSAOPass()->GetAllocatedBytes() == 0, "a disabled SSAO holds no memory");
    check(report->GetAllocatedBytes() < staticBytes, "turning SSAO off frees its targets");
    pipeline->MotionBlurOff();
    window->Render();
    check(Reason(pipeline, "Motion blur") == "disabled", "motion blur disabled, and why");
    pipeline->ReleaseGraphicsResources(window);
  }

  // Channels follow the stages.
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    renderer->SetPass(pipeline);
    window->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    report->Print(std::cout);
    check(Reason(pipeline, "Deferred lighting") == "1 light: forward shading is cheaper",
      "one light: lit forward, and why");
    check(Reason(pipeline, "G-buffer") == "no running stage reads it", "no G-buffer, and why");
    check(report->GetChannels() == 0 && report->GetAllocatedBytes() == 0,
      "lighting only with one light: no G-buffer, no memory");
    bool untimed = !report->GetTimingAvailable();
    for (int i = 0; i < report->GetNumberOfStages(); ++i)
    {
      untimed = untimed && report->GetStageMilliseconds(i) == -1.0;
    }
    check(untimed, "stage timing off (the default): no times");
    const std::vector<unsigned char> forward = vtkDeferredLightingTest::Capture(window);
    pipeline->SetMaximumForwardLights(0);
    window->Render();
    check(Ran(pipeline, "Deferred lighting"), "MaximumForwardLights 0: deferred");
    const std::vector<unsigned char> deferred = vtkDeferredLightingTest::Capture(window);
    int differing = 0;
    const int worst = vtkMotionBlurTest::MaxDifference(forward, deferred, &differing);
    std::printf("forward shortcut vs deferred: max %d/255, %d values differ\n", worst, differing);
    check(worst <= 1, "lighting forward gives the deferred picture (within 1/255)");

    pipeline->LightingOff();
    pipeline->SSAOOn();
    window->Render();
    check(report->GetChannels() ==
        Mask({ vtkGBufferPass::NORMAL, vtkGBufferPass::DEPTH, vtkGBufferPass::MATERIAL }),
      "SSAO over forward lighting: normals, depth and the material's unlit mark only");
    check(Reason(pipeline, "Deferred lighting") == "disabled: VTK's forward lighting",
      "lighting off, and why");
    pipeline->AntiAliasingOn();
    window->Render();
    check(Reason(pipeline, "Anti-aliasing") == "needs deferred lighting (the jitter)",
      "anti-aliasing over forward lighting: left out, and why");
    check(pipeline->GetTemporalAntiAliasing()->GetAllocatedBytes() == 0, "and holds nothing");
    pipeline->AntiAliasingOff();
    const vtkTypeInt64 expected = static_cast<vtkTypeInt64>(w) * h * (4 + 4 + 8 + 4) +
      pipeline->GetSSAOPass()->GetAllocatedBytes();
    check(report->GetAllocatedBytes() == expected,
      "bytes: normal, view depth, material, depth and AO targets");
    pipeline->SSAOOff();
    pipeline->MotionBlurOn();
    window->Render();
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    check(Ran(pipeline, "Motion blur") && !Ran(pipeline, "SSAO"), "blur alone runs");
    check(report->GetChannels() == Mask({ vtkGBufferPass::DEPTH, vtkGBufferPass::VELOCITY }),
      "blur over forward lighting: depth and velocity only");
    check(report->GetStageFullScreenPasses(report->FindStage("Motion blur")) == 4,
      "the blur copies the frame: 4 passes");
    // After the anti-aliasing it reads the resolved frame instead.
    pipeline->LightingOn(); // (the jitter needs deferred lighting)
    pipeline->AntiAliasingOn();
    window->Render();
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    std::printf("anti-aliasing and blur: blur %d passes\n",
      report->GetStageFullScreenPasses(report->FindStage("Motion blur")));
    check(Ran(pipeline, "Anti-aliasing") && Ran(pipeline, "Motion blur") &&
        report->GetStageFullScreenPasses(report->FindStage("Motion blur")) == 3,
      "after the anti-aliasing the blur reads its resolved frame: no copy, 3 passes");
    // Translucent props drawn between them make that texture old: the blur
    // copies the frame again.
    pipeline->GetMotionBlurPass()->BlurNonOpaquePropsOn();
    scene.Cube->GetProperty()->SetOpacity(0.5);
    scene.Isosurface->RotateZ(10.0);
    window->Render();
    check(Ran(pipeline, "Translucent") && Ran(pipeline, "Motion blur") &&
        report->GetStageFullScreenPasses(report->FindStage("Motion blur")) == 4,
      "translucent props drawn after the anti-aliasing: the blur copies the frame, 4 passes");
    scene.Cube->GetProperty()->SetOpacity(1.0);
    pipeline->GetMotionBlurPass()->BlurNonOpaquePropsOff();
    pipeline->AntiAliasingOff();
    pipeline->LightingOff();
    pipeline->MotionBlurOff();
    window->Render();
    check(report->GetChannels() == 0 && report->GetAllocatedBytes() == 0,
      "blur switched off: nothing held");
    pipeline->ReleaseGraphicsResources(window);
  }

  // Translucent props, a volume and a 2D overlay get their stages.
  {
    scene.Cube->GetProperty()->SetOpacity(0.5);
    vtkNew<vtkRTAnalyticSource> source;
    source->SetWholeExtent(-8, 8, -8, 8, -8, 8);
    vtkNew<vtkSmartVolumeMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(37, 0.0);
    opacity->AddPoint(276, 0.2);
    volume->GetProperty()->SetScalarOpacity(opacity);
    volume->SetScale(0.05);
    renderer->AddVolume(volume);
    vtkNew<vtkTextActor> text;
    text->SetInput("overlay");
    renderer->AddViewProp(text);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    renderer->SetPass(pipeline);
    window->Render();
    pipeline->GetFrameReport()->Print(std::cout);
    check(Ran(pipeline, "Translucent"), "translucent props: translucent stage");
    check(Ran(pipeline, "Volumes"), "a volume: volume stage");
    check(Ran(pipeline, "Volume front"), "and its front for SSAO");
    check(Ran(pipeline, "Overlays"), "a 2D prop: overlay stage");
    // What the effects cannot reach is listed, and warned about once: not
    // the volume, which has a front.
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(report->GetNumberOfForwardProps() == 0, "nothing is listed as drawn forward");
    // Emissive splats add up (no G-buffer can hold them): drawn forward.
    vtkNew<vtkSphereSource> ball;
    vtkNew<vtkPointGaussianMapper> glowMapper;
    glowMapper->SetInputConnection(ball->GetOutputPort());
    glowMapper->SetScaleFactor(0.05);
    glowMapper->EmissiveOn();
    vtkNew<vtkActor> glow;
    glow->SetMapper(glowMapper);
    renderer->AddActor(glow);
    vtkNew<vtkTest::ErrorObserver> warnings;
    pipeline->AddObserver(vtkCommand::WarningEvent, warnings);
    window->Render();
    check(warnings->GetWarning() != 0 &&
        warnings->GetWarningMessage().find("PointGaussianMapper") != std::string::npos,
      "emissive splats are warned about");
    warnings->Clear();
    window->Render();
    check(warnings->GetWarning() == 0, "once");
    bool glowListed = false;
    for (int i = 0; i < report->GetNumberOfForwardProps(); ++i)
    {
      glowListed = glowListed ||
        std::string(report->GetForwardProp(i)).find("PointGaussianMapper") != std::string::npos;
    }
    check(glowListed, "and listed in the report");
    renderer->RemoveActor(glow);
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
