#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkDeferredMotionTracker.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferMotion.h"
#include "vtkGBufferPass.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include "vtkMotionBlurSubFramesFS.h"
#include "vtkTemporalAntiAliasingFS.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace
{
// The radical inverse of i in `base`: i's digits mirrored after the point.
double RadicalInverse(int i, int base)
{
  double result = 0.0;
  double scale = 1.0 / base;
  for (; i > 0; i /= base, scale /= base)
  {
    result += (i % base) * scale;
  }
  return result;
}

glm::dmat4 FromVTK(vtkMatrix4x4* m)
{
  return glm::transpose(glm::make_mat4(m->GetData()));
}
}

class vtkDeferredTemporalAntiAliasing::vtkInternals
{
public:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkWeakPointer<vtkWindow> LastWindow;        // the window it last drew in
  vtkSmartPointer<vtkTextureObject> Current;   // this frame, jittered
  vtkSmartPointer<vtkTextureObject> Color[2];  // history colours: last resolve, this one
  vtkSmartPointer<vtkTextureObject> Motion[2]; // velocity, view depth, frames of each
  std::unique_ptr<vtkOpenGLQuadHelper> Resolve[3]; // by variant: subframe, still, moving
  std::unique_ptr<vtkOpenGLQuadHelper> Copy;
  int Newest = 0;            // index of the last resolve
  vtkDeferredStageCost Cost; // of the last Resolve()
  bool HaveHistory = false;
  unsigned long long FrameIndex = 0; // of the jitter sequence
  std::vector<double> SampleJitters;  // a finished first frame's, at the window's samples
  size_t NextSampleJitter = 0;        // the one the next resolve uses
};

vtkStandardNewMacro(vtkDeferredTemporalAntiAliasing);

