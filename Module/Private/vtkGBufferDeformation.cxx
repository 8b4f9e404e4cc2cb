#include "vtkGBufferDeformation.h"

#include <cstring>

#include "vtkDataArray.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkFloatArray.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <cstring>

#include <cmath>
#include <unordered_map>
#include <vector>

namespace
{
struct Record
{
  vtkWeakPointer<vtkMapper> Mapper; // against a new mapper at a reused address
  vtkMTimeType PointsTime = 0;      // of the points copied below
  std::vector<double> Points;       // last frame's (or this frame's, once updated)
  std::vector<double> Previous;     // the frame before, for a DEFORMED frame
  vtkTypeUInt64 Frame = 0;          // last Update()
  int State = vtkGBufferDeformation::NEW;
  vtkSmartPointer<vtkOpenGLVertexBufferObject> Buffer;
  double Centre[3] = { 0.0, 0.0, 0.0 };
  bool Uploaded = false;  // Previous is in Buffer
  size_t BufferBytes = 0; // what Buffer holds on the GPU
};
}

class vtkGBufferDeformation::vtkInternals
{
public:
  std::unordered_map<vtkMapper*, Record> Records;
};

vtkStandardNewMacro(vtkGBufferDeformation);

//------------------------------------------------------------------------------
vtkGBufferDeformation::vtkGBufferDeformation()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferDeformation::~vtkGBufferDeformation() = default;

//------------------------------------------------------------------------------
namespace
{
// Whether `points` hold the values copied in `copy` (a reader's new step
// of the same geometry has new points of the same values: no motion).
bool SameValues(const std::vector<double>& copy, vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  if (static_cast<vtkIdType>(copy.size()) != 3 * n)
  {
    return false;
  }
  double p[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, p);
    const double* c = copy.data() + 3 * i;
    // (Bitwise: NaN points that stay NaN are unchanged too.)
    if (std::memcmp(p, c, sizeof(p)) != 0)
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
int vtkGBufferDeformation::Update(vtkMapper* mapper, vtkPolyData* input, vtkTypeUInt64 frame)
{
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  if (!mapper || !points)
  {
    return NEW;
  }
  Record& record = this->Internals->Records[mapper];
  if (record.Mapper == mapper && record.Frame == frame)
  {
    return record.State; // several draws of one mapper in a frame
  }
  const bool known = record.Mapper == mapper && record.Frame + 1 == frame;
  const vtkIdType n = points->GetNumberOfPoints();
  const vtkMTimeType time = points->GetMTime();
  record.Mapper = mapper;
  record.Frame = frame;
  if (known && (time == record.PointsTime || SameValues(record.Points, points)))
  {
    record.PointsTime = time;
    record.State = STILL;
    return record.State;
  }
  const bool sameCount = known && static_cast<vtkIdType>(record.Points.size()) == 3 * n;
  record.Previous.swap(record.Points);
  record.Points.resize(3 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, record.Points.data() + 3 * i);
  }
  record.PointsTime = time;
  record.State = !known ? NEW : (sameCount ? DEFORMED : TOPOLOGY_CHANGED);
  record.Uploaded = false;
  return record.State;
}

//------------------------------------------------------------------------------
bool vtkGBufferDeformation::Bind(vtkMapper* mapper, vtkShaderProgram* program,
  vtkOpenGLVertexArrayObject* vao, vtkMatrix4x4* previousMCToClip)
{
  auto it = this->Internals->Records.find(mapper);
  if (it == this->Internals->Records.end() || it->second.State != DEFORMED || !vao ||
    !program->IsAttributeUsed("gbPrevVertexMC"))
  {
    return false;
  }
  Record& record = it->second;
  const size_t n = record.Previous.size() / 3;
  if (!record.Uploaded)
  {
    // Relative to the centre of the previous points, in float: the offset
    // goes into the matrix, in double.
    double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double v = record.Previous[3 * i + c];
        if (std::isfinite(v))
        {
          low[c] = std::min(low[c], v);
          high[c] = std::max(high[c], v);
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      record.Centre[c] = low[c] <= high[c] ? 0.5 * (low[c] + high[c]) : 0.0;
    }
    std::vector<float> relative(3 * n);
    for (size_t i = 0; i < 3 * n; ++i)
    {
      const double v = record.Previous[i] - record.Centre[i % 3];
      relative[i] = std::isfinite(v) ? static_cast<float>(v) : 0.f; // NaN points: no motion data
    }
    if (!record.Buffer)
    {
      record.Buffer = vtkSmartPointer<vtkOpenGLVertexBufferObject>::New();
    }
    record.Buffer->Upload(relative, vtkOpenGLBufferObject::ArrayBuffer);
    record.BufferBytes = relative.size() * sizeof(float);
    record.Uploaded = true;
  }
  if (!vao->AddAttributeArray(
        program, record.Buffer, "gbPrevVertexMC", 0, 3 * sizeof(float), VTK_FLOAT, 3, false))
  {
    return false;
  }
  vtkNew<vtkMatrix4x4> translate;
  for (int c = 0; c < 3; ++c)
  {
    translate->SetElement(c, 3, record.Centre[c]);
  }
  vtkNew<vtkMatrix4x4> toClip;
  vtkMatrix4x4::Multiply4x4(previousMCToClip, translate, toClip);
  vtkDeferredPassUtilities::SetMatrixUniform(program, "gbPrevMCToClip", toClip);
  return true;
}

//------------------------------------------------------------------------------
bool vtkGBufferDeformation::Changed(vtkMapper* mapper, vtkPolyData* input) const
{
  auto it = this->Internals->Records.find(mapper);
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  return it != this->Internals->Records.end() && it->second.Mapper == mapper && points &&
    points->GetMTime() != it->second.PointsTime && !SameValues(it->second.Points, points);
}

//------------------------------------------------------------------------------
void vtkGBufferDeformation::MarkStaticFrame(vtkTypeUInt64 frame)
{
  for (auto& entry : this->Internals->Records)
  {
    if (entry.second.Frame + 1 == frame)
    {
      entry.second.Frame = frame;
      entry.second.State = STILL;
    }
  }
}

//------------------------------------------------------------------------------
void vtkGBufferDeformation::EndFrame(vtkTypeUInt64 frame)
{
  auto& records = this->Internals->Records;
  for (auto it = records.begin(); it != records.end();)
  {
    it = (!it->second.Mapper || it->second.Frame != frame) ? records.erase(it) : std::next(it);
  }
}

//------------------------------------------------------------------------------
void vtkGBufferDeformation::Clear(vtkWindow* w)
{
  this->ReleaseGraphicsResources(w);
  this->Internals->Records.clear();
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferDeformation::GetAllocatedBytes() const
{
  vtkTypeInt64 bytes = 0;
  for (const auto& entry : this->Internals->Records)
  {
    bytes += entry.second.Buffer ? static_cast<vtkTypeInt64>(entry.second.BufferBytes) : 0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
int vtkGBufferDeformation::GetNumberOfMappers() const
{
  return static_cast<int>(this->Internals->Records.size());
}

//------------------------------------------------------------------------------
void vtkGBufferDeformation::ReleaseGraphicsResources(vtkWindow* vtkNotUsed(w))
{
  for (auto& entry : this->Internals->Records)
  {
    if (entry.second.Buffer)
    {
      entry.second.Buffer->ReleaseGraphicsResources();
      entry.second.Buffer = nullptr;
      entry.second.Uploaded = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkGBufferDeformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfMappers: " << this->GetNumberOfMappers() << "\n";
}
