// Helpers for the deferred lighting tests: render a scene with VTK's forward
// path and with vtkDeferredLightingPass in the same window, and compare the
// pictures over the pixels the G-buffer covers.
#ifndef vtkDeferredLightingTestUtilities_h
#define vtkDeferredLightingTestUtilities_h

#include "vtkDeferredLightingPass.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkUnsignedCharArray.h"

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
  return std::vector<unsigned char>(pixels->GetPointer(0),
    pixels->GetPointer(0) + pixels->GetNumberOfValues());
}

/// Forward picture, then the deferred one, of the renderer's scene as it is.
inline Difference CompareWithForward(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkDeferredLightingPass* lighting, const char* label)
{
  renderer->SetPass(nullptr);
  window->Render();
  const std::vector<unsigned char> forward = Capture(window);
  renderer->SetPass(lighting);
  window->Render();
  const std::vector<unsigned char> deferred = Capture(window);

  Difference d;
  double sum = 0.0;
  vtkGBufferTest::ForEachCovered(lighting->GetGBufferPass(), [&](int, int, vtkIdType k) {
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
  std::printf("%-28s covered %6d  mean |diff| %.3f/255  max %.0f/255  frame max %.0f/255\n",
    label, d.Covered, d.Mean, d.Max, d.FrameMax);
  return d;
}
}

#endif
