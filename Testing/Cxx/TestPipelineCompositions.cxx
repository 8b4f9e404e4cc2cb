// What applications compose around the pipeline, each held by a check
// (issue 31, "what held"):
// - a text renderer on layer 1 over the pipeline's renderer changes only
//   the pixels of its text;
// - a resize between frames: the next frame is of the new size, with no
//   black pixel and no GL error;
// - every effect toggled 20 times: the bytes the renderer's frame holds
//   come back to where they were with every effect off;
// - eye-dome lighting on a white and on a coloured background keeps the
//   background's colour exactly, and darkens the silhouettes;
// - an alpha background (compositing): the background is transparent, the
//   props opaque, with SSAO;
// - a maximum-intensity volume with SSAO: drawn, no black pixel, no error;
// - depth peeling: GetLastRenderingUsedDepthPeeling() says what VTK's own
//   frame says, with it asked for and not.
// (Side-by-side viewports, each with its pipeline or sharing one, are
// TestPipelineSharing's.)
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredEyeDomeLighting.h"
#include "vtkDeferredPipeline.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkActor> AddSphere(vtkRenderer* renderer, double x, double y, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, y, 0);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.15); // no pixel is black but by a fault
  renderer->AddActor(actor);
  return actor;
}

/// Three spheres, a floor behind them: silhouettes over the background and
/// over the floor.
void AddScene(vtkRenderer* renderer)
{
  AddSphere(renderer, -0.9, 0.0, 0.5);
  AddSphere(renderer, 0.3, 0.2, 0.6);
  AddSphere(renderer, 1.1, -0.3, 0.3)->GetProperty()->SetColor(0.9, 0.4, 0.3);
  vtkGBufferTest::MakeSquare(0.0, -1.2, -1.0, 2.0, renderer)->GetProperty()->SetAmbient(0.15);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 6, 40, 1, 20);
}

std::vector<unsigned char> CaptureRGBA(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetRGBACharPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

void Layers(vtkGBufferTest::Checker& check)
{
  const int w = 240, h = 160;
  // Two windows, the same scene and pipeline settings, the same frames; the
  // second has a text renderer on layer 1.
  vtkSmartPointer<vtkRenderWindow> windows[2];
  vtkNew<vtkRenderer> renderers[2];
  vtkNew<vtkDeferredPipeline> pipelines[2];
  for (int k = 0; k < 2; ++k)
  {
    windows[k] = vtkGBufferTest::MakeWindow(renderers[k], w, h);
    AddScene(renderers[k]);
    pipelines[k]->SSAOOn();
    pipelines[k]->OutlinesOn();
    renderers[k]->SetPass(pipelines[k]);
  }
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->InteractiveOff();
  vtkNew<vtkTextActor> text;
  text->SetInput("layer 1");
  text->GetTextProperty()->SetFontSize(18);
  text->GetTextProperty()->SetColor(1, 1, 0);
  text->SetDisplayPosition(10, 10);
  overlay->AddViewProp(text);
  windows[1]->SetNumberOfLayers(2);
  windows[1]->AddRenderer(overlay);
  for (int frame = 0; frame < 3; ++frame)
  {
    windows[0]->Render();
    windows[1]->Render();
  }
  const std::vector<unsigned char> alone = vtkDeferredLightingTest::Capture(windows[0]);
  const std::vector<unsigned char> layered = vtkDeferredLightingTest::Capture(windows[1]);
  // The text's box: its position and its size in pixels.
  double size[2];
  text->GetSize(overlay, size);
  const double box[4] = { 10.0, 10.0 + size[0], 10.0, 10.0 + size[1] };
  int inside = 0, outside = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t k = 3 * (static_cast<size_t>(j) * w + i);
      const bool differs = alone[k] != layered[k] || alone[k + 1] != layered[k + 1] ||
        alone[k + 2] != layered[k + 2];
      const bool inBox = i >= box[0] - 2 && i <= box[1] + 2 && j >= box[2] - 2 && j <= box[3] + 2;
      (inBox ? inside : outside) += differs ? 1 : 0;
    }
  }
  std::printf("layer 1 text: %d pixels changed in its box, %d outside it\n", inside, outside);
  check(inside > 30 && outside == 0, "a renderer on layer 1: only its text's pixels change");
  check(vtkDeferredTest::GLErrors(windows[0]) == 0 && vtkDeferredTest::GLErrors(windows[1]) == 0,
    "layers: no GL error");
}

void Resize(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  AddScene(renderer);
  renderer->SetBackground(0.3, 0.35, 0.4);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  pipeline->AntiAliasingOn();
  pipeline->MotionBlurOn();
  renderer->SetPass(pipeline);
  const int sizes[][2] = { { 200, 150 }, { 260, 120 }, { 90, 200 }, { 1, 1 }, { 200, 150 } };
  int black = 0;
  bool sized = true;
  for (const auto& size : sizes)
  {
    window->SetSize(size[0], size[1]);
    for (int frame = 0; frame < 2; ++frame)
    {
      renderer->GetActiveCamera()->Azimuth(2);
      window->Render();
      const std::vector<unsigned char> pixels = vtkDeferredLightingTest::Capture(window);
      black += vtkMotionBlurTest::BlackPixels(pixels);
      sized = sized && pixels.size() == 3u * size[0] * size[1] &&
        pipeline->GetGBufferPass()->GetWidth() == size[0] &&
        pipeline->GetGBufferPass()->GetHeight() == size[1];
    }
  }
  check(sized, "resized between frames: each frame is of the window's new size");
  check(black == 0, "resized between frames: no black pixel");
  check(vtkDeferredTest::GLErrors(window) == 0, "resized between frames: no GL error");
}

