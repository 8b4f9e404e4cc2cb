#include "vtkDeferredMotionTracker.h"

#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkProp.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkWeakPointer.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <vector>

namespace
{
// VTK matrices are row-major, GLM's column-major.
glm::dmat4 FromVTK(vtkMatrix4x4* m)
{
  return m ? glm::transpose(glm::make_mat4(m->GetData())) : glm::dmat4(1.0);
}

void ToVTK(const glm::dmat4& m, vtkMatrix4x4* out)
{
  if (out)
  {
    const glm::dmat4 rows = glm::transpose(m);
    out->DeepCopy(glm::value_ptr(rows));
  }
}

// Projections equal to within what float arithmetic changes: VTK recomputes
// the aspect of a tiled viewport (vtkWindowToImageFilter's re-render) in
// float, which moves entries by about 3e-8 relative, some 1e-5 pixel.
// Projection entries are of order one (no world offsets), so a relative
// tolerance cannot hide real motion; view and model matrices, which carry
// the scene's offsets, are compared exactly.
bool SameProjection(const glm::dmat4& a, const glm::dmat4& b)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!(std::abs(a[c][r] - b[c][r]) <= 1e-6 * std::max(1.0, std::abs(b[c][r]))))
      {
        return false;
      }
    }
  }
  return true;
}

glm::dmat4 ModelMatrix(vtkProp* prop)
{
  vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop);
  return prop3D ? FromVTK(prop3D->GetMatrix()) : glm::dmat4(1.0);
}

// The parts of an assembly (vtkAssembly, vtkPropAssembly), each with the
// whole matrix of its path, as VTK draws them: f(part, model).
void ForEachPart(vtkProp* prop, const std::function<void(vtkProp*, const glm::dmat4&)>& f)
{
  if (!prop || !prop->GetNumberOfPaths())
  {
    return;
  }
  prop->InitPathTraversal();
  while (vtkAssemblyPath* path = prop->GetNextPath())
  {
    vtkAssemblyNode* node = path->GetLastNode();
    vtkProp* part = node ? node->GetViewProp() : nullptr;
    if (part && part != prop)
    {
      f(part, node->GetMatrix() ? FromVTK(node->GetMatrix()) : ModelMatrix(part));
    }
  }
}

struct Entry
{
  vtkWeakPointer<vtkProp> Prop;
  glm::dmat4 Model{ 1.0 }; // when last tracked
  vtkTypeUInt64 Frame = 0; // frame in which Model was recorded
  glm::dmat4 PreviousViewToClip{ 1.0 };
  bool Moving = false;   // moved on screen since the last frame
  bool TopLevel = false; // a render state's prop (else a part)
};
}

class vtkDeferredMotionTracker::vtkInternals
{
public:
  glm::dmat4 View{ 1.0 };
  glm::dmat4 Projection{ 1.0 };
  glm::dmat4 PreviousView{ 1.0 };
  glm::dmat4 PreviousProjection{ 1.0 };
  glm::dmat4 InverseView{ 1.0 };
  bool HasPreviousCamera = false;
  bool CameraMoved = false;
  std::unordered_map<vtkProp*, Entry> Entries;

  const Entry* Find(vtkProp* prop, vtkTypeUInt64 frame) const
  {
    auto it = this->Entries.find(prop);
    return it != this->Entries.end() && it->second.Prop == prop && it->second.Frame == frame
      ? &it->second
      : nullptr;
  }
};

vtkStandardNewMacro(vtkDeferredMotionTracker);

