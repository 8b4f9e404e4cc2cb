#include "vtkDeferredCompositedEffects.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredEffectStages.h"
#include "vtkDeferredEyeDomeLighting.h"
#include "vtkDeferredFrameGraph.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredOutlines.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredSelectionRender.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredStageList.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkGBufferPass.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include "vtkDeferredCopyFS.h"

class vtkDeferredCompositedEffects::vtkInternals
{
public:
  vtkDeferredSelectionRender Selection; // its picks and selections, which are no frames
  vtkNew<vtkGBufferPass> GBuffer;
  vtkNew<vtkDeferredSSAOPass> SSAO;
  vtkNew<vtkRadiusMotionBlurPass> Blur;
  vtkNew<vtkDeferredTemporalAntiAliasing> AntiAliasing;
  vtkNew<vtkDeferredFrameReport> Report;
  vtkDeferredFrameGraph Graph;
  vtkDeferredStageList Stages; // the registration list
  vtkNew<vtkDeferredFrameContext> Context;
  vtkDeferredFrameContext::StateStore States; // the stages' states (one renderer's)
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  int DepthFormat = -1;
  std::unique_ptr<vtkOpenGLQuadHelper> CopyQuad;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
  bool WarnedNoDelegate = false;
  bool WarnedEmptyViewport = false;

  // Only what a frame with effects uses; nothing on frames without.
  void ReleaseFrame(vtkWindow* w)
  {
    for (vtkSmartPointer<vtkTextureObject>* texture : { &this->Color, &this->Depth })
    {
      if (*texture)
      {
        (*texture)->ReleaseGraphicsResources(w);
        *texture = nullptr;
      }
    }
    if (this->Framebuffer)
    {
      this->Framebuffer->ReleaseGraphicsResources(w);
      this->Framebuffer = nullptr;
    }
    if (this->CopyQuad)
    {
      this->CopyQuad->ReleaseGraphicsResources(w);
      this->CopyQuad.reset();
    }
    this->GBuffer->ReleaseGraphicsResources(w);
    this->SSAO->ReleaseGraphicsResources(w);
    this->Stages.ReleaseGraphicsResources(w);
    this->Stages.ReleaseStates(this->States, w);
    this->Blur->ReleaseGraphicsResources(w);
    this->AntiAliasing->ReleaseGraphicsResources(w);
  }
};

namespace
{
// The renderer draws on transparent black while it lives (no gradient or
// textured background), then gets its background back.
class ScopedTransparentBackground
{
public:
  explicit ScopedTransparentBackground(vtkRenderer* renderer)
    : Renderer(renderer)
    , Alpha(renderer->GetBackgroundAlpha())
    , Gradient(renderer->GetGradientBackground())
    , Textured(renderer->GetTexturedBackground())
  {
    renderer->GetBackground(this->Colour);
    renderer->SetBackground(0.0, 0.0, 0.0);
    renderer->SetBackgroundAlpha(0.0);
    renderer->SetGradientBackground(false);
    renderer->SetTexturedBackground(false);
  }
  ~ScopedTransparentBackground()
  {
    this->Renderer->SetBackground(this->Colour);
    this->Renderer->SetBackgroundAlpha(this->Alpha);
    this->Renderer->SetGradientBackground(this->Gradient);
    this->Renderer->SetTexturedBackground(this->Textured);
  }
  ScopedTransparentBackground(const ScopedTransparentBackground&) = delete;
  ScopedTransparentBackground& operator=(const ScopedTransparentBackground&) = delete;

private:
  vtkRenderer* Renderer;
  double Colour[3];
  double Alpha;
  bool Gradient;
  bool Textured;
};

// The vtkTextureObject depth format of the draw framebuffer's depth.
int TargetDepthFormat(vtkOpenGLState* ostate)
{
  GLint framebuffer = 0;
  ostate->vtkglGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  const GLenum attachment = framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint type = GL_NONE;
  GLint bits = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type == GL_NONE)
  {
    return vtkTextureObject::Fixed24; // no depth there: VTK's usual
  }
  GLint component = GL_UNSIGNED_NORMALIZED;
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &component);
  glGetFramebufferAttachmentParameteriv(
    GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  if (component == GL_FLOAT)
  {
    return vtkTextureObject::Float32;
  }
  return bits <= 16 ? vtkTextureObject::Fixed16
                    : (bits > 24 ? vtkTextureObject::Fixed32 : vtkTextureObject::Fixed24);
}
}

