// vtkDeferredAppearance: whether what a renderer's G-buffer holds looks
// otherwise than at the last frame (private).
//
// The anti-aliasing's history holds last frame's colours. A change of
// scalars, colours, lookup table, texture or data that moves nothing (a
// time step that changes only scalars) is no motion: no velocity, no blur,
// and the history must restart, or the old colours linger in it over its
// frames. The times the props' looks last changed (LooksTime()) are
// compared with the last frame's; props the G-buffer does not
// hold (overlays, volumes, what is drawn forward) are drawn after the
// anti-aliasing and do not count.
#ifndef vtkDeferredAppearance_h
#define vtkDeferredAppearance_h

#include "vtkDeferredPropCompositor.h"
#include "vtkAbstractMapper.h"
#include "vtkDataObject.h"
#include "vtkImageMapper3D.h"
#include "vtkActor.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkMapper.h"
#include "vtkProp.h"
#include "vtkProperty.h"
#include "vtkTexture.h"
#include "vtkRenderState.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <utility>
#include <vector>

class vtkDeferredAppearance
{
public:
  /// Whether the props of `s` look otherwise than when Record() was last
  /// called (false before, and after Clear()).
  bool Changed(const vtkRenderState* s) const
  {
    return this->Recorded && Looks(s) != this->Last;
  }
  /// Record how the props of `s` look, after a frame (what its drawing
  /// brought up to date counts as the frame's own).
  void Record(const vtkRenderState* s)
  {
    this->Last = Looks(s);
    this->Recorded = true;
  }

  /// When what `prop` shows last changed: for an actor, its properties,
  /// texture, mapper (with its lookup table) and the mapper's input (not
  /// the actor itself: the G-buffer sets its keys every frame, and its
  /// matrix is motion); for an image slice the same; else its redraw time.
  static vtkMTimeType LooksTime(vtkProp* prop)
  {
    vtkMTimeType time = 0;
    auto add = [&time](vtkObject* object)
    {
      if (object)
      {
        time = std::max(time, object->GetMTime());
      }
    };
    auto addMapper = [&add](vtkAbstractMapper* mapper)
    {
      add(mapper);
      if (mapper && mapper->GetNumberOfInputPorts() > 0 &&
        mapper->GetNumberOfInputConnections(0) > 0)
      {
        add(mapper->GetInputDataObject(0, 0));
      }
    };
    if (vtkActor* actor = vtkActor::SafeDownCast(prop))
    {
      add(actor->GetProperty());
      add(actor->GetBackfaceProperty());
      add(actor->GetTexture());
      addMapper(actor->GetMapper());
      return time;
    }
    if (vtkImageSlice* slice = vtkImageSlice::SafeDownCast(prop))
    {
      add(slice->GetProperty());
      addMapper(slice->GetMapper());
      return time;
    }
    return prop->GetRedrawMTime();
  }

  using Signature = std::vector<std::pair<vtkWeakPointer<vtkProp>, vtkMTimeType>>;
  static Signature Looks(const vtkRenderState* s)
  {
    Signature now;
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      vtkProp* prop = s->GetPropArray()[i];
      if (prop->GetVisibility() && vtkDeferredPropCompositor::CanHold(prop))
      {
        now.emplace_back(prop, LooksTime(prop));
      }
    }
    return now;
  }

  void Clear()
  {
    this->Last.clear();
    this->Recorded = false;
  }

private:
  Signature Last;
  bool Recorded = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredAppearance.h