//------------------------------------------------------------------------------
vtkDeferredTemporalAntiAliasing::vtkDeferredTemporalAntiAliasing()
  : MaximumHistoryFrames(16)
  , MaximumMovingHistoryFrames(2)
  , JitterSequenceLength(16)
  , VelocityTolerance(0.5)
  , DepthTolerance(0.05)
  , NeighborhoodClamping(true)
  , CameraCutAngle(45.0)
  , FirstFrameSubFrames(0)
  , StillFrames(0)
  , NumberOfHistoryResets(0)
  , CameraCut(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredTemporalAntiAliasing::~vtkDeferredTemporalAntiAliasing()
{
  // Destroyed while its window lives (as the other passes): give back what
  // it holds, quietly.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::GetJitterOf(int k, double jitter[2])
{
  const int index = std::max(k, 0) + 1; // Halton's 0th point is the corner (0, 0)
  jitter[0] = RadicalInverse(index, 2) - 0.5;
  jitter[1] = RadicalInverse(index, 3) - 0.5;
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::GetJitter(double jitter[2]) const
{
  const vtkInternals& internals = *this->Internals;
  if (internals.NextSampleJitter < internals.SampleJitters.size() / 2)
  {
    jitter[0] = internals.SampleJitters[2 * internals.NextSampleJitter];
    jitter[1] = internals.SampleJitters[2 * internals.NextSampleJitter + 1];
    return;
  }
  // The sequence's own mean is taken off, so that the jitters average to
  // the pixel's centre (and a sequence of one does not jitter).
  const int length = this->JitterSequenceLength;
  double mean[2] = { 0.0, 0.0 };
  for (int k = 0; k < length; ++k)
  {
    double offset[2];
    GetJitterOf(k, offset);
    mean[0] += offset[0] / length;
    mean[1] += offset[1] / length;
  }
  GetJitterOf(
    static_cast<int>(this->Internals->FrameIndex % static_cast<unsigned>(length)), jitter);
  jitter[0] -= mean[0];
  jitter[1] -= mean[1];
}

//------------------------------------------------------------------------------
int vtkDeferredTemporalAntiAliasing::BeginFirstFrame(vtkOpenGLRenderWindow* window)
{
  vtkInternals& internals = *this->Internals;
  internals.SampleJitters.clear();
  internals.NextSampleJitter = 0;
  if (this->FirstFrameSubFrames > 0 || !window)
  {
    return std::max(this->FirstFrameSubFrames, 1);
  }
  // The samples of the framebuffer drawn into (a multisampled window's
  // own): their positions, from the pixel's centre, are the jitters.
  int samples = 0;
  window->GetState()->vtkglGetIntegerv(GL_SAMPLES, &samples);
  if (samples < 2 || samples > 64)
  {
    return 4;
  }
  for (int k = 0; k < samples; ++k)
  {
    float position[2] = { 0.5f, 0.5f };
    glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<unsigned int>(k), position);
    internals.SampleJitters.push_back(position[0] - 0.5);
    internals.SampleJitters.push_back(position[1] - 0.5);
  }
  // And the pixel's centre: the edges a little closer to supersampling
  // than the window's own frame, for one subframe more.
  internals.SampleJitters.push_back(0.0);
  internals.SampleJitters.push_back(0.0);
  return samples + 1;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkDeferredTemporalAntiAliasing::GetResolvedColor()
{
  return this->Internals->HaveHistory ? this->Internals->Color[this->Internals->Newest].Get()
                                      : nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::ResetHistory()
{
  if (this->Internals->HaveHistory)
  {
    ++this->NumberOfHistoryResets;
  }
  this->Internals->HaveHistory = false;
  this->StillFrames = 0;
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::IsCameraCut(vtkMatrix4x4* view, vtkMatrix4x4* previousView,
  vtkMatrix4x4* previousProjection, double distance) const
{
  // A turn of the view direction by more than CameraCutAngle, or the point
  // the camera looks at (at its distance on the view axis) off last
  // frame's screen: the history shows another view.
  // Row 2 of a view matrix is the world direction of view +z.
  const glm::dvec3 axis(view->GetElement(2, 0), view->GetElement(2, 1), view->GetElement(2, 2));
  const glm::dvec3 previousAxis(
    previousView->GetElement(2, 0), previousView->GetElement(2, 1), previousView->GetElement(2, 2));
  const double lengths = glm::length(axis) * glm::length(previousAxis);
  if (!(lengths > 0.0) ||
    glm::dot(axis, previousAxis) < lengths * std::cos(glm::radians(this->CameraCutAngle)))
  {
    return true;
  }
  const glm::dvec4 world = glm::inverse(FromVTK(view)) * glm::dvec4(0.0, 0.0, -distance, 1.0);
  const glm::dvec4 clip = FromVTK(previousProjection) * FromVTK(previousView) * world;
  if (!(clip.w > 0.0) || !std::isfinite(clip.x) || !std::isfinite(clip.y))
  {
    return true;
  }
  return std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w;
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::WillRestartHistory(
  const vtkRenderState* s, vtkGBufferPass* gbuffer)
{
  vtkInternals& internals = *this->Internals;
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  if (!internals.HaveHistory || !gbuffer || !internals.Current ||
    static_cast<int>(internals.Current->GetWidth()) != viewport[2] ||
    static_cast<int>(internals.Current->GetHeight()) != viewport[3])
  {
    return true;
  }
  // This frame's camera against the frame the tracker holds (the last one).
  vtkNew<vtkMatrix4x4> view, projection, lastView, lastProjection;
  vtkGBufferMotion::CameraMatrices(s->GetRenderer(), view, projection);
  gbuffer->GetMotionTracker()->GetViewMatrix(lastView);
  gbuffer->GetMotionTracker()->GetProjectionMatrix(lastProjection);
  return this->IsCameraCut(
    view, lastView, lastProjection, s->GetRenderer()->GetActiveCamera()->GetDistance());
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::Resolve(
  const vtkRenderState* s, vtkGBufferPass* gbuffer, bool moving)
{
  return this->ResolveFrame(s, gbuffer, moving, false, VTK_FLOAT_MAX);
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::Resolve(
  const vtkRenderState* s, vtkGBufferPass* gbuffer, bool moving, double freshSpeed)
{
  return this->ResolveFrame(s, gbuffer, moving, false,
    std::isfinite(freshSpeed) ? std::min(std::max(freshSpeed, 0.0), double(VTK_FLOAT_MAX))
                              : VTK_FLOAT_MAX);
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::AccumulateSubFrame(
  const vtkRenderState* s, vtkGBufferPass* gbuffer)
{
  return this->ResolveFrame(s, gbuffer, false, this->Internals->HaveHistory, VTK_FLOAT_MAX);
}

//------------------------------------------------------------------------------
bool vtkDeferredTemporalAntiAliasing::ResolveFrame(const vtkRenderState* s,
  vtkGBufferPass* gbuffer, bool moving, bool accumulate, double freshSpeed)
{
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  const int w = viewport[2];
  const int h = viewport[3];
  vtkTextureObject* depth = gbuffer ? gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH) : nullptr;
  vtkTextureObject* velocity =
    moving && gbuffer ? gbuffer->GetChannelTexture(vtkGBufferPass::VELOCITY) : nullptr;
  if (!renWin || w < 1 || h < 1 || !depth || gbuffer->GetWidth() != w ||
    gbuffer->GetHeight() != h || (moving && !velocity))
  {
    this->ResetHistory();
    return false;
  }

  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  using vtkDeferredPassUtilities::ReserveTarget;
  const bool resized = internals.Current &&
    (static_cast<int>(internals.Current->GetWidth()) != w ||
      static_cast<int>(internals.Current->GetHeight()) != h);
  // Half floats: a float target (inside vtkToneMappingPass, say) keeps its
  // values above 1.
  ReserveTarget(internals.Current, renWin, w, h, GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  for (int k = 0; k < 2; ++k)
  {
    const bool made = internals.Color[k] != nullptr;
    ReserveTarget(internals.Color[k], renWin, w, h, GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
    if (!made)
    {
      // Reprojection reads between texels.
      internals.Color[k]->SetMinificationFilter(vtkTextureObject::Linear);
      internals.Color[k]->SetMagnificationFilter(vtkTextureObject::Linear);
    }
    // Full floats: view depths in any unit (half floats end at 65504).
    ReserveTarget(internals.Motion[k], renWin, w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  }
  if (!accumulate)
  {
    vtkNew<vtkMatrix4x4> view, previousView, previousProjection;
    gbuffer->GetMotionTracker()->GetViewMatrix(view);
    gbuffer->GetMotionTracker()->GetPreviousViewMatrix(previousView);
    gbuffer->GetMotionTracker()->GetPreviousProjectionMatrix(previousProjection);
    this->CameraCut = internals.HaveHistory &&
      this->IsCameraCut(view, previousView, previousProjection,
        s->GetRenderer()->GetActiveCamera()->GetDistance());
  }
  if (resized || (!accumulate && this->CameraCut))
  {
    this->ResetHistory(); // the history holds other pixels, or another view
  }
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  // Both are built here; each is made current again just before its draw
  // (uniforms go to the program bound). The resolve's variant: what this
  // frame needs, and no more (TAA_VARIANT in its shader).
  const int variant = accumulate ? 0 : (velocity ? 2 : 1);
  std::unique_ptr<vtkOpenGLQuadHelper>& resolveQuad = internals.Resolve[variant];
  std::string resolveSource;
  if (!resolveQuad)
  {
    resolveSource = vtkTemporalAntiAliasingFS;
    vtkShaderProgram::Substitute(
      resolveSource, "//VTK::Variant::Dec", "#define TAA_VARIANT " + std::to_string(variant));
  }
  if (!vtkDeferredPassUtilities::ReadyQuad(
        internals.Copy, renWin, internals.Copy ? "" : vtkMotionBlurSubFramesFS) ||
    !vtkDeferredPassUtilities::ReadyQuad(resolveQuad, renWin, resolveSource))
  {
    vtkErrorMacro("Could not build the anti-aliasing shaders.");
    return false;
  }

  vtkOpenGLState* ostate = renWin->GetState();
  const vtkDeferredPassUtilities::DrawTarget target =
    vtkDeferredPassUtilities::GetDrawTarget(ostate);
  const int last = internals.Newest;
  const int next = 1 - last;
  const double pixels = static_cast<double>(w) * h;
  const double targetBytes = vtkDeferredStageCost::DrawTargetBytes();
  {
    vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate); // depth, blend, scissor off
    ostate->PushFramebufferBindings();
    vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->AddColorAttachment(0, internals.Current);
    fbo->ActivateDrawBuffers(1);
    vtkDeferredPassUtilities::CopyTargetColor(ostate, target, viewport);
    internals.Cost.AddPass(pixels, {}, { internals.Current }, targetBytes);
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->AddColorAttachment(0, internals.Color[next]);
    fbo->AddColorAttachment(1, internals.Motion[next]);
    fbo->ActivateDrawBuffers(2);
    ostate->vtkglViewport(0, 0, w, h);
    vtkShaderProgram* resolve = vtkDeferredPassUtilities::ReadyQuad(resolveQuad, renWin, "");
    internals.Current->Activate();
    internals.Color[last]->Activate();
    internals.Motion[last]->Activate();
    depth->Activate();
    resolve->SetUniformi("currentColor", internals.Current->GetTextureUnit());
    resolve->SetUniformi("historyColor", internals.Color[last]->GetTextureUnit());
    resolve->SetUniformi("historyMotion", internals.Motion[last]->GetTextureUnit());
    resolve->SetUniformi("depthTexture", depth->GetTextureUnit());
    if (velocity)
    {
      velocity->Activate();
      resolve->SetUniformi("velocityTexture", velocity->GetTextureUnit());
    }
    else
    {
      resolve->SetUniformi("velocityTexture", depth->GetTextureUnit()); // (not read)
    }
    const float size[2] = { static_cast<float>(w), static_cast<float>(h) };
    resolve->SetUniform2f("size", size);
    resolve->SetUniformi("haveHistory", internals.HaveHistory ? 1 : 0);
    resolve->SetUniformf("maximumFrames", static_cast<float>(this->MaximumHistoryFrames));
    resolve->SetUniformf(
      "maximumMovingFrames", static_cast<float>(this->MaximumMovingHistoryFrames));
    resolve->SetUniformf("velocityTolerance", static_cast<float>(this->VelocityTolerance));
    resolve->SetUniformf("depthTolerance", static_cast<float>(this->DepthTolerance));
    resolve->SetUniformi("clampHistory", this->NeighborhoodClamping ? 1 : 0);
    resolve->SetUniformf("freshSpeed", static_cast<float>(freshSpeed));
    resolveQuad->Render();
    internals.Cost.AddPass(pixels,
      { internals.Current, internals.Color[last], internals.Motion[last], depth,
        accumulate ? nullptr : velocity },
      { internals.Color[next], internals.Motion[next] });
    if (velocity)
    {
      velocity->Deactivate();
    }
    depth->Deactivate();
    internals.Motion[last]->Deactivate();
    internals.Color[last]->Deactivate();
    internals.Current->Deactivate();
    fbo->RemoveColorAttachments(2);
    ostate->PopFramebufferBindings();

    // The resolved frame into the target.
    ostate->vtkglViewport(viewport[0], viewport[1], w, h);
    vtkShaderProgram* copy = vtkDeferredPassUtilities::ReadyQuad(internals.Copy, renWin, "");
    internals.Color[next]->Activate();
    copy->SetUniformi("source", internals.Color[next]->GetTextureUnit());
    copy->SetUniformf("scale", 1.f);
    internals.Copy->Render();
    internals.Cost.AddPass(pixels, { internals.Color[next] }, {}, 0.0, targetBytes);
    internals.Color[next]->Deactivate();
  }
  internals.Newest = next;
  internals.HaveHistory = true;
  if (!accumulate)
  {
    this->StillFrames = moving ? 0 : this->StillFrames + 1; // (subframes are not frames)
  }
  if (internals.NextSampleJitter < internals.SampleJitters.size() / 2)
  {
    ++internals.NextSampleJitter;
  }
  else
  {
    ++internals.FrameIndex; // (the jitter sequence starts after the samples)
  }
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredTemporalAntiAliasing::Resolve");
  return true;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredTemporalAntiAliasing::GetAllocatedBytes() const
{
  const vtkInternals& internals = *this->Internals;
  using vtkDeferredPassUtilities::TextureBytes;
  return TextureBytes(internals.Current) + TextureBytes(internals.Color[0]) +
    TextureBytes(internals.Color[1]) + TextureBytes(internals.Motion[0]) +
    TextureBytes(internals.Motion[1]);
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  for (auto* texture : { &internals.Current, &internals.Color[0], &internals.Color[1],
         &internals.Motion[0], &internals.Motion[1] })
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
  for (auto* quad : { &internals.Resolve[0], &internals.Resolve[1], &internals.Resolve[2],
         &internals.Copy })
  {
    if (*quad)
    {
      (*quad)->ReleaseGraphicsResources(w);
      quad->reset();
    }
  }
  this->ResetHistory();
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumHistoryFrames: " << this->MaximumHistoryFrames << "\n";
  os << indent << "MaximumMovingHistoryFrames: " << this->MaximumMovingHistoryFrames << "\n";
  os << indent << "JitterSequenceLength: " << this->JitterSequenceLength << "\n";
  os << indent << "VelocityTolerance: " << this->VelocityTolerance << "\n";
  os << indent << "DepthTolerance: " << this->DepthTolerance << "\n";
  os << indent << "NeighborhoodClamping: " << this->NeighborhoodClamping << "\n";
  os << indent << "CameraCutAngle: " << this->CameraCutAngle << "\n";
  os << indent << "FirstFrameSubFrames: " << this->FirstFrameSubFrames << "\n";
  os << indent << "StillFrames: " << this->StillFrames << "\n";
  os << indent << "Converged: " << this->GetConverged() << "\n";
  os << indent << "CameraCut: " << this->CameraCut << "\n";
  os << indent << "NumberOfHistoryResets: " << this->NumberOfHistoryResets << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::SetVelocityTolerance(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "VelocityTolerance", this->VelocityTolerance, value, 0.0, 1e6);
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::SetDepthTolerance(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "DepthTolerance", this->DepthTolerance, value, 0.0, 1e6);
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::SetCameraCutAngle(double value)
{
  vtkDeferredPassUtilities::SetFinite(
    this, "CameraCutAngle", this->CameraCutAngle, value, 0.0, 180.0);
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkDeferredTemporalAntiAliasing::CopySettings(vtkDeferredTemporalAntiAliasing* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetMaximumHistoryFrames(other->MaximumHistoryFrames);
  this->SetMaximumMovingHistoryFrames(other->MaximumMovingHistoryFrames);
  this->SetJitterSequenceLength(other->JitterSequenceLength);
  this->SetVelocityTolerance(other->VelocityTolerance);
  this->SetDepthTolerance(other->DepthTolerance);
  this->SetNeighborhoodClamping(other->NeighborhoodClamping);
  this->SetCameraCutAngle(other->CameraCutAngle);
  this->SetFirstFrameSubFrames(other->FirstFrameSubFrames);
}
