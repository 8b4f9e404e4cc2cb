#include "vtkDeferredFrameGraph.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredFrameReport.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"

#include <algorithm>
#include <set>

// One stage's GPU timers (one a subframe), and how many timed the last frame.
struct vtkDeferredFrameGraph::Timer
{
  std::vector<std::unique_ptr<vtkOpenGLRenderTimer>> Queries;
  int Used = 0;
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
  this->SetSubFrames(0, -1, 1, nullptr);
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::SetSubFrames(
  int first, int last, int count, std::function<void(int)> begin)
{
  this->SubFrameFirst = first;
  this->SubFrameLast = last;
  this->SubFrameCount = count >= 2 && first <= last ? count : 1;
  this->SubFrameBegin = std::move(begin);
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
  this->ReportIndices.assign(this->Stages.size(), -1);
  // Stages before the subframes once, the subframes' range `count` times,
  // and the rest once.
  const int count = this->SubFrameCount;
  const size_t first = count > 1 ? static_cast<size_t>(std::max(this->SubFrameFirst, 0)) : 0;
  const size_t last = count > 1
    ? std::min(static_cast<size_t>(this->SubFrameLast), this->Stages.size() - 1)
    : this->Stages.size() - 1;
  for (size_t position = 0; position < first && position < this->Stages.size(); ++position)
  {
    this->RunStage(position, 0, report, timing, context);
  }
  for (int pass = 0; pass < count && !this->Stages.empty(); ++pass)
  {
    if (count > 1 && this->SubFrameBegin)
    {
      this->SubFrameBegin(pass);
    }
    for (size_t position = first; position <= last; ++position)
    {
      this->RunStage(position, pass, report, timing, context);
    }
  }
  for (size_t position = last + 1; position < this->Stages.size(); ++position)
  {
    this->RunStage(position, 0, report, timing, context);
  }
  this->TimesPending = timing;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::RunStage(size_t position, int pass, vtkDeferredFrameReport* report,
  bool timing, vtkDeferredFrameContext* context)
{
  const Stage& stage = this->Stages[position];
  if (pass > 0 && !report->GetStageRan(this->ReportIndices[position]))
  {
    return; // left out (or found nothing to do) on the first subframe: on every one
  }
  // What the stage declared is all it reaches (and writes) through the context.
  std::vector<std::string> writes = stage.Writes;
  writes.insert(writes.end(), stage.Offers.begin(), stage.Offers.end());
  context->BeginStage(stage.Name, stage.Channels, stage.Reads, writes, stage.StateKey);
  int index = this->ReportIndices[position];
  if (pass == 0)
  {
    const std::string reason =
      stage.LeftOut.empty() && stage.LateLeftOut ? stage.LateLeftOut() : stage.LeftOut;
    const bool runs = reason.empty();
    index = report->AddStage(stage.Name.c_str(), runs, reason.c_str());
    this->ReportIndices[position] = index;
    if (!runs)
    {
      if (stage.LeftOut.empty() && stage.Skip)
      {
        stage.Skip(); // left out late
      }
      context->EndStage();
      return;
    }
  }
  vtkOpenGLRenderTimer* query = nullptr;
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
    Timer* timer = this->Timers[index].get();
    if (pass == 0)
    {
      timer->Used = 0;
    }
    if (timer->Queries.size() <= static_cast<size_t>(timer->Used))
    {
      timer->Queries.emplace_back(new vtkOpenGLRenderTimer);
    }
    query = timer->Queries[timer->Used++].get();
    query->Reset();
    query->Start();
  }
  const std::string nothingToDo = stage.Execute ? stage.Execute() : std::string();
  context->EndStage();
  if (query)
  {
    query->Stop();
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
    if (!timer || timer->Used == 0)
    {
      continue;
    }
    double milliseconds = 0.0;
    bool ready = true;
    for (int k = 0; k < timer->Used; ++k)
    {
      ready = ready && timer->Queries[k]->Ready();
      milliseconds += ready ? timer->Queries[k]->GetElapsedMilliseconds() : 0.0;
    }
    if (ready)
    {
      report->SetStageMilliseconds(static_cast<int>(i), milliseconds);
    }
    timer->Used = 0;
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::ReleaseGraphicsResources()
{
  for (auto& timer : this->Timers)
  {
    if (!timer)
    {
      continue;
    }
    for (auto& query : timer->Queries)
    {
      query->ReleaseGraphicsResources();
    }
  }
  this->Timers.clear();
  this->TimesPending = false;
}