vtkStandardNewMacro(vtkDeferredCompositedEffects);

//------------------------------------------------------------------------------
vtkDeferredCompositedEffects::vtkDeferredCompositedEffects()
  : SSAO(false)
  , MotionBlur(false)
  , AntiAliasing(false)
  , Internals(new vtkInternals)
{
  // The stages read this pass's G-buffer, never one of their own.
  this->Internals->SSAO->SetGBufferPass(this->Internals->GBuffer);
  this->Internals->Blur->SetGBufferPass(this->Internals->GBuffer);
  // The SSAO pass's own setting that unlit props stay unoccluded cannot
  // apply: a depth image does not say which props were lit.
  this->Internals->SSAO->SetOccludeUnlitProps(true);
  this->Internals->Stages.AddBuiltIns();
}

//------------------------------------------------------------------------------
void vtkDeferredCompositedEffects::SetEyeDomeLighting(bool on)
{
  this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>()->SetEnabled(on);
}

bool vtkDeferredCompositedEffects::GetEyeDomeLighting()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>()->GetEnabled();
}

void vtkDeferredCompositedEffects::SetOutlines(bool on)
{
  this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>()->SetEnabled(on);
}

bool vtkDeferredCompositedEffects::GetOutlines()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>()->GetEnabled();
}

//------------------------------------------------------------------------------
bool vtkDeferredCompositedEffects::AddStage(vtkDeferredStage* stage, int where)
{
  const bool added = this->Internals->Stages.Add(this, stage, where);
  if (added)
  {
    this->Modified();
  }
  return added;
}

//------------------------------------------------------------------------------
bool vtkDeferredCompositedEffects::RemoveStage(vtkDeferredStage* stage)
{
  vtkInternals& internals = *this->Internals;
  const bool removed = internals.Stages.Remove(stage, internals.LastWindow, { &internals.States });
  if (removed)
  {
    this->Modified();
  }
  return removed;
}

//------------------------------------------------------------------------------
vtkDeferredCompositedEffects::~vtkDeferredCompositedEffects()
{
  // Destroyed while its window lives: give back what it holds, quietly.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
}

//------------------------------------------------------------------------------
vtkDeferredSSAOPass* vtkDeferredCompositedEffects::GetSSAOPass()
{
  return this->Internals->SSAO;
}

vtkDeferredEyeDomeLighting* vtkDeferredCompositedEffects::GetEyeDomeLightingPass()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredEyeDomeLighting>();
}

vtkDeferredOutlines* vtkDeferredCompositedEffects::GetOutlinesPass()
{
  return this->Internals->Stages.GetBuiltIn<vtkDeferredOutlines>();
}

vtkRadiusMotionBlurPass* vtkDeferredCompositedEffects::GetMotionBlurPass()
{
  return this->Internals->Blur;
}

vtkDeferredTemporalAntiAliasing* vtkDeferredCompositedEffects::GetTemporalAntiAliasing()
{
  return this->Internals->AntiAliasing;
}

vtkGBufferPass* vtkDeferredCompositedEffects::GetGBufferPass()
{
  return this->Internals->GBuffer;
}

