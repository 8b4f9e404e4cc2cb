/**
 * @class   vtkDeferredLightBinning
 * @brief   Bins positional lights into screen tiles (tiled deferred lighting).
 *
 * Each light is a sphere of influence in view coordinates (its centre and
 * the range where its contribution falls below 1/512 of full scale, see
 * vtkDeferredLightingPass::GetLightRange()). Bin() lists, for every tile of
 * a width x height image, the lights whose sphere's projection may touch
 * it: conservative (a tile the sphere covers always lists it), and tight
 * for spheres in front of the near plane (the exact projected bounds of the
 * sphere, not of a box around it). Spheres beyond the clipping range or of
 * zero range are left out; spheres that cross the near plane get every
 * tile.
 *
 * Given the depths of what each tile holds (SetTileDepths(), from the
 * lighting pass's depth reduction), Bin() culls by depth too (see
 * CullingModes): a tile with no covered pixel lists nothing, and a light is
 * listed only where its sphere meets the part of the tile's frustum that
 * holds covered pixels. No GL: vtkDeferredLightingPass uploads the result, and
 * the tests check it without a window.
 */

#ifndef vtkDeferredLightBinning_h
#define vtkDeferredLightBinning_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredLightBinning : public vtkObject
{
public:
  static vtkDeferredLightBinning* New();
  vtkTypeMacro(vtkDeferredLightBinning, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How Bin() culls. SCREEN: by the projected sphere only (tiles with no lit
   * pixel aside, when depths are given). DEPTH_BOUNDS: also by the box of
   * the tile's frustum between its nearest and farthest lit depth.
   * DEPTH_MASK: also by the 2.5D mask, the cells of that depth range (32,
   * even) that hold covered pixels. CLUSTERS: one list for each of 4 depth
   * slices of that range (8 cells each), culled by the slice's box; a pixel
   * reads its slice's list.
   */
  enum CullingModes
  {
    SCREEN = 0,
    DEPTH_BOUNDS = 1,
    DEPTH_MASK = 2,
    CLUSTERS = 3
  };

  /**
   * The depth reduction's layout: 32 mask cells and 4 slices a tile, and 8
   * floats a tile record.
   */
  static constexpr int NumberOfCells = 32;
  static constexpr int NumberOfSlices = 4;
  static constexpr int RecordSize = 8;

  /**
   * The depths of what each tile holds, for the depth culling modes: for
   * each tile of the next Bin()'s grid (from the bottom left, row by row),
   * the nearest and farthest view depth (distance in front of the eye, -z)
   * of its covered pixels, the 2.5D mask's low and high 16 bits (as exact
   * integers), then the number of covered pixels in each of the 4 slices. The
   * cell of depth d is floor(32 (d - near) / max(far - near, 1e-30)),
   * clamped to 0..31; slice s holds cells 8s..8s+7. nullptr, or a grid
   * other than Bin()'s: no depths (every pixel counts as covered, and Bin()
   * culls as SCREEN).
   */
  void SetTileDepths(const float* records, int tilesX, int tilesY);

  /**
   * Forget the lights (the tiles stay, empty).
   */
  void RemoveAllLights();

  /**
   * Add a light: its centre in view coordinates and its range (> 0). Its
   * index in the tiles is `index` (the lighting pass's light number).
   */
  void AddLight(const double centerVC[3], double range, int index);

  /**
   * Bin the lights added for a width x height image of tileSize-pixel tiles
   * (clamped to at least 1), with VTK's row-major projection matrix and the
   * camera's clipping range.
   */
  void Bin(const double projection[16], const double clippingRange[2], int width, int height,
    int tileSize, int culling = SCREEN);

  /**
   * The culling of the last Bin(): its argument, or SCREEN where it had no
   * depths.
   */
  int GetCulling() const { return this->Culling; }

  /**
   * Lists a tile of the last Bin(): 4 for CLUSTERS, 1 otherwise.
   */
  int GetNumberOfTileSlices() const { return this->TileSlices; }

  ///@{
  /**
   * The tiles of the last Bin(), from the bottom left, row by row.
   */
  int GetNumberOfTilesX() const { return this->TilesX; }
  int GetNumberOfTilesY() const { return this->TilesY; }
  ///@}

  /**
   * Number of lights that are in at least one tile.
   */
  int GetNumberOfBinnedLights() const { return this->NumberOfBinnedLights; }

  /**
   * Sum over the lists (tiles, or clusters) of the number of lights each
   * lists.
   */
  int GetNumberOfEntries() const { return this->NumberOfEntries; }

  /**
   * Number of lights tile (tx, ty) lists, and its k-th one (-1 outside).
   */
  int GetNumberOfTileLights(int tx, int ty) const;
  int GetTileLight(int tx, int ty, int k) const;

  /**
   * The same for slice s of tile (tx, ty) (CLUSTERS; slice 0 otherwise).
   */
  int GetNumberOfClusterLights(int tx, int ty, int s) const;
  int GetClusterLight(int tx, int ty, int s, int k) const;

  ///@{
  /**
   * All lists at once: list c (c = (ty * tiles x + tx) * slices + s) is
   * entries[offsets[c] .. offsets[c + 1]), in light order. Valid until the
   * next Bin().
   */
  const int* GetListOffsets() const;
  const int* GetListEntries() const;
  ///@}

  ///@{
  /**
   * Binned lights a covered pixel loops over in the last Bin(): the mean over
   * covered pixels and the most any covered pixel has (0 with none). Without depths
   * every pixel of the image counts.
   */
  double GetMeanLightsPerPixel() const { return this->MeanLightsPerPixel; }
  int GetMaximumLightsPerPixel() const { return this->MaximumLightsPerPixel; }
  ///@}

  /**
   * Normalized-device x (k = 0) and y (k = 1) bounds of the projection of
   * the sphere (c, r) (view coordinates, in front of the eye). Unbounded
   * sides are +/- VTK_DOUBLE_MAX.
   */
  static void GetSphereBounds(
    const double projection[16], const double c[3], double r, double lo[2], double hi[2]);

protected:
  vtkDeferredLightBinning();
  ~vtkDeferredLightBinning() override;

  int TilesX = 0;
  int TilesY = 0;
  int NumberOfBinnedLights = 0;
  int NumberOfEntries = 0;
  int Culling = SCREEN;
  int TileSlices = 1;
  double MeanLightsPerPixel = 0.0;
  int MaximumLightsPerPixel = 0;

private:
  vtkDeferredLightBinning(const vtkDeferredLightBinning&) = delete;
  void operator=(const vtkDeferredLightBinning&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
