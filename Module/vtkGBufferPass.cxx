#include "vtkGBufferPass.h"

#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkGBufferCodec.h"
#include "vtkGBufferDeformation.h"
#include "vtkGBufferForwardDepth.h"
#include "vtkGBufferFromDepth.h"
#include "vtkGBufferShaderInjection.h"
#include "vtkGBufferTargets.h"

#include "vtkActor.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkCamera.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkInformation.h"
#include "vtkLightsPass.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferDisplayFS.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

class vtkGBufferPass::vtkInternals
{
public:
  vtkNew<vtkGBufferTargets> Targets;
  vtkNew<vtkDeferredMotionTracker> Tracker;
  vtkNew<vtkDeferredPropCompositor> Compositor;
  vtkNew<vtkGBufferForwardDepth> ForwardDepth;
  vtkNew<vtkGBufferDeformation> Deformation;
  vtkNew<vtkGBufferFromDepth> FromDepth;
  vtkNew<vtkMatrix4x4> Projection;      // of the last frame, row-major
  vtkNew<vtkMatrix4x4> DrawnProjection; // the same with the jitter
  vtkNew<vtkPropCollection> NoProps;
  std::unique_ptr<vtkOpenGLQuadHelper> DisplayQuad;
  vtkSmartPointer<vtkSequencePass> DefaultGeometryPass;
  double ClippingRange[2] = { 0.0, 1.0 };
  bool WarnedEmptyViewport = false;
  bool WarnedTargets = false;
  std::set<std::string> WarnedMissingTags;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
  // The held props by their property keys, while they draw (TrackedProp).
  std::unordered_map<vtkInformation*, vtkProp*> PropsByKeys;

  // What a draw is tracked as. VTK draws some props through an actor of its
  // own that carries the prop's keys and matrix (a vtkLODActor's device
  // actor, an image slice's textured polygon): that actor is tracked as the
  // prop, whose matrices were recorded from its first frame on (the actor
  // itself is looked at only on frames with velocity, so its first moving
  // frame would have no previous matrix). An assembly's parts have entries
  // of their own, with their paths' matrices.
  vtkProp* TrackedProp(vtkProp* drawn) const
  {
    auto it = drawn ? this->PropsByKeys.find(drawn->GetPropertyKeys()) : this->PropsByKeys.end();
    if (it == this->PropsByKeys.end() || it->second == drawn || this->Tracker->IsPropTracked(drawn))
    {
      return drawn;
    }
    vtkProp3D* drawn3D = vtkProp3D::SafeDownCast(drawn);
    vtkProp3D* held3D = vtkProp3D::SafeDownCast(it->second);
    if (!drawn3D || !held3D)
    {
      return drawn;
    }
    const double* a = drawn3D->GetMatrix()->GetData();
    const double* b = held3D->GetMatrix()->GetData();
    return std::equal(a, a + 16, b) ? it->second : drawn;
  }

  vtkInternals() { this->DefaultGeometryPass = vtkDeferredPassUtilities::NewLightsAndOpaquePass(); }
};

namespace
{
// Whether a mapper is VTK's plain poly-data mapper, whose vertices are its
// input's points one to one (deforming data is followed through them).
bool IsDeformable(vtkAbstractMapper* mapper)
{
  return mapper && !strcmp(mapper->GetClassName(), "vtkOpenGLPolyDataMapper");
}

// The mapper of an actor IsDeformable() takes, or nullptr: its own, or the
// poly-data mapper a vtkDataSetMapper draws through (made at its first
// render). Its input brought up to date, as the render would.
vtkPolyDataMapper* DeformableMapper(vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  vtkDataSetMapper* dataSet = vtkDataSetMapper::SafeDownCast(mapper);
  if (dataSet)
  {
    mapper = dataSet->GetPolyDataMapper();
  }
  if (!IsDeformable(mapper))
  {
    return nullptr;
  }
  if (dataSet)
  {
    dataSet->Update(); // the data set (its surface is taken from it at the render)
  }
  mapper->Update();
  return static_cast<vtkPolyDataMapper*>(mapper);
}

// The very view and projection matrices VTK's mappers use (row-major; VTK
// hands them transposed for GL).
void CameraMatrices(vtkRenderer* ren, vtkMatrix4x4* view, vtkMatrix4x4* projection)
{
  vtkOpenGLCamera* camera = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  vtkMatrix4x4* wcvc = nullptr;
  vtkMatrix3x3* normalMatrix = nullptr;
  vtkMatrix4x4* vcdc = nullptr;
  vtkMatrix4x4* wcdc = nullptr;
  camera->GetKeyMatrices(ren, wcvc, normalMatrix, vcdc, wcdc);
  vtkMatrix4x4::Transpose(wcvc, view);
  vtkMatrix4x4::Transpose(vcdc, projection);
}

// The projection with a sub-pixel jitter (pixels) of a width x height
// image: normalized device x and y move by 2 jitter / size, so rows 0 and 1
// gain that times row 3 (w).
void JitteredProjection(
  vtkMatrix4x4* projection, const double jitter[2], int width, int height, vtkMatrix4x4* jittered)
{
  jittered->DeepCopy(projection);
  for (int column = 0; column < 4; ++column)
  {
    const double w = projection->GetElement(3, column);
    for (int row = 0; row < 2; ++row)
    {
      jittered->SetElement(row, column,
        projection->GetElement(row, column) +
          2.0 * jitter[row] / std::max(row == 0 ? width : height, 1) * w);
    }
  }
}
}

