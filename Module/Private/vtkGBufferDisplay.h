// vtkGBufferDisplay: shows one channel of a G-buffer on screen (private).
//
// The debug display of vtkGBufferPass (SetDisplayChannel()): a full-screen
// pass that draws the channel's first target, mapped to colours, with the
// G-buffer's depth. What the G-buffer does not hold is the compositor's.
#ifndef vtkGBufferDisplay_h
#define vtkGBufferDisplay_h

#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory>

class vtkGBufferTargets;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkWindow;

class VTKRENDERINGDEFERRED_NO_EXPORT vtkGBufferDisplay
{
public:
  vtkGBufferDisplay();
  ~vtkGBufferDisplay();
  vtkGBufferDisplay(const vtkGBufferDisplay&) = delete;
  vtkGBufferDisplay& operator=(const vtkGBufferDisplay&) = delete;

  /// Clear `viewport` (x, y, w, h) of the bound framebuffer as the renderer
  /// would, then draw `channel` of the targets there with their depth; the
  /// view depth is shown over `clippingRange`, velocity times
  /// `velocityScale`. False if the shader could not be built.
  bool Render(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, const int viewport[4],
    vtkGBufferTargets* targets, int channel, const double clippingRange[2], double velocityScale);

  void ReleaseGraphicsResources(vtkWindow* w);

private:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
};

#endif
// VTK-HeaderTest-Exclude: vtkGBufferDisplay.h