void Toggling(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  AddScene(renderer);
  vtkNew<vtkDeferredPipeline> pipeline;
  renderer->SetPass(pipeline);
  window->Render();
  const vtkTypeInt64 base = pipeline->GetAllocatedBytes(renderer);
  vtkTypeInt64 most = base;
  int away = 0;
  for (int round = 0; round < 20; ++round)
  {
    pipeline->SetSSAO(round % 2 == 0);
    pipeline->SetAntiAliasing(round % 3 == 0);
    pipeline->SetMotionBlur(round % 4 == 1);
    pipeline->SetEyeDomeLighting(round % 5 == 2);
    pipeline->SetOutlines(round % 2 == 1);
    renderer->GetActiveCamera()->Azimuth(1);
    window->Render();
    most = std::max(most, pipeline->GetAllocatedBytes(renderer));
    pipeline->SSAOOff();
    pipeline->AntiAliasingOff();
    pipeline->MotionBlurOff();
    pipeline->EyeDomeLightingOff();
    pipeline->OutlinesOff();
    window->Render();
    away += pipeline->GetAllocatedBytes(renderer) != base ? 1 : 0;
  }
  std::printf("toggling: %lld bytes with every effect off, up to %lld with some on; "
              "%d of 20 rounds off at another size\n",
    static_cast<long long>(base), static_cast<long long>(most), away);
  check(most > base, "the effects on hold more");
  check(away == 0, "every effect off again, 20 times: the bytes are back where they were");
}

void EyeDomeBackgrounds(vtkGBufferTest::Checker& check)
{
  const double backgrounds[][3] = { { 1.0, 1.0, 1.0 }, { 0.2, 0.5, 0.3 } };
  for (const auto& background : backgrounds)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    // (A sphere of a colour of its own: no lit pixel reads as the background.)
    AddSphere(renderer, 0, 0, 0.8)->GetProperty()->SetColor(0.8, 0.6, 0.4);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 6, 40, 1, 20);
    renderer->SetBackground(background[0], background[1], background[2]);
    window->Render();
    const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->EyeDomeLightingOn();
    renderer->SetPass(pipeline);
    window->Render();
    const std::vector<unsigned char> edl = vtkDeferredLightingTest::Capture(window);
    unsigned char bg[3];
    for (int c = 0; c < 3; ++c)
    {
      bg[c] = static_cast<unsigned char>(std::lround(255.0 * background[c]));
    }
    // The background keeps its colour beyond the rim eye-dome lighting
    // draws around silhouettes (Radius pixels, the background being far).
    const int w = 200, h = 150;
    const int rim = static_cast<int>(std::ceil(pipeline->GetEyeDomeLightingPass()->GetRadius())) + 1;
    const auto isBackground = [&](int i, int j)
    {
      const size_t k = 3 * (static_cast<size_t>(j) * w + i);
      return std::abs(plain[k] - bg[0]) <= 1 && std::abs(plain[k + 1] - bg[1]) <= 1 &&
        std::abs(plain[k + 2] - bg[2]) <= 1;
    };
    int backgroundChanged = 0, darkened = 0;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const size_t k = 3 * (static_cast<size_t>(j) * w + i);
        if (!isBackground(i, j))
        {
          darkened += (edl[k] + edl[k + 1] + edl[k + 2] + 24 < plain[k] + plain[k + 1] + plain[k + 2])
            ? 1
            : 0;
          continue;
        }
        bool nearProp = false;
        for (int dj = -rim; dj <= rim && !nearProp; ++dj)
        {
          for (int di = -rim; di <= rim && !nearProp; ++di)
          {
            const int x = std::min(std::max(i + di, 0), w - 1);
            const int y = std::min(std::max(j + dj, 0), h - 1);
            nearProp = !isBackground(x, y);
          }
        }
        if (!nearProp)
        {

          backgroundChanged += (edl[k] != plain[k] || edl[k + 1] != plain[k + 1] ||
                                 edl[k + 2] != plain[k + 2])
            ? 1
            : 0;
        }
      }
    }
    std::printf("eye-dome lighting on (%.1f, %.1f, %.1f): %d background pixels changed, "
                "%d sphere pixels darkened\n",
      background[0], background[1], background[2], backgroundChanged, darkened);
    check(backgroundChanged == 0, "eye-dome lighting keeps the background's colour beyond its rim");
    check(darkened > 50, "eye-dome lighting darkens the silhouette");
    check(vtkDeferredTest::GLErrors(window) == 0, "eye-dome lighting: no GL error");
  }
}