vtkDeferredFrameReport* vtkDeferredCompositedEffects::GetFrameReport()
{
  return this->Internals->Report;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredCompositedEffects::GetAllocatedBytes()
{
  vtkInternals& internals = *this->Internals;
  return vtkDeferredPassUtilities::TextureBytes(internals.Color) +
    vtkDeferredPassUtilities::TextureBytes(internals.Depth) +
    internals.GBuffer->GetAllocatedBytes() + internals.SSAO->GetAllocatedBytes() +
    internals.Blur->GetAllocatedBytes() + internals.AntiAliasing->GetAllocatedBytes() +
    internals.Stages.GetAllocatedBytes();
}

//------------------------------------------------------------------------------
void vtkDeferredCompositedEffects::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  vtkInternals& internals = *this->Internals;
  vtkDeferredFrameReport* report = internals.Report;
  report->Clear();
  if (!this->DelegatePass)
  {
    if (!internals.WarnedNoDelegate)
    {
      vtkWarningMacro("No delegate pass: nothing to draw.");
      internals.WarnedNoDelegate = true;
    }
    return;
  }
  internals.WarnedNoDelegate = false;
  if (internals.Selection.IsDelegated(s, report))
  {
    // A pick: the delegate draws the ids (VTK's selection render through
    // vtkDeferredPipeline), and no effect runs over them or moves a history.
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  // The stages after compositing, in the order they run (the runner culls
  // the G-buffer when no effect is on).
  vtkDeferredFrameGraph& graph = internals.Graph;
  graph.Clear();
  vtkGBufferPass* gbuffer = internals.GBuffer;
  vtkOpenGLFramebufferObject* fbo = nullptr; // the frame's colour and depth, once made
  vtkRenderState own(ren);
  bool haveGBuffer = false;
  int channels = 0;
  double jitter[2] = { 0.0, 0.0 };
  const auto bindFrame = [&]()
  {
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->ActivateDrawBuffers(1);
  };
  // What a stage that does not run holds is given back.
  const auto release = [renWin](auto* holder)
  {
    if (renWin && holder->GetAllocatedBytes() > 0)
    {
      holder->ReleaseGraphicsResources(renWin);
    }
  };
  const auto depth = vtkGBufferPass::GetChannelBit(vtkGBufferPass::DEPTH);
  const auto velocity = vtkGBufferPass::GetChannelBit(vtkGBufferPass::VELOCITY);
  // A G-buffer from the depth of the delegate's frame.
  graph.Add(vtkDeferredEffectStages::CompositedGBuffer(
    gbuffer,
    [&]()
    {
      gbuffer->SetChannels(channels);
      gbuffer->SetJitter(jitter);
      gbuffer->DisplayEnabledOff();
      haveGBuffer = gbuffer->FillFromDepth(&own, internals.Depth);
      return std::string(haveGBuffer ? "" : "could not be made");
    },
    [&]() { release(gbuffer); }));
  // The effects' stages (shared with vtkDeferredPipeline), on the frame's
  // own framebuffer; no volume front here ("volumeFront" stays empty).
  vtkDeferredStageFrame frame;
  frame.State = &own;
  frame.GBuffer = gbuffer;
  frame.Context = internals.Context;
  frame.States = &internals.States;
  frame.HaveGBuffer = &haveGBuffer;
  frame.BindTarget = bindFrame;
  graph.Add(vtkDeferredEffectStages::SSAO(internals.SSAO, frame, this->SSAO ? "" : "switched off",
    true, [&]() { release(internals.SSAO.GetPointer()); }));
  internals.Stages.AddTo(graph, vtkDeferredStage::AFTER_LIGHTING, frame, "switched off", renWin);
  graph.Add(vtkDeferredEffectStages::AntiAliasing(
    internals.AntiAliasing, frame, this->AntiAliasing ? "" : "switched off", depth | velocity,
    [gbuffer]() { return gbuffer->GetNumberOfMovingDraws() > 0; },
    [&]()
    {
      internals.AntiAliasing->ResetHistory();       // a later frame starts afresh
      release(internals.AntiAliasing.GetPointer()); // nothing held when off
    }));
  internals.Stages.AddTo(
    graph, vtkDeferredStage::AFTER_ANTI_ALIASING, frame, "switched off", renWin);
  bool blurred = false;
  graph.Add(vtkDeferredEffectStages::MotionBlur(internals.Blur, frame,
    this->MotionBlur ? "" : "switched off", &blurred, "the camera did not move",
    [&]() { release(internals.Blur.GetPointer()); }));
  // After compositing, the frame is whole: the later points come last.
  internals.Stages.AddTo(graph, vtkDeferredStage::AFTER_OPAQUE, frame, "switched off", renWin);
  internals.Stages.AddTo(graph, vtkDeferredStage::BEFORE_OVERLAYS, frame, "switched off", renWin);
  channels = graph.Compile();
  if (channels == 0)
  {
    // Nothing to do after compositing: the delegate draws straight in.
    if (renWin)
    {
      internals.ReleaseFrame(renWin);
    }
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    int none[4] = { 0, 0, 0, 0 };
    internals.Context->BeginFrame(&own, gbuffer, none, jitter, nullptr, &internals.States);
    graph.Execute(report, renWin, false, internals.Context);
    return;
  }
  int viewport[4];
  if (!vtkDeferredPassUtilities::BeginFrame(this, s, viewport, internals.WarnedEmptyViewport))
  {
    vtkDeferredEffectStages::ReportNothingToDraw(report, true);
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  vtkOpenGLState* ostate = renWin->GetState();
  const int w = viewport[2];
  const int h = viewport[3];

  // The delegate's frame (composited, when the delegate composites) into
  // a colour and a depth texture.
  vtkDeferredPassUtilities::ReserveTarget(
    internals.Color, renWin, w, h, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, VTK_UNSIGNED_CHAR);
  // The depth in the target's own format: VTK's volume mapper blits the
  // depth of the framebuffer it draws into to a texture of that format, and
  // a blit between depth formats is an error (the volume then ignores the
  // opaque geometry).
  const int depthFormat = TargetDepthFormat(ostate);
  if (internals.Depth && internals.DepthFormat != depthFormat)
  {
    internals.Depth->ReleaseGraphicsResources(renWin);
    internals.Depth = nullptr;
  }
  internals.DepthFormat = depthFormat;
  if (!internals.Depth)
  {
    internals.Depth = vtkDeferredPassUtilities::NewNearestTexture(renWin);
    internals.Depth->AllocateDepth(w, h, depthFormat);
  }
  else if (static_cast<int>(internals.Depth->GetWidth()) != w ||
    static_cast<int>(internals.Depth->GetHeight()) != h)
  {
    internals.Depth->Resize(w, h);
  }
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  fbo = internals.Framebuffer;
  ostate->PushFramebufferBindings();
  fbo->Bind(GL_FRAMEBUFFER);
  fbo->AddColorAttachment(0, internals.Color);
  fbo->AddDepthAttachment(internals.Depth);
  fbo->ActivateDrawBuffers(1);
  fbo->Resize(w, h);
  own.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  own.SetFrameBuffer(fbo);
  // Anti-aliasing: the frame drawn with the camera's window centre moved by
  // the jitter (the content moves by -centre in normalized device units).
  vtkCamera* camera = ren->GetActiveCamera();
  double centre[2];
  camera->GetWindowCenter(centre);
  if (this->AntiAliasing)
  {
    internals.AntiAliasing->GetJitter(jitter);
    camera->SetWindowCenter(centre[0] - 2.0 * jitter[0] / w, centre[1] - 2.0 * jitter[1] / h);
  }
  {
    // The frame over transparent black, as compositors hand frames over
    // (IceT's ranks draw so): the effects then work on premultiplied colour,
    // whose blends commute with putting the background behind, done last.
    // So one process and many give the same picture at the data's edges.
    ScopedTransparentBackground transparent(ren);
    this->DelegatePass->Render(&own);
  }
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  if (this->AntiAliasing)
  {
    camera->SetWindowCenter(centre[0], centre[1]);
  }

  // The effects on the colour.
  const int frameViewport[4] = { 0, 0, w, h };
  internals.Context->BeginFrame(&own, gbuffer, frameViewport, jitter, fbo, &internals.States);
  graph.Execute(report, renWin, false, internals.Context);
  fbo->Bind(GL_FRAMEBUFFER);
  fbo->RemoveColorAttachments(1);
  fbo->RemoveDepthAttachment();
  ostate->PopFramebufferBindings();

  // The result, colour and depth, into the target's viewport.
  std::string fs; // the source is needed only to build the program
  if (!internals.CopyQuad)
  {
    fs = vtkDeferredCopyFS;
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.CopyQuad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the copy shader.");
    return;
  }
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglScissor savedScissor(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
  // The renderer's background (colour, gradient, texture), as it would
  // clear, then the frame over it (premultiplied: ONE, ONE_MINUS_SRC_ALPHA).
  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);
  internals.Color->Activate();
  internals.Depth->Activate();
  program->SetUniformi("colorTexture", internals.Color->GetTextureUnit());
  program->SetUniformi("depthTexture", internals.Depth->GetTextureUnit());
  vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.CopyQuad.get(), true);
  internals.Depth->Deactivate();
  internals.Color->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredCompositedEffects::Render");
}

//------------------------------------------------------------------------------
void vtkDeferredCompositedEffects::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Internals->LastWindow == w)
  {
    this->Internals->LastWindow = nullptr; // it holds nothing there any more
  }
  this->Internals->ReleaseFrame(w);
  this->Superclass::ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkDeferredCompositedEffects::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SSAO: " << this->SSAO << "\n";
  os << indent << "EyeDomeLighting: " << this->GetEyeDomeLighting() << "\n";
  os << indent << "Outlines: " << this->GetOutlines() << "\n";
  os << indent << "Stages:";
  this->Internals->Stages.Print(os);
  os << "\n";
  os << indent << "MotionBlur: " << this->MotionBlur << "\n";
  os << indent << "AntiAliasing: " << this->AntiAliasing << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}
