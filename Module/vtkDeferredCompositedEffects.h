/**
 * @class   vtkDeferredCompositedEffects
 * @brief   SSAO, eye-dome lighting, anti-aliasing and motion blur on a composited frame
 * (colour and depth only).
 *
 * In parallel rendering (ParaView's IceT, or any compositor that hands back
 * colour and depth) each process draws its piece of the data; the effects
 * that read neighbouring pixels would miss the occluders and surfaces of the
 * other pieces if computed before compositing. This image-processing pass
 * runs them once, after: its delegate draws (and composites) the frame into
 * a colour and a depth texture, a G-buffer is made from that depth alone
 * (vtkGBufferPass::FillFromDepth(): view depth, normals of the depth's
 * surface, the camera's motion), then SSAO and eye-dome lighting darken
 * the colour, outlines are drawn over it, temporal
 * anti-aliasing resolves it and the blur smears it, and the result, with its
 * depth, goes to the target.
 *
 * Because it reads only the composited colour, depth and camera, the result
 * is the same however the data is split over processes. What it cannot see:
 * a prop's own motion (only the camera's is in a depth image), the
 * G-buffer's exact normals (they come from depth differences), and which
 * pixels VTK drew unlit (every covered pixel is occluded). Pixel-local work
 * (deferred lighting) belongs before compositing: vtkDeferredPipeline with
 * lighting alone, as the delegate's geometry pass.
 *
 * With every effect off the delegate draws straight into the target and the
 * pass holds nothing. GetFrameReport() says what ran and why not.
 */

#ifndef vtkDeferredCompositedEffects_h
#define vtkDeferredCompositedEffects_h

#include "vtkImageProcessingPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkDeferredEyeDomeLighting;
class vtkDeferredFrameReport;
class vtkDeferredOutlines;
class vtkDeferredSSAOPass;
class vtkDeferredStage;
class vtkDeferredTemporalAntiAliasing;
class vtkGBufferPass;
class vtkRadiusMotionBlurPass;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredCompositedEffects : public vtkImageProcessingPass
{
public:
  static vtkDeferredCompositedEffects* New();
  vtkTypeMacro(vtkDeferredCompositedEffects, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Screen-space ambient occlusion of the composited frame. Default off.
   */
  vtkSetMacro(SSAO, bool);
  vtkGetMacro(SSAO, bool);
  vtkBooleanMacro(SSAO, bool);
  ///@}

  ///@{
  /**
   * Eye-dome lighting of the composited frame, from its depth (see
   * vtkDeferredEyeDomeLighting). Default off.
   */
  void SetEyeDomeLighting(bool on);
  bool GetEyeDomeLighting();
  vtkBooleanMacro(EyeDomeLighting, bool);
  ///@}

  ///@{
  /**
   * Outlines of the composited frame, from its depth and the normals made
   * from it (see vtkDeferredOutlines). Default off.
   */
  void SetOutlines(bool on);
  bool GetOutlines();
  vtkBooleanMacro(Outlines, bool);
  ///@}

  ///@{
  /**
   * Motion blur of the camera's motion. Default off.
   */
  vtkSetMacro(MotionBlur, bool);
  vtkGetMacro(MotionBlur, bool);
  vtkBooleanMacro(MotionBlur, bool);
  ///@}

  ///@{
  /**
   * Temporal anti-aliasing of the composited frame. The delegate draws each
   * frame with the camera's window centre moved by the stage's sub-pixel
   * jitter (every prop, on every process alike, since each process's pass
   * follows the same sequence), and the resolve blends it into the history
   * with the camera's motion. Default off.
   */
  vtkSetMacro(AntiAliasing, bool);
  vtkGetMacro(AntiAliasing, bool);
  vtkBooleanMacro(AntiAliasing, bool);
  ///@}

  ///@{
  /**
   * A stage of one's own (vtkDeferredStage), as vtkDeferredPipeline::AddStage():
   * it runs on the composited frame (after IceT in ParaView), from the
   * G-buffer made from the composited depth (vtkGBufferPass::FillFromDepth()).
   * The points after the anti-aliasing's come last (the frame is whole).
   */
  bool AddStage(vtkDeferredStage* stage, int where);
  bool RemoveStage(vtkDeferredStage* stage);
  ///@}

  ///@{
  /**
   * The stages, for their settings (radius, intensity, shutter, ...).
   */
  vtkDeferredSSAOPass* GetSSAOPass();
  vtkDeferredEyeDomeLighting* GetEyeDomeLightingPass();
  vtkDeferredOutlines* GetOutlinesPass();
  vtkRadiusMotionBlurPass* GetMotionBlurPass();
  vtkDeferredTemporalAntiAliasing* GetTemporalAntiAliasing();
  vtkGBufferPass* GetGBufferPass();
  ///@}

  /**
   * What the last Render() ran and left out, and why.
   */
  vtkDeferredFrameReport* GetFrameReport();

  /**
   * GPU memory held (colour and depth copies, G-buffer, stages), in bytes.
   */
  vtkTypeInt64 GetAllocatedBytes();

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkDeferredCompositedEffects();
  ~vtkDeferredCompositedEffects() override;

  bool SSAO;
  bool MotionBlur;
  bool AntiAliasing;

private:
  vtkDeferredCompositedEffects(const vtkDeferredCompositedEffects&) = delete;
  void operator=(const vtkDeferredCompositedEffects&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
