#include "vtkGBufferPass.h"

#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkDeferredSelectionRender.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferCodec.h"
#include "vtkGBufferDisplay.h"
#include "vtkGBufferForwardDepth.h"
#include "vtkGBufferFromDepth.h"
#include "vtkGBufferMotion.h"
#include "vtkGBufferShaderInjection.h"
#include "vtkGBufferTargets.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include <set>
#include <string>

class vtkGBufferPass::vtkInternals
{
public:
  vtkDeferredSelectionRender Selection; // its picks and selections, which are no frames
  vtkNew<vtkGBufferTargets> Targets;
  vtkNew<vtkDeferredPropCompositor> Compositor;
  vtkNew<vtkGBufferForwardDepth> ForwardDepth;
  vtkGBufferMotion Motion;
  vtkNew<vtkGBufferFromDepth> FromDepth;
  vtkNew<vtkMatrix4x4> Projection;      // of the last frame, row-major
  vtkNew<vtkMatrix4x4> DrawnProjection; // the same with the jitter
  vtkNew<vtkPropCollection> NoProps;
  vtkGBufferDisplay Display;
  vtkSmartPointer<vtkSequencePass> DefaultGeometryPass;
  double ClippingRange[2] = { 0.0, 1.0 };
  bool WarnedEmptyViewport = false;
  std::set<std::string> WarnedMissingTags;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
  vtkInternals() { this->DefaultGeometryPass = vtkDeferredPassUtilities::NewLightsAndOpaquePass(); }
};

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
    this->Internals->Motion.SetWritesVelocity((mask & (1 << VELOCITY)) != 0);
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

vtkDeferredMotionTracker* vtkGBufferPass::GetMotionTracker()
{
  return this->Internals->Motion.GetTracker();
}

//------------------------------------------------------------------------------
int vtkGBufferPass::DecideMotion(const vtkRenderState* s, bool holdLastBlur)
{
  const vtkGBufferMotion::Decision d = this->Internals->Motion.Decide(s, holdLastBlur);
  return (d.Moved ? MOVED : 0) | (d.Motion ? MOTION : 0) | (d.KeepVelocity ? KEEP_VELOCITY : 0);
}

bool vtkGBufferPass::KeepVelocity(bool moving)
{
  return this->Internals->Motion.KeepVelocity(moving);
}

void vtkGBufferPass::ResetMotion()
{
  this->Internals->Motion.Reset();
}

void vtkGBufferPass::RepeatMotion()
{
  this->Internals->Motion.RepeatLastMotion();
}

void vtkGBufferPass::TrackFrame(const vtkRenderState* s)
{
  this->Internals->Motion.TrackFrame(s);
}

void vtkGBufferPass::MarkStaticFrame()
{
  this->Internals->Motion.MarkStaticFrame();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetFollowDeformation(bool follow)
{
  if (follow != this->Internals->Motion.GetFollowDeformation())
  {
    this->Internals->Motion.SetFollowDeformation(follow);
    this->Modified();
  }
}

bool vtkGBufferPass::GetFollowDeformation()
{
  return this->Internals->Motion.GetFollowDeformation();
}

int vtkGBufferPass::GetNumberOfFollowedMappers()
{
  return this->Internals->Motion.GetNumberOfFollowedMappers();
}

bool vtkGBufferPass::GetMotionDetected()
{
  return this->Internals->Motion.GetTracker()->GetMotionDetected();
}

vtkTypeInt64 vtkGBufferPass::GetAllocatedBytes() const
{
  return this->Internals->Targets->GetAllocatedBytes() +
    this->Internals->ForwardDepth->GetAllocatedBytes() +
    this->Internals->Motion.GetAllocatedBytes();
}

void vtkGBufferPass::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Targets->GetCost(), cost);
}

