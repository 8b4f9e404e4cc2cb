#include "vtkGBufferVolumeFront.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferPass.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumetricPass.h"
#include "vtkWeakPointer.h"

#include "vtkGBufferVelocityFS.h"
#include "vtkGBufferVolumeFrontFS.h"

#include <vector>

namespace
{
// The part of vtkGBufferVolumeFrontFS.glsl after "//VTK::GBufferVolumeFront::<name>".
std::string Section(const std::string& name)
{
  const std::string source = vtkGBufferVolumeFrontFS;
  const std::string marker = "//VTK::GBufferVolumeFront::";
  const std::string::size_type start = source.find(marker + name);
  if (start == std::string::npos)
  {
    return std::string();
  }
  const std::string::size_type body = source.find('\n', start) + 1;
  const std::string::size_type end = source.find(marker, body);
  return source.substr(body, end == std::string::npos ? std::string::npos : end - body);
}

// The state's props HasFront() takes.
std::vector<vtkProp*> RayCastVolumes(const vtkRenderState* s)
{
  std::vector<vtkProp*> volumes;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    if (vtkGBufferVolumeFront::HasFront(s->GetPropArray()[i]) &&
      s->GetPropArray()[i]->GetVisibility())
    {
      volumes.push_back(s->GetPropArray()[i]);
    }
  }
  return volumes;
}
}

//------------------------------------------------------------------------------
bool vtkGBufferVolumeFront::HasFront(vtkProp* prop)
{
  vtkVolume* volume = vtkVolume::SafeDownCast(prop);
  vtkAbstractVolumeMapper* mapper = volume ? volume->GetMapper() : nullptr;
  return mapper &&
    (mapper->IsA("vtkGPUVolumeRayCastMapper") || mapper->IsA("vtkSmartVolumeMapper"));
}

//------------------------------------------------------------------------------
// The render-pass hooks VTK's volume mapper calls while the fronts are cast.
class vtkGBufferVolumeFrontHooks : public vtkOpenGLRenderPass
{
public:
  static vtkGBufferVolumeFrontHooks* New();
  vtkTypeMacro(vtkGBufferVolumeFrontHooks, vtkOpenGLRenderPass);

  double OpacityThreshold = 0.3;
  int Size[2] = { 1, 1 };
  // The G-buffer's tracker, read only: the volumes were tracked in its frame.
  const vtkDeferredMotionTracker* Tracker = nullptr;
  int NumberOfMissingTags = 0;
  int NumberOfMovingVolumes = 0;

  void Render(const vtkRenderState*) override {} // driven by vtkGBufferVolumeFront

  // Put these hooks on the state's props' keys, and take them off.
  void Attach(const vtkRenderState* s) { this->PreRender(s); }
  void Detach(const vtkRenderState* s) { this->PostRender(s); }

  bool PreReplaceShaderValues(std::string& vtkNotUsed(vertexShader),
    std::string& vtkNotUsed(geometryShader), std::string& fragmentShader, vtkAbstractMapper* mapper,
    vtkProp* vtkNotUsed(prop)) override
  {
    if (!mapper->IsA("vtkOpenGLGPUVolumeRayCastMapper"))
    {
      return true;
    }
    const std::pair<const char*, std::string> places[] = {
      { "//VTK::RenderToImage::Dec", Section("Dec") + vtkGBufferVelocityFS },
      { "//VTK::RenderToImage::Init", Section("Init") },
      { "//VTK::RenderToImage::Impl", Section("Impl") },
      { "//VTK::DepthPass::Exit", Section("Exit") },
    };
    for (const auto& place : places)
    {
      if (!vtkShaderProgram::Substitute(
            fragmentShader, place.first, std::string(place.first) + "\n" + place.second, false))
      {
        ++this->NumberOfMissingTags;
      }
    }
    return true;
  }

  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* vtkNotUsed(mapper),
    vtkProp* prop, vtkOpenGLVertexArrayObject* vtkNotUsed(VAO)) override
  {
    if (!program->IsUniformUsed("gbFrontOpacity"))
    {
      return true;
    }
    program->SetUniformf("gbFrontOpacity", static_cast<float>(this->OpacityThreshold));
    const float size[2] = { static_cast<float>(this->Size[0]), static_cast<float>(this->Size[1]) };
    program->SetUniform2f("gbViewportSize", size);
    const bool moving = this->Tracker && this->Tracker->IsPropMoving(prop);
    this->NumberOfMovingVolumes += moving ? 1 : 0;
    // Without a tracker (no velocity asked for) nothing moves: identity.
    float matrix[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    if (this->Tracker)
    {
      this->Tracker->GetPreviousViewToClip(prop, matrix);
    }
    program->SetUniformMatrix4x4("gbPrevVCToClip", matrix);
    program->SetUniformi("gbMoving", moving ? 1 : 0);
    return true;
  }

  vtkMTimeType GetShaderStageMTime() override { return this->StageTime.GetMTime(); }

protected:
  vtkGBufferVolumeFrontHooks() { this->StageTime.Modified(); }
  ~vtkGBufferVolumeFrontHooks() override = default;
  vtkTimeStamp StageTime;
};
vtkStandardNewMacro(vtkGBufferVolumeFrontHooks);

