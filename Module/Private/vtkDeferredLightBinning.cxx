#include "vtkDeferredLightBinning.h"

#include "vtkObjectFactory.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkDeferredLightBinning);

struct vtkDeferredLightBinning::vtkInternals
{
  struct Light
  {
    glm::dvec3 Center;
    double Range;
    int Index;
  };
  std::vector<Light> Lights;
  std::vector<std::vector<int>> Tiles;
};

//------------------------------------------------------------------------------
vtkDeferredLightBinning::vtkDeferredLightBinning()
  : Internals(new vtkInternals)
{
}

vtkDeferredLightBinning::~vtkDeferredLightBinning() = default;

//------------------------------------------------------------------------------
void vtkDeferredLightBinning::RemoveAllLights()
{
  this->Internals->Lights.clear();
}

void vtkDeferredLightBinning::AddLight(const double centerVC[3], double range, int index)
{
  this->Internals->Lights.push_back({ glm::make_vec3(centerVC), range, index });
}

//------------------------------------------------------------------------------
void vtkDeferredLightBinning::GetSphereBounds(
  const double p[16], const double c[3], double r, double lo[2], double hi[2])
{
  // For a perspective projection the extremes of x / -z lie on the tangents
  // from the eye to the sphere's outline in the xz plane (likewise for y),
  // tighter than projecting a bounding box.
  const bool perspective = p[14] != 0.0;
  for (int k = 0; k < 2; ++k)
  {
    const double scale = p[5 * k];     // P00 or P11
    const double shear = p[4 * k + 2]; // P02 or P12 (off-axis projections)
    if (!perspective)
    {
      const double centre = scale * c[k] + shear * c[2] + p[4 * k + 3];
      const double extent = std::abs(scale) * r + std::abs(shear) * r;
      lo[k] = centre - extent;
      hi[k] = centre + extent;
      continue;
    }
    const double d = glm::length(glm::dvec2(c[k], c[2]));
    lo[k] = -VTK_DOUBLE_MAX;
    hi[k] = VTK_DOUBLE_MAX;
    if (d <= r)
    {
      continue; // the eye is inside: everything
    }
    const double alpha = std::asin(r / d);
    const double theta = std::atan2(c[k], -c[2]); // angle from the view axis (-z)
    const double halfPi = glm::half_pi<double>();
    // Tangent directions at theta -/+ alpha; beyond 90 degrees the bound is
    // unlimited on that side.
    if (theta - alpha > -halfPi)
    {
      lo[k] = scale * std::tan(theta - alpha) - shear;
    }
    if (theta + alpha < halfPi)
    {
      hi[k] = scale * std::tan(theta + alpha) - shear;
    }
  }
}

//------------------------------------------------------------------------------
void vtkDeferredLightBinning::Bin(
  const double p[16], const double clipping[2], int width, int height, int tileSize)
{
  vtkInternals& internals = *this->Internals;
  const int tile = std::max(tileSize, 1);
  width = std::max(width, 1);
  height = std::max(height, 1);
  this->TilesX = (width + tile - 1) / tile;
  this->TilesY = (height + tile - 1) / tile;
  internals.Tiles.assign(static_cast<size_t>(this->TilesX) * this->TilesY, {});
  this->NumberOfBinnedLights = 0;
  this->NumberOfEntries = 0;
  for (const vtkInternals::Light& light : internals.Lights)
  {
    const double r = light.Range;
    const glm::dvec3& c = light.Center;
    if (!(r > 0.0) || !std::isfinite(c.x + c.y + c.z) || c.z - r > -clipping[0] ||
      c.z + r < -clipping[1])
    {
      continue; // negligible, not a number, or wholly outside the clipping range
    }
    int box[4] = { 0, 0, this->TilesX - 1, this->TilesY - 1 };
    if (c.z + r < -clipping[0])
    {
      // In front of the near plane: exact bounds of the projected sphere.
      double lo[2];
      double hi[2];
      vtkDeferredLightBinning::GetSphereBounds(p, glm::value_ptr(c), r, lo, hi);
      const int size[2] = { width, height };
      const int tiles[2] = { this->TilesX, this->TilesY };
      bool visible = true;
      for (int k = 0; k < 2; ++k)
      {
        const double first = std::floor((lo[k] * 0.5 + 0.5) * size[k] / tile);
        const double last = std::floor((hi[k] * 0.5 + 0.5) * size[k] / tile);
        visible = visible && last >= 0.0 && first < tiles[k];
        box[k] = static_cast<int>(std::max(first, 0.0));
        box[k + 2] = static_cast<int>(std::min(last, tiles[k] - 1.0));
      }
      if (!visible)
      {
        continue;
      }
    }
    ++this->NumberOfBinnedLights;
    for (int ty = box[1]; ty <= box[3]; ++ty)
    {
      for (int tx = box[0]; tx <= box[2]; ++tx)
      {
        internals.Tiles[static_cast<size_t>(ty) * this->TilesX + tx].push_back(light.Index);
        ++this->NumberOfEntries;
      }
    }
  }
}

//------------------------------------------------------------------------------
int vtkDeferredLightBinning::GetNumberOfTileLights(int tx, int ty) const
{
  if (tx < 0 || ty < 0 || tx >= this->TilesX || ty >= this->TilesY)
  {
    return 0;
  }
  return static_cast<int>(
    this->Internals->Tiles[static_cast<size_t>(ty) * this->TilesX + tx].size());
}

int vtkDeferredLightBinning::GetTileLight(int tx, int ty, int k) const
{
  if (k < 0 || k >= this->GetNumberOfTileLights(tx, ty))
  {
    return -1;
  }
  return this->Internals->Tiles[static_cast<size_t>(ty) * this->TilesX + tx][k];
}

//------------------------------------------------------------------------------
void vtkDeferredLightBinning::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lights: " << this->Internals->Lights.size() << "\n";
  os << indent << "Tiles: " << this->TilesX << " x " << this->TilesY << "\n";
  os << indent << "NumberOfBinnedLights: " << this->NumberOfBinnedLights << "\n";
  os << indent << "NumberOfEntries: " << this->NumberOfEntries << "\n";
}
