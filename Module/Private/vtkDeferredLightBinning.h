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
 * tile. No GL: vtkDeferredLightingPass uploads the result, and the tests
 * check it without a window.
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
    int tileSize);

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
   * Sum over the tiles of the number of lights each lists.
   */
  int GetNumberOfEntries() const { return this->NumberOfEntries; }

  /**
   * Number of lights tile (tx, ty) lists, and its k-th one (-1 outside).
   */
  int GetNumberOfTileLights(int tx, int ty) const;
  int GetTileLight(int tx, int ty, int k) const;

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

private:
  vtkDeferredLightBinning(const vtkDeferredLightBinning&) = delete;
  void operator=(const vtkDeferredLightBinning&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
