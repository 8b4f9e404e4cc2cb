// vtkDeferredStageList: an orchestrator's registration list of stages (private).
//
// vtkDeferredPipeline and vtkDeferredCompositedEffects each hold one: the
// stages (vtkDeferredStage) their frame runs at each point, built-in ones
// first (eye-dome lighting, outlines), then the application's in the order
// added. The list adds them to the frame graph at their point, releases
// what they hold, and keeps no per-effect wiring.
#ifndef vtkDeferredStageList_h
#define vtkDeferredStageList_h

#include "vtkDeferredEffectStages.h"
#include "vtkDeferredFrameContext.h" // for StateStore
#include "vtkDeferredStage.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkWindow;

class VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredStageList
{
public:
  /// The built-in stages (eye-dome lighting, outlines), made and registered
  /// switched off, each at its point: one line each, the one place a
  /// built-in effect is registered for both orchestrators.
  void AddBuiltIns();

  /// The built-in stage of a class (for the orchestrators' getters).
  template <typename T>
  T* GetBuiltIn() const
  {
    for (const Registration& registered : this->Stages)
    {
      T* stage = registered.BuiltIn ? T::SafeDownCast(registered.Stage) : nullptr;
      if (stage)
      {
        return stage;
      }
    }
    return nullptr;
  }

  /// An application's stage at `where` (warned about by `owner` and
  /// refused: none, no such point, already there).
  bool Add(vtkObject* owner, vtkDeferredStage* stage, int where);

  /// Take out an application's stage: its states in `stores` and what it
  /// holds are released in `window` (when there is one).
  bool Remove(vtkDeferredStage* stage, vtkWindow* window,
    const std::vector<vtkDeferredFrameContext::StateStore*>& stores);

  /// The stages registered at `point`, into `graph`: left out with
  /// `disabled` when switched off; a stage left out releases in `window`.
  void AddTo(vtkDeferredFrameGraph& graph, int point, const vtkDeferredStageFrame& frame,
    const std::string& disabled, vtkWindow* window) const;

  /// Whether an enabled stage reads the G-buffer.
  bool ReadGBuffer() const;
  vtkTypeInt64 GetAllocatedBytes() const;
  void ReleaseGraphicsResources(vtkWindow* w) const;
  /// Release the states of one renderer's store in `w`, and clear it.
  void ReleaseStates(vtkDeferredFrameContext::StateStore& store, vtkWindow* w) const;
  /// Release and drop what `stage` keeps in one renderer's store (its quad
  /// and its state object) in `w`.
  static void ReleaseState(
    vtkDeferredStage* stage, vtkDeferredFrameContext::StateStore& store, vtkWindow* w);

  int GetNumberOfStages() const { return static_cast<int>(this->Stages.size()); }
  vtkDeferredStage* GetStage(int i) const;
  void Print(ostream& os) const;

private:
  void AddBuiltIn(vtkDeferredStage* stage, int point);

  struct Registration
  {
    vtkSmartPointer<vtkDeferredStage> Stage;
    int Point;
    bool BuiltIn;
  };
  std::vector<Registration> Stages;
};

#endif
