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
  // The lists (one a tile, or a tile's slice) as one array: list c is
  // Entries[Offsets[c] .. Offsets[c + 1]), built from (list, light) pairs.
  std::vector<int> Offsets;
  std::vector<int> Entries;
  std::vector<std::pair<int, int>> Pairs;
  std::vector<float> Depths;            // SetTileDepths()'s records
  int DepthTilesX = 0;
  int DepthTilesY = 0;
};

namespace
{
// A box in view coordinates.
struct Box
{
  glm::dvec3 Lo;
  glm::dvec3 Hi;
};

// The view-coordinate point at normalized-device (x, y) and view depth d
// (-z), for a perspective or a parallel projection (as the lighting shader
// reconstructs it).
glm::dvec3 Unproject(const double p[16], double x, double y, double d)
{
  const double z = -d;
  const double w = p[14] * z + p[15];
  const double vy = (y * w - p[6] * z - p[7]) / p[5];
  const double vx = (x * w - p[1] * vy - p[2] * z - p[3]) / p[0];
  return { vx, vy, z };
}

// The box of the part of a tile's frustum (normalized-device rectangle lo,
// hi) between view depths d0 and d1, grown by a relative margin for the
// GPU's single precision (some 8 to 16 units in the last place).
Box SlabBox(const double p[16], const double lo[2], const double hi[2], double d0, double d1)
{
  Box box{ glm::dvec3(VTK_DOUBLE_MAX), glm::dvec3(-VTK_DOUBLE_MAX) };
  for (int k = 0; k < 8; ++k)
  {
    const glm::dvec3 v = Unproject(
      p, (k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? d1 : d0);
    box.Lo = glm::min(box.Lo, v);
    box.Hi = glm::max(box.Hi, v);
  }
  const glm::dvec3 margin = 1e-6 * (glm::abs(box.Lo) + glm::abs(box.Hi)) + 1e-30;
  box.Lo -= margin;
  box.Hi += margin;
  return box;
}

bool SphereMeetsBox(const glm::dvec3& c, double r, const Box& box)
{
  const glm::dvec3 nearest = glm::clamp(c, box.Lo, box.Hi);
  const glm::dvec3 d = c - nearest;
  return glm::dot(d, d) <= r * r;
}

// The 2.5D mask's cells that view depths [d0, d1] meet, in a tile whose
// lit depths span [near, far] (a cell's share of margin each side).
unsigned int CellMask(double d0, double d1, double nearDepth, double farDepth)
{
  const int cells = vtkDeferredLightBinning::NumberOfCells;
  const double scale = cells / std::max(farDepth - nearDepth, 1e-30);
  const double margin = 1e-3 + 1e-6 * std::abs(farDepth) * scale;
  const double first = std::floor((d0 - nearDepth) * scale - margin);
  const double last = std::floor((d1 - nearDepth) * scale + margin);
  if (last < 0.0 || first > cells - 1.0)
  {
    return 0u;
  }
  const int a = static_cast<int>(std::max(first, 0.0));
  const int b = static_cast<int>(std::min(last, cells - 1.0));
  const unsigned long long bits = ((2ull << b) - 1ull) & ~((1ull << a) - 1ull);
  return static_cast<unsigned int>(bits);
}
}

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

void vtkDeferredLightBinning::SetTileDepths(const float* records, int tilesX, int tilesY)
{
  vtkInternals& internals = *this->Internals;
  if (!records || tilesX <= 0 || tilesY <= 0)
  {
    internals.Depths.clear();
    internals.DepthTilesX = internals.DepthTilesY = 0;
    return;
  }
  internals.Depths.assign(records, records + static_cast<size_t>(tilesX) * tilesY * RecordSize);
  internals.DepthTilesX = tilesX;
  internals.DepthTilesY = tilesY;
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
void vtkDeferredLightBinning::Bin(const double p[16], const double clipping[2], int width,
  int height, int tileSize, int culling)
{
  vtkInternals& internals = *this->Internals;
  const int tile = std::max(tileSize, 1);
  width = std::max(width, 1);
  height = std::max(height, 1);
  this->TilesX = (width + tile - 1) / tile;
  this->TilesY = (height + tile - 1) / tile;
  const bool depths = internals.DepthTilesX == this->TilesX &&
    internals.DepthTilesY == this->TilesY && !internals.Depths.empty();
  this->Culling = depths && culling >= DEPTH_BOUNDS && culling <= CLUSTERS ? culling : SCREEN;
  this->TileSlices = this->Culling == CLUSTERS ? NumberOfSlices : 1;
  const size_t tiles = static_cast<size_t>(this->TilesX) * this->TilesY;
  const size_t lists = tiles * this->TileSlices;
  internals.Pairs.clear();
  this->NumberOfBinnedLights = 0;
  this->NumberOfEntries = 0;

  // Per tile: its lit pixels (a slice's, for clusters), and the boxes of
  // its frustum that hold them.
  std::vector<double> litPixels(tiles * this->TileSlices, 0.0);
  std::vector<Box> boxes(this->Culling == SCREEN ? 0 : tiles * this->TileSlices);
  for (int ty = 0; ty < this->TilesY; ++ty)
  {
    for (int tx = 0; tx < this->TilesX; ++tx)
    {
      const size_t t = static_cast<size_t>(ty) * this->TilesX + tx;
      const int x1 = std::min((tx + 1) * tile, width);
      const int y1 = std::min((ty + 1) * tile, height);
      if (!depths)
      {
        litPixels[t] = static_cast<double>(x1 - tx * tile) * (y1 - ty * tile);
        continue;
      }
      const float* record = &internals.Depths[t * RecordSize];
      for (int s = 0; s < NumberOfSlices; ++s)
      {
        litPixels[t * this->TileSlices + (this->TileSlices > 1 ? s : 0)] +=
          std::max(0.0, static_cast<double>(record[4 + s]));
      }
      if (this->Culling == SCREEN)
      {
        continue;
      }
      const double lo[2] = { 2.0 * tx * tile / width - 1.0, 2.0 * ty * tile / height - 1.0 };
      const double hi[2] = { 2.0 * x1 / width - 1.0, 2.0 * y1 / height - 1.0 };
      const double d0 = record[0];
      const double d1 = record[1];
      for (int s = 0; s < this->TileSlices; ++s)
      {
        const double a = this->TileSlices > 1 ? d0 + (d1 - d0) * s / NumberOfSlices : d0;
        const double b = this->TileSlices > 1 ? d0 + (d1 - d0) * (s + 1) / NumberOfSlices : d1;
        if (litPixels[t * this->TileSlices + s] > 0.0 && std::isfinite(a + b))
        {
          boxes[t * this->TileSlices + s] = SlabBox(p, lo, hi, a, b);
        }
      }
    }
  }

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
      const int tilesXY[2] = { this->TilesX, this->TilesY };
      bool visible = true;
      for (int k = 0; k < 2; ++k)
      {
        const double first = std::floor((lo[k] * 0.5 + 0.5) * size[k] / tile);
        const double last = std::floor((hi[k] * 0.5 + 0.5) * size[k] / tile);
        visible = visible && last >= 0.0 && first < tilesXY[k];
        box[k] = static_cast<int>(std::max(first, 0.0));
        box[k + 2] = static_cast<int>(std::min(last, tilesXY[k] - 1.0));
      }
      if (!visible)
      {
        continue;
      }
    }
    // The view depths the sphere spans (the 2.5D mask's test).
    const double depth0 = -c.z - r;
    const double depth1 = -c.z + r;
    const double grown = r * (1.0 + 1e-6);
    bool binned = false;
    for (int ty = box[1]; ty <= box[3]; ++ty)
    {
      for (int tx = box[0]; tx <= box[2]; ++tx)
      {
        const size_t t = static_cast<size_t>(ty) * this->TilesX + tx;
        for (int s = 0; s < this->TileSlices; ++s)
        {
          const size_t cell = t * this->TileSlices + s;
          if (depths && !(litPixels[cell] > 0.0))
          {
            continue; // background, or nothing lit
          }
          if (this->Culling != SCREEN && !SphereMeetsBox(c, grown, boxes[cell]))
          {
            continue;
          }
          if (this->Culling == DEPTH_MASK)
          {
            const float* record = &internals.Depths[t * RecordSize];
            const unsigned int mask = static_cast<unsigned int>(record[2]) |
              (static_cast<unsigned int>(record[3]) << 16);
            if (!(mask & CellMask(depth0, depth1, record[0], record[1])))
            {
              continue;
            }
          }
          internals.Pairs.emplace_back(static_cast<int>(cell), light.Index);
          binned = true;
        }
      }
    }
    this->NumberOfBinnedLights += binned ? 1 : 0;
  }

