/**
 * @class   vtkDeferredOutlines
 * @brief   Silhouette and crease lines from the G-buffer's depth and normals.
 *
 * A pixel of a lit surface in the G-buffer is on a line when it lies on
 * the near side of a depth discontinuity or of a crease (unlit points and
 * lines, which VTK draws without normals, get none: eye-dome lighting is
 * their cue). Depth: the second difference of the
 * inverse view depth (of the view depth in parallel projection) across the
 * pixel, along x or y, relative to the pixel's own, exceeds DepthThreshold;
 * it is zero on any plane, however slanted, so only steps and silhouettes
 * (the background counts as infinitely far) draw lines, on the nearer
 * surface. Crease: a neighbour's normal turns by more than CreaseAngle, and
 * the pixel is the nearer of the two. Lines are drawn Width pixels wide in
 * Color, over the lit frame (after SSAO and eye-dome lighting, before the
 * anti-aliasing, whose history then steadies them on still frames), only
 * where the frame shows the G-buffer's surface; overlays are drawn after.
 *
 * A stage of vtkDeferredPipeline (SetOutlines()) and of
 * vtkDeferredCompositedEffects. It reads DEPTH, NORMAL and MATERIAL and holds no
 * texture: its shader is kept by the frame for each window and renderer
 * (vtkDeferredFrameContext::ReadyQuad()).
 */

#ifndef vtkDeferredOutlines_h
#define vtkDeferredOutlines_h

#include "vtkDeferredStage.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredOutlines : public vtkDeferredStage
{
public:
  static vtkDeferredOutlines* New();
  vtkTypeMacro(vtkDeferredOutlines, vtkDeferredStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Line width in pixels, 1 to 8. Default 1.
   */
  vtkSetClampMacro(Width, int, 1, 8);
  vtkGetMacro(Width, int);
  ///@}

  ///@{
  /**
   * Line colour (RGB in [0, 1]). Default black.
   */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /**
   * Relative depth step that draws a line (the second difference of the
   * inverse depth over the pixel's own), above 0. Default 0.02: a step of
   * 2 % of the depth. A NaN is refused and a value out of range (1e-6 to
   * 100) clamped, each with a warning.
   */
  virtual void SetDepthThreshold(double value);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /**
   * Angle between neighbouring normals, in degrees, above which a crease
   * draws a line (0 to 180; 180: no creases). Default 40. A NaN is refused
   * and a value out of range clamped, each with a warning.
   */
  virtual void SetCreaseAngle(double value);
  vtkGetMacro(CreaseAngle, double);
  ///@}

  /**
   * Draw the lines into the framebuffer the frame context binds (its
   * viewport) from the G-buffer, filled this frame at the viewport's size
   * with DEPTH, NORMAL and MATERIAL. Returns false, drawing nothing, when
   * the G-buffer does not match the viewport or the shader does not build.
   */
  bool Render(vtkDeferredFrameContext* context) override;

  /**
   * Left out when nothing was drawn into the G-buffer.
   */
  std::string GetLeftOutReason(vtkDeferredFrameContext* context) override;

  /**
   * What the last Render() drew: { full-screen passes, bytes read a pixel,
   * bytes written a pixel } (see vtkDeferredFrameReport).
   */
  void GetStageCost(double cost[3]) override;

protected:
  vtkDeferredOutlines();
  ~vtkDeferredOutlines() override;

  int Width;
  double Color[3];
  double DepthThreshold;
  double CreaseAngle;

private:
  vtkDeferredOutlines(const vtkDeferredOutlines&) = delete;
  void operator=(const vtkDeferredOutlines&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
