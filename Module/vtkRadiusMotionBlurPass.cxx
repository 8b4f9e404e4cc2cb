#include "vtkRadiusMotionBlurPass.h"
#include "vtkDeferredEffectStages.h"
#include "vtkDeferredFrameGraph.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPipelineStages.h"
#include "vtkDeferredSelectionRender.h"

#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkGBufferPass.h"
#include "vtkGBufferVolumeFront.h"
#include "vtkMatrix4x4.h"
#include "vtkMotionBlurSubFrames.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include "vtkGBufferCommon.h"
#include "vtkMotionBlurCommon.h"
#include "vtkMotionBlurFS.h"
#include "vtkMotionBlurTileMaxFS.h"
#include "vtkMotionBlurTilesVS.h"

#include <algorithm>
#include <string>

using vtkDeferredPassUtilities::ReadyQuad;

class vtkRadiusMotionBlurPass::vtkInternals
{
public:
  vtkDeferredSelectionRender Selection; // its picks and selections, which are no frames
  // On its own: the frame graph it runs, its report and context.
  vtkDeferredFrameGraph Graph;
  vtkNew<vtkDeferredFrameReport> Report;
  vtkNew<vtkDeferredFrameContext> Context;

  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
  vtkSmartPointer<vtkTextureObject> Color;
  bool ColorIsFloat = false;
  vtkSmartPointer<vtkTextureObject> TileMax;
  vtkSmartPointer<vtkTextureObject> NeighbourMax;
  std::unique_ptr<vtkOpenGLQuadHelper> TileQuad;
  vtkShaderProgram* BlurProgram = nullptr; // owned by the window's shader cache
  int BlurProgramMethod = -1;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> TileArray;
  bool LastFrameBlurred = false; // for HoldMotion
  vtkNew<vtkMotionBlurSubFrames> SubFrames;
  vtkDeferredStageCost Cost; // of the last BlurFrame() or AccumulateSubFrame()
};

vtkStandardNewMacro(vtkRadiusMotionBlurPass);

