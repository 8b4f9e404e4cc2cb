// Ground truth for motion blur: the temporal integral of the picture over
// the shutter, approximated by averaging many subframes rendered at
// stratified times with the actors' and camera's transforms interpolated.
//
// A scene is a function that puts everything where it is at time t (in
// frames: the previous frame at t = 0, the current one at t = 1). The blur
// passes centre their streaks on the current frame, so the reference
// integrates t over [1 - shutter / 2, 1 + shutter / 2] (linear extrapolation
// past t = 1).
#ifndef vtkReferenceMotionBlur_h
#define vtkReferenceMotionBlur_h

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>
#include <vector>

namespace vtkReferenceMotionBlur
{
/// The window's picture as floats in [0, 1], RGB.
inline std::vector<float> Capture(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  std::vector<float> values(pixels->GetNumberOfValues());
  for (vtkIdType i = 0; i < pixels->GetNumberOfValues(); ++i)
  {
    values[i] = pixels->GetValue(i) / 255.f;
  }
  return values;
}

/// Average of `subframes` pictures at stratified times across the shutter.
/// `setTime(t)` moves the scene; the window renders without blur.
inline std::vector<float> Accumulate(vtkRenderWindow* window,
  const std::function<void(double)>& setTime, double shutter, int subframes)
{
  std::vector<double> sum;
  for (int i = 0; i < subframes; ++i)
  {
    setTime(1.0 + shutter * ((i + 0.5) / subframes - 0.5));
    window->Render();
    const std::vector<float> frame = Capture(window);
    sum.resize(frame.size(), 0.0);
    for (size_t k = 0; k < frame.size(); ++k)
    {
      sum[k] += frame[k];
    }
  }
  std::vector<float> average(sum.size());
  for (size_t k = 0; k < sum.size(); ++k)
  {
    average[k] = static_cast<float>(sum[k] / subframes);
  }
  return average;
}

/// Root mean square difference over all values.
inline double RMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
  {
    const double d = double(a[k]) - double(b[k]);
    sum += d * d;
  }
  return a.empty() ? 0.0 : std::sqrt(sum / a.size());
}
}

#endif
