#include "vtkDeferredFrameReport.h"

#include "vtkGBufferChannels.h"
#include "vtkObjectFactory.h"

#include <cstring>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Stage
{
  std::string Name;
  bool Ran = false;
  std::string Reason;
  std::string Note;
  double Milliseconds = -1.0;
  int FullScreenPasses = -1; // -1: not counted
  double BytesRead = -1.0;
  double BytesWritten = -1.0;
};
}

class vtkDeferredFrameReport::vtkInternals
{
public:
  std::vector<Stage> Stages;
  std::vector<std::string> ForwardProps;
  std::vector<std::string> UnblurredProps;
  const Stage* Get(int i) const
  {
    return i >= 0 && i < static_cast<int>(this->Stages.size()) ? &this->Stages[i] : nullptr;
  }
};

vtkStandardNewMacro(vtkDeferredFrameReport);

//------------------------------------------------------------------------------
vtkDeferredFrameReport::vtkDeferredFrameReport()
  : AllocatedBytes(0)
  , Channels(0)
  , TimingAvailable(false)
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredFrameReport::~vtkDeferredFrameReport() = default;

//------------------------------------------------------------------------------
int vtkDeferredFrameReport::GetNumberOfStages() const
{
  return static_cast<int>(this->Internals->Stages.size());
}

const char* vtkDeferredFrameReport::GetStageName(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->Name.c_str() : "";
}

bool vtkDeferredFrameReport::GetStageRan(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage && stage->Ran;
}

