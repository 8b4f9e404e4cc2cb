/**
 * @class   vtkDeferredEyeDomeLighting
 * @brief   Eye-dome lighting of the frame from the G-buffer's view depth.
 *
 * A depth cue that needs no normals, for point clouds, lines and surfaces
 * alike: each pixel the G-buffer covers is darkened by how much nearer
 * than it its 8 neighbours at Radius pixels are, measured in log view
 * depth (Boucheny 2009), `shade = exp(-Strength * mean(clamp(ln z - ln z_k, 0, ln 2)))`.
 * The background counts as infinitely far: next to a silhouette it gets a
 * dark rim (each nearer neighbour a step of ln 2), elsewhere it is kept.
 * Depth ratios, not depth values, set the shade, so it does not change
 * when the camera's clipping range does (unlike vtkEDLShading, which reads
 * the window depth between the near and far planes), nor with the scene's
 * units. The radius is in pixels: the dark rim keeps its width at any zoom
 * and window size.
 *
 * This is a stage of vtkDeferredPipeline (SetEyeDomeLighting()) and of
 * vtkDeferredCompositedEffects: it multiplies the frame's colour after the
 * lighting (and SSAO) and before the anti-aliasing and motion blur, only
 * where the frame shows the G-buffer's surface, so props drawn forward in
 * front of it and 2D overlays keep their colour. It holds no texture: its
 * shader is kept by the frame for each window and renderer
 * (vtkDeferredFrameContext::ReadyQuad()).
 */

#ifndef vtkDeferredEyeDomeLighting_h
#define vtkDeferredEyeDomeLighting_h

#include "vtkDeferredStage.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredEyeDomeLighting : public vtkDeferredStage
{
public:
  static vtkDeferredEyeDomeLighting* New();
  vtkTypeMacro(vtkDeferredEyeDomeLighting, vtkDeferredStage);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Darkening per unit of mean log-depth step, at least 0 (0: no change).
   * Default 20: a rim where half the neighbours are 10 % nearer is shaded
   * 0.35, a 1 % step 0.90. A NaN or infinite value is refused and a
   * negative one clamped to 0, each with a warning.
   */
  virtual void SetStrength(double value);
  vtkGetMacro(Strength, double);
  ///@}

  ///@{
  /**
   * Distance of the neighbours, in pixels (0.5 to 64). Default 2. A NaN
   * is refused and a value out of range clamped, each with a warning.
   */
  virtual void SetRadius(double value);
  vtkGetMacro(Radius, double);
  ///@}

  /**
   * Darken the colour of the framebuffer the frame context binds (its
   * viewport) with the view depth of the G-buffer, filled this frame at the
   * viewport's size with DEPTH. Returns false, drawing nothing, when the
   * G-buffer does not match the viewport or the shader does not build.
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
  vtkDeferredEyeDomeLighting();
  ~vtkDeferredEyeDomeLighting() override;

  double Strength;
  double Radius;

private:
  vtkDeferredEyeDomeLighting(const vtkDeferredEyeDomeLighting&) = delete;
  void operator=(const vtkDeferredEyeDomeLighting&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
