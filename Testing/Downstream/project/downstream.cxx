// A downstream user of the installed vtkDeferred:
// 1. render a sphere into the G-buffer and read its albedo back;
// 2. add a stage of its own (vtkDepthFogStage, Examples/vtkDepthFogStage.h:
//    public headers only) to vtkDeferredPipeline, and check its picture
//    against the same fog computed on the CPU from the read-back DEPTH
//    channel and the frame without fog.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDeferredPipeline.h>
#include <vtkDepthFogStage.h>
#include <vtkGBufferPass.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
vtkNew<vtkImageData> Capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  capture->ReadFrontBufferOff();
  capture->SetInputBufferTypeToRGB();
  capture->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(capture->GetOutput());
  return image;
}

bool AlbedoReadBack()
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.25, 0.5, 0.75);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  renderer->SetPass(gbuffer);
  window->Render();
  vtkNew<vtkImageData> albedo;
  const bool ok = gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, albedo);
  double centre[3] = { 0, 0, 0 };
  if (ok)
  {
    albedo->GetPointData()->GetScalars()->GetTuple(16 * 32 + 16, centre);
  }
  gbuffer->ReleaseGraphicsResources(window);
  std::printf("centre albedo %g %g %g\n", centre[0], centre[1], centre[2]);
  return ok && std::abs(centre[0] - 0.25) < 1e-3 && std::abs(centre[2] - 0.75) < 1e-3;
}

bool FogStage()
{
  const int w = 160, h = 120;
  vtkNew<vtkRenderer> renderer;
  for (int k = 0; k < 3; ++k) // three spheres, one behind the other
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.8 * (k - 1), 0.0, -2.0 * k);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.5, 0.2);
    renderer->AddActor(actor);
  }
  renderer->SetBackground(0.1, 0.1, 0.1);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // no automatic anti-aliasing: one frame is the picture
  window->SetSize(w, h);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(2.0);
  vtkNew<vtkDeferredPipeline> pipeline;
  renderer->SetPass(pipeline);
  vtkNew<vtkDepthFogStage> fog;
  fog->SetColor(0.6, 0.7, 0.8);
  pipeline->AddStage(fog, vtkDeferredStage::AFTER_LIGHTING);

  // The frame with the stage running and no fog, its view depth, then the fog.
  fog->SetDensity(0.0);
  window->Render();
  vtkNew<vtkImageData> depth;
  const bool read = pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkNew<vtkImageData> clear = Capture(window);
  const double start = renderer->GetActiveCamera()->GetDistance() - 3.0;
  fog->SetStart(start);
  fog->SetDensity(0.4);
  window->Render();
  vtkNew<vtkImageData> fogged = Capture(window);
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const bool listed = report->GetStageRan(report->FindStage("Depth fog"));
  if (!read || !listed)
  {
    std::printf("fog stage: read back %d, in the report %d\n", read, listed);
    return false;
  }
  auto* z = depth->GetPointData()->GetScalars();
  auto* a = vtkUnsignedCharArray::SafeDownCast(clear->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(fogged->GetPointData()->GetScalars());
  double worst = 0.0, sum = 0.0, fogSum = 0.0;
  int covered = 0;
  const double colour[3] = { 0.6, 0.7, 0.8 };
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(w) * h; ++i)
  {
    const double f = fog->FogAt(z->GetComponent(i, 0));
    fogSum += f;
    covered += z->GetComponent(i, 0) > 0.0 ? 1 : 0;
    for (int c = 0; c < 3; ++c)
    {
      const double expected = 255.0 * (a->GetValue(3 * i + c) / 255.0 * (1.0 - f) + colour[c] * f);
      const double error = std::abs(b->GetValue(3 * i + c) - expected);
      worst = std::max(worst, error);
      sum += error;
    }
  }
  const double mean = sum / (3.0 * w * h);
  const double meanFog = fogSum / std::max(covered, 1);
  std::printf("fog stage: %d pixels covered, mean fog %.3f there, picture against the CPU's: "
              "max %.2f/255, mean %.3f/255\n",
    covered, meanFog, worst, mean);
  fog->EnabledOff();
  window->Render();
  const int stage = report->FindStage("Depth fog");
  const bool leftOut =
    !report->GetStageRan(stage) && std::string(report->GetStageReason(stage)) == "disabled";
  pipeline->ReleaseGraphicsResources(window);
  // Three 8-bit roundings lie between the two: the fog-free frame read
  // back, the fog's colour and weight as the blend takes them, and the
  // result: at most 1.5/255 apart.
  return covered > 2000 && meanFog > 0.2 && worst <= 1.5 && mean <= 0.5 && leftOut;
}
}

int main()
{
  const bool albedo = AlbedoReadBack();
  const bool fog = FogStage();
  return albedo && fog ? EXIT_SUCCESS : EXIT_FAILURE;
}
