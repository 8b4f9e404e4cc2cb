/**
 * @class   vtkDeferredPipeline
 * @brief   Deferred lighting, SSAO, motion blur and temporal anti-aliasing in one render pass
 * that runs only what a frame needs.
 *
 * vtkDeferredPipeline is the one pass an application sets on a renderer:
 *
 * @code{.cpp}
 * vtkNew<vtkDeferredPipeline> pipeline;   // deferred lighting on, every effect off
 * pipeline->SetSSAO(true);
 * pipeline->SetMotionBlur(true);
 * renderer->SetPass(pipeline);
 * window->Render();
 * pipeline->GetFrameReport()->Print(cout); // what ran, what was left out and why
 * @endcode
 *
 * It owns the G-buffer (vtkGBufferPass) and the stages that read it:
 * deferred lighting (vtkDeferredLightingPass), ambient occlusion
 * (vtkDeferredSSAOPass) and motion blur (vtkRadiusMotionBlurPass); their
 * settings are reached through GetLightingPass() and the like. Each frame
 * it decides which stages run and allocates only the G-buffer channels
 * those stages read:
 * - deferred lighting reads ALBEDO, NORMAL, DEPTH and MATERIAL; SSAO reads
 *   NORMAL and DEPTH (inside deferred lighting it darkens ambient and
 *   diffuse light; over forward lighting it darkens the colour); motion
 *   blur reads DEPTH and VELOCITY and runs after the opaque frame (after
 *   translucent props and volumes too with its BlurNonOpaqueProps on, or
 *   when volumes have a front);
 * - with the blur's SetSubFrames(K) > 1, a last stage sums K renders and
 *   shows their average every K-th one; with the blur on, the G-buffer
 *   follows deforming data (vtkGBufferPass::SetFollowDeformation());
 * - volumes drawn by VTK's GPU ray caster get a front when SSAO or blur
 *   runs (vtkGBufferVolumeFront, GetVolumeFront()): SSAO's occluders and
 *   blur's depth and velocity include it;
 * - eye-dome lighting (SetEyeDomeLighting()) reads DEPTH and darkens the
 *   lit frame, after SSAO and before the anti-aliasing and the blur;
 *   outlines (SetOutlines()) read DEPTH, NORMAL and MATERIAL and draw after it;
 * - temporal anti-aliasing (SetAntiAliasing()) reads DEPTH, and VELOCITY
 *   on frames with motion; it runs after the opaque frame, before the
 *   blur, translucent props, volumes and overlays;
 * - motion blur runs only on frames where the camera or a prop moved;
 *   velocity stays allocated for 8 still frames (a change of channels
 *   makes the mappers rebuild their shaders), then is released;
 * - lighting is forward (VTK's own) when SetLighting(false), or when
 *   every effect is off and the renderer has at most
 *   GetMaximumForwardLights() lights on, where forward shading is cheaper
 *   and gives the same picture;
 * - a stage left out allocates nothing; translucent, volume and overlay
 *   stages run only when the scene has such props.
 * GetFrameReport() tells, after each Render(), what ran, what was left out
 * and why, the GPU time of each stage (with SetStageTiming()), the channels
 * and the GPU memory.
 *
 * The pipeline can be set on several renderers, in one window or several:
 * each renderer gets its own G-buffer, histories and passes, made in its
 * window. Effects can be toggled between frames, stages of one's own added
 * (AddStage(), vtkDeferredStage), and ReleaseGraphicsResources() may be
 * followed by more rendering.
 *
 * @sa vtkDeferredFrameReport vtkGBufferPass vtkDeferredLightingPass
 * vtkDeferredSSAOPass vtkRadiusMotionBlurPass vtkGBufferVolumeFront
 */

#ifndef vtkDeferredPipeline_h
#define vtkDeferredPipeline_h

#include "vtkRenderPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro

// The stages and the report, so that their settings are at hand.
#include "vtkDeferredEyeDomeLighting.h"      // for GetEyeDomeLightingPass()
#include "vtkDeferredFrameReport.h"          // for GetFrameReport()
#include "vtkDeferredLightingPass.h"         // for GetLightingPass()
#include "vtkDeferredOutlines.h"             // for GetOutlinesPass()
#include "vtkDeferredSSAOPass.h"             // for GetSSAOPass()
#include "vtkDeferredStage.h"                // for AddStage()
#include "vtkDeferredTemporalAntiAliasing.h" // for GetTemporalAntiAliasing()
#include "vtkGBufferPass.h"                  // for GetGBufferPass()
#include "vtkGBufferVolumeFront.h"           // for GetVolumeFront()
#include "vtkRadiusMotionBlurPass.h"         // for GetMotionBlurPass()

