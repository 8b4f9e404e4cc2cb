#include "vtkDeferredPipeline.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDeferredAppearance.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredEffectStages.h"
#include "vtkDeferredFrameContext.h"
#include "vtkDeferredFrameGraph.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredPipelineStages.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredStage.h"
#include "vtkDeferredSelectionRender.h"
#include "vtkDeferredStageList.h"
#include "vtkGBufferMotion.h"
#include "vtkGBufferPass.h"
#include "vtkGBufferVolumeFront.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightsPass.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <functional>
#include <list>
#include <set>
#include <string>
#include <vector>

namespace
{
int Bit(int channel)
{
  return 1 << channel;
}

// The passes one renderer draws its frame with besides its G-buffer and
// anti-aliasing: each renderer has its own, so that their histories (SSAO's
// accumulation, the blur's subframes and held motion) and their GL objects
// (made in that renderer's window) are its own, and windows that alternate
// rebuild nothing. Their settings are kept alike (vtkInternals::Synchronize()).
struct RendererPasses
{
  vtkNew<vtkDeferredLightingPass> Lighting;
  vtkNew<vtkDeferredSSAOPass> SSAO;
  vtkNew<vtkRadiusMotionBlurPass> Blur;
  vtkNew<vtkGBufferVolumeFront> VolumeFront;
  vtkNew<vtkDeferredPropCompositor> Compositor;
  vtkSmartPointer<vtkSequencePass> ForwardOpaque =
    vtkDeferredPassUtilities::NewLightsAndOpaquePass();
  vtkDeferredFrameGraph Graph; // its GPU timers

  void Release(vtkWindow* w)
  {
    this->Graph.ReleaseGraphicsResources();
    this->Lighting->ReleaseGraphicsResources(w);
    this->SSAO->ReleaseGraphicsResources(w);
    this->Blur->ReleaseGraphicsResources(w);
    this->VolumeFront->ReleaseGraphicsResources(w);
    this->Compositor->ReleaseGraphicsResources(w);
    this->ForwardOpaque->ReleaseGraphicsResources(w);
  }
  vtkTypeInt64 GetAllocatedBytes()
  {
    return this->Lighting->GetAllocatedBytes() + this->SSAO->GetAllocatedBytes() +
      this->Blur->GetAllocatedBytes() + this->VolumeFront->GetAllocatedBytes();
  }
};

// What one renderer needs of its own: the G-buffer (with the motion
// tracker, whose matrices belong to that renderer's camera and props), the
// anti-aliasing history (of its pixels), the passes of its frame and the
// registered stages' states.
struct RendererState
{
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkGBufferPass> GBuffer;
  vtkSmartPointer<vtkDeferredTemporalAntiAliasing> AntiAliasing;
  std::shared_ptr<RendererPasses> Passes = std::make_shared<RendererPasses>();
  vtkWeakPointer<vtkWindow> Window; // where its GL objects live (its last frame's)
  // That window's address, to know it when it releases what lives in it
  // while it is deleted (Window is cleared then).
  const vtkWindow* WindowAddress = nullptr;
  bool TrackedLastFrame = false;
  bool LastFrameBlurred = false; // for the blur's HoldMotion
  bool LastFrameAntiAliased = false;
  // The matrices of the props the blur cannot reach at the last frame: what
  // moved is said in the report.
  std::vector<std::pair<vtkWeakPointer<vtkProp>, std::array<double, 16>>> UnblurredMatrices;
  // The renderer's renders (its StartEvent) and how many there were at this
  // pipeline's last frame: a renderer that rendered without the pipeline
  // (another pass set meanwhile) starts its motion history afresh.
  unsigned long RenderStarts = 0;
  unsigned long RenderStartsAtLastFrame = 0;
  unsigned long StartObserver = 0;
  // The registered stages' states for this renderer (vtkDeferredFrameContext::SetState()).
  vtkDeferredFrameContext::StateStore StageStates;
  // Its picks and selections, which are no frames.
  vtkDeferredSelectionRender Selection;
  // How the props the G-buffer holds looked at the last frame.
  vtkDeferredAppearance Appearance;

  void Observe(vtkRenderer* ren)
  {
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(this);
    count->SetCallback([](vtkObject*, unsigned long, void* state, void*)
      { ++static_cast<RendererState*>(state)->RenderStarts; });
    this->StartObserver = ren->AddObserver(vtkCommand::StartEvent, count);
  }
  void StopObserving()
  {
    if (this->Renderer && this->StartObserver)
    {
      this->Renderer->RemoveObserver(this->StartObserver);
    }
    this->StartObserver = 0;
  }
  bool WarnedEmptyViewport = false; // per renderer: another's frames do not re-arm it
};

}

class vtkDeferredPipeline::vtkInternals
{
public:
  std::list<RendererState> Renderers; // stable addresses
  RendererState* Current = nullptr;
  vtkDeferredStageList Stages; // the registration list
  vtkNew<vtkDeferredFrameContext> Context;
  vtkNew<vtkDeferredFrameReport> Report;
  std::set<std::string> WarnedForward;   // props described once
  std::set<std::string> WarnedUnblurred; // moving props not blurred, once each
  // The window where the registered stages' own GL objects live (a stage
  // that keeps its resources in its per-renderer state has none).
  vtkWeakPointer<vtkWindow> StageWindow;

