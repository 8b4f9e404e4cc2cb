// vtkDeferredPipelineStages: the stage records only vtkDeferredPipeline
// runs (private).
//
// The stages of a frame drawn from the scene, besides the G-buffer's fill
// and the effects (vtkDeferredEffectStages): the volumes' front, the
// deferred lighting, and what VTK draws around the deferred frame (the
// forward props, translucent props, volumes, overlays) and the subframes'
// sum. Each function gives one record for the frame graph
// (vtkDeferredFrameGraph), so that the pipeline's Render() is its list.
// The props each draws are added to `*rendered`.
#ifndef vtkDeferredPipelineStages_h
#define vtkDeferredPipelineStages_h

#include "vtkDeferredEffectStages.h"

#include <functional>
#include <string>

class vtkDeferredLightingPass;
class vtkDeferredPropCompositor;
class vtkDeferredFrameReport;
class vtkGBufferPass;
class vtkOpenGLRenderWindow;
class vtkGBufferVolumeFront;
class vtkRadiusMotionBlurPass;
class vtkWindow;

namespace vtkDeferredPipelineStages
{
/// The G-buffer's fill (`fill`, which draws it with the frame's jitter and
/// channels); culled when no running stage reads a channel, then `skip`.
/// `note`: what the report says of it after it ran.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage GBuffer(vtkGBufferPass* gbuffer,
  std::function<void()> fill, std::function<void()> skip, std::function<std::string()> note);

/// The G-buffer of a pass on its own: asked for the channels `*channels`
/// holds when it runs (added to those it was asked for), drawn, its props
/// added to `*rendered`; `*have` is set when it matches `viewport`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage RequestedGBuffer(
  vtkGBufferPass* gbuffer, const vtkRenderState* s, const int viewport[4], const int* channels,
  bool* have, int* rendered);

/// Compile a pass's own list into `*channels` and run it in `context` (no
/// jitter, no stage states), into the pass's own `report`.
VTKRENDERINGDEFERRED_NO_EXPORT void RunOnItsOwn(vtkDeferredFrameGraph& graph,
  vtkDeferredFrameReport* report, vtkDeferredFrameContext* context, const vtkRenderState* s,
  vtkGBufferPass* gbuffer, const int viewport[4], vtkOpenGLRenderWindow* renWin, int* channels);

/// A stage that draws props with `draw` (it returns how many), added to
/// `*rendered`; left out with `leftOut`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage Draw(
  const char* name, const std::string& leftOut, std::function<int()> draw, int* rendered);

/// VTK's forward lighting of the opaque props (`draw`: the props drawn),
/// left out with `leftOut`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage ForwardLighting(
  const std::string& leftOut, std::function<int()> draw, int* rendered);

/// The volumes' front ("volumeFront": SSAO's occluders, the blur's
/// motion), with velocity when `velocity`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage VolumeFront(
  vtkGBufferVolumeFront* front, const vtkDeferredStageFrame& frame, const std::string& leftOut,
  bool velocity, std::function<void()> skip);

/// VTK's lighting from the G-buffer, darkened by "ao" when there is one.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage DeferredLighting(
  vtkDeferredLightingPass* lighting, const vtkDeferredStageFrame& frame, const std::string& leftOut,
  std::function<void()> skip);

/// The opaque props the G-buffer does not hold, drawn by VTK depth tested
/// against the deferred frame (the compositor split the props already).
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage ForwardProps(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame,
  const std::string& leftOut, int* rendered);

/// Translucent props, volumes and 2D props (each left out when the scene
/// has none); a translucent stage left out gives back its targets in `w`.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage Translucent(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame, vtkWindow* w,
  int* rendered);
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage Volumes(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame, int* rendered);
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage Overlays(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame, int* rendered);

/// The frame added to the blur's subframe average.
VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph::Stage SubFrames(
  vtkRadiusMotionBlurPass* blur, const vtkDeferredStageFrame& frame, const std::string& leftOut);
}

#endif
// VTK-HeaderTest-Exclude: vtkDeferredPipelineStages.h