int vtkGBufferPass::GetAllocatedChannels() const
{
  return this->Internals->Targets->GetAllocatedChannels();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->Internals->Selection.Render(s, nullptr, &this->NumberOfRenderedProps))
  {
    return; // a pick: VTK's selection render, no frame
  }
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
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  vtkOpenGLState* ostate = renWin->GetState();
  const int width = viewport[2];
  const int height = viewport[3];

  int wanted = this->Channels;
  if (this->DisplayEnabled)
  {
    wanted |= 1 << this->DisplayChannel;
  }
  // No ambient term in the scene: the ambient colour would be zero everywhere.
  const int leftOut = vtkDeferredPropCompositor::NeedsAmbientColor(s)
    ? 0
    : 1 << vtkGBufferTargets::AMBIENT;
  bool layoutChanged = false;
  if (!this->BeginTargets(renWin, wanted, width, height, layoutChanged, leftOut))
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
  const bool repeat = internals.Motion.BeginFrame(s, view, internals.Projection);
  // (The targets' framebuffer is bound, from above.)

  internals.Targets->ClearAndDraw(ostate, width, height, [&]() { this->RenderGeometry(s); });
  ostate->PopFramebufferBindings();

  internals.Motion.EndFrame(
    repeat, internals.Targets->GetAttachment(vtkGBufferTargets::VELOCITY) < 0);

  if (this->DisplayEnabled)
  {
    this->RenderDisplay(s, viewport[0], viewport[1]);
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::Render");
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::GetAmbientLeftOut() const
{
  return (this->Internals->Targets->GetLeftOutTargets() & (1 << vtkGBufferTargets::AMBIENT)) != 0;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::BeginTargets(vtkOpenGLRenderWindow* renWin, int channels, int width,
  int height, bool& layoutChanged, int leftOutTargets)
{
  // The targets first: a frame they cannot hold changes nothing else (the
  // tracker does not advance), and readers see an empty G-buffer rather
  // than last frame's. On success the targets' framebuffer is bound, over
  // the bindings pushed here.
  vtkInternals& internals = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  const bool made = internals.Targets->UpdateOrWarn(
    this, renWin, channels, width, height, layoutChanged, leftOutTargets);
  internals.Motion.SetVelocityAllocated(
    (internals.Targets->GetAllocatedChannels() & (1 << VELOCITY)) != 0);
  if (!made)
  {
    ostate->PopFramebufferBindings();
    this->Size[0] = this->Size[1] = 0;
    return false;
  }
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
  vtkGBufferMotion::CameraMatrices(ren, view, internals.Projection);
  ren->GetActiveCamera()->GetClippingRange(internals.ClippingRange);
  vtkGBufferMotion::JitteredProjection(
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
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  bool layoutChanged = false; // (a depth image has no ambient colour)
  if (!this->BeginTargets(
        renWin, this->Channels, width, height, layoutChanged, 1 << vtkGBufferTargets::AMBIENT))
  {
    return false;
  }
  // The camera alone moves what a depth image shows. The depth was drawn
  // with the jitter, if any (SetJitter()); velocity leaves it out.
  vtkNew<vtkMatrix4x4> view;
  this->BeginCamera(ren, view);
  vtkNew<vtkMatrix4x4> viewToLastClip;
  const bool cameraMoved = internals.Motion.TrackCamera(view, internals.Projection, viewToLastClip);
  const bool drawn = internals.FromDepth->Render(renWin, windowDepth, internals.Targets,
    internals.DrawnProjection, internals.Projection, viewToLastClip);
  renWin->GetState()->PopFramebufferBindings();
  this->NumberOfGBufferDraws = drawn ? 1 : 0;
  this->NumberOfMovingDraws = drawn && cameraMoved ? 1 : 0;
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::FillFromDepth");
  return drawn;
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

int vtkGBufferPass::RenderForwardOpaqueProps(const vtkRenderState* s)
{
  return this->Internals->Compositor->RenderForwardOpaque(s);
}

int vtkGBufferPass::RenderNonOpaqueProps(const vtkRenderState* s)
{
  return this->Internals->Compositor->RenderNonOpaque(s);
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkGBufferPass::GetForwardProps()
{
  return this->Internals->Compositor->GetForwardOpaqueProps();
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
  internals.Motion.IndexHeldProps(state.GetPropArray(), state.GetPropArrayCount());
  geometryPass->Render(&state);
  internals.Motion.ClearHeldProps();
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
  if (!internals.Display.Render(renWin, ren, viewport, internals.Targets, this->DisplayChannel,
        internals.ClippingRange, this->VelocityDisplayScale))
  {
    vtkErrorMacro("Could not build the G-buffer display shader.");
    return;
  }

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
  const std::string missing =
    vtkGBufferShaderInjection::AddTags(vertexShader, geometryShader, fragmentShader);
  if (vtkGBufferShaderInjection::WarnMissingTags(
        this, mapper->GetClassName(), missing, this->Internals->WarnedMissingTags))
  {
    ++this->NumberOfInjectionFailures;
  }
  return true;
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
  const bool deformable = vtkGBufferMotion::IsDeformable(mapper);
  int attachments[vtkGBufferTargets::NUMBER_OF_TARGETS];
  this->Internals->Targets->GetAttachments(attachments);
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
  internals.Motion.SetFrameUniforms(program, this->Jitter, this->Size);
  if (program->IsUniformUsed("gbPrevVCToClip"))
  {
    this->NumberOfMovingDraws += internals.Motion.SetDrawUniforms(program, mapper, prop, VAO);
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
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  internals.DefaultGeometryPass->ReleaseGraphicsResources(w);
  internals.Compositor->ReleaseGraphicsResources(w);
  internals.ForwardDepth->ReleaseGraphicsResources(w);
  internals.FromDepth->ReleaseGraphicsResources(w);
  internals.Motion.ReleaseGraphicsResources(w);
  internals.Display.ReleaseGraphicsResources(w);
  internals.Targets->ReleaseGraphicsResources(w);
  internals.Motion.SetVelocityAllocated(false);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferPass::GetChannelTexture(int channel, int index)
{
  return this->Internals->Targets->GetChannelTexture(channel, index);
}

vtkTextureObject* vtkGBufferPass::GetDepthTexture()
{
  return this->Internals->Targets->GetDepthTexture();
}

vtkOpenGLFramebufferObject* vtkGBufferPass::GetFramebuffer()
{
  return this->Internals->Targets->GetFramebuffer();
}

void vtkGBufferPass::ReconstructViewPosition(
  double x, double y, double depth, double position[3]) const
{
  vtkGBufferCodec::ReconstructViewPosition(this->Internals->DrawnProjection->GetData(),
    this->Size[0], this->Size[1], x, y, depth, position);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::ReadChannel(int channel, vtkImageData* output)
{
  std::string why;
  if (!this->Internals->Targets->ReadChannel(channel, this->Size[0], this->Size[1],
        this->Internals->DrawnProjection->GetData(), output, why))
  {
    vtkWarningMacro("ReadChannel: " << why << ".");
    return false;
  }
  return true;
}

void vtkGBufferPass::GetProjectionMatrix(vtkMatrix4x4* m) const
{
  m->DeepCopy(this->Internals->DrawnProjection);
}

//------------------------------------------------------------------------------
void vtkGBufferPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Channels:" << vtkGBufferChannels::GetNames(this->Channels) << "\n";
  os << indent << "DisplayChannel: " << GetChannelName(this->DisplayChannel) << "\n";
  os << indent << "DisplayEnabled: " << this->DisplayEnabled << "\n";
  os << indent << "FollowDeformation: " << this->Internals->Motion.GetFollowDeformation() << "\n";
  os << indent << "Jitter: " << this->Jitter[0] << " " << this->Jitter[1] << "\n";
  os << indent << "VelocityDisplayScale: " << this->VelocityDisplayScale << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "FrameCount: " << this->FrameCount << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
  os << indent << "NumberOfInjectionFailures: " << this->NumberOfInjectionFailures << "\n";
  os << indent << "MotionTracker:\n";
  this->Internals->Motion.GetTracker()->PrintSelf(os, indent.GetNextIndent());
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

void vtkGBufferPass::SetJitter(double x, double y)
{
  // A shift of up to a pixel either way (a jitter); anything else is not one.
  vtkDeferredPassUtilities::SetFinite(this, "Jitter x", this->Jitter[0], x, -1.0, 1.0);
  vtkDeferredPassUtilities::SetFinite(this, "Jitter y", this->Jitter[1], y, -1.0, 1.0);
}