  // What a renderer's state holds in `w` (its window's context) is given
  // back: its G-buffer, history, passes and stage states.
  void Release(RendererState& state, vtkWindow* w)
  {
    state.GBuffer->ReleaseGraphicsResources(w);
    state.AntiAliasing->ReleaseGraphicsResources(w);
    state.Passes->Release(w);
    this->Stages.ReleaseStates(state.StageStates, w);
    state.TrackedLastFrame = false;
  }

  // The settings of each renderer's passes are those last changed on any
  // renderer's (what GetSSAOPass() and the like return is the current
  // renderer's): `state`'s take the newest.
  // A new state's passes (made later than the others, with VTK's
  // defaults) take the newest of the others' first (`others`).
  template <typename Get>
  void SynchronizeOne(RendererState& state, Get get, bool others)
  {
    auto* mine = get(state);
    decltype(mine) newest = others ? nullptr : mine;
    for (RendererState& other : this->Renderers)
    {
      auto* theirs = get(other);
      if (theirs != mine && (!newest || theirs->GetMTime() > newest->GetMTime()))
      {
        newest = theirs;
      }
    }
    if (newest && newest != mine)
    {
      mine->CopySettings(newest);
    }
  }
  void Synchronize(RendererState& state, bool others = false)
  {
    this->SynchronizeOne(
      state, [](RendererState& r) { return r.Passes->Lighting.GetPointer(); }, others);
    this->SynchronizeOne(
      state, [](RendererState& r) { return r.Passes->SSAO.GetPointer(); }, others);
    this->SynchronizeOne(
      state, [](RendererState& r) { return r.Passes->Blur.GetPointer(); }, others);
    this->SynchronizeOne(
      state, [](RendererState& r) { return r.Passes->VolumeFront.GetPointer(); }, others);
    this->SynchronizeOne(
      state, [](RendererState& r) { return r.AntiAliasing.GetPointer(); }, others);
  }

  // One frame of one renderer: what its stages share, set by Begin() and
  // Decide(), and what they found.
  struct Frame
  {
    vtkDeferredPipeline* Pipeline = nullptr;
    const vtkRenderState* S = nullptr;
    vtkRenderer* Ren = nullptr;
    vtkOpenGLRenderWindow* Window = nullptr;
    int Viewport[4] = { 0, 0, 0, 0 };
    RendererState* State = nullptr;
    RendererPasses* Passes = nullptr;
    vtkGBufferPass* GBuffer = nullptr;
    vtkDeferredTemporalAntiAliasing* AntiAliasing = nullptr;
    // The decisions.
    int Lights = 0;
    int Samples = 0;
    bool Deferred = false;
    bool AutomaticAntiAliasing = false;
    bool AntiAliasingOn = false;
    bool AutomaticYields = false;
    bool LooksChanged = false; // colours or data changed, nothing moved: the history restarts
    double FreshSpeed = 1e30;  // pixels faster skip the history (the blur smears them)
    bool AntiAliasingRuns = false;
    bool Tracking = false;
    bool Motion = false;       // velocity is written: what moved, or the blur's held motion
    bool Moved = false;        // something really moved (anti-aliasing reprojects by it)
    bool KeepVelocity = false; // velocity stays over a few still frames
    bool BlurRuns = false;
    bool BlurLast = false;
    bool SubFrames = false;
    int FirstFrameSubFrames = 1; // jittered subframes of this Render() (a finished first frame)
    int SubFramePass = 0;        // the one drawn now
    int AntiAliasingPosition = -1;
    double Jitter[2] = { 0.0, 0.0 };
    std::string FrontAvailable; // why volumes get no front ("" they do)
    // What the stages share and found.
    vtkDeferredStageFrame Shared;
    int Channels = 0; // what the G-buffer holds: set once the list is compiled
    bool HaveGBuffer = false;
    bool HaveFront = false;
    bool Blurred = false;
    int BlurPosition = -1;
  };
  using Stage = vtkDeferredFrameGraph::Stage;
  bool Begin(vtkDeferredPipeline* pipeline, const vtkRenderState* s, Frame& f);
  void Decide(Frame& f);
  void AddLightingStages(Frame& f);
  void AddFrameStages(Frame& f);
  void ReportUnreached(Frame& f);
  // What a stage that does not run holds is given back.
  template <typename Holder>
  static void Release(const Frame& f, Holder* holder)
  {
    if (holder->GetAllocatedBytes() > 0)
    {
      holder->ReleaseGraphicsResources(f.Window);
    }
  }

  vtkInternals()
  {
    this->Stages.AddBuiltIns();
    this->Renderers.emplace_back();
    this->Renderers.back().GBuffer = vtkSmartPointer<vtkGBufferPass>::New();
    this->Renderers.back().AntiAliasing = vtkSmartPointer<vtkDeferredTemporalAntiAliasing>::New();
    this->Current = &this->Renderers.back();
  }

  // The state of a renderer; the first renderer takes the entry made at
  // construction, so that GetGBufferPass() before any Render() is the one
  // used.
  const RendererState* Find(vtkRenderer* ren) const
  {
    for (const RendererState& state : this->Renderers)
    {
      if (ren && state.Renderer == ren)
      {
        return &state;
      }
    }
    return nullptr;
  }

  // The states of renderers deleted since: their stage states are released
  // in `w` (the shared stages' window), and they are dropped.
  void Prune(vtkWindow* w)
  {
    for (auto state = this->Renderers.begin(); state != this->Renderers.end();)
    {
      if (!state->Renderer && state->StartObserver != 0 && &*state != this->Current)
      {
        // What it holds lives in its window's context: given back there,
        // then this frame's window is current again. A window already gone
        // took its GL objects along.
        if (vtkWindow* window = state->Window)
        {
          window->MakeCurrent();
          this->Release(*state, window);
          w->MakeCurrent();
        }
        state = this->Renderers.erase(state);
      }
      else
      {
        ++state;
      }
    }
  }

