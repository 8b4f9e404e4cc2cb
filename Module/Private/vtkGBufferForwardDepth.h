/**
 * @class   vtkGBufferForwardDepth
 * @brief   Puts the props a G-buffer cannot hold into it as solid, still, unshaded things.
 *
 * The props that keep VTK's forward path (vtkGBufferPass::CanHold() says
 * no: emissive splats, mappers other than VTK's) are drawn by VTK after the
 * G-buffer is composed. Without their depth, SSAO and motion blur would see
 * the background or what is behind them: a moving object's streak could
 * paint over one in front of it. vtkGBufferForwardDepth draws their opaque
 * geometry into the G-buffer with colour writes off (depth only, VTK's own
 * shaders: the same programs that draw them later, so the same depths), and
 * where they won the depth test writes their view depth, a normal facing the
 * camera, zero velocity and the forward marker of the MATERIAL channel
 * (gbIsOccludable() in vtkGBufferCommon.glsl: never darkened by SSAO).
 * It costs two depth copies and a full-screen pass, only on frames with
 * such props; the copies are given back on the first frame without.
 */

#ifndef vtkGBufferForwardDepth_h
#define vtkGBufferForwardDepth_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkGBufferTargets;
class vtkMatrix4x4;
class vtkPropCollection;
class vtkRenderState;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkGBufferForwardDepth : public vtkObject
{
public:
  static vtkGBufferForwardDepth* New();
  vtkTypeMacro(vtkGBufferForwardDepth, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * With the G-buffer of `targets` bound and filled with the held props:
   * draw the opaque 3D props of `props` into it as described above.
   * `projection` is the G-buffer's (row-major). Returns how many props VTK
   * drew (0, and nothing done, when none has opaque 3D geometry).
   */
  int Render(const vtkRenderState* s, vtkPropCollection* props, vtkGBufferTargets* targets,
    vtkMatrix4x4* projection);

  /**
   * GPU memory of the two depth copies (0 until a frame needed them).
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  /**
   * Release the depth copies and the shader.
   */
  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkGBufferForwardDepth();
  ~vtkGBufferForwardDepth() override;

private:
  vtkGBufferForwardDepth(const vtkGBufferForwardDepth&) = delete;
  void operator=(const vtkGBufferForwardDepth&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
