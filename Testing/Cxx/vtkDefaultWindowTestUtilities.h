// Helpers of the tests in VTK's default window (multisampled): the window
// as an application gets it, and the edge error against supersampling.
#ifndef vtkDefaultWindowTestUtilities_h
#define vtkDefaultWindowTestUtilities_h

#include "vtkDeferredTestOutput.h" // WatchGLErrors()

#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace vtkDefaultWindowTest
{
// A window as VTK makes it for an application: its default samples (VTK
// 9.7 makes them 0 under VTK_TESTING, which ctest sets, so they are set
// here as VTK sets them otherwise).
inline vtkSmartPointer<vtkRenderWindow> DefaultWindow(vtkRenderer* renderer, int w, int h)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetMultiSamples(vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples());
  window->SetSize(w, h);
  window->OffScreenRenderingOn();
  window->AddRenderer(renderer);
  vtkDeferredTest::WatchGLErrors(window); // every GL error, however VTK drains them
  return window;
}

// RMSE of `picture` against `reference` over the pixels where `aliased`
// (one sample a pixel) is more than 4/255 away from it: the edges.
inline double EdgeRMSE(const std::vector<float>& picture, const std::vector<float>& reference,
  const std::vector<float>& aliased, int* edges = nullptr)
{
  double sum = 0.0;
  int n = 0;
  for (size_t p = 0; p + 2 < reference.size(); p += 3)
  {
    bool edge = false;
    for (int c = 0; c < 3; ++c)
    {
      edge = edge || std::abs(aliased[p + c] - reference[p + c]) > 4.f / 255.f;
    }
    if (edge)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = picture[p + c] - reference[p + c];
        sum += d * d;
      }
      ++n;
    }
  }
  if (edges)
  {
    *edges = n;
  }
  return n ? std::sqrt(sum / (3.0 * n)) : 0.0;
}

inline double MeanDifference255(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (size_t k = 0; k < a.size(); ++k)
  {
    sum += std::abs(a[k] - b[k]);
  }
  return 255.0 * sum / static_cast<double>(a.size());
}

}

#endif
