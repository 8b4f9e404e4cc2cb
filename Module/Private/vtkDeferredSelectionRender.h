// vtkDeferredSelectionRender: the renders of a pick or a selection (private).
//
// vtkRenderer::PickProp() and vtkHardwareSelector render through the
// renderer's pass with the renderer's selector set; each pass of the
// selector reads ids back from the colour buffer. A point selection renders
// once more before that, with no selector yet, for the depth buffer
// (vtkOpenGLHardwareSelector::BeginSelection()). A pass of vtkDeferred that
// is the renderer's pass (the pipeline, the passes on their own, the
// composited effects) hands its render here first: for these renders it
// draws what VTK's own renderer draws, with no lighting, effect, jitter or
// history, and says so in the frame report. One for each renderer.
#ifndef vtkDeferredSelectionRender_h
#define vtkDeferredSelectionRender_h

#include "vtkRenderingDeferredModule.h" // for export macro

class vtkDeferredFrameReport;
class vtkRenderState;

class VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredSelectionRender
{
public:
  /// True when the render is one of a selection (IsSelecting() or
  /// IsDepthPrepass()). Then it is done: VTK's selection render of the props
  /// (the renderer's pick list when it has one), or their opaque geometry
  /// for the depth, into the bound framebuffer; `*rendered` is the number of
  /// props drawn. The report, when given, holds one stage, "Selection" or
  /// "Selection depth", and keeps its allocated bytes and channels (a pick
  /// frees and makes nothing). False for a frame, which is noted for
  /// IsDepthPrepass().
  bool Render(const vtkRenderState* s, vtkDeferredFrameReport* report, int* rendered);

  /// True when `s`'s renderer renders for its selector.
  static bool IsSelecting(const vtkRenderState* s);

  /// True when the render is the one vtkOpenGLHardwareSelector makes before
  /// a point selection, with no selector set yet, "to set the zbuffer".
  /// VTK sets no flag for it; it is known by the state VTK's selector leaves
  /// (vtkHardwareSelector::CaptureBuffers(), BeginSelection()): swap buffers
  /// off, no samples, a black background with no gradient and neither
  /// buffer preserved, where the renderer's last frame swapped and had a
  /// background of another colour or samples.
  bool IsDepthPrepass(const vtkRenderState* s) const;

  /// For a pass whose delegate draws a selection's renders (the composited
  /// effects): true when the render is one of a selection, and then the
  /// report holds one stage, "Selection", that says so; false for a frame,
  /// which is noted for IsDepthPrepass().
  bool IsDelegated(const vtkRenderState* s, vtkDeferredFrameReport* report);

private:
  struct Key
  {
    bool Swap = false;
    bool Black = false;
    int Samples = 0;
  };
  static bool KeyOf(const vtkRenderState* s, Key& key);
  bool HaveLastFrame = false;
  Key LastFrame;
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredSelectionRender.h