//------------------------------------------------------------------------------
vtkDeferredMotionTracker::vtkDeferredMotionTracker()
  : MotionDetected(false)
  , FrameCount(0)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredMotionTracker::~vtkDeferredMotionTracker() = default;

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::BeginFrame(vtkMatrix4x4* view, vtkMatrix4x4* projection)
{
  vtkInternals& internals = *this->Internals;
  const glm::dmat4 v = FromVTK(view);
  const glm::dmat4 p = FromVTK(projection);
  ++this->FrameCount;
  internals.HasPreviousCamera = this->FrameCount > 1;
  internals.PreviousView = internals.HasPreviousCamera ? internals.View : v;
  internals.PreviousProjection = internals.HasPreviousCamera ? internals.Projection : p;
  internals.View = v;
  internals.Projection = p;
  internals.InverseView = glm::inverse(v);
  internals.CameraMoved = internals.HasPreviousCamera &&
    (internals.PreviousView != v || !SameProjection(internals.PreviousProjection, p));
  this->MotionDetected = internals.CameraMoved;
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::Track(vtkProp* prop, bool topLevel)
{
  return prop ? this->TrackWithMatrix(prop, topLevel, glm::value_ptr(ModelMatrix(prop))) : false;
}

//------------------------------------------------------------------------------
int vtkDeferredMotionTracker::TrackParts(vtkProp* prop)
{
  int parts = 0;
  ForEachPart(prop,
    [&](vtkProp* part, const glm::dmat4& model)
    {
      this->TrackWithMatrix(part, false, glm::value_ptr(model));
      ++parts;
    });
  return parts;
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::TrackWithMatrix(
  vtkProp* prop, bool topLevel, const double modelValues[16])
{
  const glm::dmat4 model = glm::make_mat4(modelValues);
  vtkInternals& internals = *this->Internals;
  Entry& entry = internals.Entries[prop];
  if (entry.Frame == this->FrameCount && entry.Prop == prop)
  {
    entry.TopLevel = entry.TopLevel || topLevel;
    return entry.Moving; // already tracked this frame (several draws per prop)
  }
  // Seen in the frame just before, by this very object (not a new prop that
  // reuses the address of a deleted one): it has a previous matrix.
  const bool continuing = entry.Prop == prop && entry.Frame + 1 == this->FrameCount;
  const bool hasPrevious = continuing && internals.HasPreviousCamera;
  const glm::dmat4 previousModel = continuing ? entry.Model : model;
  entry.TopLevel = (entry.Prop == prop && entry.TopLevel) || topLevel;
  entry.Prop = prop;
  entry.Model = model;
  entry.Frame = this->FrameCount;
  entry.PreviousViewToClip = internals.Projection; // a first frame has zero velocity
  entry.Moving = false;
  if (hasPrevious)
  {
    if (previousModel != model)
    {
      this->MotionDetected = true;
    }
    if (previousModel != model || internals.CameraMoved)
    {
      entry.PreviousViewToClip = internals.PreviousProjection * internals.PreviousView *
        previousModel * glm::inverse(model) * internals.InverseView;
      entry.Moving = entry.PreviousViewToClip != internals.Projection;
    }
  }
  return entry.Moving;
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::EndFrame(bool keepParts)
{
  vtkInternals& internals = *this->Internals;
  for (auto it = internals.Entries.begin(); it != internals.Entries.end();)
  {
    Entry& entry = it->second;
    if (keepParts && entry.Prop && !entry.TopLevel && entry.Frame + 1 == this->FrameCount)
    {
      entry.Frame = this->FrameCount; // not looked at this frame: still where it was
    }
    if (entry.Frame != this->FrameCount || !entry.Prop)
    {
      it = internals.Entries.erase(it);
    }
    else
    {
      ++it;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::GetPreviousViewToClip(vtkProp* prop, float glMatrix[16]) const
{
  const Entry* entry = this->Internals->Find(prop, this->FrameCount);
  const glm::mat4 m(entry ? entry->PreviousViewToClip : this->Internals->Projection);
  std::copy(glm::value_ptr(m), glm::value_ptr(m) + 16, glMatrix);
  return entry != nullptr;
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::GetPreviousViewToClip(vtkProp* prop, vtkMatrix4x4* matrix) const
{
  const Entry* entry = this->Internals->Find(prop, this->FrameCount);
  ToVTK(entry ? entry->PreviousViewToClip : this->Internals->Projection, matrix);
  return entry != nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::GetCameraPreviousViewToClip(vtkMatrix4x4* matrix) const
{
  const auto& internals = *this->Internals;
  ToVTK(internals.PreviousProjection * internals.PreviousView * internals.InverseView, matrix);
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::IsPropMoving(vtkProp* prop) const
{
  const Entry* entry = this->Internals->Find(prop, this->FrameCount);
  return entry && entry->Moving;
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::PredictMotion(
  vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkPropCollection* props)
{
  std::vector<vtkProp*> array;
  if (props)
  {
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      array.push_back(prop);
    }
  }
  return this->PredictMotion(view, projection, array.data(), static_cast<int>(array.size()));
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::PredictMotion(
  vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkProp** props, int count)
{
  const vtkInternals& internals = *this->Internals;
  if (this->FrameCount == 0)
  {
    return false;
  }
  if (FromVTK(view) != internals.View || !SameProjection(FromVTK(projection), internals.Projection))
  {
    return true;
  }
  for (int i = 0; i < count; ++i)
  {
    const Entry* entry = internals.Find(props[i], this->FrameCount);
    if (entry && ModelMatrix(props[i]) != entry->Model)
    {
      return true;
    }
    bool partMoved = false;
    ForEachPart(props[i],
      [&](vtkProp* part, const glm::dmat4& model)
      {
        const Entry* partEntry = internals.Find(part, this->FrameCount);
        partMoved = partMoved || (partEntry && partEntry->Model != model);
      });
    if (partMoved)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::MarkStaticFrame()
{
  vtkInternals& internals = *this->Internals;
  if (this->FrameCount == 0)
  {
    return; // nothing tracked yet: the next frame is a first frame anyway
  }
  ++this->FrameCount;
  internals.PreviousView = internals.View;
  internals.PreviousProjection = internals.Projection;
  internals.CameraMoved = false;
  this->MotionDetected = false;
  for (auto& entry : internals.Entries)
  {
    if (entry.second.Frame + 1 == this->FrameCount)
    {
      entry.second.Frame = this->FrameCount; // still where it was
      entry.second.Moving = false;
      entry.second.PreviousViewToClip = internals.Projection;
    }
  }
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::Reset()
{
  this->Internals.reset(new vtkInternals);
  this->FrameCount = 0;
  this->MotionDetected = false;
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::GetCameraMoved() const
{
  return this->Internals->CameraMoved;
}

//------------------------------------------------------------------------------
int vtkDeferredMotionTracker::GetNumberOfTrackedProps() const
{
  return static_cast<int>(this->Internals->Entries.size());
}

//------------------------------------------------------------------------------
bool vtkDeferredMotionTracker::IsPropTracked(vtkProp* prop) const
{
  auto it = this->Internals->Entries.find(prop);
  return it != this->Internals->Entries.end() && it->second.Prop == prop;
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::GetViewMatrix(vtkMatrix4x4* m) const
{
  ToVTK(this->Internals->View, m);
}

void vtkDeferredMotionTracker::GetProjectionMatrix(vtkMatrix4x4* m) const
{
  ToVTK(this->Internals->Projection, m);
}

void vtkDeferredMotionTracker::GetPreviousViewMatrix(vtkMatrix4x4* m) const
{
  ToVTK(this->Internals->PreviousView, m);
}

void vtkDeferredMotionTracker::GetPreviousProjectionMatrix(vtkMatrix4x4* m) const
{
  ToVTK(this->Internals->PreviousProjection, m);
}

//------------------------------------------------------------------------------
void vtkDeferredMotionTracker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FrameCount: " << this->FrameCount << "\n";
  os << indent << "MotionDetected: " << this->MotionDetected << "\n";
  os << indent << "CameraMoved: " << this->Internals->CameraMoved << "\n";
  os << indent << "NumberOfTrackedProps: " << this->GetNumberOfTrackedProps() << "\n";
}