  // Counting sort of the pairs by list (stable: each list in light order).
  internals.Offsets.assign(lists + 1, 0);
  for (const auto& pair : internals.Pairs)
  {
    ++internals.Offsets[pair.first + 1];
  }
  for (size_t c = 0; c < lists; ++c)
  {
    internals.Offsets[c + 1] += internals.Offsets[c];
  }
  internals.Entries.resize(internals.Pairs.size());
  {
    std::vector<int> next(internals.Offsets.begin(), internals.Offsets.end() - 1);
    for (const auto& pair : internals.Pairs)
    {
      internals.Entries[next[pair.first]++] = pair.second;
    }
  }
  this->NumberOfEntries = static_cast<int>(internals.Entries.size());

  double lit = 0.0;
  double loops = 0.0;
  this->MaximumLightsPerPixel = 0;
  for (size_t cell = 0; cell < lists; ++cell)
  {
    const int n = internals.Offsets[cell + 1] - internals.Offsets[cell];
    lit += litPixels[cell];
    loops += litPixels[cell] * n;
    if (litPixels[cell] > 0.0)
    {
      this->MaximumLightsPerPixel = std::max(this->MaximumLightsPerPixel, n);
    }
  }
  this->MeanLightsPerPixel = lit > 0.0 ? loops / lit : 0.0;
}