vtkStandardNewMacro(vtkGBufferPass);

//------------------------------------------------------------------------------
vtkGBufferPass::vtkGBufferPass()
  : DelegatePass(nullptr)
  , Channels(1 << ALBEDO)
  , DisplayChannel(ALBEDO)
  , VelocityDisplayScale(16.0)
  , DisplayEnabled(true)
  , FrameCount(0)
  , NumberOfGBufferDraws(0)
  , NumberOfMovingDraws(0)
  , RepeatMotion(false)
  , FollowDeformation(false)
  , NumberOfInjectionFailures(0)
  , Size{ 0, 0 }
  , Jitter{ 0.0, 0.0 }
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferPass::~vtkGBufferPass()
{
  this->SetDelegatePass(nullptr);
  // Destroyed while its window lives (a renderer given another pass, say):
  // give back what it holds, quietly. A window already gone took the GL
  // objects with its context.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetChannelBit(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkGenericWarningMacro("vtkGBufferPass: unknown channel " << channel << " (valid: 0 to "
                                                              << NUMBER_OF_CHANNELS - 1 << ").");
    return 0;
  }
  return 1 << channel;
}

//------------------------------------------------------------------------------
const char* vtkGBufferPass::GetChannelName(int channel)
{
  return vtkGBufferChannels::GetName(channel);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetChannels(int mask)
{
  const int valid = (1 << NUMBER_OF_CHANNELS) - 1;
  if (mask & ~valid)
  {
    vtkWarningMacro("SetChannels: dropping unknown channel bits 0x" << std::hex << (mask & ~valid)
                                                                    << std::dec << ".");
    mask &= valid;
  }
  if (mask != this->Channels)
  {
    this->Channels = mask;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RequestChannel(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("RequestChannel: unknown channel " << channel << ", ignored.");
    return;
  }
  this->SetChannels(this->Channels | (1 << channel));
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::HasChannel(int channel) const
{
  return channel >= 0 && channel < NUMBER_OF_CHANNELS && (this->Channels & (1 << channel));
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetDisplayChannel(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("SetDisplayChannel: unknown channel "
      << channel << ", keeping " << GetChannelName(this->DisplayChannel) << ".");
    return;
  }
  if (channel != this->DisplayChannel)
  {
    this->DisplayChannel = channel;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetDelegatePass(vtkRenderPass* delegatePass)
{
  vtkSetObjectBodyMacro(DelegatePass, vtkRenderPass, delegatePass);
}

//------------------------------------------------------------------------------
vtkDeferredMotionTracker* vtkGBufferPass::GetMotionTracker()
{
  return this->Internals->Tracker;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::GetMotionDetected()
{
  return this->Internals->Tracker->GetMotionDetected();
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferPass::GetAllocatedBytes() const
{
  return this->Internals->Targets->GetAllocatedBytes() +
    this->Internals->ForwardDepth->GetAllocatedBytes();
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetAllocatedChannels() const
{
  return this->Internals->Targets->GetAllocatedChannels();
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PredictMotion(const vtkRenderState* s)
{
  vtkNew<vtkMatrix4x4> view;
  vtkNew<vtkMatrix4x4> projection;
  CameraMatrices(s->GetRenderer(), view, projection);
  if (this->Internals->Tracker->PredictMotion(
        view, projection, s->GetPropArray(), s->GetPropArrayCount()))
  {
    return true;
  }
  // Deforming data: points that changed (brought up to date first, as the
  // render would).
  for (int i = 0; this->FollowDeformation && i < s->GetPropArrayCount(); ++i)
  {
    vtkPolyDataMapper* mapper =
      s->GetPropArray()[i]->GetVisibility() ? DeformableMapper(s->GetPropArray()[i]) : nullptr;
    if (mapper)
    {
      if (this->Internals->Deformation->Changed(mapper, mapper->GetInput()))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetNumberOfFollowedMappers() const
{
  return this->Internals->Deformation->GetNumberOfMappers();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::TrackDeformation(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  if (!this->FollowDeformation && !(this->Channels & (1 << VELOCITY)))
  {
    if (internals.Deformation->GetNumberOfMappers() > 0)
    {
      internals.Deformation->Clear(s->GetRenderer()->GetRenderWindow());
    }
    return;
  }
  const vtkTypeUInt64 frame = internals.Tracker->GetFrameCount();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkPolyDataMapper* mapper =
      s->GetPropArray()[i]->GetVisibility() ? DeformableMapper(s->GetPropArray()[i]) : nullptr;
    if (mapper)
    {
      internals.Deformation->Update(mapper, mapper->GetInput(), frame);
    }
  }
  internals.Deformation->EndFrame(frame);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::TrackFrame(const vtkRenderState* s)
{
  vtkNew<vtkMatrix4x4> view;
  vtkNew<vtkMatrix4x4> projection;
  CameraMatrices(s->GetRenderer(), view, projection);
  vtkDeferredMotionTracker* tracker = this->Internals->Tracker;
  tracker->BeginFrame(view, projection);
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    tracker->Track(s->GetPropArray()[i], true);
    tracker->TrackParts(s->GetPropArray()[i]); // an assembly's parts, with their paths
  }
  tracker->EndFrame(true); // the parts mappers draw were not looked at
  this->TrackDeformation(s);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RepeatLastMotion()
{
  this->RepeatMotion = true;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::MarkStaticFrame()
{
  this->Internals->Tracker->MarkStaticFrame();
  this->Internals->Deformation->MarkStaticFrame(this->Internals->Tracker->GetFrameCount());
}

//------------------------------------------------------------------------------
void vtkGBufferPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->NumberOfGBufferDraws = 0;
  this->NumberOfMovingDraws = 0;
  vtkInternals& internals = *this->Internals;

  vtkRenderer* ren = s->GetRenderer();
  vtkRenderState none(ren); // last frame's props are not this one's, even if nothing is drawn
  internals.Compositor->Split(&none, false);
  int viewport[4];
  vtkOpenGLRenderWindow* renWin =
    vtkDeferredPassUtilities::BeginFrame(this, s, viewport, internals.WarnedEmptyViewport);
  if (!renWin)
  {
    return;
  }
  internals.LastWindow = renWin;
  vtkOpenGLState* ostate = renWin->GetState();
  const int width = viewport[2];
  const int height = viewport[3];

  int wanted = this->Channels;
  if (this->DisplayEnabled)
  {
    wanted |= 1 << this->DisplayChannel;
  }
  bool layoutChanged = false;
  if (!this->BeginTargets(renWin, wanted, width, height, layoutChanged))
  {
    return;
  }
  if (layoutChanged)
  {
    // The mapper shaders write one output per attachment: rebuild them.
    this->ShaderStageTime.Modified();
  }
  vtkNew<vtkMatrix4x4> view;
  this->BeginCamera(ren, view);
  vtkDeferredMotionTracker* tracker = internals.Tracker;
  const bool repeat = this->RepeatMotion && tracker->GetFrameCount() > 0;
  this->RepeatMotion = false;
  if (!repeat)
  {
    tracker->BeginFrame(view, internals.Projection);
  }
  // (Repeating: the tracker stays in last frame, whose entries the draws
  // find already computed, with last frame's motion.)
  // Every prop of the frame is tracked, whether or not velocity is written
  // this frame: velocity is left out on static frames, and the first moving
  // frame after them still needs last frame's matrices (the draws below
  // find their entry already computed).
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    tracker->Track(s->GetPropArray()[i], true);
    tracker->TrackParts(s->GetPropArray()[i]); // an assembly's parts, with their paths
  }
  if (!repeat)
  {
    this->TrackDeformation(s);
  }
  // (The targets' framebuffer is bound, from above.)

  {
    vtkOpenGLState::ScopedglViewport savedViewport(ostate);
    vtkOpenGLState::ScopedglScissor savedScissor(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    // Blending would mix packed data (powers, encoded normals) with what
    // lies behind; the G-buffer holds the nearest opaque surface only.
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglScissor(0, 0, width, height);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    internals.Targets->Clear();
    this->RenderGeometry(s);
  }
  ostate->PopFramebufferBindings();

  // Props not drawn this frame (removed, hidden, deleted) leave the tracker.
  // Without velocity, what the mappers draw is not looked at: the parts of
  // assemblies and the actors LOD props draw keep last frame's entry, as on
  // a static frame, so the next frame with velocity still finds them.
  if (!repeat)
  {
    tracker->EndFrame(internals.Targets->GetAttachment(vtkGBufferTargets::VELOCITY) < 0);
  }

  if (this->DisplayEnabled)
  {
    this->RenderDisplay(s, viewport[0], viewport[1]);
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::Render");
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::BeginTargets(
  vtkOpenGLRenderWindow* renWin, int channels, int width, int height, bool& layoutChanged)
{
  // The targets first: a frame they cannot hold changes nothing else (the
  // tracker does not advance), and readers see an empty G-buffer rather
  // than last frame's. On success the targets' framebuffer is bound, over
  // the bindings pushed here.
  vtkInternals& internals = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  if (!internals.Targets->Update(renWin, channels, width, height, layoutChanged))
  {
    ostate->PopFramebufferBindings();
    this->Size[0] = this->Size[1] = 0;
    if (!internals.WarnedTargets)
    {
      vtkWarningMacro("The G-buffer cannot be made at " << width << "x" << height << ": "
                                                        << internals.Targets->GetLastError()
                                                        << "; frames draw nothing until it can.");
      internals.WarnedTargets = true;
    }
    return false;
  }
  internals.WarnedTargets = false;
  this->Size[0] = width;
  this->Size[1] = height;
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::BeginCamera(vtkRenderer* ren, vtkMatrix4x4* view)
{
  // This frame's matrices, and the projection drawn with the jitter: it
  // moves normalized device x and y by 2 jitter / size.
  vtkInternals& internals = *this->Internals;
  ++this->FrameCount;
  CameraMatrices(ren, view, internals.Projection);
  ren->GetActiveCamera()->GetClippingRange(internals.ClippingRange);
  JitteredProjection(
    internals.Projection, this->Jitter, this->Size[0], this->Size[1], internals.DrawnProjection);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::FillFromDepth(const vtkRenderState* s, vtkTextureObject* windowDepth)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->NumberOfGBufferDraws = 0;
  this->NumberOfMovingDraws = 0;
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  int viewport[4];
  vtkOpenGLRenderWindow* renWin =
    vtkDeferredPassUtilities::BeginFrame(this, s, viewport, internals.WarnedEmptyViewport);
  if (!renWin)
  {
    this->Size[0] = this->Size[1] = 0;
    return false;
  }
  const int width = viewport[2];
  const int height = viewport[3];
  if (!windowDepth || static_cast<int>(windowDepth->GetWidth()) != width ||
    static_cast<int>(windowDepth->GetHeight()) != height)
  {
    vtkWarningMacro("FillFromDepth: the depth texture is not of the viewport's size ("
      << width << "x" << height << ").");
    this->Size[0] = this->Size[1] = 0;
    return false;
  }
  internals.LastWindow = renWin;
  vtkOpenGLState* ostate = renWin->GetState();
  bool layoutChanged = false;
  if (!this->BeginTargets(renWin, this->Channels, width, height, layoutChanged))
  {
    return false;
  }
  // The camera alone moves what a depth image shows. The depth was drawn
  // with the jitter, if any (SetJitter()); velocity leaves it out.
  vtkNew<vtkMatrix4x4> view;
  this->BeginCamera(ren, view);
  vtkDeferredMotionTracker* tracker = internals.Tracker;
  tracker->BeginFrame(view, internals.Projection);
  tracker->EndFrame();
  vtkNew<vtkMatrix4x4> viewToLastClip;
  tracker->GetCameraPreviousViewToClip(viewToLastClip);
  bool drawn = false;
  {
    vtkOpenGLState::ScopedglScissor savedScissor(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    internals.Targets->Clear();
    drawn = internals.FromDepth->Render(renWin, windowDepth, internals.Targets,
      internals.DrawnProjection, internals.Projection, viewToLastClip);
  }
  ostate->PopFramebufferBindings();
  this->NumberOfGBufferDraws = drawn ? 1 : 0;
  this->NumberOfMovingDraws = drawn && tracker->GetCameraMoved() ? 1 : 0;
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::FillFromDepth");
  return drawn;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::GetRenderViewport(const vtkRenderState* s, int viewport[4])
{
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
}

//------------------------------------------------------------------------------
int vtkGBufferPass::RenderNonOpaqueProps(const vtkRenderState* s)
{
  return this->Internals->Compositor->RenderNonOpaque(s);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::CanHold(vtkProp* prop)
{
  return vtkDeferredPropCompositor::CanHold(prop);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::GetHeldPropBounds(double bounds[6])
{
  return this->Internals->Compositor->GetHeldPropBounds(bounds);
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkGBufferPass::GetForwardProps()
{
  return this->Internals->Compositor->GetForwardOpaqueProps();
}

//------------------------------------------------------------------------------
int vtkGBufferPass::RenderForwardProps(const vtkRenderState* s)
{
  return this->Internals->Compositor->RenderForwardOpaque(s);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RenderGeometry(const vtkRenderState* s)
{
  // Props the G-buffer cannot hold keep VTK's forward path (see CanHold()).
  vtkInternals& internals = *this->Internals;
  internals.Compositor->Split(s, this->DelegatePass != nullptr);
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(
    internals.Compositor->GetHeldProps(), internals.Compositor->GetNumberOfHeldProps());
  state.SetFrameBuffer(internals.Targets->GetFramebuffer());
  state.SetRequiredKeys(s->GetRequiredKeys());

  vtkRenderPass* geometryPass =
    this->DelegatePass ? this->DelegatePass : internals.DefaultGeometryPass.Get();
  this->PreRender(&state);
  internals.PropsByKeys.clear();
  for (int i = 0; i < state.GetPropArrayCount(); ++i)
  {
    vtkProp* prop = state.GetPropArray()[i];
    if (prop->GetPropertyKeys())
    {
      internals.PropsByKeys[prop->GetPropertyKeys()] = prop;
    }
  }
  geometryPass->Render(&state);
  internals.PropsByKeys.clear();
  this->PostRender(&state);
  this->NumberOfRenderedProps += geometryPass->GetNumberOfRenderedProps();
  // The forward props' depth, so that the effects see them as solid.
  internals.ForwardDepth->Render(
    s, internals.Compositor->GetForwardOpaqueProps(), internals.Targets, internals.Projection);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RenderDisplay(const vtkRenderState* s, int x, int y)
{
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());

  const int viewport[4] = { x, y, this->Size[0], this->Size[1] };
  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);

  std::string fs; // the source is needed only to build the program
  if (!internals.DisplayQuad)
  {
    fs = vtkGBufferDisplayFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
  }
  vtkShaderProgram* program =
    vtkDeferredPassUtilities::ReadyQuad(internals.DisplayQuad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the G-buffer display shader.");
    return;
  }

  // The channel's first target holds what the display shows.
  vtkTextureObject* channelTexture =
    internals.Targets->GetTexture(vtkGBufferTargets::GetFirstTarget(this->DisplayChannel));
  vtkTextureObject* depth = internals.Targets->GetDepthTexture();
  depth->Activate();
  channelTexture->Activate();
  program->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  program->SetUniformi("gbChannelTexture", channelTexture->GetTextureUnit());
  program->SetUniformi("gbDisplayMode", this->DisplayChannel);
  const float depthRange[2] = { static_cast<float>(internals.ClippingRange[0]),
    static_cast<float>(internals.ClippingRange[1]) };
  program->SetUniform2f("gbDepthRange", depthRange);
  program->SetUniformf("gbVelocityScale", static_cast<float>(this->VelocityDisplayScale));

  vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.DisplayQuad.get());
  channelTexture->Deactivate();
  depth->Deactivate();

  // What the G-buffer does not hold is drawn by VTK, depth tested against it.
  this->NumberOfRenderedProps += internals.Compositor->RenderForwardOpaque(s);
  this->NumberOfRenderedProps += internals.Compositor->RenderNonOpaque(s);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* vtkNotUsed(prop))
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    return true;
  }
  this->ReportMissingTags(
    mapper, vtkGBufferShaderInjection::AddTags(vertexShader, geometryShader, fragmentShader));
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::ReportMissingTags(vtkAbstractMapper* mapper, const std::string& missing)
{
  if (!missing.empty())
  {
    ++this->NumberOfInjectionFailures;
    if (this->Internals->WarnedMissingTags.insert(missing).second)
    {
      vtkWarningMacro("VTK's " << mapper->GetClassName() << " shader lacks " << missing
                               << ": its G-buffer outputs are incomplete.");
    }
  }
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    return true;
  }
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  const bool prelit = actor && actor->GetProperty()->GetInterpolation() == VTK_PBR;
  const bool deformable = IsDeformable(mapper);
  int attachments[vtkGBufferTargets::NUMBER_OF_TARGETS];
  for (int t = 0; t < vtkGBufferTargets::NUMBER_OF_TARGETS; ++t)
  {
    attachments[t] = this->Internals->Targets->GetAttachment(t);
  }
  vtkGBufferShaderInjection::Fill(
    vertexShader, geometryShader, fragmentShader, attachments, prelit, deformable);
  return true;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* VAO)
{
  vtkInternals& internals = *this->Internals;
  vtkOpenGLFramebufferObject* fbo = internals.Targets->GetFramebuffer();
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    // Mappers whose shaders this pass does not rewrite write one output.
    fbo->ActivateDrawBuffers(1);
    return true;
  }
  fbo->ActivateDrawBuffers(internals.Targets->GetNumberOfAttachments());
  ++this->NumberOfGBufferDraws;
  const float size[2] = { static_cast<float>(this->Size[0]), static_cast<float>(this->Size[1]) };
  program->SetUniform2f("gbViewportSize", size);
  // Only what VTK's vertex shader drew (its position tag) is jittered.
  const bool jittered = program->IsUniformUsed("gbJitterClip");
  if (jittered)
  {
    const float clip[2] = { static_cast<float>(2.0 * this->Jitter[0] / std::max(size[0], 1.f)),
      static_cast<float>(2.0 * this->Jitter[1] / std::max(size[1], 1.f)) };
    program->SetUniform2f("gbJitterClip", clip);
  }
  if (program->IsUniformUsed("gbJitterPixels"))
  {
    const float pixels[2] = { jittered ? static_cast<float>(this->Jitter[0]) : 0.f,
      jittered ? static_cast<float>(this->Jitter[1]) : 0.f };
    program->SetUniform2f("gbJitterPixels", pixels);
  }
  if (program->IsUniformUsed("gbClipToVC"))
  {
    vtkNew<vtkMatrix4x4> clipToVC;
    internals.Tracker->GetProjectionMatrix(clipToVC);
    clipToVC->Invert();
    vtkDeferredPassUtilities::SetMatrixUniform(program, "gbClipToVC", clipToVC);
  }
  if (program->IsUniformUsed("gbPrevVCToClip"))
  {
    prop = internals.TrackedProp(prop);
    bool moving = internals.Tracker->Track(prop, false);
    if (program->IsUniformUsed("gbDeforming"))
    {
      // Deforming data: velocity from each point's last position; a new
      // topology gets none this frame.
      vtkPolyDataMapper* polyMapper = static_cast<vtkPolyDataMapper*>(mapper);
      const int state = internals.Deformation->Update(
        polyMapper, polyMapper->GetInput(), internals.Tracker->GetFrameCount());
      bool deformed = false;
      if (state == vtkGBufferDeformation::DEFORMED)
      {
        // Last frame's model to clip: (its view to clip of this frame's view
        // coordinates) x view x model.
        vtkNew<vtkMatrix4x4> previous, view, toClip;
        internals.Tracker->GetPreviousViewToClip(prop, previous);
        internals.Tracker->GetViewMatrix(view);
        vtkMatrix4x4::Multiply4x4(previous, view, toClip);
        if (vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop))
        {
          vtkMatrix4x4::Multiply4x4(toClip, prop3D->GetMatrix(), toClip);
        }
        deformed = internals.Deformation->Bind(polyMapper, program, VAO, toClip);
      }
      program->SetUniformi("gbDeforming", deformed ? 1 : 0);
      moving = deformed || (moving && state != vtkGBufferDeformation::TOPOLOGY_CHANGED);
    }
    this->NumberOfMovingDraws += moving ? 1 : 0;
    float matrix[16];
    internals.Tracker->GetPreviousViewToClip(prop, matrix);
    program->SetUniformMatrix4x4("gbPrevVCToClip", matrix);
    program->SetUniformi("gbMoving", moving ? 1 : 0);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkGBufferPass::GetShaderStageMTime()
{
  return this->ShaderStageTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  internals.DefaultGeometryPass->ReleaseGraphicsResources(w);
  internals.Compositor->ReleaseGraphicsResources(w);
  internals.ForwardDepth->ReleaseGraphicsResources(w);
  internals.FromDepth->ReleaseGraphicsResources(w);
  internals.Deformation->ReleaseGraphicsResources(w);
  if (internals.DisplayQuad)
  {
    internals.DisplayQuad->ReleaseGraphicsResources(w);
    internals.DisplayQuad.reset();
  }
  internals.Targets->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferPass::GetChannelTexture(int channel, int index)
{
  for (int t = 0; t < vtkGBufferTargets::NUMBER_OF_TARGETS; ++t)
  {
    if (vtkGBufferTargets::GetTargetChannel(t) == channel && index-- == 0)
    {
      return this->Internals->Targets->GetTexture(t);
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferPass::GetDepthTexture()
{
  return this->Internals->Targets->GetDepthTexture();
}

//------------------------------------------------------------------------------
vtkOpenGLFramebufferObject* vtkGBufferPass::GetFramebuffer()
{
  return this->Internals->Targets->GetFramebuffer();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::ReconstructViewPosition(
  double x, double y, double depth, double position[3]) const
{
  vtkGBufferCodec::ReconstructViewPosition(this->Internals->DrawnProjection->GetData(),
    this->Size[0], this->Size[1], x, y, depth, position);
}

//------------------------------------------------------------------------------
namespace
{
vtkSmartPointer<vtkFloatArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::ReadChannel(int channel, vtkImageData* output)
{
  if (!output)
  {
    vtkWarningMacro("ReadChannel: no output image given.");
    return false;
  }
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("ReadChannel: unknown channel " << channel << ".");
    return false;
  }
  vtkGBufferTargets* targets = this->Internals->Targets;
  if (!targets->GetFramebuffer() ||
    targets->GetAttachment(vtkGBufferTargets::GetFirstTarget(channel)) < 0)
  {
    vtkWarningMacro("ReadChannel: channel " << GetChannelName(channel)
                                            << " was not rendered (request it before Render()).");
    return false;
  }
  if (this->Size[0] < 1 || this->Size[1] < 1)
  {
    vtkWarningMacro("ReadChannel: the last frame's G-buffer could not be made.");
    return false;
  }
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(targets->GetFramebuffer()->GetContext());
  if (!renWin)
  {
    return false;
  }
  renWin->MakeCurrent();

  const int w = this->Size[0];
  const vtkIdType n = static_cast<vtkIdType>(w) * this->Size[1];
  output->Initialize();
  output->SetDimensions(w, this->Size[1], 1);
  vtkPointData* pd = output->GetPointData();
  auto read = [&](int target, int components) { return targets->Read(target, components); };

  switch (channel)
  {
    case ALBEDO:
    {
      const std::vector<float> diffuse = read(vtkGBufferTargets::DIFFUSE, 4);
      const std::vector<float> ambient = read(vtkGBufferTargets::AMBIENT, 4);
      auto albedo = NewArray("Albedo", 3, n);
      auto amb = NewArray("Ambient", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        albedo->SetTypedTuple(i, &diffuse[4 * i]);
        amb->SetTypedTuple(i, &ambient[4 * i]);
      }
      pd->SetScalars(albedo);
      pd->AddArray(amb);
      break;
    }
    case NORMAL:
    {
      const std::vector<float> encoded = read(vtkGBufferTargets::NORMAL, 2);
      auto normals = NewArray("Normal", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const double e[2] = { encoded[2 * i], encoded[2 * i + 1] };
        double v[3];
        vtkGBufferCodec::DecodeNormal(e, v);
        normals->SetTuple(i, v);
      }
      pd->SetScalars(normals);
      break;
    }
    case DEPTH:
    {
      const std::vector<float> viewDepth = read(vtkGBufferTargets::VIEW_DEPTH, 1);
      const std::vector<float> windowDepth = targets->ReadDepth();
      auto depthArray = NewArray("Depth", 1, n);
      auto windowArray = NewArray("WindowDepth", 1, n);
      auto positions = NewArray("Position", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const bool covered = windowDepth[i] < 1.f;
        double p[3] = { 0.0, 0.0, 0.0 };
        if (covered)
        {
          this->ReconstructViewPosition((i % w) + 0.5, (i / w) + 0.5, viewDepth[i], p);
        }
        depthArray->SetValue(i, covered ? viewDepth[i] : 0.f);
        windowArray->SetValue(i, windowDepth[i]);
        positions->SetTuple(i, p);
      }
      pd->SetScalars(depthArray);
      pd->AddArray(windowArray);
      pd->AddArray(positions);
      break;
    }
    case MATERIAL:
    {
      const std::vector<float> material = read(vtkGBufferTargets::MATERIAL, 4);
      auto specular = NewArray("SpecularColor", 3, n);
      auto power = NewArray("SpecularPower", 1, n);
      auto lighting = NewArray("Lighting", 1, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        // C++ twin of the markers of gbIsOccludable() in vtkGBufferCommon.glsl.
        const float a = material[4 * i + 3];
        specular->SetTypedTuple(i, &material[4 * i]);
        power->SetValue(i, a >= 0.f ? a : 0.f);
        lighting->SetValue(i, a >= 0.f ? 1.f : (a > -1.5f ? 0.f : (a > -2.5f ? 2.f : 3.f)));
      }
      pd->SetScalars(specular);
      pd->AddArray(power);
      pd->AddArray(lighting);
      break;
    }
    default:
    {
      const std::vector<float> velocity = read(vtkGBufferTargets::VELOCITY, 2);
      auto array = NewArray("Velocity", 2, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        array->SetTypedTuple(i, &velocity[2 * i]);
      }
      pd->SetScalars(array);
      break;
    }
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::ReadChannel");
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::GetViewMatrix(vtkMatrix4x4* m) const
{
  this->Internals->Tracker->GetViewMatrix(m);
}

void vtkGBufferPass::GetProjectionMatrix(vtkMatrix4x4* m) const
{
  m->DeepCopy(this->Internals->DrawnProjection);
}

void vtkGBufferPass::GetPreviousViewMatrix(vtkMatrix4x4* m) const
{
  this->Internals->Tracker->GetPreviousViewMatrix(m);
}

void vtkGBufferPass::GetPreviousProjectionMatrix(vtkMatrix4x4* m) const
{
  this->Internals->Tracker->GetPreviousProjectionMatrix(m);
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetNumberOfTrackedProps() const
{
  return this->Internals->Tracker->GetNumberOfTrackedProps();
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::IsPropTracked(vtkProp* prop) const
{
  return this->Internals->Tracker->IsPropTracked(prop);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Channels:";
  for (int c = 0; c < NUMBER_OF_CHANNELS; ++c)
  {
    if (this->Channels & (1 << c))
    {
      os << " " << GetChannelName(c);
    }
  }
  os << "\n";
  os << indent << "DisplayChannel: " << GetChannelName(this->DisplayChannel) << "\n";
  os << indent << "DisplayEnabled: " << this->DisplayEnabled << "\n";
  os << indent << "Jitter: " << this->Jitter[0] << " " << this->Jitter[1] << "\n";
  os << indent << "VelocityDisplayScale: " << this->VelocityDisplayScale << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "FrameCount: " << this->FrameCount << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
  os << indent << "NumberOfInjectionFailures: " << this->NumberOfInjectionFailures << "\n";
  os << indent << "MotionTracker:\n";
  this->Internals->Tracker->PrintSelf(os, indent.GetNextIndent());
  os << indent << "DelegatePass: ";
  if (this->DelegatePass)
  {
    this->DelegatePass->PrintSelf(os, indent.GetNextIndent());
  }
  else
  {
    os << "(none: lights and opaque props)\n";
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetVelocityDisplayScale(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "VelocityDisplayScale", this->VelocityDisplayScale, value, 1e-6, 1e6);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetJitter(double x, double y)
{
  // A shift of up to a pixel either way (a jitter); anything else is not one.
  vtkDeferredPassUtilities::SetFinite(this, "Jitter x", this->Jitter[0], x, -1.0, 1.0);
  vtkDeferredPassUtilities::SetFinite(this, "Jitter y", this->Jitter[1], y, -1.0, 1.0);
}