const char* vtkDeferredFrameReport::GetStageNote(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->Note.c_str() : "";
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::SetStageNote(int i, const char* note)
{
  if (i >= 0 && i < static_cast<int>(this->Internals->Stages.size()))
  {
    this->Internals->Stages[i].Note = note ? note : "";
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::SetStageLeftOut(int i, const char* reason)
{
  if (i >= 0 && i < static_cast<int>(this->Internals->Stages.size()))
  {
    Stage& stage = this->Internals->Stages[i];
    stage.Ran = false;
    stage.Reason = reason ? reason : "";
    stage.Note.clear();
  }
}

//------------------------------------------------------------------------------
const char* vtkDeferredFrameReport::GetStageReason(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->Reason.c_str() : "";
}

double vtkDeferredFrameReport::GetStageMilliseconds(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->Milliseconds : -1.0;
}

//------------------------------------------------------------------------------
int vtkDeferredFrameReport::FindStage(const char* name) const
{
  for (size_t i = 0; name && i < this->Internals->Stages.size(); ++i)
  {
    if (this->Internals->Stages[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
int vtkDeferredFrameReport::GetStageFullScreenPasses(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->FullScreenPasses : -1;
}

//------------------------------------------------------------------------------
double vtkDeferredFrameReport::GetStageBytesRead(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->BytesRead : -1.0;
}

//------------------------------------------------------------------------------
double vtkDeferredFrameReport::GetStageBytesWritten(int i) const
{
  const Stage* stage = this->Internals->Get(i);
  return stage ? stage->BytesWritten : -1.0;
}

//------------------------------------------------------------------------------
double vtkDeferredFrameReport::GetTotalMilliseconds() const
{
  double total = 0.0;
  for (const Stage& stage : this->Internals->Stages)
  {
    total += stage.Milliseconds > 0.0 ? stage.Milliseconds : 0.0;
  }
  return total;
}

//------------------------------------------------------------------------------
int vtkDeferredFrameReport::GetNumberOfForwardProps() const
{
  return static_cast<int>(this->Internals->ForwardProps.size());
}

const char* vtkDeferredFrameReport::GetForwardProp(int i) const
{
  return i >= 0 && i < this->GetNumberOfForwardProps() ? this->Internals->ForwardProps[i].c_str()
                                                       : "";
}

int vtkDeferredFrameReport::GetNumberOfUnblurredProps() const
{
  return static_cast<int>(this->Internals->UnblurredProps.size());
}

const char* vtkDeferredFrameReport::GetUnblurredProp(int i) const
{
  return i >= 0 && i < this->GetNumberOfUnblurredProps()
    ? this->Internals->UnblurredProps[i].c_str()
    : "";
}

void vtkDeferredFrameReport::AddUnblurredProp(const char* description)
{
  this->Internals->UnblurredProps.emplace_back(description ? description : "");
}

void vtkDeferredFrameReport::AddForwardProp(const char* description)
{
  this->Internals->ForwardProps.emplace_back(description ? description : "");
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkDeferredFrameReport::HasChannel(int channel) const
{
  return channel >= 0 && channel < vtkGBufferChannels::NUMBER_OF_CHANNELS &&
    (this->Channels & (1 << channel)) != 0;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::Clear()
{
  this->Internals->Stages.clear();
  this->Internals->ForwardProps.clear();
  this->Internals->UnblurredProps.clear();
  this->AllocatedBytes = 0;
  this->Channels = 0;
  this->TimingAvailable = false;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkDeferredFrameReport::AddStage(const char* name, bool ran, const char* reason)
{
  Stage stage;
  stage.Name = name ? name : "";
  stage.Ran = ran;
  stage.Reason = (!ran && reason) ? reason : "";
  this->Internals->Stages.push_back(stage);
  this->Modified();
  return static_cast<int>(this->Internals->Stages.size()) - 1;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::SetStageCost(
  int i, int fullScreenPasses, double bytesRead, double bytesWritten)
{
  if (i >= 0 && i < static_cast<int>(this->Internals->Stages.size()))
  {
    Stage& stage = this->Internals->Stages[i];
    stage.FullScreenPasses = fullScreenPasses;
    stage.BytesRead = bytesRead;
    stage.BytesWritten = bytesWritten;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::SetStageMilliseconds(int i, double ms)
{
  if (i >= 0 && i < static_cast<int>(this->Internals->Stages.size()))
  {
    this->Internals->Stages[i].Milliseconds = ms;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDeferredFrameReport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  // Formatted in a stream of its own: the caller's keeps its flags,
  // precision and fill.
  std::ostringstream out;
  out << indent << "Stages:\n";
  const std::ios::fmtflags flags = out.flags();
  for (const Stage& stage : this->Internals->Stages)
  {
    out << indent.GetNextIndent() << std::left << std::setw(18) << stage.Name << " ";
    out.flags(flags);
    if (stage.Ran)
    {
      out << "ran";
      if (stage.Milliseconds >= 0.0)
      {
        out << ", " << std::fixed << std::setprecision(2) << stage.Milliseconds << " ms";
        out.flags(flags);
      }
      if (stage.FullScreenPasses >= 0)
      {
        out << ", " << stage.FullScreenPasses
           << (stage.FullScreenPasses == 1 ? " pass, " : " passes, ") << std::fixed
           << std::setprecision(1) << stage.BytesRead << " B read, " << stage.BytesWritten
           << " B written a pixel";
        out.flags(flags);
      }
      if (!stage.Note.empty())
      {
        out << " (" << stage.Note << ")";
      }
    }
    else
    {
      out << "left out: " << stage.Reason;
    }
    out << "\n";
  }
  out.flags(flags);
  for (const std::string& prop : this->Internals->UnblurredProps)
  {
    out << indent << "Unblurred: " << prop << "\n";
  }
  for (const std::string& prop : this->Internals->ForwardProps)
  {
    out << indent << "Drawn forward, no SSAO or blur: " << prop << "\n";
  }
  out << indent << "Channels:" << (this->Channels ? vtkGBufferChannels::GetNames(this->Channels) : " (none)")
     << "\n";
  out << indent << "AllocatedBytes: " << this->AllocatedBytes << "\n";
  out << indent << "TimingAvailable: " << this->TimingAvailable << "\n";
  os << out.str();
}
