// VTK-HeaderTest-Exclude: vtkDeferredStageList.h
#include "vtkDeferredStageList.h"

#include "vtkDeferredEyeDomeLighting.h"
#include "vtkDeferredOutlines.h"
#include "vtkDeferredStage.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkWindow.h"

#include <algorithm>

//------------------------------------------------------------------------------
void vtkDeferredStageList::AddBuiltIns()
{
  this->AddBuiltIn(
    vtkSmartPointer<vtkDeferredEyeDomeLighting>::New(), vtkDeferredStage::AFTER_LIGHTING);
  this->AddBuiltIn(vtkSmartPointer<vtkDeferredOutlines>::New(), vtkDeferredStage::AFTER_LIGHTING);
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::AddBuiltIn(vtkDeferredStage* stage, int point)
{
  stage->EnabledOff(); // the orchestrators' effects are off until asked for
  this->Stages.push_back({ stage, point, true });
}

//------------------------------------------------------------------------------
bool vtkDeferredStageList::Add(vtkObject* owner, vtkDeferredStage* stage, int where)
{
  if (!stage || where < 0 || where >= vtkDeferredStage::NUMBER_OF_POINTS)
  {
    vtkWarningWithObjectMacro(owner,
      "AddStage(" << stage << ", " << where
                  << ") refused: " << (stage ? "no such point of the frame" : "no stage") << ".");
    return false;
  }
  if (std::any_of(this->Stages.begin(), this->Stages.end(),
        [stage](const Registration& registered) { return registered.Stage == stage; }))
  {
    vtkWarningWithObjectMacro(
      owner, "AddStage(): the stage " << stage->GetStageName() << " is already added.");
    return false;
  }
  this->Stages.push_back({ stage, where, false });
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeferredStageList::Remove(vtkDeferredStage* stage, vtkWindow* window,
  const std::vector<vtkDeferredFrameContext::StateStore*>& stores)
{
  const auto registered = std::find_if(this->Stages.begin(), this->Stages.end(),
    [stage](const Registration& r) { return r.Stage == stage && !r.BuiltIn; });
  if (registered == this->Stages.end())
  {
    return false;
  }
  if (window)
  {
    window->MakeCurrent();
  }
  for (vtkDeferredFrameContext::StateStore* store : stores)
  {
    ReleaseState(stage, *store, window);
  }
  if (window)
  {
    stage->ReleaseGraphicsResources(window);
  }
  this->Stages.erase(registered);
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::AddTo(vtkDeferredFrameGraph& graph, int point,
  const vtkDeferredStageFrame& frame, const std::string& disabled, vtkWindow* window) const
{
  for (const Registration& registered : this->Stages)
  {
    if (registered.Point == point)
    {
      graph.Add(vtkDeferredEffectStages::Registered(registered.Stage, frame, disabled, window));
    }
  }
}

//------------------------------------------------------------------------------
bool vtkDeferredStageList::ReadGBuffer() const
{
  return std::any_of(this->Stages.begin(), this->Stages.end(),
    [](const Registration& registered)
    { return registered.Stage->GetEnabled() && registered.Stage->GetReadChannels() != 0; });
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredStageList::GetAllocatedBytes() const
{
  vtkTypeInt64 bytes = 0;
  for (const Registration& registered : this->Stages)
  {
    bytes += registered.Stage->GetAllocatedBytes();
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::ReleaseGraphicsResources(vtkWindow* w) const
{
  for (const Registration& registered : this->Stages)
  {
    registered.Stage->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::ReleaseStates(
  vtkDeferredFrameContext::StateStore& store, vtkWindow* w) const
{
  for (const Registration& registered : this->Stages)
  {
    ReleaseState(registered.Stage, store, w);
  }
  store.clear();
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::ReleaseState(
  vtkDeferredStage* stage, vtkDeferredFrameContext::StateStore& store, vtkWindow* w)
{
  const auto found = store.find(stage);
  if (found == store.end())
  {
    return;
  }
  if (w)
  {
    if (found->second.Quad)
    {
      found->second.Quad->ReleaseGraphicsResources(w);
    }
    if (found->second.Object)
    {
      stage->ReleaseState(found->second.Object, w);
    }
  }
  store.erase(found);
}

//------------------------------------------------------------------------------
vtkDeferredStage* vtkDeferredStageList::GetStage(int i) const
{
  return i >= 0 && i < this->GetNumberOfStages() ? this->Stages[i].Stage.GetPointer() : nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredStageList::Print(ostream& os) const
{
  for (const Registration& registered : this->Stages)
  {
    os << " " << registered.Stage->GetStageName() << " ("
       << vtkDeferredStage::GetPointName(registered.Point) << ")";
  }
}
