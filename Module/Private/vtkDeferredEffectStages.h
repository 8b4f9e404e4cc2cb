// vtkDeferredEffectStages: the effects' stage records, written once (private).
//
// SSAO, anti-aliasing, motion blur and the registered stages (vtkDeferredStage:
// eye-dome lighting, outlines, a user's) run in both orchestrators: in
// vtkDeferredPipeline on the G-buffer it filled, and in
// vtkDeferredCompositedEffects on a G-buffer filled from a composited
// depth. Each function here gives an effect's stage for the frame graph
// (vtkDeferredFrameGraph): what it reads and writes, its work and its
// release, so that an effect's record is one line in each orchestrator's
// list. What differs between the two (why an effect is left out, what the
// anti-aliasing calls moving, what a release keeps) is a parameter.
#ifndef vtkDeferredEffectStages_h
#define vtkDeferredEffectStages_h

#include "vtkDeferredFrameGraph.h"

#include <functional>
#include <string>

class vtkDeferredFrameReport;
class vtkDeferredSSAOPass;
class vtkDeferredStage;
class vtkDeferredTemporalAntiAliasing;
class vtkGBufferPass;
class vtkRadiusMotionBlurPass;
class vtkRenderState;
class vtkWindow;

/// What a frame's effect stages share.
struct VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredStageFrame
{
  const vtkRenderState* State = nullptr; ///< what the effects draw into
  vtkGBufferPass* GBuffer = nullptr;
  vtkDeferredFrameContext* Context = nullptr;            ///< the products ("ao", "volumeFront")
  vtkDeferredFrameContext::StateStore* States = nullptr; ///< the renderer's stage states
  const bool* HaveGBuffer = nullptr;      ///< set once the G-buffer stage ran
  std::function<void()> BindTarget;       ///< before an effect draws (none: the bound one)
};

namespace vtkDeferredEffectStages
{
/// SSAO: the occlusion of the G-buffer (occluders: the volume front, when
/// there is one), published as "ao"; with `overFrame` it also darkens the
/// frame's colour (over forward lighting, or a composited frame) and writes
/// no product.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage SSAO(vtkDeferredSSAOPass* ssao,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, bool overFrame,
  std::function<void()> skip);

/// The display of SSAO's occlusion (reads "ao"): the pass on its own shows it.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage SSAODisplay(
  vtkDeferredSSAOPass* ssao, const vtkDeferredStageFrame& frame);

/// A G-buffer made from a composited depth (`fill` makes it: "" when made,
/// else why not); culled when no running stage reads it, then `skip`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage CompositedGBuffer(
  vtkGBufferPass* gbuffer, std::function<std::string()> fill, std::function<void()> skip);

/// The report of a frame with nothing to draw into: its G-buffer stage
/// (composited or not) left out, and why.
VTKRENDERINGDEFERRED_NO_EXPORT void ReportNothingToDraw(
  vtkDeferredFrameReport* report, bool composited);

/// A registered stage (vtkDeferredStage: a built-in effect such as eye-dome
/// lighting or outlines, or a user's): left out when disabled (`disabled`
/// says so), late when there is no G-buffer or the stage says why
/// (GetLeftOutReason()); when it does not run it gives back what it holds
/// in `window`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage Registered(vtkDeferredStage* stage,
  const vtkDeferredStageFrame& frame, const std::string& disabled, vtkWindow* window);

/// Temporal anti-aliasing of the frame; `moving()` says whether velocity
/// reprojects the history this frame, `subFrame()` (if given) whether this
/// pass is another subframe of the same frame (averaged in); pixels faster
/// than `freshSpeed` (pixels a frame) take the frame alone; `note`, if any,
/// is the report's.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage AntiAliasing(
  vtkDeferredTemporalAntiAliasing* antiAliasing, const vtkDeferredStageFrame& frame,
  const std::string& leftOut, int channels, std::function<bool()> moving,
  std::function<void()> skip, const std::string& note = std::string(),
  std::function<bool()> subFrame = std::function<bool()>(), double freshSpeed = 1e30);

/// Motion blur of the frame (volumes moved by their front's velocity);
/// `blurred` is set to whether it changed the frame. When it did not, the
/// stage is reported as left out with `nothingMoved` (unless empty: the
/// orchestrator says why itself).
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage MotionBlur(
  vtkRadiusMotionBlurPass* blur, const vtkDeferredStageFrame& frame, const std::string& leftOut,
  bool* blurred, const std::string& nothingMoved, std::function<void()> skip);
}

#endif
// VTK-HeaderTest-Exclude: vtkDeferredEffectStages.h
