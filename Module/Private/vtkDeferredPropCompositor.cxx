#include "vtkDeferredPropCompositor.h"

#include "vtkActor.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredCompatibility.h" // the composite mapper
#include "vtkDeferredRendererAccess.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOverlayPass.h"
#include "vtkPointGaussianMapper.h"
#include "vtkProp.h"
#include "vtkProp3D.h"
#include "vtkProperty.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

class vtkDeferredPropCompositor::vtkInternals
{
public:
  std::vector<vtkProp*> Held; // this frame's, for its render states
  std::vector<vtkProp*> Forward;
  // The held props again, weakly: read after the frame (GetHeldProp), a prop
  // deleted since is gone, not dangling.
  std::vector<vtkWeakPointer<vtkProp>> HeldSince;
  vtkNew<vtkPropCollection> ForwardOpaque;
  vtkSmartPointer<vtkOpaquePass> OpaquePass;
  vtkSmartPointer<vtkTranslucentPass> TranslucentPass;
  vtkSmartPointer<vtkOrderIndependentTranslucentPass> BlendedPass;
  vtkSmartPointer<vtkDualDepthPeelingPass> PeelingPass;
  vtkSmartPointer<vtkVolumetricPass> VolumetricPass;
  vtkSmartPointer<vtkOverlayPass> OverlayPass;
  bool TranslucentUsed = false; // the translucent passes hold targets

  template <class T>
  static T* Get(vtkSmartPointer<T>& pass)
  {
    if (!pass)
    {
      pass = vtkSmartPointer<T>::New();
    }
    return pass;
  }
};

vtkStandardNewMacro(vtkDeferredPropCompositor);

//------------------------------------------------------------------------------
vtkDeferredPropCompositor::vtkDeferredPropCompositor()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredPropCompositor::~vtkDeferredPropCompositor() = default;

//------------------------------------------------------------------------------
void vtkDeferredPropCompositor::Split(const vtkRenderState* s, bool holdAll)
{
  vtkInternals& internals = *this->Internals;
  internals.Held.clear();
  internals.HeldSince.clear();
  internals.Forward.clear();
  internals.ForwardOpaque->RemoveAllItems();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (holdAll || vtkDeferredPropCompositor::CanHold(prop))
    {
      internals.Held.push_back(prop);
      internals.HeldSince.emplace_back(prop);
    }
    else
    {
      internals.Forward.push_back(prop);
      if (prop->HasOpaqueGeometry())
      {
        internals.ForwardOpaque->AddItem(prop);
      }
    }
  }
}

//------------------------------------------------------------------------------
vtkProp** vtkDeferredPropCompositor::GetHeldProps()
{
  return this->Internals->Held.data();
}

vtkProp* vtkDeferredPropCompositor::GetHeldProp(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Internals->HeldSince.size())
    ? this->Internals->HeldSince[i].GetPointer()
    : nullptr;
}

int vtkDeferredPropCompositor::GetNumberOfHeldProps() const
{
  return static_cast<int>(this->Internals->Held.size());
}

int vtkDeferredPropCompositor::GetNumberOfForwardProps() const
{
  return static_cast<int>(this->Internals->Forward.size());
}