  RendererState& StateOf(vtkRenderer* ren)
  {
    for (RendererState& state : this->Renderers)
    {
      if (state.Renderer == ren)
      {
        return state;
      }
    }
    for (RendererState& state : this->Renderers)
    {
      if (!state.Renderer && state.GBuffer->GetAllocatedBytes() == 0)
      {
        state = RendererState{ ren, state.GBuffer, state.AntiAliasing, state.Passes };
        state.GBuffer->ResetMotion();
        state.AntiAliasing->ResetHistory();
        state.Observe(ren);
        return state;
      }
    }
    this->Renderers.push_back(RendererState{ ren, vtkSmartPointer<vtkGBufferPass>::New(),
      vtkSmartPointer<vtkDeferredTemporalAntiAliasing>::New() });
    this->Renderers.back().Observe(ren);
    this->Synchronize(this->Renderers.back(), true);
    return this->Renderers.back();
  }
};

namespace
{
// The lights the frame is lit with: VTK creates its headlight during the
// first frame's light update, after this is asked.
int NumberOfLightsOn(vtkRenderer* ren)
{
  if (ren->GetLights()->GetNumberOfItems() == 0)
  {
    return ren->GetAutomaticLightCreation() ? 1 : 0;
  }
  int count = 0;
  vtkCollectionSimpleIterator it;
  ren->GetLights()->InitTraversal(it);
  while (vtkLight* light = ren->GetLights()->GetNextLight(it))
  {
    count += light->GetSwitch() > 0 ? 1 : 0;
  }
  return count;
}

// A prop as its class and its mapper's.
std::string Describe(vtkProp* prop)
{
  std::string text = prop->GetClassName();
  vtkAbstractMapper* mapper = nullptr;
  if (vtkActor* actor = vtkActor::SafeDownCast(prop))
  {
    mapper = actor->GetMapper();
  }
  else if (vtkVolume* volume = vtkVolume::SafeDownCast(prop))
  {
    mapper = volume->GetMapper();
  }
  return mapper ? text + " (" + mapper->GetClassName() + ")" : text;
}
}

vtkStandardNewMacro(vtkDeferredPipeline);

//------------------------------------------------------------------------------
vtkDeferredPipeline::vtkDeferredPipeline()
  : Lighting(true)
  , SSAO(false)
  , MotionBlur(false)
  , AntiAliasing(false)
  , AutomaticAntiAliasing(true)
  , FinishFirstFrame(false)
  , MaximumForwardLights(1)
  , StageTiming(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredPipeline::~vtkDeferredPipeline()
{
  for (RendererState& state : this->Internals->Renderers)
  {
    state.StopObserving();
  }
  // Destroyed while the renderers' windows live: each renderer's state
  // gives back what it holds there (a window already gone took its context
  // along).
  for (RendererState& state : this->Internals->Renderers)
  {
    if (vtkWindow* window = state.Window)
    {
      window->MakeCurrent();
      this->Internals->Release(state, window);
    }
  }
  if (vtkWindow* window = this->Internals->StageWindow)
  {
    window->MakeCurrent();
    this->Internals->Stages.ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
vtkGBufferPass* vtkDeferredPipeline::GetGBufferPass()
{
  return this->Internals->Current->GBuffer;
}

vtkDeferredLightingPass* vtkDeferredPipeline::GetLightingPass()
{
  return this->Internals->Current->Passes->Lighting;
}

vtkDeferredSSAOPass* vtkDeferredPipeline::GetSSAOPass()
{
  return this->Internals->Current->Passes->SSAO;
}

vtkDeferredEyeDomeLighting* vtkDeferredPipeline::GetEyeDomeLightingPass()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>();
}

vtkDeferredOutlines* vtkDeferredPipeline::GetOutlinesPass()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>();
}

vtkRadiusMotionBlurPass* vtkDeferredPipeline::GetMotionBlurPass()
{
  return this->Internals->Current->Passes->Blur;
}

vtkGBufferVolumeFront* vtkDeferredPipeline::GetVolumeFront()
{
  return this->Internals->Current->Passes->VolumeFront;
}

vtkDeferredTemporalAntiAliasing* vtkDeferredPipeline::GetTemporalAntiAliasing()
{
  return this->Internals->Current->AntiAliasing;
}

//------------------------------------------------------------------------------
vtkDeferredFrameReport* vtkDeferredPipeline::GetFrameReport()
{
  this->Internals->Current->Passes->Graph.ResolveTimes(this->Internals->Report);
  return this->Internals->Report;
}

//------------------------------------------------------------------------------
void vtkDeferredPipeline::SetEyeDomeLighting(bool on)
{
  this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>()->SetEnabled(on);
}

bool vtkDeferredPipeline::GetEyeDomeLighting()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>()->GetEnabled();
}

void vtkDeferredPipeline::SetOutlines(bool on)
{
  this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>()->SetEnabled(on);
}

