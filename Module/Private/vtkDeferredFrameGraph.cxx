#include "vtkDeferredFrameGraph.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredFrameReport.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"

#include <algorithm>
#include <set>

// One stage's GPU timer, and whether it timed the last frame.
struct vtkDeferredFrameGraph::Timer
{
  vtkOpenGLRenderTimer Query;
  bool Used = false;
};

//------------------------------------------------------------------------------
vtkDeferredFrameGraph::vtkDeferredFrameGraph() = default;

//------------------------------------------------------------------------------
vtkDeferredFrameGraph::~vtkDeferredFrameGraph() = default;

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::Clear()
{
  this->Stages.clear();
  this->ReportIndices.clear();
}

//------------------------------------------------------------------------------
int vtkDeferredFrameGraph::Add(Stage stage)
{
  this->Stages.push_back(std::move(stage));
  return static_cast<int>(this->Stages.size()) - 1;
}

//------------------------------------------------------------------------------
int vtkDeferredFrameGraph::GetReportIndex(int position) const
{
  return position >= 0 && position < static_cast<int>(this->ReportIndices.size())
    ? this->ReportIndices[position]
    : -1;
}

//------------------------------------------------------------------------------
int vtkDeferredFrameGraph::Compile()
{
  // From the last stage back: a stage runs if it is on and something
  // running after it reads what it writes (the frame is always read).
  std::set<std::string> readProducts;
  int readChannels = 0;
  for (auto stage = this->Stages.rbegin(); stage != this->Stages.rend(); ++stage)
  {
    if (!stage->LeftOut.empty())
    {
      continue;
    }
    if (stage->WritesChannels && readChannels == 0)
    {
      stage->LeftOut = "no running stage reads it";
      continue;
    }
    if (!stage->Writes.empty() &&
      std::none_of(stage->Writes.begin(), stage->Writes.end(),
        [&](const std::string& name) { return readProducts.count(name) > 0; }))
    {
      std::string names;
      for (const std::string& name : stage->Writes)
      {
        names += (names.empty() ? "" : ", ") + name;
      }
      stage->LeftOut = "no running stage reads its " + names;
      continue;
    }
    readProducts.insert(stage->Reads.begin(), stage->Reads.end());
    readChannels |= stage->Channels;
  }
  return readChannels;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::Execute(vtkDeferredFrameReport* report, vtkOpenGLRenderWindow* window,
  bool timing, vtkDeferredFrameContext* context)
{
  timing = timing && window && vtkOpenGLRenderTimer::IsSupported();
  this->TimerWindow = window;
  // What the stages left out hold is given back first: a stage's release
  // may reach what it shares with a running one (a G-buffer), which then
  // fills it again.
  for (const Stage& stage : this->Stages)
  {
    if (!stage.LeftOut.empty() && stage.Skip)
    {
      stage.Skip();
    }
  }
  this->ReportIndices.clear();
  for (const Stage& stage : this->Stages)
  {
    // What the stage declared is all it reaches (and writes) through the context.
    std::vector<std::string> writes = stage.Writes;
    writes.insert(writes.end(), stage.Offers.begin(), stage.Offers.end());
    context->BeginStage(stage.Name, stage.Channels, stage.Reads, writes, stage.StateKey);
    const std::string reason =
      stage.LeftOut.empty() && stage.LateLeftOut ? stage.LateLeftOut() : stage.LeftOut;
    const bool runs = reason.empty();
    const int index = report->AddStage(stage.Name.c_str(), runs, reason.c_str());
    this->ReportIndices.push_back(index);
    if (!runs)
    {
      if (stage.LeftOut.empty() && stage.Skip)
      {
        stage.Skip(); // left out late
      }
      context->EndStage();
      continue;
    }
    Timer* timer = nullptr;
    if (timing)
    {
      if (this->Timers.size() <= static_cast<size_t>(index))
      {
        this->Timers.resize(index + 1);
      }
      if (!this->Timers[index])
      {
        this->Timers[index].reset(new Timer);
      }
      timer = this->Timers[index].get();
      timer->Query.Reset();
      timer->Query.Start();
      timer->Used = true;
    }
    const std::string nothingToDo = stage.Execute ? stage.Execute() : std::string();
    context->EndStage();
    if (timer)
    {
      timer->Query.Stop();
    }
    const std::string frameColor = FrameColor().Name;
    if (stage.Writes.empty() && !stage.WritesChannels &&
      std::find(stage.Offers.begin(), stage.Offers.end(), frameColor) == stage.Offers.end())
    {
      context->RemoveProduct(frameColor.c_str()); // it drew into the frame: the texture is old
    }
    if (!nothingToDo.empty())
    {
      report->SetStageLeftOut(index, nothingToDo.c_str());
    }
    else if (stage.Cost)
    {
      const Counts counts = stage.Cost();
      report->SetStageCost(index, counts.FullScreenPasses, counts.BytesRead, counts.BytesWritten);
    }
    const std::string note = stage.Note ? stage.Note() : std::string();
    if (!note.empty())
    {
      report->SetStageNote(index, note.c_str());
    }
  }
  this->TimesPending = timing;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::ResolveTimes(vtkDeferredFrameReport* report)
{
  if (!this->TimesPending)
  {
    return;
  }
  this->TimesPending = false;
  if (!this->TimerWindow)
  {
    return;
  }
  this->TimerWindow->MakeCurrent();
  glFinish();
  for (size_t i = 0; i < this->Timers.size(); ++i)
  {
    Timer* timer = this->Timers[i].get();
    if (timer && timer->Used && timer->Query.Ready())
    {
      report->SetStageMilliseconds(static_cast<int>(i), timer->Query.GetElapsedMilliseconds());
    }
    if (timer)
    {
      timer->Used = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::ReleaseGraphicsResources()
{
  for (auto& timer : this->Timers)
  {
    if (timer)
    {
      timer->Query.ReleaseGraphicsResources();
    }
  }
  this->Timers.clear();
  this->TimesPending = false;
}
