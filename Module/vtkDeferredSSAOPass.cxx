#include "vtkDeferredSSAOPass.h"

#include "vtkDeferredEffectStages.h"
#include "vtkDeferredFrameGraph.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipelineStages.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkDeferredSelectionRender.h"

#include "vtkDeferredAmbientOcclusion.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkFloatArray.h"
#include "vtkGBufferPass.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include "vtkDeferredMotionTracker.h"
#include "vtkGBufferVolumeFront.h"

#include "vtkGBufferCommon.h"
#include "vtkSSAOAccumulateFS.h"
#include "vtkSSAOBlurFS.h"
#include "vtkSSAODisplayFS.h"
#include "vtkSSAOFS.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using vtkDeferredPassUtilities::ReadyQuad;
using vtkDeferredPassUtilities::SetProjectionRows;

class vtkDeferredSSAOPass::vtkInternals
{
public:
  vtkDeferredSelectionRender Selection; // its picks and selections, which are no frames
  // On its own: the frame graph it runs, its report and context.
  vtkDeferredFrameGraph Graph;
  vtkNew<vtkDeferredFrameReport> Report;
  vtkNew<vtkDeferredFrameContext> Context;

  // The occlusion of the last ComputeAmbientOcclusion() with `gbuffer`, as a
  // later stage samples it (the "ao" product), or nullptr when none was
  // computed for that G-buffer at its size.
  const vtkDeferredAmbientOcclusion* Occlusion(vtkDeferredSSAOPass* self, vtkGBufferPass* gbuffer);

  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Targets[2]; // (visibility, view depth); result in 0
  std::unique_ptr<vtkOpenGLQuadHelper> OcclusionQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> BlurQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> DisplayQuad;
  std::unique_ptr<vtkOpenGLQuadHelper> AccumulateQuad;
  // Temporal accumulation: the mean so far (two, read one, write the
  // other), and what it is the mean of.
  vtkSmartPointer<vtkTextureObject> History[2];
  int Newest = 0;
  int AccumulatedFrames = 0;
  vtkTypeUInt64 AccumulatedFrame = 0; // the G-buffer's frame count then
  // Weak: a G-buffer replaced and deleted since (a new one may take its
  // address) is not read, nor taken for the one accumulated over.
  vtkWeakPointer<vtkGBufferPass> AccumulatedGBuffer;
  double AccumulatedRadius = 0.0;
  vtkMTimeType AccumulatedMTime = 0;
  unsigned int NoiseFrame = 0;
  vtkTextureObject* Result = nullptr;         // the occlusion readers take: Targets[0] or History
  int Size[2] = { 0, 0 };                     // AO target
  int GBufferSize[2] = { 0, 0 };              // G-buffer of the last computation
  vtkWeakPointer<vtkGBufferPass> LastGBuffer; // of the last computation
  vtkWeakPointer<vtkWindow> LastWindow;       // the window it last drew in
  vtkDeferredAmbientOcclusion Product;        // handed to readers (GetAmbientOcclusion)
  vtkDeferredStageCost Cost;                  // of the last ComputeAmbientOcclusion() on
  bool WarnedEmptyViewport = false;
};

vtkStandardNewMacro(vtkDeferredSSAOPass);

