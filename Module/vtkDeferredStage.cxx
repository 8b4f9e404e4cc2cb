#include "vtkDeferredStage.h"

#include "vtkGBufferChannels.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkDeferredStage::vtkDeferredStage()
  : Enabled(true)
  , StageName(nullptr)
  , ReadChannels(0)
{
}

//------------------------------------------------------------------------------
vtkDeferredStage::~vtkDeferredStage()
{
  this->SetStageName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkDeferredStage::GetPointName(int point)
{
  static const char* const names[NUMBER_OF_POINTS] = { "after lighting", "after anti-aliasing",
    "after opaque", "before overlays" };
  return point >= 0 && point < NUMBER_OF_POINTS ? names[point] : "unknown";
}

//------------------------------------------------------------------------------
const char* vtkDeferredStage::GetStageName()
{
  return this->StageName ? this->StageName : this->GetClassName();
}

//------------------------------------------------------------------------------
void vtkDeferredStage::ReadChannel(int channel)
{
  const int bit = vtkGBufferChannels::GetBit(channel);
  if (bit == 0)
  {
    vtkWarningMacro("ReadChannel(" << channel << ") refused: no such G-buffer channel.");
    return;
  }
  this->SetReadChannels(this->ReadChannels | bit);
}

//------------------------------------------------------------------------------
namespace
{
void AddName(vtkObject* self, std::vector<std::string>& names, const char* name)
{
  if (!name || !*name)
  {
    vtkWarningWithObjectMacro(self, "A product needs a name; refused.");
    return;
  }
  if (std::find(names.begin(), names.end(), name) == names.end())
  {
    names.emplace_back(name);
    self->Modified();
  }
}

const char* NameAt(const std::vector<std::string>& names, int i)
{
  return i >= 0 && i < static_cast<int>(names.size()) ? names[i].c_str() : nullptr;
}
}

void vtkDeferredStage::ReadProduct(const char* name)
{
  AddName(this, this->Reads, name);
}

void vtkDeferredStage::WriteProduct(const char* name)
{
  AddName(this, this->Writes, name);
}

const char* vtkDeferredStage::GetReadProduct(int i)
{
  return NameAt(this->Reads, i);
}

const char* vtkDeferredStage::GetWrittenProduct(int i)
{
  return NameAt(this->Writes, i);
}

//------------------------------------------------------------------------------
std::string vtkDeferredStage::GetLeftOutReason(vtkDeferredFrameContext*)
{
  return std::string();
}

//------------------------------------------------------------------------------
void vtkDeferredStage::GetStageCost(double cost[3])
{
  cost[0] = cost[1] = cost[2] = -1.0;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredStage::GetAllocatedBytes()
{
  return 0;
}

//------------------------------------------------------------------------------
bool vtkDeferredStage::GetHoldsGraphicsResources()
{
  return false;
}

//------------------------------------------------------------------------------
void vtkDeferredStage::ReleaseGraphicsResources(vtkWindow*) {}

//------------------------------------------------------------------------------
void vtkDeferredStage::ReleaseState(vtkObject*, vtkWindow*) {}

//------------------------------------------------------------------------------
void vtkDeferredStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Enabled: " << this->Enabled << "\n";
  os << indent << "StageName: " << this->GetStageName() << "\n";
  os << indent << "ReadChannels:" << vtkGBufferChannels::GetNames(this->ReadChannels) << "\n";
  os << indent << "ReadProducts:";
  for (const std::string& name : this->Reads)
  {
    os << " " << name;
  }
  os << "\n" << indent << "WrittenProducts:";
  for (const std::string& name : this->Writes)
  {
    os << " " << name;
  }
  os << "\n";
}