//------------------------------------------------------------------------------
vtkRadiusMotionBlurPass::vtkRadiusMotionBlurPass()
  : DelegatePass(nullptr)
  , GBufferPass(vtkGBufferPass::New())
  , Method(COVERAGE)
  , Shutter(0.5)
  , MaximumRadius(32)
  , NumberOfSamples(16)
  , BlurNonOpaqueProps(false)
  , HoldMotion(false)
  , SubFrames(1)
  , BlurApplied(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkRadiusMotionBlurPass::~vtkRadiusMotionBlurPass()
{
  // Destroyed while its window lives (a renderer given another pass, say):
  // give back what it holds, quietly. A window already gone took the GL
  // objects with its context.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
  this->SetDelegatePass(nullptr);
  this->GBufferPass->Delete();
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::SetDelegatePass(vtkRenderPass* delegatePass)
{
  if (delegatePass == this->DelegatePass)
  {
    return;
  }
  if (this->DelegatePass)
  {
    this->DelegatePass->UnRegister(this);
  }
  this->DelegatePass = delegatePass;
  if (this->DelegatePass)
  {
    this->DelegatePass->Register(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::SetMethod(int method)
{
  if (method < RADIUS || method > COVERAGE)
  {
    vtkWarningMacro("SetMethod(" << method
                                 << ") refused: use RADIUS, CAMERA_ONLY, "
                                    "RECONSTRUCTION or COVERAGE.");
    return;
  }
  if (method != this->Method)
  {
    this->Method = method;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::SetGBufferPass(vtkGBufferPass* gbuffer)
{
  if (!vtkDeferredPassUtilities::SwapGBuffer(this, this->GBufferPass, gbuffer))
  {
    vtkWarningMacro("SetGBufferPass(nullptr) ignored: the pass needs a G-buffer.");
  }
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->Internals->Selection.Render(s, this->Internals->Report, &this->NumberOfRenderedProps))
  {
    return; // a pick: VTK's selection render, no frame
  }
  this->BlurApplied = false;
  vtkInternals& internals = *this->Internals;
  if (!this->DelegatePass)
  {
    // Nothing to draw: the viewport is cleared as the renderer would, so
    // that no stale frame stays on screen.
    vtkWarningMacro("No delegate pass: nothing to blur.");
    vtkOpenGLRenderWindow* window =
      vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
    if (window)
    {
      int viewport[4];
      vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
      vtkOpenGLState::ScopedglEnableDisable savedScissor(window->GetState(), GL_SCISSOR_TEST);
      vtkDeferredPassUtilities::BeginViewport(window, s->GetRenderer(), viewport);
    }
    return;
  }
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  const int w = viewport[2];
  const int h = viewport[3];
  vtkGBufferPass* gbuffer = this->GBufferPass;
  if (renWin)
  {
    // Drawn in another window before: what it and its G-buffer hold there
    // goes first, before its G-buffer draws here.
    vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  }

  // On its own, the pass is a front of the frame graph, with the records
  // the pipeline runs. On a static frame the G-buffer is not drawn at all
  // (its tracker just counts the frame), and the delegate's frame is left
  // untouched. Velocity is written on moving frames, and dropped after a
  // few still ones, so a still scene allocates and writes no velocity (the
  // G-buffer tracks props without it). The motion policy is the pipeline's
  // (vtkGBufferPass::DecideMotion()).
  gbuffer->FollowDeformationOn(); // points that move are motion too
  const bool drawable = renWin && w > 0 && h > 0;
  const int decision = drawable
    ? gbuffer->DecideMotion(s, this->HoldMotion && internals.LastFrameBlurred)
    : (gbuffer->KeepVelocity(false) ? vtkGBufferPass::KEEP_VELOCITY : 0);
  const bool motion = (decision & vtkGBufferPass::MOTION) != 0;
  const bool velocity = (decision & vtkGBufferPass::KEEP_VELOCITY) != 0; // (a few still frames)
  bool haveGBuffer = false;
  bool blurred = false;
  vtkDeferredFrameGraph& graph = internals.Graph;
  graph.Clear();
  graph.Add(vtkDeferredPipelineStages::GBuffer(
    gbuffer,
    [&]()
    {
      gbuffer->SetChannels(vtkGBufferPass::GetChannelBit(vtkGBufferPass::DEPTH) |
        (velocity ? vtkGBufferPass::GetChannelBit(vtkGBufferPass::VELOCITY) : 0));
      gbuffer->DisplayEnabledOff();
      gbuffer->Render(s);
      haveGBuffer = true;
    },
    [&]()
    {
      gbuffer->MarkStaticFrame();
      if (renWin && !velocity && gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY))
      {
        // Still for long enough: the velocity target and the blur's own go
        // (the G-buffer is drawn again, with depth only, on the next moving
        // frame).
        gbuffer->ReleaseGraphicsResources(renWin);
        this->ReleaseOwnTargets(renWin);
      }
    },
    nullptr));
  // The delegate draws into the target, blurred or not.
  graph.Add(vtkDeferredPipelineStages::Draw(
    "Delegate", "",
    [this, s]()
    {
      this->DelegatePass->Render(s);
      return this->DelegatePass->GetNumberOfRenderedProps();
    },
    &this->NumberOfRenderedProps));
  vtkDeferredStageFrame frame;
  frame.State = s;
  frame.GBuffer = gbuffer;
  frame.Context = internals.Context;
  frame.HaveGBuffer = &haveGBuffer;
  // (The first frame is drawn into the G-buffer too: the tracking starts.)
  graph.Add(vtkDeferredEffectStages::MotionBlur(this, frame,
    motion || gbuffer->GetFrameCount() == 0 ? "" : "nothing moved since the last frame", &blurred,
    "nothing moved on screen", nullptr));
  graph.Add(vtkDeferredPipelineStages::SubFrames(this, frame, ""));
  int channels = 0; // (the G-buffer's own: depth, and velocity while it is kept)
  vtkDeferredPipelineStages::RunOnItsOwn(
    graph, internals.Report, internals.Context, s, gbuffer, viewport, renWin, &channels);
  internals.LastFrameBlurred = this->BlurApplied;
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::SetSubFrames(int subFrames)
{
  subFrames = std::min(std::max(subFrames, 1), 64);
  if (subFrames != this->SubFrames)
  {
    this->SubFrames = subFrames;
    this->Internals->SubFrames->Restart(); // a new output frame starts now
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkRadiusMotionBlurPass::AccumulateSubFrame(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  if (this->SubFrames < 2)
  {
    if (internals.SubFrames->GetAllocatedBytes() > 0)
    {
      internals.SubFrames->ReleaseGraphicsResources(s->GetRenderer()->GetRenderWindow());
    }
    return true;
  }
  return internals.SubFrames->Accumulate(s, this->SubFrames, &internals.Cost);
}

//------------------------------------------------------------------------------
bool vtkRadiusMotionBlurPass::BlurFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer,
  vtkGBufferVolumeFront* front, vtkTextureObject* frameColor)
{
  vtkOpenGLClearErrorMacro();
  this->BlurApplied = false;
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkDeferredPassUtilities::MoveToWindow(this, this->Internals->LastWindow, renWin);
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  const int w = viewport[2];
  const int h = viewport[3];
  if (!renWin || !gbuffer || w < 1 || h < 1 || gbuffer->GetWidth() != w ||
    gbuffer->GetHeight() != h)
  {
    return false;
  }
  // Every velocity zero (nothing held moved on screen, every prop drawn
  // forward): the frame stays as it is, and says so.
  if (gbuffer->GetNumberOfMovingDraws() == 0 && !(front && front->GetNumberOfMovingVolumes() > 0))
  {
    return false;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  const vtkDeferredPassUtilities::DrawTarget target =
    vtkDeferredPassUtilities::GetDrawTarget(ostate);

  // Its colour is copied into a texture for the gather (a blit also
  // resolves a multisampled target); its depth stays in the target. A float
  // target (inside vtkToneMappingPass, say) is copied as float, so bright
  // values are not clipped at 1 before tone mapping.
  int componentType = GL_UNSIGNED_NORMALIZED;
  if (target.Framebuffer != 0)
  {
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, static_cast<GLenum>(target.Buffer),
      GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
  }
  const bool floatTarget = componentType == GL_FLOAT;
  // A texture of the frame as it is now (the anti-aliasing's resolve) needs
  // no copy, and the copy's texture is given back.
  const bool haveFrame = frameColor && static_cast<int>(frameColor->GetWidth()) == w &&
    static_cast<int>(frameColor->GetHeight()) == h;
  if (internals.Color && (internals.ColorIsFloat != floatTarget || haveFrame))
  {
    internals.Color->ReleaseGraphicsResources(renWin);
    internals.Color = nullptr;
  }
  internals.ColorIsFloat = floatTarget;
  if (floatTarget && !haveFrame)
  {
    vtkDeferredPassUtilities::ReserveTarget(
      internals.Color, renWin, w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  }
  else if (!haveFrame)
  {
    vtkDeferredPassUtilities::ReserveTarget(
      internals.Color, renWin, w, h, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, VTK_UNSIGNED_CHAR);
  }
  // A tile is at least as wide as the largest blur radius, so its 3 x 3
  // neighbourhood holds every pixel whose streak can reach it; at least 8
  // pixels, so that small radii do not make a quad of every pixel.
  const int tile = std::max(this->MaximumRadius, 8);
  const int tw = (w + tile - 1) / tile;
  const int th = (h + tile - 1) / tile;
  for (auto* maxima : { &internals.TileMax, &internals.NeighbourMax })
  {
    vtkDeferredPassUtilities::ReserveTarget(
      *maxima, renWin, tw, th, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT);
  }
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  vtkTextureObject* velocity = gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY);
  vtkTextureObject* viewDepth = gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH);
  if (velocity && front && front->GetVelocityTexture() && front->GetViewDepthTexture() &&
    front->GetVelocityTexture()->GetWidth() == velocity->GetWidth() &&
    front->GetVelocityTexture()->GetHeight() == velocity->GetHeight())
  {
    velocity = front->GetVelocityTexture(); // the nearest things', volume fronts included
    viewDepth = front->GetViewDepthTexture();
  }
  std::string tileFS; // the sources are needed only to build the programs
  if (!internals.TileQuad)
  {
    tileFS = vtkMotionBlurTileMaxFS;
    vtkShaderProgram::Substitute(tileFS, "//VTK::MotionBlurCommon::Dec", vtkMotionBlurCommon);
  }
  vtkShaderProgram* tileProgram = ReadyQuad(internals.TileQuad, renWin, tileFS);
  if (!tileProgram || !velocity || !viewDepth)
  {
    vtkErrorMacro("Could not set up the motion blur (shader or G-buffer missing).");
    return false;
  }
  const double pixels = static_cast<double>(w) * h;
  const double targetBytes = vtkDeferredStageCost::DrawTargetBytes();
  {
    // (The blit is scissored too: the scissor test is off.)
    vtkDeferredPassUtilities::ScopedOwnTargetState savedState(ostate);
    ostate->PushFramebufferBindings();
    fbo->Bind(GL_FRAMEBUFFER);
    if (!haveFrame)
    {
      fbo->AddColorAttachment(0, internals.Color);
      fbo->ActivateDrawBuffers(1);
      vtkDeferredPassUtilities::CopyTargetColor(ostate, target, viewport);
      internals.Cost.AddPass(pixels, {}, { internals.Color }, targetBytes);
    }

    // Tile maxima of the blur vectors, then their 3 x 3 neighbourhood maxima.
    ostate->vtkglViewport(0, 0, tw, th);
    const int sizes[2][2] = { { w, h }, { tw, th } };
    vtkTextureObject* sources[2] = { velocity, internals.TileMax };
    vtkTextureObject* targets[2] = { internals.TileMax, internals.NeighbourMax };
    const int targetSize[2] = { tw, th };
    for (int mode = 0; mode < 2; ++mode)
    {
      fbo->AddColorAttachment(0, targets[mode]);
      fbo->ActivateDrawBuffers(1);
      sources[mode]->Activate();
      tileProgram->SetUniformi("sourceTexture", sources[mode]->GetTextureUnit());
      tileProgram->SetUniformi("mode", mode);
      tileProgram->SetUniform2i("sourceSize", sizes[mode]);
      tileProgram->SetUniform2i("targetSize", targetSize);
      tileProgram->SetUniformi("tileSize", tile);
      tileProgram->SetUniformf("shutter", static_cast<float>(this->Shutter));
      tileProgram->SetUniformf("maximumRadius", static_cast<float>(this->MaximumRadius));
      internals.TileQuad->Render();
      internals.Cost.AddPass(pixels, { sources[mode] }, { targets[mode] });
      sources[mode]->Deactivate();
    }
    fbo->RemoveColorAttachments(1);
    ostate->PopFramebufferBindings();
  }

  // The blur, drawn over the moving tiles only, onto the delegate's frame.
  vtkShaderProgram* blur = nullptr;
  if (internals.BlurProgram && internals.BlurProgramMethod == this->Method)
  {
    blur = internals.BlurProgram;
    renWin->GetShaderCache()->ReadyShaderProgram(blur);
  }
  else
  {
    std::string fs = vtkMotionBlurFS;
    vtkShaderProgram::Substitute(fs, "//VTK::MotionBlurConfig::Dec",
      "#define MOTION_BLUR_METHOD " + std::to_string(this->Method) + "\n");
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    vtkShaderProgram::Substitute(fs, "//VTK::MotionBlurCommon::Dec", vtkMotionBlurCommon);
    blur = renWin->GetShaderCache()->ReadyShaderProgram(vtkMotionBlurTilesVS, fs.c_str(), "");
    internals.BlurProgram = blur;
    internals.BlurProgramMethod = this->Method;
  }
  if (!blur || !blur->GetCompiled())
  {
    internals.BlurProgram = nullptr;
    vtkErrorMacro("Could not build the motion blur shader.");
    return false;
  }
  struct Binding
  {
    const char* Name;
    vtkTextureObject* Texture;
  };
  vtkTextureObject* color = haveFrame ? frameColor : internals.Color.Get();
  const Binding bindings[] = { { "colorTexture", color }, { "velocityTexture", velocity },
    { "viewDepthTexture", viewDepth }, { "neighbourMaxTexture", internals.NeighbourMax } };
  for (const Binding& binding : bindings)
  {
    binding.Texture->Activate();
    blur->SetUniformi(binding.Name, binding.Texture->GetTextureUnit());
  }
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  const int tiles[2] = { tw, th };
  blur->SetUniform2f("size", size);
  blur->SetUniform2i("tiles", tiles);
  blur->SetUniformi("tileSize", tile);
  blur->SetUniformi("samples", this->NumberOfSamples);
  blur->SetUniformf("shutter", static_cast<float>(this->Shutter));
  blur->SetUniformf("maximumRadius", static_cast<float>(this->MaximumRadius));
  // Depth order fades over 1 % of the view depth range in front.
  double clipping[2];
  ren->GetActiveCamera()->GetClippingRange(clipping);
  blur->SetUniformf("softDepth", static_cast<float>(0.01 * (clipping[1] - clipping[0])));
  vtkDeferredPassUtilities::SetProjectionRows(blur, gbuffer);
  // CAMERA_ONLY: this frame's view coordinates to last frame's clip, for
  // static geometry: previous projection x previous view x inverse view.
  vtkNew<vtkMatrix4x4> view;
  vtkNew<vtkMatrix4x4> previousProjection;
  vtkNew<vtkMatrix4x4> previousView;
  gbuffer->GetMotionTracker()->GetViewMatrix(view);
  gbuffer->GetMotionTracker()->GetPreviousProjectionMatrix(previousProjection);
  gbuffer->GetMotionTracker()->GetPreviousViewMatrix(previousView);
  vtkNew<vtkMatrix4x4> inverseView;
  vtkMatrix4x4::Invert(view, inverseView);
  vtkNew<vtkMatrix4x4> cameraMotion;
  vtkMatrix4x4::Multiply4x4(previousView, inverseView, cameraMotion);
  vtkMatrix4x4::Multiply4x4(previousProjection, cameraMotion, cameraMotion);
  vtkNew<vtkMatrix4x4> glMatrix;
  vtkMatrix4x4::Transpose(cameraMotion, glMatrix);
  blur->SetUniformMatrix("cameraPrevVCToClip", glMatrix);
  const float jitter[2] = { static_cast<float>(gbuffer->GetJitter()[0]),
    static_cast<float>(gbuffer->GetJitter()[1]) };
  blur->SetUniform2f("jitter", jitter);
  {
    // The renderer's scissor (its viewport, or the camera's scissor
    // rectangle) is kept; the quads are clipped to the viewport.
    vtkOpenGLState::ScopedglViewport savedViewport(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglViewport(viewport[0], viewport[1], w, h);
    if (!internals.TileArray)
    {
      internals.TileArray = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    }
    internals.TileArray->Bind(); // no attributes: the shader works from gl_VertexID
    glDrawArrays(GL_TRIANGLES, 0, 6 * tw * th);
    internals.TileArray->Release();
  }
  // (Drawn over the moving tiles only: counted as the whole frame.)
  internals.Cost.AddPass(
    pixels, { color, velocity, viewDepth, internals.NeighbourMax }, {}, 0.0, targetBytes);
  for (const Binding& binding : bindings)
  {
    binding.Texture->Deactivate();
  }
  this->BlurApplied = true;
  vtkOpenGLCheckErrorMacro("failed after vtkRadiusMotionBlurPass::BlurFrame");
  return true;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkRadiusMotionBlurPass::GetAllocatedBytes()
{
  vtkInternals& internals = *this->Internals;
  return vtkDeferredPassUtilities::TextureBytes(internals.Color) +
    vtkDeferredPassUtilities::TextureBytes(internals.TileMax) +
    vtkDeferredPassUtilities::TextureBytes(internals.NeighbourMax) +
    internals.SubFrames->GetAllocatedBytes();
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::ReleaseOwnTargets(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  for (auto* texture : { &internals.Color, &internals.TileMax, &internals.NeighbourMax })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      *texture = nullptr;
    }
  }
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  internals.Graph.ReleaseGraphicsResources();
  if (internals.TileQuad)
  {
    internals.TileQuad->ReleaseGraphicsResources(w);
    internals.TileQuad.reset();
  }
  internals.BlurProgram = nullptr; // the shader cache releases it with the window
  if (internals.TileArray)
  {
    internals.TileArray->ReleaseGraphicsResources();
    internals.TileArray = nullptr;
  }
  this->ReleaseOwnTargets(w);
  internals.SubFrames->ReleaseGraphicsResources(w);
  if (internals.Framebuffer)
  {
    internals.Framebuffer->ReleaseGraphicsResources(w);
    internals.Framebuffer = nullptr;
  }
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  this->GBufferPass->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* methods[4] = { "RADIUS", "CAMERA_ONLY", "RECONSTRUCTION", "COVERAGE" };
  os << indent << "Method: " << methods[this->Method] << "\n";
  os << indent << "Shutter: " << this->Shutter << "\n";
  os << indent << "MaximumRadius: " << this->MaximumRadius << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "BlurNonOpaqueProps: " << this->BlurNonOpaqueProps << "\n";
  os << indent << "HoldMotion: " << this->HoldMotion << "\n";
  os << indent << "SubFrames: " << this->SubFrames << "\n";
  os << indent << "BlurApplied: " << this->BlurApplied << "\n";
  os << indent << "GBufferPass: " << this->GBufferPass << "\n";
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::SetShutter(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "Shutter", this->Shutter, value, 0.0, 1.0);
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkRadiusMotionBlurPass::CopySettings(vtkRadiusMotionBlurPass* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetMethod(other->Method);
  this->SetShutter(other->Shutter);
  this->SetMaximumRadius(other->MaximumRadius);
  this->SetNumberOfSamples(other->NumberOfSamples);
  this->SetBlurNonOpaqueProps(other->BlurNonOpaqueProps);
  this->SetHoldMotion(other->HoldMotion);
  this->SetSubFrames(other->SubFrames);
}