//------------------------------------------------------------------------------
vtkDeferredSSAOPass::vtkDeferredSSAOPass()
  : GBufferPass(vtkGBufferPass::New())
  , Radius(0.05)
  , RadiusRelativeToScene(true)
  , ReferenceBounds{ 0, -1, 0, -1, 0, -1 }
  , HasReferenceBounds(false)
  , WorldRadius(0.0)
  , Intensity(1.0)
  , NumberOfDirections(4)
  , NumberOfSteps(6)
  , BlurRadius(3)
  , HalfResolution(true)
  , TemporalAccumulation(false)
  , MaximumAccumulatedFrames(16)
  , NumberOfAccumulatedFrames(0)
  , DarkenWholeColor(false)
  , MaximumPixelRadius(256.0)
  , OccludeUnlitProps(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredSSAOPass::~vtkDeferredSSAOPass()
{
  // Destroyed while its window lives (a renderer given another pass, say):
  // give back what it holds, quietly. A window already gone took the GL
  // objects with its context.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
  this->GBufferPass->Delete();
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::SetReferenceBounds(const double bounds[6])
{
  bool valid = true;
  for (int i = 0; i < 6; ++i)
  {
    valid = valid && std::isfinite(bounds[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    valid = valid && bounds[2 * i] <= bounds[2 * i + 1];
  }
  if (!valid)
  {
    vtkWarningMacro("SetReferenceBounds: bounds not finite or inverted ("
      << bounds[0] << ", " << bounds[1] << ", " << bounds[2] << ", " << bounds[3] << ", "
      << bounds[4] << ", " << bounds[5] << ") refused.");
    return;
  }
  if (!this->HasReferenceBounds || !std::equal(bounds, bounds + 6, this->ReferenceBounds))
  {
    std::copy(bounds, bounds + 6, this->ReferenceBounds);
    this->HasReferenceBounds = true;
    this->Modified();
  }
}

void vtkDeferredSSAOPass::UnsetReferenceBounds()
{
  if (this->HasReferenceBounds)
  {
    this->HasReferenceBounds = false;
    this->Modified();
  }
}

bool vtkDeferredSSAOPass::GetReferenceBounds(double bounds[6]) const
{
  if (this->HasReferenceBounds)
  {
    std::copy(this->ReferenceBounds, this->ReferenceBounds + 6, bounds);
  }
  return this->HasReferenceBounds;
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::SetRadius(double radius)
{
  if (!(radius >= 0.0) || !std::isfinite(radius))
  {
    vtkWarningMacro("SetRadius(" << radius << ") refused: the radius must be finite, 0 or more.");
    return;
  }
  if (radius != this->Radius)
  {
    this->Radius = radius;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::SetGBufferPass(vtkGBufferPass* gbuffer)
{
  if (!vtkDeferredPassUtilities::SwapGBuffer(this, this->GBufferPass, gbuffer))
  {
    vtkWarningMacro("SetGBufferPass(nullptr) ignored: the pass needs a G-buffer.");
  }
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::ComputeAmbientOcclusion(
  const vtkRenderState* s, vtkGBufferPass* gbuffer, vtkGBufferVolumeFront* front)
{
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  vtkTextureObject* viewDepth = gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH);
  vtkTextureObject* normals = gbuffer->GetChannelTexture(vtkGBufferPass::NORMAL);
  const int width = gbuffer->GetWidth();
  const int height = gbuffer->GetHeight();
  if (!renWin || !viewDepth || !normals || width < 1 || height < 1)
  {
    vtkWarningMacro("ComputeAmbientOcclusion needs a rendered G-buffer with NORMAL and DEPTH.");
    return false;
  }
  internals.LastGBuffer = gbuffer;
  internals.GBufferSize[0] = width;
  internals.GBufferSize[1] = height;
  internals.Cost.Clear();
  const double pixels = static_cast<double>(width) * height;
  const int aoWidth = this->HalfResolution ? (width + 1) / 2 : width;
  const int aoHeight = this->HalfResolution ? (height + 1) / 2 : height;

  // The radius in world units.
  this->WorldRadius = this->Radius;
  if (this->RadiusRelativeToScene)
  {
    // The opaque props the G-buffer holds: an unrelated volume or overlay
    // does not change the occlusion of a surface.
    double bounds[6];
    if (!this->GetReferenceBounds(bounds) && !gbuffer->GetHeldPropBounds(bounds))
    {
      ren->ComputeVisiblePropBounds(bounds);
    }
    const double diagonal = vtkMath::AreBoundsInitialized(bounds)
      ? std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]))
      : 0.0;
    this->WorldRadius = this->Radius * diagonal;
  }

  for (auto& target : internals.Targets)
  {
    vtkDeferredPassUtilities::ReserveTarget(
      target, renWin, aoWidth, aoHeight, GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT);
  }
  internals.Size[0] = aoWidth;
  internals.Size[1] = aoHeight;
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }

  std::string occlusionFS; // the source is needed only to build the program
  if (!internals.OcclusionQuad)
  {
    occlusionFS = vtkSSAOFS;
    vtkShaderProgram::Substitute(occlusionFS, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
  }
  // Each program is made current right before its uniforms are set.
  vtkShaderProgram* occlusion = ReadyQuad(internals.OcclusionQuad, renWin, occlusionFS);
  if (!occlusion)
  {
    vtkErrorMacro("Could not build the ambient occlusion shader.");
    return false;
  }

  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushFramebufferBindings();
  vtkDeferredPassUtilities::ScopedOwnTargetState savedState(ostate);
  ostate->vtkglViewport(0, 0, aoWidth, aoHeight);
  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  fbo->Bind(GL_FRAMEBUFFER);

  // Occlusion into target 0.
  fbo->AddColorAttachment(0, internals.Targets[0]);
  fbo->ActivateDrawBuffers(1);
  vtkTextureObject* depth = gbuffer->GetDepthTexture();
  depth->Activate();
  viewDepth->Activate();
  normals->Activate();
  occlusion->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  occlusion->SetUniformi("gbViewDepthTexture", viewDepth->GetTextureUnit());
  occlusion->SetUniformi("gbNormalTexture", normals->GetTextureUnit());
  // Occluders: the G-buffer's surfaces, or the nearest things with volume fronts.
  vtkTextureObject* occluders = front && front->GetViewDepthTexture() &&
      static_cast<int>(front->GetViewDepthTexture()->GetWidth()) == width &&
      static_cast<int>(front->GetViewDepthTexture()->GetHeight()) == height
    ? front->GetViewDepthTexture()
    : viewDepth;
  if (occluders != viewDepth)
  {
    occluders->Activate();
  }
  occlusion->SetUniformi("occluderDepthTexture", occluders->GetTextureUnit());
  const float gbSize[2] = { static_cast<float>(width), static_cast<float>(height) };
  const float aoSize[2] = { static_cast<float>(aoWidth), static_cast<float>(aoHeight) };
  occlusion->SetUniform2f("gbSize", gbSize);
  occlusion->SetUniform2f("aoSize", aoSize);
  SetProjectionRows(occlusion, gbuffer);
  vtkNew<vtkMatrix4x4> projection;
  gbuffer->GetProjectionMatrix(projection);
  const bool parallel = projection->GetElement(3, 2) == 0.0;
  occlusion->SetUniformi("parallelProjection", parallel ? 1 : 0);
  occlusion->SetUniformf("radius", static_cast<float>(this->WorldRadius));
  occlusion->SetUniformf(
    "pixelsPerUnit", static_cast<float>(0.5 * height * projection->GetElement(1, 1)));
  occlusion->SetUniformf("maximumPixelRadius", static_cast<float>(this->MaximumPixelRadius));
  occlusion->SetUniformi("directions", this->NumberOfDirections);
  occlusion->SetUniformi("steps", this->NumberOfSteps);
  // A new rotation every frame (golden-ratio steps) when frames add up.
  occlusion->SetUniformf("noiseOffset",
    this->TemporalAccumulation
      ? static_cast<float>(std::fmod(internals.NoiseFrame * 0.6180339887, 1.0))
      : 0.f);
  internals.NoiseFrame = this->TemporalAccumulation ? internals.NoiseFrame + 1 : 0;
  internals.OcclusionQuad->Render();
  internals.Cost.AddPass(pixels,
    { depth, viewDepth, normals, occluders != viewDepth ? occluders : nullptr },
    { internals.Targets[0] });
  if (occluders != viewDepth)
  {
    occluders->Deactivate();
  }
  normals->Deactivate();
  viewDepth->Deactivate();
  depth->Deactivate();

  // Separable blur: 0 -> 1 horizontally, 1 -> 0 vertically.
  vtkShaderProgram* blur =
    this->BlurRadius > 0 ? ReadyQuad(internals.BlurQuad, renWin, vtkSSAOBlurFS) : nullptr;
  if (blur)
  {
    const int directions[2][2] = { { 1, 0 }, { 0, 1 } };
    for (int pass = 0; pass < 2; ++pass)
    {
      vtkTextureObject* source = internals.Targets[pass];
      fbo->AddColorAttachment(0, internals.Targets[1 - pass]);
      fbo->ActivateDrawBuffers(1);
      source->Activate();
      blur->SetUniformi("aoTexture", source->GetTextureUnit());
      blur->SetUniform2f("aoSize", aoSize);
      blur->SetUniform2i("blurDirection", directions[pass]);
      blur->SetUniformi("blurRadius", this->BlurRadius);
      blur->SetUniformf("depthSharpness", 20.0f);
      internals.BlurQuad->Render();
      internals.Cost.AddPass(pixels, { source }, { internals.Targets[1 - pass] });
      source->Deactivate();
    }
  }
  internals.Result = internals.Targets[0];
  this->NumberOfAccumulatedFrames = 1;
  if (this->TemporalAccumulation)
  {
    this->Accumulate(gbuffer, renWin, pixels);
  }
  else
  {
    for (auto& history : internals.History) // switched off: nothing held for it
    {
      if (history)
      {
        history->ReleaseGraphicsResources(renWin);
        history = nullptr;
      }
    }
    internals.AccumulatedFrames = 0;
  }
  fbo->RemoveColorAttachments(1);
  ostate->PopFramebufferBindings();
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredSSAOPass::ComputeAmbientOcclusion");
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::Accumulate(
  vtkGBufferPass* gbuffer, vtkOpenGLRenderWindow* renWin, double pixels)
{
  // With this pass's framebuffer bound and its viewport set.
  vtkInternals& internals = *this->Internals;
  const int w = internals.Size[0];
  const int h = internals.Size[1];
  bool resized = false;
  for (auto& history : internals.History)
  {
    resized = resized ||
      (history &&
        (static_cast<int>(history->GetWidth()) != w ||
          static_cast<int>(history->GetHeight()) != h));
    vtkDeferredPassUtilities::ReserveTarget(
      history, renWin, w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  }
  // A still frame right after the last one, of the same G-buffer, radius
  // and settings, continues the mean.
  vtkDeferredMotionTracker* tracker = gbuffer->GetMotionTracker();
  const bool continues = internals.AccumulatedFrames > 0 && !resized &&
    internals.AccumulatedGBuffer == gbuffer &&
    gbuffer->GetFrameCount() == internals.AccumulatedFrame + 1 && tracker->GetFrameCount() > 1 &&
    !tracker->GetMotionDetected() && !tracker->GetCameraMoved() &&
    internals.AccumulatedRadius == this->WorldRadius &&
    internals.AccumulatedMTime == this->GetMTime();
  const int frames =
    continues ? std::min(internals.AccumulatedFrames + 1, this->MaximumAccumulatedFrames) : 1;
  vtkShaderProgram* accumulate = vtkDeferredPassUtilities::ReadyQuad(
    internals.AccumulateQuad, renWin, internals.AccumulateQuad ? "" : vtkSSAOAccumulateFS);
  if (!accumulate)
  {
    vtkErrorMacro("Could not build the ambient occlusion accumulation shader.");
    return;
  }
  const int next = 1 - internals.Newest;
  vtkTextureObject* now = internals.Targets[0];
  vtkTextureObject* before = internals.History[internals.Newest];
  internals.Framebuffer->AddColorAttachment(0, internals.History[next]);
  internals.Framebuffer->ActivateDrawBuffers(1);
  now->Activate();
  before->Activate();
  const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
  accumulate->SetUniformi("aoTexture", now->GetTextureUnit());
  accumulate->SetUniformi("historyTexture", before->GetTextureUnit());
  accumulate->SetUniform2f("aoSize", size);
  accumulate->SetUniformi("restart", continues ? 0 : 1);
  accumulate->SetUniformf("maximumFrames", static_cast<float>(this->MaximumAccumulatedFrames));
  internals.AccumulateQuad->Render();
  internals.Cost.AddPass(pixels, { now, before }, { internals.History[next] });
  before->Deactivate();
  now->Deactivate();
  internals.Newest = next;
  internals.Result = internals.History[next];
  internals.AccumulatedFrames = frames;
  internals.AccumulatedFrame = gbuffer->GetFrameCount();
  internals.AccumulatedGBuffer = gbuffer;
  internals.AccumulatedRadius = this->WorldRadius;
  internals.AccumulatedMTime = this->GetMTime();
  this->NumberOfAccumulatedFrames = frames;
}

//------------------------------------------------------------------------------
const vtkDeferredAmbientOcclusion* vtkDeferredSSAOPass::vtkInternals::Occlusion(
  vtkDeferredSSAOPass* self, vtkGBufferPass* gbuffer)
{
  if (!this->Result || !gbuffer || this->LastGBuffer != gbuffer ||
    gbuffer->GetWidth() != this->GBufferSize[0] || gbuffer->GetHeight() != this->GBufferSize[1])
  {
    return nullptr;
  }
  vtkDeferredAmbientOcclusion& ao = this->Product;
  ao.Texture = this->Result;
  ao.Scale[0] = static_cast<float>(this->Size[0]) / std::max(this->GBufferSize[0], 1);
  ao.Scale[1] = static_cast<float>(this->Size[1]) / std::max(this->GBufferSize[1], 1);
  ao.Intensity = static_cast<float>(self->Intensity);
  ao.DarkenWholeColor = self->DarkenWholeColor;
  ao.OccludeUnlitProps = self->OccludeUnlitProps;
  return &ao;
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::HasAmbientOcclusion(vtkGBufferPass* gbuffer)
{
  return this->Internals->Occlusion(this, gbuffer) != nullptr;
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::WriteAmbientOcclusion(
  vtkDeferredFrameContext* context, vtkGBufferPass* gbuffer)
{
  const vtkDeferredAmbientOcclusion* ao = this->Internals->Occlusion(this, gbuffer);
  if (context)
  {
    context->Set(vtkDeferredFrameGraph::AmbientOcclusion(), ao);
  }
  return ao != nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->Internals->Selection.Render(s, this->Internals->Report, &this->NumberOfRenderedProps))
  {
    return; // a pick: VTK's selection render, no frame
  }
  vtkInternals& internals = *this->Internals;
  int viewport[4];
  vtkOpenGLRenderWindow* renWin =
    vtkDeferredPassUtilities::BeginFrame(this, s, viewport, internals.WarnedEmptyViewport);
  if (!renWin)
  {
    return;
  }
  // Drawn in another window before: what it and its G-buffer hold there
  // goes first, before its G-buffer draws here.
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  // On its own, the pass is a front of the frame graph, with the records
  // the pipeline runs: its G-buffer (the channels the stages read, added to
  // those the G-buffer was asked for), the occlusion ("ao"), its display,
  // then, like the G-buffer's own display, what the G-buffer does not hold.
  vtkGBufferPass* gbuffer = this->GBufferPass;
  int* rendered = &this->NumberOfRenderedProps;
  bool haveGBuffer = false;
  int channels = 0;
  vtkDeferredFrameGraph& graph = internals.Graph;
  graph.Clear();
  graph.Add(vtkDeferredPipelineStages::RequestedGBuffer(
    gbuffer, s, viewport, &channels, &haveGBuffer, rendered));
  vtkDeferredStageFrame frame;
  frame.State = s;
  frame.GBuffer = gbuffer;
  frame.Context = internals.Context;
  frame.HaveGBuffer = &haveGBuffer;
  graph.Add(vtkDeferredEffectStages::SSAO(this, frame, "", false, nullptr));
  graph.Add(vtkDeferredEffectStages::SSAODisplay(this, frame));
  graph.Add(vtkDeferredPipelineStages::Draw("Props the G-buffer does not hold", "",
    [gbuffer, s]()
    { return gbuffer->RenderForwardOpaqueProps(s) + gbuffer->RenderNonOpaqueProps(s); },
    rendered));
  vtkDeferredPipelineStages::RunOnItsOwn(
    graph, internals.Report, internals.Context, s, gbuffer, viewport, renWin, &channels);
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredSSAOPass::Render");
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::DisplayAmbientOcclusion(const vtkRenderState* s, vtkGBufferPass* gbuffer)
{
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (!renWin || !this->HasAmbientOcclusion(gbuffer))
  {
    return false;
  }
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  vtkDeferredPassUtilities::BeginViewport(renWin, s->GetRenderer(), viewport);
  return this->DrawOcclusion(s, gbuffer, false);
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::DrawOcclusion(
  const vtkRenderState* s, vtkGBufferPass* gbuffer, bool darkenTarget)
{
  vtkInternals& internals = *this->Internals;
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  vtkTextureObject* depth = gbuffer->GetDepthTexture();
  vtkTextureObject* viewDepth = gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH);
  vtkTextureObject* normals = gbuffer->GetChannelTexture(vtkGBufferPass::NORMAL);
  const vtkDeferredAmbientOcclusion* ao = internals.Occlusion(this, gbuffer);
  if (!renWin || !depth || !viewDepth || !normals || !ao)
  {
    return false;
  }
  std::string fs; // the source is needed only to build the program
  if (!internals.DisplayQuad)
  {
    fs = vtkSSAODisplayFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    vtkShaderProgram::Substitute(fs, "//VTK::AmbientOcclusion::Dec",
      "uniform sampler2D gbViewDepthTexture;\nuniform sampler2D gbNormalTexture;\n" +
        vtkDeferredAmbientOcclusion::GetShaderCode());
  }
  vtkShaderProgram* program = ReadyQuad(internals.DisplayQuad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the ambient occlusion display shader.");
    return false;
  }
  depth->Activate();
  viewDepth->Activate();
  normals->Activate(); // (the upsampling follows normals)
  program->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  program->SetUniformi("gbViewDepthTexture", viewDepth->GetTextureUnit());
  program->SetUniformi("gbNormalTexture", normals->GetTextureUnit());
  // Unlit fragments (a negative specular power) keep their colour.
  vtkTextureObject* material = gbuffer->GetChannelTexture(vtkGBufferPass::MATERIAL);
  const bool skipUnlit = !this->OccludeUnlitProps && material;
  if (skipUnlit)
  {
    material->Activate();
    program->SetUniformi("gbMaterialTexture", material->GetTextureUnit());
  }
  program->SetUniformi("skipUnlit", skipUnlit ? 1 : 0);
  const float size[2] = { static_cast<float>(gbuffer->GetWidth()),
    static_cast<float>(gbuffer->GetHeight()) };
  program->SetUniform2f("gbSize", size);
  ao->Bind(program);
  program->SetUniformf("depthOffset", darkenTarget ? 2e-6f : 0.f);
  // Over the target: its colour read and written (the blend), its depth
  // read (the test); else its colour and depth written.
  const double colour = vtkDeferredStageCost::DrawTargetBytes();
  const double colourAndDepth = vtkDeferredStageCost::DrawTargetBytes(true);
  const double pixels = static_cast<double>(gbuffer->GetWidth()) * gbuffer->GetHeight();
  internals.Cost.AddPass(pixels,
    { depth, viewDepth, ao->Scale[0] < 1.f ? normals : nullptr, skipUnlit ? material : nullptr,
      ao->Texture },
    {}, darkenTarget ? colourAndDepth : 0.0, darkenTarget ? colour : colourAndDepth);
  if (darkenTarget)
  {
    // target colour x occlusion, only where the target shows the surface
    // the G-buffer holds (depth test against the target's depth, the
    // G-buffer's depth moved a hair toward the camera): a prop drawn only
    // forward, in front of it, keeps its colour. The target keeps its depth.
    int viewport[4];
    vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
    vtkDeferredPassUtilities::RenderOverFrame(
      renWin, viewport, internals.DisplayQuad.get(), GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);
  }
  else
  {
    vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.DisplayQuad.get());
  }
  ao->Unbind();
  if (skipUnlit)
  {
    material->Deactivate();
  }
  normals->Deactivate();
  viewDepth->Deactivate();
  depth->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::ApplyToTarget(const vtkRenderState* s, vtkGBufferPass* gbuffer)
{
  vtkOpenGLClearErrorMacro();
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (!renWin || gbuffer->GetWidth() != viewport[2] || gbuffer->GetHeight() != viewport[3])
  {
    return false;
  }
  const bool drawn = this->DrawOcclusion(s, gbuffer, true); // (in the state's viewport)
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredSSAOPass::ApplyToTarget");
  return drawn;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredSSAOPass::GetAllocatedBytes()
{
  const vtkInternals& internals = *this->Internals;
  using vtkDeferredPassUtilities::TextureBytes;
  return TextureBytes(internals.Targets[0]) + TextureBytes(internals.Targets[1]) +
    TextureBytes(internals.History[0]) + TextureBytes(internals.History[1]);
}

//------------------------------------------------------------------------------
bool vtkDeferredSSAOPass::ReadAmbientOcclusion(vtkImageData* output)
{
  vtkInternals& internals = *this->Internals;
  if (!output || !internals.Result || !internals.LastGBuffer ||
    internals.LastGBuffer->GetWidth() != internals.GBufferSize[0] ||
    internals.LastGBuffer->GetHeight() != internals.GBufferSize[1])
  {
    vtkWarningMacro("ReadAmbientOcclusion: nothing computed yet, or its G-buffer is gone.");
    return false;
  }
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(internals.Targets[0]->GetContext());
  renWin->MakeCurrent();
  vtkOpenGLState* ostate = renWin->GetState();
  const int aoWidth = internals.Size[0];
  const int aoHeight = internals.Size[1];
  std::vector<float> ao(static_cast<size_t>(aoWidth) * aoHeight * 2);
  ostate->PushFramebufferBindings();
  internals.Framebuffer->Bind(GL_FRAMEBUFFER);
  internals.Framebuffer->AddColorAttachment(0, internals.Result);
  internals.Framebuffer->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, aoWidth, aoHeight, GL_RG, GL_FLOAT, ao.data());
  internals.Framebuffer->RemoveColorAttachments(1);
  ostate->PopFramebufferBindings();

  vtkNew<vtkImageData> depthImage;
  if (!internals.LastGBuffer->ReadChannel(vtkGBufferPass::DEPTH, depthImage))
  {
    return false;
  }
  vtkDataArray* viewDepth = depthImage->GetPointData()->GetScalars();
  vtkNew<vtkImageData> normalImage;
  if (!internals.LastGBuffer->ReadChannel(vtkGBufferPass::NORMAL, normalImage))
  {
    return false;
  }
  vtkDataArray* normals = normalImage->GetPointData()->GetScalars();
  vtkDataArray* windowDepth = depthImage->GetPointData()->GetArray("WindowDepth");
  const int width = internals.GBufferSize[0];
  const int height = internals.GBufferSize[1];
  vtkNew<vtkFloatArray> values;
  values->SetName("AmbientOcclusion");
  values->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  // The CPU twin of gbAmbientOcclusion() in vtkSSAOSampleFS.glsl (in double,
  // so it may differ from the GPU's by float rounding).
  const double scale[2] = { static_cast<double>(aoWidth) / width,
    static_cast<double>(aoHeight) / height };
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const vtkIdType k = static_cast<vtkIdType>(j) * width + i;
      float visibility = 1.f;
      if (windowDepth->GetComponent(k, 0) < 1.0)
      {
        if (scale[0] >= 1.0)
        {
          visibility = ao[2 * k];
        }
        else
        {
          const double d = viewDepth->GetComponent(k, 0);
          double normal[3];
          normals->GetTuple(k, normal);
          const double px = (i + 0.5) * scale[0] - 0.5;
          const double py = (j + 0.5) * scale[1] - 0.5;
          const double bx = std::floor(px);
          const double by = std::floor(py);
          const double f[2] = { px - bx, py - by };
          double sum = 0.0;
          double weights = 0.0;
          for (int n = 0; n < 4; ++n)
          {
            const int cx = n & 1;
            const int cy = n >> 1;
            const int x = std::min(std::max(static_cast<int>(bx) + cx, 0), aoWidth - 1);
            const int y = std::min(std::max(static_cast<int>(by) + cy, 0), aoHeight - 1);
            const size_t t = 2 * (static_cast<size_t>(y) * aoWidth + x);
            const double bilinear = (cx ? f[0] : 1.0 - f[0]) * (cy ? f[1] : 1.0 - f[1]);
            const double relative = std::abs(ao[t + 1] - d) / std::max(d, 1e-30);
            const int sx = std::min(static_cast<int>((x + 0.5) / scale[0]), width - 1);
            const int sy = std::min(static_cast<int>((y + 0.5) / scale[1]), height - 1);
            double other[3];
            normals->GetTuple(static_cast<vtkIdType>(sy) * width + sx, other);
            const double facing = std::max(vtkMath::Dot(normal, other), 0.0);
            const double weight = bilinear * (std::max(0.0, 1.0 - 20.0 * relative) + 1e-4) *
              (std::pow(facing, 32.0) + 1e-4);
            sum += weight * ao[t];
            weights += weight;
          }
          visibility = static_cast<float>(weights > 0.0 ? sum / weights : 1.0);
        }
        visibility =
          static_cast<float>(std::pow(std::min(std::max(visibility, 0.f), 1.f), this->Intensity));
      }
      values->SetValue(k, visibility);
    }
  }
  output->Initialize();
  output->SetDimensions(width, height, 1);
  output->GetPointData()->SetScalars(values);
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  internals.Graph.ReleaseGraphicsResources();
  for (auto* quad : { &internals.OcclusionQuad, &internals.BlurQuad, &internals.DisplayQuad,
         &internals.AccumulateQuad })
  {
    if (*quad)
    {
      (*quad)->ReleaseGraphicsResources(w);
      quad->reset();
    }
  }
  for (auto* target :
    { &internals.Targets[0], &internals.Targets[1], &internals.History[0], &internals.History[1] })
  {
    if (*target)
    {
      (*target)->ReleaseGraphicsResources(w);
      *target = nullptr;
    }
  }
  internals.Result = nullptr;
  internals.AccumulatedFrames = 0;
  internals.AccumulatedGBuffer = nullptr;
  if (internals.Framebuffer)
  {
    internals.Framebuffer->ReleaseGraphicsResources(w);
    internals.Framebuffer = nullptr;
  }
  internals.LastGBuffer = nullptr;
  this->GBufferPass->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius
     << (this->RadiusRelativeToScene ? " (of the scene diagonal)" : " (world units)") << "\n";
  os << indent << "WorldRadius: " << this->WorldRadius << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "BlurRadius: " << this->BlurRadius << "\n";
  os << indent << "HalfResolution: " << this->HalfResolution << "\n";
  os << indent << "TemporalAccumulation: " << this->TemporalAccumulation << "\n";
  os << indent << "MaximumAccumulatedFrames: " << this->MaximumAccumulatedFrames << "\n";
  os << indent << "NumberOfAccumulatedFrames: " << this->NumberOfAccumulatedFrames << "\n";
  os << indent << "DarkenWholeColor: " << this->DarkenWholeColor << "\n";
  os << indent << "MaximumPixelRadius: " << this->MaximumPixelRadius << "\n";
  os << indent << "OccludeUnlitProps: " << this->OccludeUnlitProps << "\n";
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::SetIntensity(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "Intensity", this->Intensity, value, 0.01, 16.0);
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::SetMaximumPixelRadius(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "MaximumPixelRadius", this->MaximumPixelRadius, value, 1.0, 4096.0);
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkDeferredSSAOPass::CopySettings(vtkDeferredSSAOPass* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetRadius(other->Radius);
  this->SetRadiusRelativeToScene(other->RadiusRelativeToScene);
  if (other->HasReferenceBounds)
  {
    this->SetReferenceBounds(other->ReferenceBounds);
  }
  else if (this->HasReferenceBounds)
  {
    this->UnsetReferenceBounds();
  }
  this->SetIntensity(other->Intensity);
  this->SetNumberOfDirections(other->NumberOfDirections);
  this->SetNumberOfSteps(other->NumberOfSteps);
  this->SetBlurRadius(other->BlurRadius);
  this->SetHalfResolution(other->HalfResolution);
  this->SetTemporalAccumulation(other->TemporalAccumulation);
  this->SetMaximumAccumulatedFrames(other->MaximumAccumulatedFrames);
  this->SetDarkenWholeColor(other->DarkenWholeColor);
  this->SetMaximumPixelRadius(other->MaximumPixelRadius);
  this->SetOccludeUnlitProps(other->OccludeUnlitProps);
}
