// Helpers for the deferred lighting tests: render a scene with VTK's forward
// path and with vtkDeferredLightingPass in the same window, and compare the
// pictures over the pixels the G-buffer covers.
#ifndef vtkDeferredLightingTestUtilities_h
#define vtkDeferredLightingTestUtilities_h

#include "vtkDataArray.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>

#include <string>
#include <vector>

namespace vtkDeferredLightingTest
{
struct Difference
{
  double Mean = 0.0; // per channel, in 1/255 units, over covered pixels
  double Max = 0.0;
  double FrameMax = 0.0; // over the whole frame: background, forward props, overlays
  int Covered = 0;
  bool Finite = true;
};

inline std::vector<unsigned char> Capture(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

/// Forward picture, then the deferred one, of the renderer's scene as it is.
/// As above, for any pass that fills `gbuffer` (vtkDeferredPipeline lit deferred).
inline Difference CompareWithForward(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkRenderPass* pass, vtkGBufferPass* gbuffer, const char* label)
{
  renderer->SetPass(nullptr);
  window->Render();
  const std::vector<unsigned char> forward = Capture(window);
  renderer->SetPass(pass);
  window->Render();
  const std::vector<unsigned char> deferred = Capture(window);

  Difference d;
  double sum = 0.0;
  vtkGBufferTest::ForEachCovered(gbuffer,
    [&](int, int, vtkIdType k)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double diff = std::abs(double(forward[3 * k + c]) - double(deferred[3 * k + c]));
        sum += diff;
        d.Max = std::max(d.Max, diff);
      }
      ++d.Covered;
    });
  d.Mean = d.Covered ? sum / (3.0 * d.Covered) : 0.0;
  for (size_t i = 0; i < forward.size(); ++i)
  {
    d.FrameMax = std::max(d.FrameMax, std::abs(double(forward[i]) - double(deferred[i])));
  }
  std::printf("%-28s covered %6d  mean |diff| %.3f/255  max %.0f/255  frame max %.0f/255\n", label,
    d.Covered, d.Mean, d.Max, d.FrameMax);
  return d;
}

inline Difference CompareWithForward(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkDeferredLightingPass* lighting, const char* label)
{
  return CompareWithForward(window, renderer, lighting, lighting->GetGBufferPass(), label);
}
/// Set the pass (nullptr: VTK's own), render and capture.
inline std::vector<unsigned char> RenderWith(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* pass)
{
  renderer->SetPass(pass);
  window->Render();
  return Capture(window);
}

/// Values of `a` darker than the same values of `b` by more than 4/255.
inline int CountDarker(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  int darker = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    darker += a[i] + 4 < b[i] ? 1 : 0;
  }
  return darker;
}

/// The largest gap between the G-buffer's depth attachment and the window
/// depth its linear view depth projects to, over covered pixels.
inline double ViewDepthMismatch(vtkGBufferPass* gbuffer)
{
  vtkNew<vtkImageData> depth;
  gbuffer->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkNew<vtkMatrix4x4> projection;
  gbuffer->GetProjectionMatrix(projection);
  vtkDataArray* viewDepth = depth->GetPointData()->GetScalars();
  vtkDataArray* windowDepth = depth->GetPointData()->GetArray("WindowDepth");
  double worst = 0.0;
  for (vtkIdType k = 0; viewDepth && windowDepth && k < viewDepth->GetNumberOfTuples(); ++k)
  {
    const double wd = windowDepth->GetComponent(k, 0);
    if (wd < 1.0)
    {
      const double z = -viewDepth->GetComponent(k, 0);
      const double clipZ = projection->GetElement(2, 2) * z + projection->GetElement(2, 3);
      const double clipW = projection->GetElement(3, 2) * z + projection->GetElement(3, 3);
      worst = std::max(worst, std::abs((clipZ / clipW) * 0.5 + 0.5 - wd));
    }
  }
  return worst;
}

/// The occlusion (visibility, 1 = open) of an SSAO pass's last frame, a
/// value a pixel; empty when none was computed.
inline std::vector<float> ReadVisibility(vtkDeferredSSAOPass* ssao)
{
  vtkNew<vtkImageData> image;
  std::vector<float> values;
  if (ssao->ReadAmbientOcclusion(image))
  {
    vtkDataArray* a = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      values.push_back(static_cast<float>(a->GetComponent(i, 0)));
    }
  }
  return values;
}
}

#endif
