/**
 * @class   vtkPVDeferredRenderView
 * @brief   A ParaView render view that draws each rank's geometry with
 * vtkDeferredPipeline (deferred lighting, SSAO, motion blur, temporal
 * anti-aliasing).
 *
 * The server-manager proxy is `views, DeferredRenderView` (vtkDeferred
 * plugin): in Python, `CreateView('DeferredRenderView')`. It is a render
 * view (as RenderViewWithEDL is) whose per-rank render pass, the one IceT
 * composites, is a vtkDeferredPipeline.
 *
 * First milestone: the whole pipeline runs per rank, before compositing, so
 * SSAO, motion blur and anti-aliasing see only the rank's own piece; a later
 * milestone runs them once on the composited image.
 *
 * The settings forward to the pipeline's stages, whose setters refuse NaN
 * and infinities with a warning and clamp out-of-range values.
 */
#ifndef vtkPVDeferredRenderView_h
#define vtkPVDeferredRenderView_h

#include "vtkDeferredViewModule.h" // for export macro
#include "vtkPVRenderView.h"

#include <string> // for FrameReportText

class vtkDeferredPipeline;

class VTKDEFERREDVIEW_EXPORT vtkPVDeferredRenderView : public vtkPVRenderView
{
public:
  static vtkPVDeferredRenderView* New();
  vtkTypeMacro(vtkPVDeferredRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The pipeline's switches (0/1): deferred lighting (default 1; 0 keeps
   * VTK's forward lighting with the effects over it), SSAO, motion blur and
   * temporal anti-aliasing (default 0).
   */
  void SetDeferredLighting(int on);
  int GetDeferredLighting();
  void SetSSAO(int on);
  int GetSSAO();
  void SetMotionBlur(int on);
  int GetMotionBlur();
  void SetAntiAliasing(int on);
  int GetAntiAliasing();
  ///@}

  ///@{
  /**
   * SSAO radius as a fraction of the diagonal of the opaque props' bounds
   * (default 0.05; negative or not finite: refused with a warning) and
   * intensity (exponent on the visibility, default 1, clamped to 0.01..16).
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
   * What this rank's pipeline ran and left out in its last frame, one stage
   * a line ("SSAO: ran" / "Motion blur: left out: disabled"), then the
   * channels' memory. Empty before the first frame.
   */
  const char* GetFrameReportText();

#ifndef __VTK_WRAP__
  /**
   * The pipeline, for settings the view has no property for (C++ only).
   */
  vtkDeferredPipeline* GetPipeline();
#endif

protected:
  vtkPVDeferredRenderView();
  ~vtkPVDeferredRenderView() override;

private:
  vtkPVDeferredRenderView(const vtkPVDeferredRenderView&) = delete;
  void operator=(const vtkPVDeferredRenderView&) = delete;

  vtkDeferredPipeline* Pipeline;
  std::string FrameReportText;
};

#endif
