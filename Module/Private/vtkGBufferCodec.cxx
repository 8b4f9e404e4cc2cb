#include "vtkGBufferCodec.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkGBufferCodec);

namespace
{
double SignNotZero(double v)
{
  return v >= 0.0 ? 1.0 : -1.0;
}
}

//------------------------------------------------------------------------------
void vtkGBufferCodec::EncodeNormal(const double normal[3], double encoded[2])
{
  // Twin of gbEncodeNormal().
  const double l1 = std::abs(normal[0]) + std::abs(normal[1]) + std::abs(normal[2]);
  if (!(l1 > 1e-30 && l1 < 1e30)) // zero length, NaN and infinite
  {
    encoded[0] = encoded[1] = 0.5;
    return;
  }
  double p[2] = { normal[0] / l1, normal[1] / l1 };
  if (normal[2] < 0.0)
  {
    const double folded[2] = { (1.0 - std::abs(p[1])) * SignNotZero(p[0]),
      (1.0 - std::abs(p[0])) * SignNotZero(p[1]) };
    p[0] = folded[0];
    p[1] = folded[1];
  }
  for (int i = 0; i < 2; ++i)
  {
    encoded[i] = std::min(std::max(p[i] * 0.5 + 0.5, 0.0), 1.0);
  }
}

//------------------------------------------------------------------------------
void vtkGBufferCodec::DecodeNormal(const double encoded[2], double normal[3])
{
  // Twin of gbDecodeNormal().
  // (Stored encodings are unorm; a NaN given here is read as the centre.)
  const auto unorm = [](double v) { return v >= 0.0 ? std::min(v, 1.0) : (v < 0.0 ? 0.0 : 0.5); };
  const double fx = unorm(encoded[0]) * 2.0 - 1.0;
  const double fy = unorm(encoded[1]) * 2.0 - 1.0;
  double n[3] = { fx, fy, 1.0 - std::abs(fx) - std::abs(fy) };
  const double t = std::max(-n[2], 0.0);
  n[0] -= t * SignNotZero(n[0]);
  n[1] -= t * SignNotZero(n[1]);
  // |n|_1 = 1, so |n|_2 >= 1/sqrt(3): the division is safe.
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int i = 0; i < 3; ++i)
  {
    normal[i] = n[i] / length;
  }
}

//------------------------------------------------------------------------------
void vtkGBufferCodec::ReconstructViewPosition(
  const double p[16], int width, int height, double x, double y, double depth, double position[3])
{
  // Twin of gbReconstructPositionVC(): solve rows 0, 1 and 3 of the
  // projection for x and y at the known z.
  const double ndcX = 2.0 * x / std::max(width, 1) - 1.0;
  const double ndcY = 2.0 * y / std::max(height, 1) - 1.0;
  const double z = -depth;
  const double w = p[14] * z + p[15];
  const double vy = (ndcY * w - p[6] * z - p[7]) / p[5];
  const double vx = (ndcX * w - p[1] * vy - p[2] * z - p[3]) / p[0];
  position[0] = vx;
  position[1] = vy;
  position[2] = z;
}

//------------------------------------------------------------------------------
void vtkGBufferCodec::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