vtkPropCollection* vtkDeferredPropCompositor::GetForwardOpaqueProps()
{
  return this->Internals->ForwardOpaque;
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::HasTranslucent(const vtkRenderState* s)
{
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    if (s->GetPropArray()[i]->HasTranslucentPolygonalGeometry())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::HasVolumes(const vtkRenderState* s)
{
  vtkNew<vtkPropCollection> volumes;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    s->GetPropArray()[i]->GetVolumes(volumes);
    if (volumes->GetNumberOfItems() > 0)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::NeedsAmbientColor(const vtkRenderState* s)
{
  const auto ambient = [](vtkProperty* property)
  {
    return property &&
      (property->GetAmbient() > 0.0 || property->GetEdgeVisibility() ||
        property->GetVertexVisibility());
  };
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    prop->InitPathTraversal();
    while (vtkAssemblyPath* path = prop->GetNextPath())
    {
      vtkProp* part = path->GetLastNode() ? path->GetLastNode()->GetViewProp() : nullptr;
      vtkActor* actor = vtkActor::SafeDownCast(part);
      vtkImageSlice* slice = vtkImageSlice::SafeDownCast(part);
      if (!part || !part->GetVisibility())
      {
        continue;
      }
      // (VTK draws an image slice with its image property's ambient and
      // diffuse coefficients, 1 and 0 by default.)
      if ((actor && (ambient(actor->GetProperty()) || ambient(actor->GetBackfaceProperty()))) ||
        (slice && slice->GetProperty()->GetAmbient() > 0.0))
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::HasOverlays(const vtkRenderState* s)
{
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    if (!vtkProp3D::SafeDownCast(s->GetPropArray()[i]))
    {
      return true; // 2D props (and prop assemblies) may draw overlays
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkDeferredPropCompositor::RenderForwardOpaque(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  if (internals.Forward.empty())
  {
    return 0;
  }
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(internals.Forward.data(), static_cast<int>(internals.Forward.size()));
  state.SetFrameBuffer(s->GetFrameBuffer());
  vtkOpaquePass* pass = vtkInternals::Get(internals.OpaquePass);
  pass->Render(&state);
  return pass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
int vtkDeferredPropCompositor::RenderTranslucent(const vtkRenderState* s)
{
  if (!vtkDeferredPropCompositor::HasTranslucent(s))
  {
    return 0;
  }
  // As VTK's renderer does: depth peeling if asked for, otherwise its
  // order-independent blending, both against the depth written before.
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkTranslucentPass* translucent = vtkInternals::Get(internals.TranslucentPass);
  vtkRenderPass* pass = nullptr;
  if (ren->GetUseDepthPeeling())
  {
    vtkDualDepthPeelingPass* peeling = vtkInternals::Get(internals.PeelingPass);
    peeling->SetTranslucentPass(translucent);
    peeling->SetMaximumNumberOfPeels(ren->GetMaximumNumberOfPeels());
    peeling->SetOcclusionRatio(ren->GetOcclusionRatio());
    pass = peeling;
  }
  else
  {
    vtkOrderIndependentTranslucentPass* blended = vtkInternals::Get(internals.BlendedPass);
    blended->SetTranslucentPass(translucent);
    pass = blended;
  }
  pass->Render(s);
  // As VTK's renderer says after its own translucent pass.
  vtkDeferredRendererAccess::SetLastRenderingUsedDepthPeeling(ren, pass == internals.PeelingPass);
  internals.TranslucentUsed = true;
  return pass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkDeferredPropCompositor::ReleaseTranslucentResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.TranslucentUsed)
  {
    return;
  }
  vtkRenderPass* passes[] = { internals.TranslucentPass, internals.BlendedPass,
    internals.PeelingPass };
  for (vtkRenderPass* pass : passes)
  {
    if (pass)
    {
      pass->ReleaseGraphicsResources(w);
    }
  }
  internals.TranslucentUsed = false;
}

//------------------------------------------------------------------------------
int vtkDeferredPropCompositor::RenderVolumes(const vtkRenderState* s)
{
  vtkVolumetricPass* pass = vtkInternals::Get(this->Internals->VolumetricPass);
  pass->Render(s);
  return pass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
int vtkDeferredPropCompositor::RenderOverlays(const vtkRenderState* s)
{
  vtkOverlayPass* pass = vtkInternals::Get(this->Internals->OverlayPass);
  pass->Render(s);
  return pass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
int vtkDeferredPropCompositor::RenderNonOpaque(const vtkRenderState* s)
{
  return this->RenderTranslucent(s) + this->RenderVolumes(s) + this->RenderOverlays(s);
}

//------------------------------------------------------------------------------
void vtkDeferredPropCompositor::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  internals.TranslucentUsed = false;
  vtkRenderPass* passes[] = { internals.OpaquePass, internals.TranslucentPass,
    internals.BlendedPass, internals.PeelingPass, internals.VolumetricPass, internals.OverlayPass };
  for (vtkRenderPass* pass : passes)
  {
    if (pass)
    {
      pass->ReleaseGraphicsResources(w);
    }
  }
}

//------------------------------------------------------------------------------
void vtkDeferredPropCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeldProps: " << this->Internals->Held.size() << "\n";
  os << indent << "ForwardProps: " << this->Internals->Forward.size() << "\n";
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::CanHold(vtkProp* prop)
{
  if (prop && !vtkActor::SafeDownCast(prop) && prop->GetNumberOfPaths() > 0 &&
    (prop->IsA("vtkAssembly") || prop->IsA("vtkPropAssembly")))
  {
    // An assembly is held when every part is (VTK draws the parts with the
    // assembly's keys, each with the whole matrix of its path).
    bool all = true;
    int parts = 0;
    prop->InitPathTraversal();
    while (vtkAssemblyPath* path = prop->GetNextPath())
    {
      vtkProp* part = path->GetLastNode() ? path->GetLastNode()->GetViewProp() : nullptr;
      all = all && part && part != prop && vtkDeferredPropCompositor::CanHold(part);
      ++parts;
    }
    return all && parts > 0;
  }
  if (vtkImageSlice* slice = vtkImageSlice::SafeDownCast(prop))
  {
    // VTK draws an image slice as a textured polygon through poly-data
    // actors of its own, which it gives the slice's keys.
    return slice->GetMapper() && slice->GetMapper()->IsA("vtkOpenGLImageSliceMapper") &&
      !slice->HasTranslucentPolygonalGeometry();
  }
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (!actor || !actor->GetMapper())
  {
    return false;
  }
  // Imposter mappers (spheres, sticks) write their own depth and normals
  // with shaders of their own. A vtkDataSetMapper draws through a poly-data
  // mapper of its own, VTK's OpenGL one, with the actor's keys, so its
  // shaders take the G-buffer outputs too.
  vtkMapper* mapper = actor->GetMapper();
  if (vtkDataSetMapper::SafeDownCast(mapper) || mapper->IsA("vtkOpenGLGlyph3DMapper") ||
    mapper->IsA("vtkOpenGLMoleculeMapper"))
  {
    return true;
  }
  if (vtkPointGaussianMapper* splats = vtkPointGaussianMapper::SafeDownCast(mapper))
  {
    // Its helpers are VTK's poly-data mappers. Held where it draws opaque
    // points or splats: emissive splats add up, and its default Gaussian
    // splats blend by their alpha, neither of which a G-buffer can hold.
    const char* code = splats->GetSplatShaderCode();
    const bool points = splats->GetScaleFactor() == 0.0;
    return !splats->GetEmissive() && (points || (code && *code)) &&
      !actor->HasTranslucentPolygonalGeometry();
  }
  // The composite mapper draws its blocks through VTK's OpenGL poly-data
  // mappers, with the actor's keys (see vtkDeferredCompatibility.h).
  return vtkOpenGLPolyDataMapper::SafeDownCast(mapper) != nullptr ||
    vtkDeferredCompatibility::DrawsBlocksThroughOpenGLMappers(mapper);
}

//------------------------------------------------------------------------------
bool vtkDeferredPropCompositor::GetHeldPropBounds(double bounds[6])
{
  vtkDeferredPropCompositor* compositor = this;
  double all[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool found = false;
  for (int i = 0; i < compositor->GetNumberOfHeldProps(); ++i)
  {
    vtkProp* prop = compositor->GetHeldProp(i); // (nullptr: deleted since the frame)
    const double* b =
      prop && prop->GetVisibility() && prop->GetUseBounds() ? prop->GetBounds() : nullptr;
    if (b && vtkMath::AreBoundsInitialized(b) && std::isfinite(b[0]) && std::isfinite(b[1]))
    {
      for (int k = 0; k < 3; ++k)
      {
        all[2 * k] = std::min(all[2 * k], b[2 * k]);
        all[2 * k + 1] = std::max(all[2 * k + 1], b[2 * k + 1]);
      }
      found = true;
    }
  }
  if (found)
  {
    std::copy(all, all + 6, bounds);
  }
  return found;
}
