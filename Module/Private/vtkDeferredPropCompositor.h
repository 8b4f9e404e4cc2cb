/**
 * @class   vtkDeferredPropCompositor
 * @brief   Draws what a G-buffer does not hold: forward, translucent, volume and overlay props.
 *
 * vtkDeferredPropCompositor splits a render state's props into those a
 * G-buffer holds (CanHold()) and those left to VTK's
 * forward path, and draws the latter, and everything that is not opaque
 * geometry, into the framebuffer bound at the time, depth tested against the
 * depth there (the G-buffer's, written by whoever composed the opaque
 * frame):
 * - RenderForwardOpaque(): the opaque geometry of the forward props;
 * - RenderTranslucent(): translucent props, with depth peeling when the
 *   renderer asks for it and VTK's order-independent blending otherwise,
 *   as vtkRenderer does;
 * - RenderVolumes(), RenderOverlays(): volumes and 2D props.
 * The Has...() queries cost no rendering, so that a pipeline can leave a
 * stage out and say why. Each passes' resources are made on first use.
 */

#ifndef vtkDeferredPropCompositor_h
#define vtkDeferredPropCompositor_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkProp;
class vtkPropCollection;
class vtkRenderState;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkDeferredPropCompositor : public vtkObject
{
public:
  static vtkDeferredPropCompositor* New();
  vtkTypeMacro(vtkDeferredPropCompositor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Whether a G-buffer holds the prop: VTK's OpenGL poly-data mappers (and
   * those that draw through them: composite, data set, glyph, molecule and
   * opaque point-Gaussian mappers), image slices, and assemblies of such
   * parts. vtkGBufferPass::CanHold() is this.
   */
  static bool CanHold(vtkProp* prop);

  /**
   * The bounds of the visible held props of the last Split() (deleted ones
   * skipped); false if there is none.
   */
  bool GetHeldPropBounds(double bounds[6]);

  /**
   * Sort the state's props into held (by the G-buffer) and forward ones.
   * With `holdAll` every prop counts as held (a G-buffer whose geometry a
   * delegate pass draws).
   */
  void Split(const vtkRenderState* s, bool holdAll);

  ///@{
  /**
   * The props of the last Split(): held ones (as an array for a render
   * state), forward ones, and the forward ones with opaque geometry.
   */
  vtkProp** GetHeldProps();
  int GetNumberOfHeldProps() const;
  /**
   * The i-th held prop of the last Split(), or nullptr if it was deleted
   * since (what is read after the frame: GetHeldProps() is the frame's own).
   */
  vtkProp* GetHeldProp(int i) const;
  int GetNumberOfForwardProps() const;
  vtkPropCollection* GetForwardOpaqueProps();
  ///@}

  ///@{
  /**
   * Whether the state has translucent geometry, volumes, or 2D props.
   */
  static bool HasTranslucent(const vtkRenderState* s);
  static bool HasVolumes(const vtkRenderState* s);
  static bool HasOverlays(const vtkRenderState* s);
  ///@}

  /**
   * Whether a prop of the state may give its fragments an ambient colour:
   * an actor (or an assembly's part) with an ambient coefficient above 0,
   * front or back, or that draws edges or vertices (VTK colours those
   * through the ambient term), or an image slice with one (VTK's default
   * image property has ambient 1). False lets the G-buffer leave its ambient
   * target out: the colour is zero everywhere.
   */
  static bool NeedsAmbientColor(const vtkRenderState* s);

  ///@{
  /**
   * Draw into the bound framebuffer; each returns the props drawn.
   */
  int RenderForwardOpaque(const vtkRenderState* s);
  int RenderTranslucent(const vtkRenderState* s);
  int RenderVolumes(const vtkRenderState* s);
  int RenderOverlays(const vtkRenderState* s);
  int RenderNonOpaque(const vtkRenderState* s); // the last three
  ///@}

  /**
   * Release the translucent passes' targets only (depth peeling, blending),
   * if they were used: for frames without translucent props.
   */
  void ReleaseTranslucentResources(vtkWindow* w);

  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkDeferredPropCompositor();
  ~vtkDeferredPropCompositor() override;

private:
  vtkDeferredPropCompositor(const vtkDeferredPropCompositor&) = delete;
  void operator=(const vtkDeferredPropCompositor&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