#include <memory> // for std::unique_ptr

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredPipeline : public vtkRenderPass
{
public:
  static vtkDeferredPipeline* New();
  vtkTypeMacro(vtkDeferredPipeline, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Deferred lighting (default on). Off: VTK's own forward lighting, with
   * the effects still applied over it.
   */
  vtkSetMacro(Lighting, bool);
  vtkGetMacro(Lighting, bool);
  vtkBooleanMacro(Lighting, bool);
  ///@}

  ///@{
  /**
   * Screen-space ambient occlusion (default off).
   */
  vtkSetMacro(SSAO, bool);
  vtkGetMacro(SSAO, bool);
  vtkBooleanMacro(SSAO, bool);
  ///@}

  ///@{
  /**
   * Eye-dome lighting (default off): a depth cue from the G-buffer's view
   * depth alone, for points, lines and surfaces alike
   * (vtkDeferredEyeDomeLighting, GetEyeDomeLightingPass()). It darkens
   * the lit frame (after SSAO, before anti-aliasing and motion blur) and
   * reads DEPTH only.
   */
  void SetEyeDomeLighting(bool on);
  bool GetEyeDomeLighting();
  vtkBooleanMacro(EyeDomeLighting, bool);
  ///@}

  ///@{
  /**
   * Outlines (default off): silhouette and crease lines from the G-buffer's
   * depth and normals (vtkDeferredOutlines, GetOutlinesPass(): width in
   * pixels, colour, depth threshold, crease angle), drawn over the lit
   * frame after eye-dome lighting and before the anti-aliasing.
   */
  void SetOutlines(bool on);
  bool GetOutlines();
  vtkBooleanMacro(Outlines, bool);
  ///@}

  ///@{
  /**
   * Motion blur (default off); runs only on frames with motion.
   */
  vtkSetMacro(MotionBlur, bool);
  vtkGetMacro(MotionBlur, bool);
  vtkBooleanMacro(MotionBlur, bool);
  ///@}

  ///@{
  /**
   * Temporal anti-aliasing (default off): the G-buffer is drawn with a
   * sub-pixel jitter and each frame is blended into a history reprojected
   * with the velocity (vtkDeferredTemporalAntiAliasing,
   * GetTemporalAntiAliasing()). Needs deferred lighting; overlays stay
   * sharp (drawn after it).
   */
  vtkSetMacro(AntiAliasing, bool);
  vtkGetMacro(AntiAliasing, bool);
  vtkBooleanMacro(AntiAliasing, bool);
  ///@}

  ///@{
  /**
   * Honour a multisampled window (default on): the window's samples do not
   * reach a deferred frame (the G-buffer has one sample a pixel), so when
   * the window asks for samples (VTK's default window does) and the frame
   * is lit deferred, temporal anti-aliasing runs as if SetAntiAliasing(true)
   * had been called; the report says so. What VTK draws itself (forward
   * lighting, translucent props, volumes, overlays) keeps the window's
   * multisampling. Off: anti-aliasing only when asked for.
   */
  vtkSetMacro(AutomaticAntiAliasing, bool);
  vtkGetMacro(AutomaticAntiAliasing, bool);
  vtkBooleanMacro(AutomaticAntiAliasing, bool);
  ///@}

  ///@{
  /**
   * Finish the first frame of the anti-aliasing's history in one Render()
   * in any window (default off): its jittered subframes
   * (vtkDeferredTemporalAntiAliasing::SetFirstFrameSubFrames()) are drawn
   * and averaged before the frame is shown, so that a screenshot after one
   * Render() is smooth. A multisampled window always has its first frame
   * finished (as VTK's multisampled frame is); a single-sampled one only
   * when this is on. The first frame costs about one deferred frame a
   * subframe; the frames after it one frame each. The report's
   * anti-aliasing stage says how many subframes a frame drew.
   */
  vtkSetMacro(FinishFirstFrame, bool);
  vtkGetMacro(FinishFirstFrame, bool);
  vtkBooleanMacro(FinishFirstFrame, bool);
  ///@}

  ///@{
  /**
   * Whether temporal anti-aliasing ran in the last frame (of `renderer`, or
   * of the renderer drawn last): asked for, or automatic in a multisampled
   * window.
   */
  bool GetAntiAliasingApplied() const;
  bool GetAntiAliasingApplied(vtkRenderer* renderer) const;
  ///@}

  ///@{
  /**
   * With lighting on and every effect off (SSAO, eye-dome lighting,
   * outlines, blur, anti-aliasing), light forward (VTK's shaders) when the
   * renderer has at most this many lights switched on: the picture is the
   * same and a G-buffer costs more than it saves. 0: always deferred.
   * Default 1 (see Documentation/design.md for the measurement).
   */
  vtkSetClampMacro(MaximumForwardLights, int, 0, 1024);
  vtkGetMacro(MaximumForwardLights, int);
  ///@}

  ///@{
  /**
   * Time each stage on the GPU with GL timer queries, for the report's
   * GetStageMilliseconds() (-1 when off, or where the driver has none).
   * Default off: the queries are not free everywhere (on Mesa's llvmpipe
   * they cost about 12 ms a frame on the bunny at 1280x720, a fifth of the
   * frame).
   */
  vtkSetMacro(StageTiming, bool);
  vtkGetMacro(StageTiming, bool);
  vtkBooleanMacro(StageTiming, bool);
  ///@}

  ///@{
  /**
   * The stages, for their settings (method, radius, tile size, ...).
   * The pipeline decides when they run and which G-buffer channels exist.
   * Each renderer has its own (made in its window, with its own history);
   * these are the current renderer's (the last one drawn, or the first's
   * before any frame), and a setting changed on them reaches every
   * renderer's at its next frame.
   */
  vtkGBufferPass* GetGBufferPass();
  vtkDeferredLightingPass* GetLightingPass();
  vtkDeferredSSAOPass* GetSSAOPass();
  vtkDeferredEyeDomeLighting* GetEyeDomeLightingPass();
  vtkDeferredOutlines* GetOutlinesPass();
  vtkRadiusMotionBlurPass* GetMotionBlurPass();
  vtkGBufferVolumeFront* GetVolumeFront();
  ///@}

  /**
   * The anti-aliasing stage of the renderer last drawn (one per renderer,
   * as the G-buffer: its history is of that renderer's pixels), for its
   * settings and state (GetConverged()).
   */
  vtkDeferredTemporalAntiAliasing* GetTemporalAntiAliasing();

  /**
   * What the last Render() ran, left out and why, and cost. Waits for the
   * GPU times of that frame (the render window's context is made current).
   */
  vtkDeferredFrameReport* GetFrameReport();

  ///@{
  /**
   * Whether the last Render() (of `renderer`, or of the renderer drawn
   * last) blurred its picture: the motion blur stage ran because a prop it
   * holds, or the camera, moved on screen. False on still frames, unless the
   * blur's HoldMotion repeats the last motion, and when only props the blur
   * cannot reach moved (the report lists them: GetUnblurredProp()).
   */
  bool GetMotionBlurApplied() const;
  bool GetMotionBlurApplied(vtkRenderer* renderer) const;
  ///@}

  ///@{
  /**
   * Add a stage of one's own (vtkDeferredStage) at a point of the frame
   * (vtkDeferredStage::Point: AFTER_LIGHTING, AFTER_ANTI_ALIASING,
   * AFTER_OPAQUE, BEFORE_OVERLAYS), after the stages already there; it
   * runs when enabled, with the G-buffer channels and products it declared.
   * RemoveStage() takes it out and gives back what it holds (the built-in
   * eye-dome lighting and outlines stay: switch them off). Both return
   * whether they changed the list; a stage is added once.
   */
  bool AddStage(vtkDeferredStage* stage, int where);
  bool RemoveStage(vtkDeferredStage* stage);
  ///@}

  ///@{
  /**
   * The registered stages, built-in first (eye-dome lighting, outlines),
   * in the order they run at each point.
   */
  int GetNumberOfStages();
  vtkDeferredStage* GetStage(int i);
  ///@}

  /**
   * How many states the registered stages keep, one for each stage that
   * ran in a window and renderer (its shader, its state object): a stage
   * left out, a renderer deleted, a window released keep none.
   */
  int GetNumberOfStageStates();

  /**
   * GPU memory the frame of one renderer holds (its G-buffer, histories and
   * the targets of its passes), in bytes; 0 for a renderer it has not drawn.
   * Each renderer sharing the pipeline has its own, kept in its window.
   */
  vtkTypeInt64 GetAllocatedBytes(vtkRenderer* renderer);

  /**
   * Draw the frame; see the class description.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Release every stage's textures, framebuffers, shaders and timers.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

protected:
  vtkDeferredPipeline();
  ~vtkDeferredPipeline() override;

  bool Lighting;
  bool SSAO;
  bool MotionBlur;
  bool AntiAliasing;
  bool AutomaticAntiAliasing;
  bool FinishFirstFrame;
  int MaximumForwardLights;
  bool StageTiming;

private:
  vtkDeferredPipeline(const vtkDeferredPipeline&) = delete;
  void operator=(const vtkDeferredPipeline&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