void AlphaBackground(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  window->AlphaBitPlanesOn();
  AddSphere(renderer, 0, 0, 0.8);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 6, 40, 1, 20);
  renderer->SetBackground(0.3, 0.3, 0.3);
  renderer->SetBackgroundAlpha(0.0);
  window->Render();
  const std::vector<unsigned char> plain = CaptureRGBA(window);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  const std::vector<unsigned char> ours = CaptureRGBA(window);
  int alphaDiffers = 0, transparent = 0, opaque = 0;
  for (size_t k = 3; k < plain.size() && k < ours.size(); k += 4)
  {
    alphaDiffers += std::abs(plain[k] - ours[k]) > 1 ? 1 : 0;
    transparent += ours[k] == 0 ? 1 : 0;
    opaque += ours[k] == 255 ? 1 : 0;
  }
  std::printf("alpha background: %d transparent, %d opaque pixels, %d alphas differ from VTK's\n",
    transparent, opaque, alphaDiffers);
  check(transparent > 1000 && opaque > 1000 && alphaDiffers == 0,
    "an alpha background: VTK's alpha, transparent around opaque props");
  check(vtkDeferredTest::GLErrors(window) == 0, "alpha background: no GL error");
}

void MaximumIntensityVolume(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkSmartPointer<vtkVolume> volume = vtkDeferredTest::WaveletVolume(0.8, false);
  vtkVolumeMapper::SafeDownCast(volume->GetMapper())->SetBlendModeToMaximumIntensity();
  volume->SetScale(0.06);
  renderer->AddVolume(volume);
  AddSphere(renderer, 1.2, 0, 0.4);
  vtkGBufferTest::MakeSquare(0, 0, -1.0, 4.0, renderer);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 6, 40, 1, 20);
  renderer->SetBackground(0.3, 0.35, 0.4);
  window->Render();
  const std::vector<unsigned char> plain = vtkDeferredLightingTest::Capture(window);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  const std::vector<unsigned char> ours = vtkDeferredLightingTest::Capture(window);
  // The volume over the floor: where VTK's frame is brighter than the floor alone.
  int volumePixels = 0, kept = 0;
  for (size_t k = 0; k + 2 < plain.size(); k += 3)
  {
    const int y = static_cast<int>((k / 3) / 200);
    const int x = static_cast<int>((k / 3) % 200);
    if (x > 60 && x < 120 && y > 45 && y < 105 && plain[k] + plain[k + 1] + plain[k + 2] > 300)
    {
      ++volumePixels;
      kept += std::abs(int(ours[k]) + ours[k + 1] + ours[k + 2] - plain[k] - plain[k + 1] - plain[k + 2]) < 90 ? 1 : 0;
    }
  }
  std::printf("maximum-intensity volume with SSAO: %d of %d bright volume pixels kept, %d black "
              "(VTK's frame %d)\n",
    kept, volumePixels, vtkMotionBlurTest::BlackPixels(ours), vtkMotionBlurTest::BlackPixels(plain));
  check(volumePixels > 100 && kept > 0.9 * volumePixels,
    "a maximum-intensity volume with SSAO is drawn as VTK draws it");
  check(vtkMotionBlurTest::BlackPixels(ours) <= vtkMotionBlurTest::BlackPixels(plain),
    "a maximum-intensity volume: no black pixel but VTK's own (the volume's colours)");
  check(vtkDeferredTest::GLErrors(window) == 0, "a maximum-intensity volume: no GL error");
}

void DepthPeeling(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  AddScene(renderer);
  vtkSmartPointer<vtkActor> glass = AddSphere(renderer, 0.0, 0.0, 1.0);
  glass->GetProperty()->SetOpacity(0.4);
  vtkNew<vtkDeferredPipeline> pipeline;
  // VTK's renderer sets the flag when it draws translucent geometry: 1 when
  // it peeled, 0 when it blended.
  for (int peeling : { 1, 0, 1 })
  {
    renderer->SetUseDepthPeeling(peeling);
    renderer->SetPass(nullptr);
    window->Render();
    const bool vtk = renderer->GetLastRenderingUsedDepthPeeling() != 0;
    renderer->SetPass(pipeline);
    window->Render();
    const bool ours = renderer->GetLastRenderingUsedDepthPeeling() != 0;
    std::printf("UseDepthPeeling %d, a translucent prop: VTK's frame says %d, the pipeline's %d\n",
      peeling, vtk ? 1 : 0, ours ? 1 : 0);
    check(ours == vtk && vtk == (peeling == 1),
      "GetLastRenderingUsedDepthPeeling() says what VTK's own frame says");
  }
  check(vtkDeferredTest::GLErrors(window) == 0, "depth peeling: no GL error");
}
}

int TestPipelineCompositions(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scoped(output);
  Layers(check);
  Resize(check);
  Toggling(check);
  EyeDomeBackgrounds(check);
  AlphaBackground(check);
  MaximumIntensityVolume(check);
  DepthPeeling(check);
  std::printf("VTK errors %d, warnings %d\n", output->Errors, output->Warnings);
  check(output->Errors == 0, "no VTK error");
  return check.ExitCode();
}