bool vtkDeferredPipeline::GetOutlines()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>()->GetEnabled();
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::AddStage(vtkDeferredStage* stage, int where)
{
  const bool added = this->Internals->Stages.Add(this, stage, where);
  if (added)
  {
    this->Modified();
  }
  return added;
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::RemoveStage(vtkDeferredStage* stage)
{
  vtkInternals& internals = *this->Internals;
  std::vector<vtkDeferredFrameContext::StateStore*> stores;
  for (RendererState& state : internals.Renderers)
  {
    stores.push_back(&state.StageStates);
  }
  const bool removed = internals.Stages.Remove(stage, internals.StageWindow, stores);
  if (removed)
  {
    this->Modified();
  }
  return removed;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredPipeline::GetAllocatedBytes(vtkRenderer* renderer)
{
  for (RendererState& state : this->Internals->Renderers)
  {
    if (renderer && state.Renderer == renderer)
    {
      return state.GBuffer->GetAllocatedBytes() + state.AntiAliasing->GetAllocatedBytes() +
        state.Passes->GetAllocatedBytes();
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkDeferredPipeline::GetNumberOfStageStates()
{
  size_t count = 0;
  for (const RendererState& state : this->Internals->Renderers)
  {
    count += state.StageStates.size();
  }
  return static_cast<int>(count);
}

//------------------------------------------------------------------------------
int vtkDeferredPipeline::GetNumberOfStages()
{
  return this->Internals->Stages.GetNumberOfStages();
}

vtkDeferredStage* vtkDeferredPipeline::GetStage(int i)
{
  return this->Internals->Stages.GetStage(i);
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::GetMotionBlurApplied() const
{
  return this->Internals->Current && this->Internals->Current->LastFrameBlurred;
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::GetAntiAliasingApplied() const
{
  return this->Internals->Current && this->Internals->Current->LastFrameAntiAliased;
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::GetMotionBlurApplied(vtkRenderer* renderer) const
{
  const RendererState* state = this->Internals->Find(renderer);
  return state && state->LastFrameBlurred;
}

//------------------------------------------------------------------------------
bool vtkDeferredPipeline::GetAntiAliasingApplied(vtkRenderer* renderer) const
{
  const RendererState* state = this->Internals->Find(renderer);
  return state && state->LastFrameAntiAliased;
}

//------------------------------------------------------------------------------
// The start of a renderer's frame: its state, its window (what it held in
// another one is given back there), its passes' settings. False when there
// is nothing to draw into.
bool vtkDeferredPipeline::vtkInternals::Begin(
  vtkDeferredPipeline* pipeline, const vtkRenderState* s, Frame& f)
{
  f.Pipeline = pipeline;
  f.S = s;
  f.Ren = s->GetRenderer();
  RendererState& state = this->StateOf(f.Ren);
  f.Window =
    vtkDeferredPassUtilities::BeginFrame(pipeline, s, f.Viewport, state.WarnedEmptyViewport);
  if (!f.Window)
  {
    vtkDeferredEffectStages::ReportNothingToDraw(this->Report, false);
    state.TrackedLastFrame = false; // the next frame starts afresh
    return false;
  }
  this->Current = &state;
  // Each renderer's passes live in its window; a registered stage that holds
  // GL objects of its own (not in its per-renderer state) gives them back
  // in the last window's context when the frame moves to another window.
  if (this->StageWindow && this->StageWindow != f.Window)
  {
    this->StageWindow->MakeCurrent();
    this->Stages.ReleaseGraphicsResources(this->StageWindow);
    f.Window->MakeCurrent();
  }
  this->StageWindow = f.Window;
  if (state.Window && state.Window != f.Window)
  {
    // The renderer moved to another window: what it held stays in the old one.
    state.Window->MakeCurrent();
    this->Release(state, state.Window);
    f.Window->MakeCurrent();
  }
  state.Window = f.Window;
  state.WindowAddress = f.Window;
  this->Synchronize(state);
  this->Prune(f.Window);
  // Frames the renderer drew without this pipeline (another pass meanwhile):
  // what moved then is no motion of this frame. (A caller that renders the
  // pipeline itself, or several times a frame, starts no renderer frame.)
  if (state.RenderStarts > state.RenderStartsAtLastFrame + 1)
  {
    state.TrackedLastFrame = false;
  }
  state.RenderStartsAtLastFrame = state.RenderStarts;
  f.State = &state;
  f.Passes = state.Passes.get();
  f.GBuffer = state.GBuffer;
  f.AntiAliasing = state.AntiAliasing;
  return true;
}

//------------------------------------------------------------------------------
// The decisions that several stages share: lit deferred or forward, the
// anti-aliasing (asked for, or automatic in a multisampled window), the
// motion (the one policy, vtkGBufferMotion::Decide()).
void vtkDeferredPipeline::vtkInternals::Decide(Frame& f)
{
  vtkDeferredPipeline* p = f.Pipeline;
  f.Lights = NumberOfLightsOn(f.Ren);
  // Forward only when no effect needs a G-buffer either: drawing the held
  // props into it and again forward would make VTK rebuild their shaders
  // twice a frame (a change in the number of render passes on a prop).
  const bool forwardCheaper = p->Lighting && !p->SSAO && !this->Stages.ReadGBuffer() &&
    !p->MotionBlur && !p->AntiAliasing && p->MaximumForwardLights > 0 &&
    f.Lights <= p->MaximumForwardLights;
  f.Deferred = p->Lighting && !forwardCheaper;
  // A multisampled window's samples do not reach a deferred frame: its
  // edges are smoothed over frames instead (AutomaticAntiAliasing).
  f.Samples = f.Window->GetMultiSamples();
  f.AutomaticAntiAliasing =
    !p->AntiAliasing && p->AutomaticAntiAliasing && f.Deferred && f.Samples > 0;
  f.AntiAliasingOn = p->AntiAliasing || f.AutomaticAntiAliasing;
  // Motion blur and anti-aliasing's reprojection read velocity (the latter
  // runs with deferred lighting only).
  f.Tracking = p->MotionBlur || (f.AntiAliasingOn && p->Lighting);
  f.GBuffer->SetFollowDeformation(f.Tracking); // moving points are motion too
  if (f.Tracking)
  {
    if (!f.State->TrackedLastFrame)
    {
      f.GBuffer->ResetMotion(); // a gap in the tracking: start again with zero velocity
      f.AntiAliasing->ResetHistory();
    }
    const int decision = f.GBuffer->DecideMotion(
      f.S, p->MotionBlur && f.Passes->Blur->GetHoldMotion() && f.State->LastFrameBlurred);
    f.Motion = (decision & vtkGBufferPass::MOTION) != 0;
    f.Moved = (decision & vtkGBufferPass::MOVED) != 0;
    f.KeepVelocity = (decision & vtkGBufferPass::KEEP_VELOCITY) != 0;
  }
  // Automatic anti-aliasing and the motion blur: while the camera moves,
  // every pixel moves and the anti-aliasing yields (the history of a moving
  // frame only adds its ghosts: TestMotionBlurReference in a default window
  // is farther from the accumulated subframes with it); while only props
  // move, the pixels faster than a pixel a frame are left to the blur and
  // the still props keep their smoothing.
  if (f.AutomaticAntiAliasing && p->MotionBlur && f.Motion)
  {
    vtkNew<vtkMatrix4x4> view, projection;
    vtkGBufferMotion::CameraMatrices(f.Ren, view, projection);
    if (f.GBuffer->GetMotionTracker()->PredictMotion(view, projection, nullptr, 0))
    {
      f.AutomaticYields = true;
      f.AntiAliasingOn = false;
    }
    else
    {
      f.FreshSpeed = 1.0;
    }
  }
  // A change of colours or data that moves nothing is no motion: the
  // history restarts (the old colours would linger), and the frame is
  // finished again below.
  if (f.AntiAliasingOn)
  {
    f.LooksChanged = f.State->Appearance.Changed(f.S) && !f.Moved;
    if (f.LooksChanged)
    {
      f.AntiAliasing->ResetHistory();
    }
  }
  else
  {
    f.State->Appearance.Clear();
  }
  f.BlurRuns = p->MotionBlur && f.Motion;
  // Anti-aliasing: after the opaque frame, before the blur smears it and
  // before what has no jitter (translucent props, volumes, overlays).
  f.AntiAliasingRuns = f.AntiAliasingOn && f.Deferred;
  // (With subframes, the blur's accumulator sums the still frames too.)
  f.SubFrames = p->MotionBlur && f.Passes->Blur->GetSubFrames() >= 2;
  if (f.AntiAliasingRuns)
  {
    f.AntiAliasing->GetJitter(f.Jitter);
    // The first frame of a history is finished in this Render() (a
    // multisampled window's is, as VTK's; others when asked): its jittered
    // subframes are averaged before it is shown.
    if ((f.Samples > 0 || p->FinishFirstFrame) &&
      f.AntiAliasing->WillRestartHistory(f.S, f.GBuffer))
    {
      f.FirstFrameSubFrames = f.AntiAliasing->BeginFirstFrame(f.Window);
      f.AntiAliasing->GetJitter(f.Jitter); // the first subframe's
    }
  }
  f.FrontAvailable = vtkGBufferVolumeFront::WhyNot(f.S);
  // After the composite when asked, and when volumes have a front: the
  // blur then moves them with their own motion.
  f.BlurLast = f.Passes->Blur->GetBlurNonOpaqueProps() || f.FrontAvailable.empty();
}

//------------------------------------------------------------------------------
// The G-buffer, the volumes' front, SSAO and the lighting (deferred, or
// VTK's forward with SSAO over it).
void vtkDeferredPipeline::vtkInternals::AddLightingStages(Frame& f)
{
  vtkDeferredFrameGraph& graph = f.Passes->Graph;
  vtkGBufferPass* gbuffer = f.GBuffer;
  vtkDeferredPipeline* p = f.Pipeline;
  graph.Add(vtkDeferredPipelineStages::GBuffer(
    gbuffer,
    [&f, p, gbuffer]()
    {
      gbuffer->SetJitter(f.Jitter);
      gbuffer->SetChannels(f.Channels);
      gbuffer->DisplayEnabledOff();
      gbuffer->Render(f.S);
      if (f.Deferred && f.SubFramePass == 0)
      {
        p->NumberOfRenderedProps += gbuffer->GetNumberOfRenderedProps(); // (else drawn again)
      }
      f.HaveGBuffer = gbuffer->GetWidth() == f.Viewport[2] && gbuffer->GetHeight() == f.Viewport[3];
      f.State->TrackedLastFrame = true;
    },
    [&f, gbuffer]()
    {
      if (f.Tracking)
      {
        gbuffer->TrackFrame(f.S); // no drawing: the matrices for the next moving frame
      }
      f.State->TrackedLastFrame = f.Tracking;
      if (!f.KeepVelocity)
      {
        Release(f, gbuffer);
      }
    },
    [&f, gbuffer]()
    {
      return std::string(f.HaveGBuffer && gbuffer->GetAmbientLeftOut()
          ? "ambient colour left out: no prop has an ambient term"
          : "");
    }));
  // What the stages below share (the effects' with vtkDeferredCompositedEffects).
  f.Shared.State = f.S;
  f.Shared.GBuffer = gbuffer;
  f.Shared.Context = this->Context;
  f.Shared.States = &f.State->StageStates;
  f.Shared.HaveGBuffer = &f.HaveGBuffer;
  // Volumes' fronts, for the effects: SSAO's occluders, blur's motion.
  vtkGBufferVolumeFront* front = f.Passes->VolumeFront;
  graph.Add(vtkDeferredPipelineStages::VolumeFront(
    front, f.Shared, f.FrontAvailable, f.BlurRuns, [&f, front]() { Release(f, front); }));
  // Deferred, the lighting reads its occlusion; forward, it darkens the frame.
  vtkDeferredSSAOPass* ssao = f.Passes->SSAO;
  Stage ssaoStage = vtkDeferredEffectStages::SSAO(
    ssao, f.Shared, p->SSAO ? "" : "disabled", !f.Deferred, [&f, ssao]() { Release(f, ssao); });
  vtkDeferredLightingPass* lighting = f.Passes->Lighting;
  const std::string lights = std::to_string(f.Lights) + (f.Lights == 1 ? " light" : " lights") +
    ": forward shading is cheaper";
  Stage deferredStage = vtkDeferredPipelineStages::DeferredLighting(lighting, f.Shared,
    f.Deferred ? "" : (!p->Lighting ? "disabled: VTK's forward lighting" : lights),
    [&f, lighting]() { Release(f, lighting); });
  Stage forwardStage = vtkDeferredPipelineStages::ForwardLighting(
    f.Deferred ? "deferred lighting draws the opaque props" : "",
    [&f]()
    {
      vtkDeferredPassUtilities::BeginViewport(f.Window, f.Ren, f.Viewport);
      f.Passes->ForwardOpaque->Render(f.S);
      return f.Passes->ForwardOpaque->GetNumberOfRenderedProps();
    },
    &p->NumberOfRenderedProps);
  if (f.Deferred)
  {
    graph.Add(std::move(ssaoStage)); // while lighting: it darkens ambient and diffuse light
  }
  graph.Add(std::move(deferredStage));
  graph.Add(std::move(forwardStage));
  if (!f.Deferred)
  {
    graph.Add(std::move(ssaoStage)); // after the opaque frame: it darkens the colour
  }
}

//------------------------------------------------------------------------------
// After the lit frame: the registered stages (eye-dome lighting, outlines,
// a user's) at their points, the anti-aliasing, the blur, and what VTK
// draws around the deferred frame.
void vtkDeferredPipeline::vtkInternals::AddFrameStages(Frame& f)
{
  vtkDeferredFrameGraph& graph = f.Passes->Graph;
  vtkDeferredPipeline* p = f.Pipeline;
  const auto addStagesAt = [this, &f, &graph](int point)
  { this->Stages.AddTo(graph, point, f.Shared, "disabled", f.Window); };
  // Before the anti-aliasing: the jittered depth is smoothed with the colour.
  addStagesAt(vtkDeferredStage::AFTER_LIGHTING);
  std::string leftOut;
  if (f.AutomaticYields)
  {
    leftOut = "automatic anti-aliasing yields to the motion blur while the camera moves";
  }
  else if (!f.AntiAliasingOn)
  {
    leftOut = !p->AutomaticAntiAliasing
      ? "disabled"
      : (f.Samples > 0 ? "disabled (the frame is lit forward: the window's samples)"
                       : "disabled (the window is single-sampled)");
  }
  else if (!f.Deferred)
  {
    leftOut = "needs deferred lighting (the jitter)";
  }
  const bool moved = f.Moved; // (a held blur is a still frame: the history is not reprojected)
  vtkDeferredTemporalAntiAliasing* antiAliasing = f.AntiAliasing;
  std::string note = f.AutomaticAntiAliasing ? "automatic: the window asks for " +
      std::to_string(f.Samples) + " samples, which a deferred frame does not have"
                                             : "";
  if (f.LooksChanged)
  {
    note += (note.empty() ? "" : "; ") + std::string("colours or data changed, nothing moved: ") +
      "the history restarts";
  }
  if (f.FreshSpeed < 1e30)
  {
    note += (note.empty() ? "" : "; ") + std::string("pixels faster than ") +
      std::to_string(static_cast<int>(f.FreshSpeed)) + " pixel a frame are left to the motion blur";
  }
  if (f.FirstFrameSubFrames > 1)
  {
    note += (note.empty() ? "" : "; ") + std::string("first frame finished: ") +
      std::to_string(f.FirstFrameSubFrames) + " jittered subframes in this Render()";
  }
  f.AntiAliasingPosition = graph.Add(vtkDeferredEffectStages::AntiAliasing(
    antiAliasing, f.Shared, leftOut,
    Bit(vtkGBufferPass::DEPTH) | (moved ? Bit(vtkGBufferPass::VELOCITY) : 0),
    [moved]() { return moved; }, [&f, antiAliasing]() { Release(f, antiAliasing); }, note,
    [&f]() { return f.SubFramePass > 0; }, f.FreshSpeed));
  addStagesAt(vtkDeferredStage::AFTER_ANTI_ALIASING);
  // (Not blurred: the pipeline says why after the frame, from the props that moved.)
  vtkRadiusMotionBlurPass* blur = f.Passes->Blur;
  Stage blurStage = vtkDeferredEffectStages::MotionBlur(blur, f.Shared,
    f.BlurRuns ? ""
               : (!p->MotionBlur ? "disabled"
                                 : (f.GBuffer->GetMotionTracker()->GetFrameCount() == 0
                                       ? "first frame: nothing to compare with"
                                       : "nothing moved since the last frame")),
    &f.Blurred, std::string(),
    [&f, blur]()
    {
      if (!f.KeepVelocity && !f.SubFrames)
      {
        Release(f, blur);
      }
    });
  if (!f.BlurLast)
  {
    f.BlurPosition = graph.Add(std::move(blurStage)); // after the opaque frame
  }
  // The opaque props the G-buffer does not hold (3D annotation such as cube
  // axes, reslice slices): drawn by VTK after the anti-aliasing and the blur
  // of the opaque frame, depth tested against it, so that they stay sharp
  // (labels readable) when the camera moves; in the forward-lit frame VTK
  // draws them with the rest. (When the blur runs after the translucent
  // props and volumes, they are drawn before it, to stay behind those.) The
  // compositor sorts the props as the G-buffer does.
  vtkDeferredPropCompositor* compositor = f.Passes->Compositor;
  compositor->Split(f.S, f.GBuffer->GetDelegatePass() != nullptr);
  int* rendered = &p->NumberOfRenderedProps;
  graph.Add(vtkDeferredPipelineStages::ForwardProps(compositor, f.Shared,
    !f.Deferred ? "forward lighting draws every prop"
                : (compositor->GetForwardOpaqueProps()->GetNumberOfItems() > 0
                      ? ""
                      : "every opaque prop is in the G-buffer"),
    rendered));
  addStagesAt(vtkDeferredStage::AFTER_OPAQUE);
  graph.Add(vtkDeferredPipelineStages::Translucent(compositor, f.Shared, f.Window, rendered));
  graph.Add(vtkDeferredPipelineStages::Volumes(compositor, f.Shared, rendered));
  if (f.BlurLast)
  {
    f.BlurPosition = graph.Add(std::move(blurStage)); // smears translucent props and volumes
  }
  addStagesAt(vtkDeferredStage::BEFORE_OVERLAYS);
  graph.Add(vtkDeferredPipelineStages::Overlays(compositor, f.Shared, rendered));
  graph.Add(vtkDeferredPipelineStages::SubFrames(blur, f.Shared,
    !p->MotionBlur ? "motion blur disabled"
                   : (blur->GetSubFrames() < 2 ? "one subframe a frame" : "")));
}

//------------------------------------------------------------------------------
// What the effects cannot reach: said in the report, and warned about once
// for each kind of prop; with the blur on, those that moved on screen (their
// own motion or the camera's) are named as not blurred.
void vtkDeferredPipeline::vtkInternals::ReportUnreached(Frame& f)
{
  vtkDeferredPipeline* p = f.Pipeline;
  vtkDeferredFrameReport* report = this->Report;
  std::vector<std::pair<vtkWeakPointer<vtkProp>, std::array<double, 16>>> unblurred;
  const bool cameraMoved = f.Tracking && f.GBuffer->GetMotionTracker()->GetCameraMoved();
  for (int i = 0; (p->SSAO || p->MotionBlur) && i < f.S->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = f.S->GetPropArray()[i];
    vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop);
    const bool volume = vtkGBufferVolumeFront::HasFront(prop);
    if (!prop3D || vtkDeferredPropCompositor::CanHold(prop) || (f.HaveFront && volume))
    {
      continue; // 2D props are overlays, drawn after the effects anyway
    }
    const std::string description = Describe(prop);
    if (!volume)
    {
      report->AddForwardProp(description.c_str());
      if (this->WarnedForward.insert(description).second)
      {
        vtkWarningWithObjectMacro(p,
          "A " << description
               << " is drawn forward: the G-buffer cannot hold it, so it gets no "
                  "SSAO or motion blur.");
      }
    }
    if (!p->MotionBlur || !prop->GetVisibility())
    {
      continue;
    }
    std::array<double, 16> matrix;
    std::copy(prop3D->GetMatrix()->GetData(), prop3D->GetMatrix()->GetData() + 16, matrix.begin());
    bool moved = cameraMoved;
    for (const auto& last : f.State->UnblurredMatrices)
    {
      moved = moved || (last.first == prop && last.second != matrix);
    }
    unblurred.emplace_back(prop, matrix);
    if (moved)
    {
      const std::string reason = volume ? "its front cannot be cast: " +
          (f.FrontAvailable.empty() ? std::string("it could not be drawn") : f.FrontAvailable)
                                        : std::string("drawn forward: the G-buffer cannot hold it");
      const std::string line = description + ": moving, not blurred (" + reason + ")";
      report->AddUnblurredProp(line.c_str());
      if (this->WarnedUnblurred.insert(line).second)
      {
        vtkWarningWithObjectMacro(p, "A " << line << ".");
      }
    }
  }
  f.State->UnblurredMatrices.swap(unblurred);
  // The blur ran on a frame with motion, but nothing it holds moved on
  // screen (only props drawn forward did): the frame is as it was.
  const int blurIndex = f.Passes->Graph.GetReportIndex(f.BlurPosition);
  if (!f.Blurred && report->GetStageRan(blurIndex))
  {
    report->SetStageLeftOut(blurIndex,
      report->GetNumberOfUnblurredProps() > 0
        ? "what moved is drawn forward, beyond its reach (see the unblurred props)"
        : "nothing it holds moved on screen");
  }
}

//------------------------------------------------------------------------------
void vtkDeferredPipeline::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkInternals& internals = *this->Internals;
  RendererState& state = internals.StateOf(s->GetRenderer());
  if (state.Selection.Render(s, internals.Report, &this->NumberOfRenderedProps))
  {
    // A pick is not a frame: no stage runs, no history moves, and the
    // renderer's next frame follows its last one.
    ++state.RenderStartsAtLastFrame;
    return;
  }
  internals.Current->Passes->Graph.ResolveTimes(internals.Report);
  vtkDeferredFrameReport* report = internals.Report;
  report->Clear();
  vtkInternals::Frame f;
  if (!internals.Begin(this, s, f))
  {
    return;
  }
  internals.Decide(f);

  // ---- The stages, in the order they run: what each reads and writes,
  // why it is left out ("" when it runs), what it does, and what it gives
  // back when it does not run. The runner culls what no running stage
  // reads; the G-buffer holds the channels the running ones read (and
  // velocity over a few still frames).
  vtkDeferredFrameGraph& graph = f.Passes->Graph;
  graph.Clear();
  internals.AddLightingStages(f);
  internals.AddFrameStages(f);
  f.Channels = graph.Compile();
  if (f.KeepVelocity && (f.Channels != 0 || f.GBuffer->GetAllocatedChannels() != 0))
  {
    f.Channels |= Bit(vtkGBufferPass::DEPTH) | Bit(vtkGBufferPass::VELOCITY);
  }
  vtkDeferredFrameContext* context = internals.Context;
  context->BeginFrame(s, f.GBuffer, f.Viewport, f.Jitter, nullptr, &f.State->StageStates);
  if (f.FirstFrameSubFrames > 1)
  {
    // From the G-buffer to the anti-aliasing, once a subframe: each with
    // the next jitter, at the same instant (the G-buffer repeats its motion).
    graph.SetSubFrames(0, f.AntiAliasingPosition, f.FirstFrameSubFrames,
      [&f, context](int pass)
      {
        f.SubFramePass = pass;
        if (pass > 0)
        {
          f.AntiAliasing->GetJitter(f.Jitter);
          context->SetJitter(f.Jitter);
          f.GBuffer->RepeatMotion();
        }
      });
  }
  graph.Execute(report, f.Window, this->StageTiming, context);
  if (f.AntiAliasingOn)
  {
    f.State->Appearance.Record(s);
  }
  f.HaveFront = context->Get(vtkDeferredFrameGraph::VolumeFront()) != nullptr;
  context->BeginFrame(nullptr, nullptr, f.Viewport, f.Jitter, nullptr, nullptr); // held by none
  f.State->LastFrameBlurred = f.Blurred;
  f.State->LastFrameAntiAliased = f.AntiAliasingRuns && f.HaveGBuffer;
  internals.ReportUnreached(f);

  vtkTypeInt64 bytes = internals.Stages.GetAllocatedBytes();
  for (const RendererState& other : internals.Renderers)
  {
    bytes += other.GBuffer->GetAllocatedBytes() + other.AntiAliasing->GetAllocatedBytes() +
      other.Passes->GetAllocatedBytes();
  }
  report->SetAllocatedBytes(bytes);
  report->SetChannels(f.GBuffer->GetAllocatedChannels());
  report->SetTimingAvailable(this->StageTiming && vtkOpenGLRenderTimer::IsSupported());
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredPipeline::Render");
}

//------------------------------------------------------------------------------
void vtkDeferredPipeline::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  for (RendererState& state : internals.Renderers)
  {
    // Only what lives in this window (a renderer's state holds GL objects
    // only in the window it drew in; one never drawn holds none). A window
    // being deleted (no reference left, our weak pointer to it cleared)
    // releases its renderers' resources in its own context: what VTK's
    // passes hold is given back then (VTK 9.1's order-independent
    // translucency pass leaks its quad when deleted unreleased).
    const bool dying = w && !state.Window && state.WindowAddress == w && w->GetReferenceCount() == 0;
    if (state.Window == w || dying)
    {
      internals.Release(state, w);
    }
  }
  // The registered stages' own, if they live in this window (or have drawn nowhere).
  if (!internals.StageWindow || internals.StageWindow == w)
  {
    internals.Stages.ReleaseGraphicsResources(w);
    internals.StageWindow = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkDeferredPipeline::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lighting: " << this->Lighting << "\n";
  os << indent << "SSAO: " << this->SSAO << "\n";
  os << indent << "EyeDomeLighting: " << this->GetEyeDomeLighting() << "\n";
  os << indent << "Outlines: " << this->GetOutlines() << "\n";
  os << indent << "Stages:";
  this->Internals->Stages.Print(os);
  os << "\n";
  os << indent << "MotionBlur: " << this->MotionBlur << "\n";
  os << indent << "AntiAliasing: " << this->AntiAliasing << "\n";
  os << indent << "AutomaticAntiAliasing: " << this->AutomaticAntiAliasing << "\n";
  os << indent << "FinishFirstFrame: " << this->FinishFirstFrame << "\n";
  os << indent << "MaximumForwardLights: " << this->MaximumForwardLights << "\n";
  os << indent << "StageTiming: " << this->StageTiming << "\n";
  os << indent << "Renderers: " << this->Internals->Renderers.size() << "\n";
  os << indent << "FrameReport:\n";
  this->Internals->Report->PrintSelf(os, indent.GetNextIndent());
}
