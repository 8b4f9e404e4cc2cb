#include "vtkDeferredFrameGraph.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredFrameReport.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"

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
const char* vtkDeferredFrameGraph::GetProductName(Product product)
{
  switch (product)
  {
    case AMBIENT_OCCLUSION:
      return "ao";
    case VOLUME_FRONT:
      return "volumeFront";
    case FRAME_COLOR:
      return "frameColor";
    default:
      return "";
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::Clear()
{
  this->Stages.clear();
  this->AmbientOcclusion = nullptr;
  this->VolumeFront = nullptr;
  this->FrameColor = nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::Add(Stage stage)
{
  this->Stages.push_back(std::move(stage));
}

//------------------------------------------------------------------------------
int vtkDeferredFrameGraph::Compile()
{
  // From the last stage back: a stage runs if it is on and something
  // running after it reads what it writes (the frame is always read).
  int readProducts = 0;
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
    if (stage->Writes != 0 && (stage->Writes & readProducts) == 0)
    {
      std::string names;
      for (int p = 0; p < NUMBER_OF_PRODUCTS; ++p)
      {
        if (stage->Writes & Bit(static_cast<Product>(p)))
        {
          names += std::string(names.empty() ? "" : ", ") + GetProductName(static_cast<Product>(p));
        }
      }
      stage->LeftOut = "no running stage reads its " + names;
      continue;
    }
    readProducts |= stage->Reads;
    readChannels |= stage->Channels;
  }
  return readChannels;
}

//------------------------------------------------------------------------------
bool vtkDeferredFrameGraph::Runs(const std::string& name) const
{
  for (const Stage& stage : this->Stages)
  {
    if (stage.Name == name)
    {
      return stage.LeftOut.empty();
    }
  }
  return false;
}

//------------------------------------------------------------------------------
std::string vtkDeferredFrameGraph::WhyNot(const std::string& name) const
{
  for (const Stage& stage : this->Stages)
  {
    if (stage.Name == name)
    {
      return stage.LeftOut;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameGraph::Execute(
  vtkDeferredFrameReport* report, vtkOpenGLRenderWindow* window, bool timing)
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
  for (const Stage& stage : this->Stages)
  {
    const std::string reason =
      stage.LeftOut.empty() && stage.LateLeftOut ? stage.LateLeftOut() : stage.LeftOut;
    const bool runs = reason.empty();
    const int index = report->AddStage(stage.Name.c_str(), runs, reason.c_str());
    if (!runs)
    {
      if (stage.LeftOut.empty() && stage.Skip)
      {
        stage.Skip(); // left out late
      }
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
    if (timer)
    {
      timer->Query.Stop();
    }
    if (stage.Writes == 0 && !stage.WritesChannels && !(stage.Offers & Bit(FRAME_COLOR)))
    {
      this->FrameColor = nullptr; // it drew into the frame: the texture of it is old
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