//------------------------------------------------------------------------------
const int* vtkDeferredLightBinning::GetListOffsets() const
{
  return this->Internals->Offsets.data();
}

const int* vtkDeferredLightBinning::GetListEntries() const
{
  return this->Internals->Entries.data();
}

//------------------------------------------------------------------------------
int vtkDeferredLightBinning::GetNumberOfTileLights(int tx, int ty) const
{
  return this->GetNumberOfClusterLights(tx, ty, 0);
}

int vtkDeferredLightBinning::GetTileLight(int tx, int ty, int k) const
{
  return this->GetClusterLight(tx, ty, 0, k);
}

int vtkDeferredLightBinning::GetNumberOfClusterLights(int tx, int ty, int s) const
{
  if (tx < 0 || ty < 0 || tx >= this->TilesX || ty >= this->TilesY || s < 0 ||
    s >= this->TileSlices)
  {
    return 0;
  }
  const size_t t = static_cast<size_t>(ty) * this->TilesX + tx;
  const size_t c = t * this->TileSlices + s;
  return this->Internals->Offsets[c + 1] - this->Internals->Offsets[c];
}

int vtkDeferredLightBinning::GetClusterLight(int tx, int ty, int s, int k) const
{
  if (k < 0 || k >= this->GetNumberOfClusterLights(tx, ty, s))
  {
    return -1;
  }
  const size_t t = static_cast<size_t>(ty) * this->TilesX + tx;
  return this->Internals->Entries[this->Internals->Offsets[t * this->TileSlices + s] + k];
}

//------------------------------------------------------------------------------
void vtkDeferredLightBinning::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lights: " << this->Internals->Lights.size() << "\n";
  os << indent << "Tiles: " << this->TilesX << " x " << this->TilesY << "\n";
  os << indent << "NumberOfBinnedLights: " << this->NumberOfBinnedLights << "\n";
  os << indent << "NumberOfEntries: " << this->NumberOfEntries << "\n";
  os << indent << "Culling: " << this->Culling << "\n";
  os << indent << "MeanLightsPerPixel: " << this->MeanLightsPerPixel << "\n";
  os << indent << "MaximumLightsPerPixel: " << this->MaximumLightsPerPixel << "\n";
}
