/**
 * @class   vtkGBufferVolumeFront
 * @brief   The front of volumes, for the effects: view depth and velocity of the nearest thing.
 *
 * A volume is drawn by VTK after the opaque frame, and a G-buffer holds
 * none of it: SSAO would not see it, and motion blur would smear it with
 * the velocity of what lies behind. vtkGBufferVolumeFront ray casts the
 * volumes of a frame once more, through VTK's own GPU ray-cast mapper (its
 * shader gets vtkGBufferVolumeFrontFS.glsl through the render-pass hooks):
 * a ray stops where its accumulated opacity reaches OpacityThreshold, or at
 * the G-buffer's opaque depth. The result is two textures the size of the
 * G-buffer: the view depth and the screen velocity of the nearest thing at
 * each pixel, the volume's front where there is one in front, the
 * G-buffer's surfaces elsewhere (0 view depth: background); with the view
 * depth, what the nearest thing lets through (0 for surfaces, 1 minus
 * OpacityThreshold for a front), by which SSAO weighs its occlusion. SSAO takes its
 * occluders, motion blur its velocities and depths from them; the G-buffer
 * itself, which lighting reads, is left as it is.
 *
 * Volumes other than vtkGPUVolumeRayCastMapper's (vtkSmartVolumeMapper
 * uses it) are left out. VTK 9.1's mapper reads window coordinates, so the
 * renderer must start at the window's origin (RenderFront() says no
 * otherwise). It costs one more ray cast, to the front only, on frames with
 * volumes and an effect that reads it.
 */

#ifndef vtkGBufferVolumeFront_h
#define vtkGBufferVolumeFront_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkGBufferPass;
class vtkProp;
class vtkRenderState;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGDEFERRED_EXPORT vtkGBufferVolumeFront : public vtkObject
{
public:
  static vtkGBufferVolumeFront* New();
  vtkTypeMacro(vtkGBufferVolumeFront, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The accumulated opacity (0 to 1) at which a ray marks a volume's
   * front. Default 0.3: where it hides a third of what lies behind (on
   * the carotid's faint volume 0.5 marks only its densest vessels).
   */
  virtual void SetOpacityThreshold(double value);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  /**
   * Whether a prop is a volume drawn by VTK's GPU ray caster (directly or
   * through a vtkSmartVolumeMapper): one whose front this class casts.
   */
  static bool HasFront(vtkProp* prop);

  /**
   * Why the state's volumes cannot have a front this frame ("" if they
   * can): no volume with VTK's GPU ray-cast mapper, or a renderer away from
   * the window's origin.
   */
  static std::string WhyNot(const vtkRenderState* s);

  /**
   * Ray cast the fronts of the state's volumes over the G-buffer, which
   * must be filled for this frame (its view depth; its velocity too if it
   * has one). Returns false, and makes nothing, when WhyNot() says so.
   */
  bool RenderFront(const vtkRenderState* s, vtkGBufferPass* gbuffer);

  ///@{
  /**
   * The nearest thing's view depth and transmittance (RG32F, 0 depth on
   * the background) and
   * velocity (RG32F, pixels per frame; nullptr when the G-buffer had no
   * velocity) from the last RenderFront().
   */
  vtkTextureObject* GetViewDepthTexture();
  vtkTextureObject* GetVelocityTexture();
  ///@}

  /**
   * Number of volumes of the last RenderFront() that moved on screen
   * (themselves or the camera).
   */
  int GetNumberOfMovingVolumes() const;

  /**
   * GPU memory of the textures (0 until a frame needed them).
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  /**
   * What its last RenderFront() drew (the ray caster's work not counted):
   * the full-screen passes, and the bytes they read and wrote a pixel of the
   * frame, each texture or target counted once a pass (see
   * vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  /**
   * Release the textures and shaders.
   */
  void ReleaseGraphicsResources(vtkWindow* w);

  /**
   * Take the settings of `other`, not its state, results or GPU resources
   * (vtkDeferredPipeline keeps an instance for each renderer, all with the
   * settings last changed on any of them).
   */
  void CopySettings(vtkGBufferVolumeFront* other);

protected:
  vtkGBufferVolumeFront();
  ~vtkGBufferVolumeFront() override;

  double OpacityThreshold;

private:
  vtkGBufferVolumeFront(const vtkGBufferVolumeFront&) = delete;
  void operator=(const vtkGBufferVolumeFront&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