//------------------------------------------------------------------------------
class vtkGBufferVolumeFront::vtkInternals
{
public:
  vtkDeferredStageCost Cost; // of the last RenderFront()
  vtkNew<vtkGBufferVolumeFrontHooks> Hooks;
  vtkNew<vtkVolumetricPass> VolumetricPass;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> ViewDepth;
  vtkSmartPointer<vtkTextureObject> Velocity;
  vtkSmartPointer<vtkTextureObject> Depth; // a copy of the G-buffer's, for the ray caster
  bool DepthStencil = false;               // Depth has a stencil (as VTK's mapper then wants)
  std::unique_ptr<vtkOpenGLQuadHelper> CopyQuad;
  bool WithVelocity = false;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
};

vtkStandardNewMacro(vtkGBufferVolumeFront);

//------------------------------------------------------------------------------
vtkGBufferVolumeFront::vtkGBufferVolumeFront()
  : OpacityThreshold(0.3)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferVolumeFront::~vtkGBufferVolumeFront()
{
  // Destroyed without ReleaseGraphicsResources(): what it holds goes back
  // through the window it last drew in (gone: that window took it).
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
}

//------------------------------------------------------------------------------
std::string vtkGBufferVolumeFront::WhyNot(const vtkRenderState* s)
{
  if (RayCastVolumes(s).empty())
  {
    return "no volume with VTK's GPU ray-cast mapper";
  }
  int size[2], origin[2];
  s->GetRenderer()->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  if (origin[0] != 0 || origin[1] != 0)
  {
    return "the renderer is away from the window's origin (VTK 9.1's volume mapper reads "
           "window coordinates)";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkGBufferVolumeFront::RenderFront(const vtkRenderState* s, vtkGBufferPass* gbuffer)
{
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLFramebufferObject* gfbo = gbuffer ? gbuffer->GetFramebuffer() : nullptr;
  vtkTextureObject* viewDepth =
    gbuffer ? gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH) : nullptr;
  if (!renWin || !gfbo || !viewDepth || !WhyNot(s).empty())
  {
    return false;
  }
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  vtkTextureObject* velocity = gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY);
  int width = 0, height = 0;
  gfbo->GetLastSize(width, height);
  using vtkDeferredPassUtilities::ReserveTarget;
  ReserveTarget(
    internals.ViewDepth, renWin, width, height, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT);
  if (velocity)
  {
    ReserveTarget(
      internals.Velocity, renWin, width, height, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT);
  }
  else if (internals.Velocity)
  {
    internals.Velocity->ReleaseGraphicsResources(renWin);
    internals.Velocity = nullptr;
  }
  // The ray caster blits the depth of the framebuffer it draws into to a
  // texture of its own, which must have the very same format: VTK's mapper
  // makes it depth-stencil for a stencil-capable window and 32-bit fixed
  // point otherwise (a float depth there was GL_INVALID_OPERATION every
  // frame, and the volume ignored the geometry).
  const bool stencil = renWin->GetStencilCapable() != 0;
  if (internals.Depth &&
    (internals.DepthStencil != stencil || static_cast<int>(internals.Depth->GetWidth()) != width ||
      static_cast<int>(internals.Depth->GetHeight()) != height))
  {
    internals.Depth->ReleaseGraphicsResources(renWin);
    internals.Depth = nullptr;
  }
  if (!internals.Depth)
  {
    internals.Depth = vtkDeferredPassUtilities::NewNearestTexture(renWin);
    if (stencil)
    {
      internals.Depth->AllocateDepthStencil(width, height);
    }
    else
    {
      internals.Depth->AllocateDepth(width, height, vtkTextureObject::Fixed32);
    }
    internals.DepthStencil = stencil;
  }

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  fbo->Bind(GL_FRAMEBUFFER);
  fbo->RemoveColorAttachments(2);
  fbo->AddColorAttachment(0, internals.ViewDepth);
  if (internals.Velocity)
  {
    fbo->AddColorAttachment(1, internals.Velocity);
  }
  fbo->AddDepthAttachment(internals.Depth);
  const int attachments = internals.Velocity ? 2 : 1;
  fbo->ActivateDrawBuffers(attachments);

  {
    // Start from the G-buffer's surfaces: view depth, velocity and depth.
    vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate);
    ostate->vtkglViewport(0, 0, width, height);
    std::string fs; // the source is needed only to build the program
    if (!internals.CopyQuad || internals.WithVelocity != (velocity != nullptr))
    {
      internals.CopyQuad.reset();
      fs = "//VTK::System::Dec\n//VTK::Output::Dec\nin vec2 texCoord;\n"
           "uniform sampler2D viewDepthTexture;\nuniform sampler2D velocityTexture;\n"
           "uniform sampler2D depthTexture;\n"
           "void main()\n{\n  ivec2 pixel = ivec2(texCoord * vec2(textureSize(viewDepthTexture, "
           "0)));\n"
           "  gl_FragData[0] = vec4(texelFetch(viewDepthTexture, pixel, 0).r, 0.0, 0.0, 1.0);\n"
           "  gl_FragDepth = texelFetch(depthTexture, pixel, 0).r;\n";
      fs += velocity ? "  gl_FragData[1] = texelFetch(velocityTexture, pixel, 0);\n}\n" : "}\n";
      internals.WithVelocity = velocity != nullptr;
    }
    vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.CopyQuad, renWin, fs);
    if (!program)
    {
      vtkErrorMacro("Could not build the volume front's copy shader.");
      ostate->PopFramebufferBindings();
      return false;
    }
    vtkTextureObject* depth = gbuffer->GetDepthTexture();
    viewDepth->Activate();
    depth->Activate();
    program->SetUniformi("viewDepthTexture", viewDepth->GetTextureUnit());
    program->SetUniformi("depthTexture", depth->GetTextureUnit());
    if (velocity)
    {
      velocity->Activate();
      program->SetUniformi("velocityTexture", velocity->GetTextureUnit());
    }
    vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.CopyQuad.get());
    // (The ray caster's own work after it is not counted.)
    internals.Cost.AddPass(static_cast<double>(width) * height, { viewDepth, depth, velocity },
      { internals.ViewDepth, internals.Velocity, internals.Depth });
    if (velocity)
    {
      velocity->Deactivate();
    }
    depth->Deactivate();
    viewDepth->Deactivate();
  }

  // The fronts, through VTK's ray caster with this module's hooks.
  std::vector<vtkProp*> volumes = RayCastVolumes(s);
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(volumes.data(), static_cast<int>(volumes.size()));
  state.SetFrameBuffer(fbo);
  vtkGBufferVolumeFrontHooks* hooks = internals.Hooks;
  hooks->OpacityThreshold = this->OpacityThreshold;
  hooks->Size[0] = width;
  hooks->Size[1] = height;
  hooks->Tracker = velocity ? gbuffer->GetMotionTracker() : nullptr;
  const int missingBefore = hooks->NumberOfMissingTags;
  hooks->NumberOfMovingVolumes = 0;
  {
    vtkOpenGLState::ScopedglViewport savedViewport(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    ostate->vtkglViewport(0, 0, width, height);
    hooks->Attach(&state);
    internals.VolumetricPass->Render(&state);
    hooks->Detach(&state);
  }
  ostate->PopFramebufferBindings();
  if (hooks->NumberOfMissingTags != missingBefore)
  {
    vtkWarningMacro("VTK's volume shader lacks a tag the volume front needs: fronts incomplete.");
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferVolumeFront::RenderFront");
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferVolumeFront::GetViewDepthTexture()
{
  return this->Internals->ViewDepth;
}

vtkTextureObject* vtkGBufferVolumeFront::GetVelocityTexture()
{
  return this->Internals->Velocity;
}

//------------------------------------------------------------------------------
int vtkGBufferVolumeFront::GetNumberOfMovingVolumes() const
{
  return this->Internals->Hooks->NumberOfMovingVolumes;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferVolumeFront::GetAllocatedBytes() const
{
  const vtkInternals& internals = *this->Internals;
  return vtkDeferredPassUtilities::TextureBytes(internals.ViewDepth) +
    vtkDeferredPassUtilities::TextureBytes(internals.Velocity) +
    vtkDeferredPassUtilities::TextureBytes(internals.Depth);
}

//------------------------------------------------------------------------------
void vtkGBufferVolumeFront::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  for (vtkSmartPointer<vtkTextureObject>* texture :
    { &internals.ViewDepth, &internals.Velocity, &internals.Depth })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      *texture = nullptr;
    }
  }
  if (internals.Framebuffer)
  {
    internals.Framebuffer->ReleaseGraphicsResources(w);
    internals.Framebuffer = nullptr;
  }
  if (internals.CopyQuad)
  {
    internals.CopyQuad->ReleaseGraphicsResources(w);
    internals.CopyQuad.reset();
  }
  internals.VolumetricPass->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkGBufferVolumeFront::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}

//------------------------------------------------------------------------------
void vtkGBufferVolumeFront::SetOpacityThreshold(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "OpacityThreshold", this->OpacityThreshold, value, 0.001, 1.0);
}

//------------------------------------------------------------------------------
void vtkGBufferVolumeFront::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkGBufferVolumeFront::CopySettings(vtkGBufferVolumeFront* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetOpacityThreshold(other->OpacityThreshold);
}
