/**
 * @class   vtkGBufferTargets
 * @brief   The G-buffer's textures and framebuffer, one table row per target.
 *
 * vtkGBufferTargets allocates the render targets of the channels asked for
 * (vtkGBufferPass::Channel bits) at a size, drops the others, attaches them
 * to one framebuffer in table order, clears each to its own neutral value,
 * and reads them back. The table (formats and why, in vtkGBufferTargets.cxx)
 * is the one place a channel's storage is defined. The depth attachment
 * always exists. Used by vtkGBufferPass.
 */

#ifndef vtkGBufferTargets_h
#define vtkGBufferTargets_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <functional> // for ClearAndDraw()
#include <memory>     // for std::unique_ptr
#include <string>     // for GetOutputAssignments()
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class vtkImageData;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkObject;
struct vtkDeferredStageCost;
class vtkTextureObject;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkGBufferTargets : public vtkObject
{
public:
  static vtkGBufferTargets* New();
  vtkTypeMacro(vtkGBufferTargets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Physical render targets; a channel owns one or two of them.
   */
  enum Target
  {
    DIFFUSE = 0,
    AMBIENT,
    NORMAL,
    VIEW_DEPTH,
    MATERIAL,
    VELOCITY,
    NUMBER_OF_TARGETS
  };

  /**
   * The channel (vtkGBufferPass::Channel) a target belongs to, its name,
   * and the first target of a channel (-1 if none).
   */
  static int GetTargetChannel(int target);
  static const char* GetTargetName(int target);
  static int GetFirstTarget(int channel);

  /**
   * Make the targets of the channels in `channelMask` exist at the size,
   * but those in `leftOutTargets` (bits 1 << Target: a scene that writes
   * nothing there), and bind the framebuffer (GL_FRAMEBUFFER) with all of
   * them as draw buffers.
   * `layoutChanged` tells whether the attachments changed (the mapper
   * shaders then write other outputs). Returns false, allocating nothing
   * more, if the size is outside the GL's limits, and false if the
   * framebuffer is incomplete; GetLastError() then says which.
   */
  bool Update(vtkOpenGLRenderWindow* renWin, int channelMask, int width, int height,
    bool& layoutChanged, int leftOutTargets = 0);

  /**
   * Update(), warning through `reporter` (once, until a frame succeeds
   * again) when the targets cannot be made.
   */
  bool UpdateOrWarn(vtkObject* reporter, vtkOpenGLRenderWindow* renWin, int channelMask, int width,
    int height, bool& layoutChanged, int leftOutTargets = 0);

  /**
   * Why the last Update() failed ("" if it did not).
   */
  const char* GetLastError() const;

  /**
   * Fragment-shader lines that write each (target, GLSL value) pair to the
   * target's attachment, for the targets attached now
   * ("gl_FragData[attachment] = value;"); for full-screen passes that fill
   * the targets themselves.
   */
  std::string GetOutputAssignments(const std::vector<std::pair<int, const char*>>& values) const;

  /**
   * Clear every attached target to its neutral value and the depth to 1
   * (the framebuffer must be bound).
   */
  void Clear();

  /**
   * Fill the bound targets: with blending off (it would mix packed data
   * with what lies behind), the viewport and scissor on the whole
   * width x height, depth writes on, Clear() them, then call `draw`; the
   * GL state is restored after.
   */
  void ClearAndDraw(
    vtkOpenGLState* ostate, int width, int height, const std::function<void()>& draw);

  ///@{
  /**
   * Colour attachment of a target (-1 if not allocated), number of them,
   * the channels allocated now (a mask), and the targets of those
   * channels that the last Update() left out (bits 1 << Target).
   */
  int GetAttachment(int target) const;
  void GetAttachments(int attachments[]) const; // NUMBER_OF_TARGETS of them
  int GetNumberOfAttachments() const;
  int GetAllocatedChannels() const;
  int GetLeftOutTargets() const;
  ///@}

  ///@{
  /**
   * The textures (nullptr if not allocated) and the framebuffer.
   */
  vtkTextureObject* GetTexture(int target);
  vtkTextureObject* GetChannelTexture(int channel, int index = 0); // a channel's index-th target
  vtkTextureObject* GetDepthTexture();
  vtkOpenGLFramebufferObject* GetFramebuffer();
  ///@}

  /**
   * Read a target (as `components` floats a pixel) or the depth attachment
   * back; needs the context current. Empty if not allocated.
   */
  std::vector<float> Read(int target, int components);
  std::vector<float> ReadDepth();

  /**
   * Read a channel (vtkGBufferChannels) of a width x height frame into
   * `output` as vtkGBufferPass::ReadChannel() gives it: decoded (normals,
   * material markers), with view positions reconstructed through the
   * drawn projection (row-major) for DEPTH. Makes the targets' context
   * current. Returns false, with `why` said, when there is no output, the
   * channel is unknown or was not allocated, or the frame had no size.
   */
  bool ReadChannel(int channel, int width, int height, const double drawnProjection[16],
    vtkImageData* output, std::string& why);

  /**
   * GPU memory held by the textures now, in bytes; and a pixel (with the
   * depth attachment or without).
   */
  vtkTypeInt64 GetAllocatedBytes() const;
  double GetBytesPerPixel(bool depth = true) const;

  /**
   * What filling the targets cost this frame (vtkDeferredStageCost):
   * cleared by Update(), added to by Clear() (every attachment written) and
   * by the full-screen passes that fill them.
   */
  vtkDeferredStageCost& GetCost();

  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkGBufferTargets();
  ~vtkGBufferTargets() override;

private:
  vtkGBufferTargets(const vtkGBufferTargets&) = delete;
  void operator=(const vtkGBufferTargets&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
