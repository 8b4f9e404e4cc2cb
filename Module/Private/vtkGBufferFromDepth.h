/**
 * @class   vtkGBufferFromDepth
 * @brief   Fills G-buffer targets from a window depth image (a composited frame).
 *
 * After compositing (IceT in ParaView, or any pass that hands over only
 * colour and depth) the G-buffer's props are on other processes. The effects
 * that read neighbours (SSAO, motion blur) still need view depth, normals and
 * velocity; this class writes them from the depth image into the targets
 * bound: view depth and the depth attachment, the normal of the surface the
 * depth describes, every covered pixel lit, and the camera's motion as
 * velocity (props' own motion is not in a depth image). Used by
 * vtkGBufferPass::FillFromDepth().
 */

#ifndef vtkGBufferFromDepth_h
#define vtkGBufferFromDepth_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkGBufferTargets;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkGBufferFromDepth : public vtkObject
{
public:
  static vtkGBufferFromDepth* New();
  vtkTypeMacro(vtkGBufferFromDepth, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * With the targets bound: clear them, then write them from `windowDepth` (a
   * depth texture of the targets' size). `drawnProjection` is the one the
   * depth was drawn with (row-major; jittered, for anti-aliasing),
   * `projection` this frame's without the jitter, `viewToLastClip` takes
   * this frame's view coordinates to last frame's clip coordinates: the
   * velocity is the difference of the last two (no jitter in it). Returns
   * false if the shader does not build.
   */
  bool Render(vtkOpenGLRenderWindow* renWin, vtkTextureObject* windowDepth,
    vtkGBufferTargets* targets, vtkMatrix4x4* drawnProjection, vtkMatrix4x4* projection,
    vtkMatrix4x4* viewToLastClip);

  /**
   * Release the shader.
   */
  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkGBufferFromDepth();
  ~vtkGBufferFromDepth() override;

private:
  vtkGBufferFromDepth(const vtkGBufferFromDepth&) = delete;
  void operator=(const vtkGBufferFromDepth&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
