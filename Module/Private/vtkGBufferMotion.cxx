#include "vtkGBufferMotion.h"

#include "vtkActor.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkGBufferDeformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkProp3D.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <cstring>

namespace
{
// The mapper of an actor vtkGBufferMotion::IsDeformable() takes, or nullptr:
// its own, or the poly-data mapper a vtkDataSetMapper draws through (made at
// its first render). Its input brought up to date, as the render would.
vtkPolyDataMapper* DeformableMapper(vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  vtkDataSetMapper* dataSet = vtkDataSetMapper::SafeDownCast(mapper);
  if (dataSet)
  {
    mapper = dataSet->GetPolyDataMapper();
  }
  if (!vtkGBufferMotion::IsDeformable(mapper))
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
}

//------------------------------------------------------------------------------
vtkGBufferMotion::vtkGBufferMotion() = default;

//------------------------------------------------------------------------------
vtkGBufferMotion::~vtkGBufferMotion() = default;

//------------------------------------------------------------------------------
int vtkGBufferMotion::GetNumberOfFollowedMappers() const
{
  return this->Deformation->GetNumberOfMappers();
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferMotion::GetAllocatedBytes() const
{
  return this->Deformation->GetAllocatedBytes();
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::CameraMatrices(
  vtkRenderer* ren, vtkMatrix4x4* view, vtkMatrix4x4* projection)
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

//------------------------------------------------------------------------------
void vtkGBufferMotion::JitteredProjection(
  vtkMatrix4x4* projection, const double jitter[2], int width, int height, vtkMatrix4x4* jittered)
{
  // Rows 0 and 1 gain 2 jitter / size times row 3 (w).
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

//------------------------------------------------------------------------------
bool vtkGBufferMotion::IsDeformable(vtkAbstractMapper* mapper)
{
  return mapper && !strcmp(mapper->GetClassName(), "vtkOpenGLPolyDataMapper");
}

//------------------------------------------------------------------------------
bool vtkGBufferMotion::PredictMotion(const vtkRenderState* s)
{
  vtkNew<vtkMatrix4x4> view;
  vtkNew<vtkMatrix4x4> projection;
  CameraMatrices(s->GetRenderer(), view, projection);
  if (this->Tracker->PredictMotion(view, projection, s->GetPropArray(), s->GetPropArrayCount()))
  {
    return true;
  }
  // Deforming data: points that changed (brought up to date first, as the
  // render would).
  for (int i = 0; this->FollowsPoints() && i < s->GetPropArrayCount(); ++i)
  {
    vtkPolyDataMapper* mapper =
      s->GetPropArray()[i]->GetVisibility() ? DeformableMapper(s->GetPropArray()[i]) : nullptr;
    if (mapper && this->Deformation->Changed(mapper, mapper->GetInput()))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::TrackDeformation(const vtkRenderState* s)
{
  if (!this->FollowsPoints())
  {
    if (this->Deformation->GetNumberOfMappers() > 0)
    {
      this->Deformation->Clear(s->GetRenderer()->GetRenderWindow());
    }
    return;
  }
  const vtkTypeUInt64 frame = this->Tracker->GetFrameCount();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkPolyDataMapper* mapper =
      s->GetPropArray()[i]->GetVisibility() ? DeformableMapper(s->GetPropArray()[i]) : nullptr;
    if (mapper)
    {
      this->Deformation->Update(mapper, mapper->GetInput(), frame);
    }
  }
  this->Deformation->EndFrame(frame);
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::TrackFrame(const vtkRenderState* s)
{
  vtkNew<vtkMatrix4x4> view;
  vtkNew<vtkMatrix4x4> projection;
  CameraMatrices(s->GetRenderer(), view, projection);
  this->Tracker->BeginFrame(view, projection);
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    this->Tracker->Track(s->GetPropArray()[i], true);
    this->Tracker->TrackParts(s->GetPropArray()[i]); // an assembly's parts, with their paths
  }
  this->Tracker->EndFrame(true); // the parts mappers draw were not looked at
  this->TrackDeformation(s);
}

//------------------------------------------------------------------------------
bool vtkGBufferMotion::BeginFrame(
  const vtkRenderState* s, vtkMatrix4x4* view, vtkMatrix4x4* projection)
{
  const bool repeat = this->RepeatNext && this->Tracker->GetFrameCount() > 0;
  this->RepeatNext = false;
  if (!repeat)
  {
    this->Tracker->BeginFrame(view, projection);
  }
  // (Repeating: the tracker stays in last frame, whose entries the draws
  // find already computed, with last frame's motion.)
  // Every prop of the frame is tracked, whether or not velocity is written
  // this frame: velocity is left out on static frames, and the first moving
  // frame after them still needs last frame's matrices (the draws find
  // their entry already computed).
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    this->Tracker->Track(s->GetPropArray()[i], true);
    this->Tracker->TrackParts(s->GetPropArray()[i]); // an assembly's parts, with their paths
  }
  if (!repeat)
  {
    this->TrackDeformation(s);
  }
  return repeat;
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::IndexHeldProps(vtkProp** props, int count)
{
  this->PropsByKeys.clear();
  for (int i = 0; i < count; ++i)
  {
    if (props[i]->GetPropertyKeys())
    {
      this->PropsByKeys[props[i]->GetPropertyKeys()] = props[i];
    }
  }
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::EndFrame(bool repeat, bool withoutVelocity)
{
  // Props not drawn this frame (removed, hidden, deleted) leave the tracker.
  // Without velocity, what the mappers draw is not looked at: the parts of
  // assemblies and the actors LOD props draw keep last frame's entry, as on
  // a static frame, so the next frame with velocity still finds them.
  if (!repeat)
  {
    this->Tracker->EndFrame(withoutVelocity);
  }
}

//------------------------------------------------------------------------------
bool vtkGBufferMotion::TrackCamera(
  vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkMatrix4x4* viewToLastClip)
{
  this->Tracker->BeginFrame(view, projection);
  this->Tracker->EndFrame();
  this->Tracker->GetCameraPreviousViewToClip(viewToLastClip);
  return this->Tracker->GetCameraMoved();
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::SetFrameUniforms(
  vtkShaderProgram* program, const double jitter[2], const int size[2])
{
  const bool jittered = program->IsUniformUsed("gbJitterClip");
  if (jittered)
  {
    const float clip[2] = { static_cast<float>(2.0 * jitter[0] / std::max(size[0], 1)),
      static_cast<float>(2.0 * jitter[1] / std::max(size[1], 1)) };
    program->SetUniform2f("gbJitterClip", clip);
  }
  if (program->IsUniformUsed("gbJitterPixels"))
  {
    const float pixels[2] = { jittered ? static_cast<float>(jitter[0]) : 0.f,
      jittered ? static_cast<float>(jitter[1]) : 0.f };
    program->SetUniform2f("gbJitterPixels", pixels);
  }
  if (program->IsUniformUsed("gbClipToVC"))
  {
    vtkNew<vtkMatrix4x4> clipToVC;
    this->Tracker->GetProjectionMatrix(clipToVC);
    clipToVC->Invert();
    vtkDeferredPassUtilities::SetMatrixUniform(program, "gbClipToVC", clipToVC);
  }
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::Reset()
{
  this->Tracker->Reset();
  this->StillFrames = 0;
}

//------------------------------------------------------------------------------
bool vtkGBufferMotion::KeepVelocity(bool moving)
{
  // Still frames over which velocity stays allocated: a change of channels
  // makes every mapper rebuild its shader, which should not happen at each
  // pause of an interaction.
  constexpr int StillFramesKeepingVelocity = 8;
  this->StillFrames = moving ? 0 : this->StillFrames + 1;
  return moving || (this->VelocityAllocated && this->StillFrames < StillFramesKeepingVelocity);
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::MarkStaticFrame()
{
  this->Tracker->MarkStaticFrame();
  this->Deformation->MarkStaticFrame(this->Tracker->GetFrameCount());
}

//------------------------------------------------------------------------------
vtkProp* vtkGBufferMotion::TrackedProp(vtkProp* drawn) const
{
  // VTK draws some props through an actor of its own that carries the
  // prop's keys and matrix (a vtkLODActor's device actor, an image slice's
  // textured polygon): that actor is tracked as the prop, whose matrices
  // were recorded from its first frame on (the actor itself is looked at
  // only on frames with velocity, so its first moving frame would have no
  // previous matrix). An assembly's parts have entries of their own, with
  // their paths' matrices.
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

//------------------------------------------------------------------------------
bool vtkGBufferMotion::SetDrawUniforms(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* VAO)
{
  prop = this->TrackedProp(prop);
  bool moving = this->Tracker->Track(prop, false);
  if (program->IsUniformUsed("gbDeforming"))
  {
    // Deforming data: velocity from each point's last position; a new
    // topology gets none this frame.
    vtkPolyDataMapper* polyMapper = static_cast<vtkPolyDataMapper*>(mapper);
    const int state =
      this->Deformation->Update(polyMapper, polyMapper->GetInput(), this->Tracker->GetFrameCount());
    bool deformed = false;
    if (state == vtkGBufferDeformation::DEFORMED)
    {
      // Last frame's model to clip: (its view to clip of this frame's view
      // coordinates) x view x model.
      vtkNew<vtkMatrix4x4> previous, view, toClip;
      this->Tracker->GetPreviousViewToClip(prop, previous);
      this->Tracker->GetViewMatrix(view);
      vtkMatrix4x4::Multiply4x4(previous, view, toClip);
      if (vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop))
      {
        vtkMatrix4x4::Multiply4x4(toClip, prop3D->GetMatrix(), toClip);
      }
      deformed = this->Deformation->Bind(polyMapper, program, VAO, toClip);
    }
    program->SetUniformi("gbDeforming", deformed ? 1 : 0);
    moving = deformed || (moving && state != vtkGBufferDeformation::TOPOLOGY_CHANGED);
  }
  float matrix[16];
  this->Tracker->GetPreviousViewToClip(prop, matrix);
  program->SetUniformMatrix4x4("gbPrevVCToClip", matrix);
  program->SetUniformi("gbMoving", moving ? 1 : 0);
  return moving;
}

//------------------------------------------------------------------------------
void vtkGBufferMotion::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Deformation->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
vtkGBufferMotion::Decision vtkGBufferMotion::Decide(const vtkRenderState* s, bool holdLastBlur)
{
  Decision decision;
  decision.Moved = this->PredictMotion(s);
  decision.Motion = decision.Moved;
  if (!decision.Moved && holdLastBlur)
  {
    this->RepeatLastMotion(); // a still re-render shows the last blur again
    decision.Motion = true;
  }
  decision.KeepVelocity = this->KeepVelocity(decision.Motion);
  return decision;
}
