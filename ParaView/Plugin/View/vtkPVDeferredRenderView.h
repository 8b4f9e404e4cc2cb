/**
 * @class   vtkPVDeferredRenderView
 * @brief   A ParaView render view with deferred lighting per rank and SSAO,
 * eye-dome lighting, outlines, temporal anti-aliasing and motion blur after
 * compositing.
 *
 * The server-manager proxy is `views, DeferredRenderView` (vtkDeferred
 * plugin): in Python, `CreateView('DeferredRenderView')`. It is a render
 * view (as RenderViewWithEDL is) whose per-rank render pass, the one IceT
 * composites, is a vtkDeferredPipeline.
 *
 * What is local to a pixel runs on each rank before IceT composites: the
 * G-buffer and deferred lighting (vtkDeferredPipeline as the render pass).
 * What reads neighbouring pixels runs once, on the composited colour and
 * depth: SSAO, eye-dome lighting, outlines, anti-aliasing and motion blur
 * (vtkDeferredCompositedEffects as the
 * image-processing pass; its blur follows the camera's motion, the only
 * motion a depth image holds). So their pictures do not depend on how the
 * data is split. For anti-aliasing the jitter moves the camera's window
 * centre on every rank alike. When ParaView composites in order (volumes or
 * translucent geometry on several ranks) IceT hands over no depth, and the
 * effects after compositing are left out with a warning.
 *
 * The settings forward to the stages (the pipeline's lighting, the
 * effects' SSAO and blur), whose setters refuse NaN and infinities with a
 * warning and clamp out-of-range values.
 */
#ifndef vtkPVDeferredRenderView_h
#define vtkPVDeferredRenderView_h

#include "vtkDeferredViewModule.h" // for export macro
#include "vtkPVRenderView.h"

#include "vtkSmartPointer.h" // for the passes

#include <string> // for FrameReportText

class vtkDeferredCompositedEffects;
class vtkDeferredPipeline;
class vtkImageProcessingPass;
class vtkRenderPass;

class VTKDEFERREDVIEW_EXPORT vtkPVDeferredRenderView : public vtkPVRenderView
{
public:
  static vtkPVDeferredRenderView* New();
  vtkTypeMacro(vtkPVDeferredRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The switches (0/1): deferred lighting, per rank (default 1; 0 keeps
   * VTK's forward lighting with the effects over it); SSAO, eye-dome
   * lighting, outlines, motion blur and temporal anti-aliasing, after compositing
   * (default 0).
   */
  void SetDeferredLighting(int on);
  int GetDeferredLighting();
  void SetSSAO(int on);
  int GetSSAO();
  void SetEyeDomeLighting(int on);
  int GetEyeDomeLighting();
  void SetOutlines(int on);
  int GetOutlines();
  void SetMotionBlur(int on);
  int GetMotionBlur();
  void SetAntiAliasing(int on);
  int GetAntiAliasing();
  ///@}

  ///@{
  /**
   * SSAO radius as a fraction of the diagonal of all ranks' geometry
   * bounds (ParaView's synchronized bounds; default 0.05; negative or not finite: refused with a
   * warning) and intensity (exponent on the visibility, default 1, clamped to 0.01..16).
   */
  void SetSSAORadius(double radius);
  double GetSSAORadius();
  void SetSSAOIntensity(double intensity);
  double GetSSAOIntensity();
  ///@}

  ///@{
  /**
   * Motion blur shutter (fraction of the frame interval, default 0.5,
   * clamped to 0..1) and samples per pixel in moving tiles (default 16,
   * clamped to 1..128).
   */
  void SetMotionBlurShutter(double shutter);
  double GetMotionBlurShutter();
  void SetMotionBlurSamples(int samples);
  int GetMotionBlurSamples();
  ///@}

  /**
   * What the last frame ran and left out, one stage a line: first the
   * effects after compositing ("Composited SSAO: ran", "Composited Motion
   * blur: left out: switched off"), then this rank's pipeline ("Deferred
   * lighting: ran"), then its memory. Empty before the first frame.
   */
  const char* GetFrameReportText();

#ifndef __VTK_WRAP__
  /**
   * The per-rank pipeline and the effects after compositing, for settings
   * the view has no property for (C++ only).
   */
  vtkDeferredPipeline* GetPipeline();
  vtkDeferredCompositedEffects* GetEffects()
  {
    return this->Effects;
  }
#endif

protected:
  vtkPVDeferredRenderView();
  ~vtkPVDeferredRenderView() override;

  /**
   * Before each render: SSAO's radius is a fraction of the diagonal of the
   * bounds of all ranks' geometry (ParaView's synchronized bounds), not of
   * the root's own piece.
   */
  void Render(bool interactive, bool skip_rendering) override;

private:
  vtkPVDeferredRenderView(const vtkPVDeferredRenderView&) = delete;
  void operator=(const vtkPVDeferredRenderView&) = delete;

  void UpdateEffects();
  bool OrderedCompositing = false; // volumes or translucency on several ranks: no depth
  bool WarnedOrderedCompositing = false;

  vtkDeferredPipeline* Pipeline;                       // per rank, before compositing
  vtkDeferredCompositedEffects* Effects;               // once, on the composited image
  vtkSmartPointer<vtkRenderPass> RenderPass;           // the pipeline, then FXAA if last
  vtkSmartPointer<vtkImageProcessingPass> EffectsPass; // the effects
  std::string FrameReportText;
};

#endif
