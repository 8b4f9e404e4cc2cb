#include "vtkDeferredPropCompositor.h"

#include "vtkDualDepthPeelingPass.h"
#include "vtkGBufferPass.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOverlayPass.h"
#include "vtkProp.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtkWeakPointer.h"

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
    if (holdAll || vtkGBufferPass::CanHold(prop))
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
