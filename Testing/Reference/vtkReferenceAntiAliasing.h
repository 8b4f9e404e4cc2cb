// Ground truth for anti-aliasing: the picture supersampled n x n and box
// filtered, as if rendered n times the size and averaged over each pixel.
// Rendered as n^2 frames of the window's size whose projection is shifted by
// the sub-pixel offsets of an ordered n x n grid (the camera's window
// centre), so that 64x supersampling of a 1280x720 frame needs no 10240x5760
// window. The renderer draws as it is set up (use VTK's forward rendering).
#ifndef vtkReferenceAntiAliasing_h
#define vtkReferenceAntiAliasing_h

#include "vtkReferenceMotionBlur.h" // Capture(), RMSE()

#include "vtkCamera.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <vector>

namespace vtkReferenceAntiAliasing
{
/// The average of n x n renders at the sub-pixel offsets ((i + 0.5) / n -
/// 0.5, (j + 0.5) / n - 0.5), RGB floats in [0, 1].
inline std::vector<float> Supersample(vtkRenderWindow* window, vtkRenderer* renderer, int n)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[2];
  camera->GetWindowCenter(centre);
  const int* size = renderer->GetSize();
  std::vector<double> sum;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      // The window centre is in normalized device units: 2 / size a pixel.
      camera->SetWindowCenter(centre[0] + 2.0 * ((i + 0.5) / n - 0.5) / size[0],
        centre[1] + 2.0 * ((j + 0.5) / n - 0.5) / size[1]);
      window->Render();
      const std::vector<float> frame = vtkReferenceMotionBlur::Capture(window);
      sum.resize(frame.size(), 0.0);
      for (size_t k = 0; k < frame.size(); ++k)
      {
        sum[k] += frame[k];
      }
    }
  }
  camera->SetWindowCenter(centre[0], centre[1]);
  std::vector<float> average(sum.size());
  for (size_t k = 0; k < sum.size(); ++k)
  {
    average[k] = static_cast<float>(sum[k] / (n * n));
  }
  return average;
}
}

#endif
