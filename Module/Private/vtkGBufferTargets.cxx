#include "vtkGBufferTargets.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredStageCost.h"
#include "vtkFloatArray.h"
#include "vtkGBufferChannels.h"
#include "vtkGBufferCodec.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <array>
#include <string>

namespace
{
struct TargetFormat
{
  int Channel;
  const char* Name;
  unsigned int InternalFormat;
  unsigned int Format;
  unsigned int DataType;
  int Components;
  int VTKType;
  int BytesPerPixel;
  std::array<float, 4> Clear;
};

// Diffuse and ambient colours are coefficients (at most 1) times colours in
// [0,1], so RGBA16 unorm holds them: exactly for VTK's 8-bit colours
// (n/255 = 257n/65535), within 1/65535 for property colours such as 0.7
// (8 bits would round those by half a step, visible as 1/255 differences
// from VTK's picture on a quarter of the pixels). Specular power exceeds 1,
// hence RGBA16F for the material (RGBA: RGB16F is not required to be
// colour-renderable).
const TargetFormat TargetFormats[vtkGBufferTargets::NUMBER_OF_TARGETS] = {
  { vtkGBufferChannels::ALBEDO, "diffuse", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 4,
    VTK_UNSIGNED_SHORT, 8, { { 0.f, 0.f, 0.f, 0.f } } },
  { vtkGBufferChannels::ALBEDO, "ambient", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 4,
    VTK_UNSIGNED_SHORT, 8, { { 0.f, 0.f, 0.f, 0.f } } },
  // (0.5, 0.5) decodes to (0,0,1): background and unlit fragments face the camera.
  { vtkGBufferChannels::NORMAL, "normal", GL_RG16, GL_RG, GL_UNSIGNED_SHORT, 2, VTK_UNSIGNED_SHORT,
    4, { { 0.5f, 0.5f, 0.f, 0.f } } },
  { vtkGBufferChannels::DEPTH, "viewDepth", GL_R32F, GL_RED, GL_FLOAT, 1, VTK_FLOAT, 4,
    { { 0.f, 0.f, 0.f, 0.f } } },
  { vtkGBufferChannels::MATERIAL, "material", GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT, 8,
    { { 0.f, 0.f, 0.f, -1.f } } },
  { vtkGBufferChannels::VELOCITY, "velocity", GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT, 8,
    { { 0.f, 0.f, 0.f, 0.f } } },
};
constexpr int DepthBytesPerPixel = 4; // 32-bit float depth attachment
}

class vtkGBufferTargets::vtkInternals
{
public:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  std::string LastError;
  bool WarnedUpdate = false; // UpdateOrWarn() said why, since the last success
  vtkDeferredStageCost Cost; // of this frame's fill
  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkSmartPointer<vtkTextureObject> Textures[NUMBER_OF_TARGETS];
  int Attachment[NUMBER_OF_TARGETS];
  int NumberOfAttachments = 0;
  bool AttachmentsValid = false;
  int AllocatedChannels = 0;
  int LeftOutTargets = 0; // of the allocated channels
  int Size[2] = { 0, 0 };
  int MaxSize[2] = { 0, 0 };                           // GL's limits for the targets
  vtkWeakPointer<vtkOpenGLRenderWindow> MaxSizeWindow; // whose context they are of

  vtkInternals() { std::fill(this->Attachment, this->Attachment + NUMBER_OF_TARGETS, -1); }
};

vtkStandardNewMacro(vtkGBufferTargets);

//------------------------------------------------------------------------------
vtkGBufferTargets::vtkGBufferTargets()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferTargets::~vtkGBufferTargets() = default;

//------------------------------------------------------------------------------
int vtkGBufferTargets::GetTargetChannel(int target)
{
  return target >= 0 && target < NUMBER_OF_TARGETS ? TargetFormats[target].Channel : -1;
}

//------------------------------------------------------------------------------
const char* vtkGBufferTargets::GetTargetName(int target)
{
  return target >= 0 && target < NUMBER_OF_TARGETS ? TargetFormats[target].Name : "unknown";
}

//------------------------------------------------------------------------------
int vtkGBufferTargets::GetFirstTarget(int channel)
{
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (TargetFormats[t].Channel == channel)
    {
      return t;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkGBufferTargets::Update(vtkOpenGLRenderWindow* renWin, int channelMask, int width,
  int height, bool& layoutChanged, int leftOutTargets)
{
  vtkInternals& internals = *this->Internals;
  internals.LastError.clear();
  internals.Cost.Clear();
  int leftOut = 0; // only targets of the channels asked for count as left out
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if ((leftOutTargets & (1 << t)) && (channelMask & (1 << TargetFormats[t].Channel)))
    {
      leftOut |= 1 << t;
    }
  }
  layoutChanged =
    channelMask != internals.AllocatedChannels || leftOut != internals.LeftOutTargets;
  // Beyond the GL's limits no texture can be allocated (and the driver's
  // error would leave the framebuffer incomplete).
  // (Asked once per context: they do not change.)
  if (internals.MaxSize[0] == 0 || internals.MaxSizeWindow != renWin)
  {
    GLint maxTexture = 0;
    GLint maxFramebuffer[2] = { 0, 0 };
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, maxFramebuffer);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, maxFramebuffer + 1);
    for (int k = 0; k < 2; ++k)
    {
      internals.MaxSize[k] =
        std::min<int>(maxTexture, maxFramebuffer[k] > 0 ? maxFramebuffer[k] : maxTexture);
    }
    internals.MaxSizeWindow = renWin;
  }
  const int maxWidth = internals.MaxSize[0];
  const int maxHeight = internals.MaxSize[1];
  if (width < 1 || height < 1 || width > maxWidth || height > maxHeight)
  {
    internals.LastError = "the size is outside this GL's limits (1x1 to " +
      std::to_string(maxWidth) + "x" + std::to_string(maxHeight) + ")";
    return false;
  }
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  if (!internals.DepthTexture)
  {
    internals.DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    internals.DepthTexture->SetContext(renWin);
    internals.DepthTexture->AllocateDepth(width, height, vtkTextureObject::Float32);
    internals.DepthTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    internals.DepthTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    internals.AttachmentsValid = false;
  }
  else if (static_cast<int>(internals.DepthTexture->GetWidth()) != width ||
    static_cast<int>(internals.DepthTexture->GetHeight()) != height)
  {
    internals.DepthTexture->Resize(width, height);
  }

  bool attachmentsChanged = layoutChanged;
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    const TargetFormat& format = TargetFormats[t];
    vtkSmartPointer<vtkTextureObject>& texture = internals.Textures[t];
    if (!(channelMask & (1 << format.Channel)) || (leftOut & (1 << t)))
    {
      if (texture)
      {
        texture->ReleaseGraphicsResources(renWin);
        texture = nullptr;
      }
      continue;
    }
    if (!texture)
    {
      texture = vtkSmartPointer<vtkTextureObject>::New();
      texture->SetContext(renWin);
      texture->SetInternalFormat(format.InternalFormat);
      texture->SetFormat(format.Format);
      texture->SetDataType(format.DataType);
      texture->Allocate2D(width, height, format.Components, format.VTKType);
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      attachmentsChanged = true;
    }
    else if (static_cast<int>(texture->GetWidth()) != width ||
      static_cast<int>(texture->GetHeight()) != height)
    {
      texture->Resize(width, height);
      attachmentsChanged = true;
    }
  }

  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  fbo->Bind(GL_FRAMEBUFFER);
  if (attachmentsChanged || !internals.AttachmentsValid)
  {
    fbo->RemoveColorAttachments(NUMBER_OF_TARGETS);
    int next = 0;
    for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
    {
      internals.Attachment[t] = internals.Textures[t] ? next : -1;
      if (internals.Textures[t])
      {
        fbo->AddColorAttachment(next++, internals.Textures[t]);
      }
    }
    internals.NumberOfAttachments = next;
    fbo->AddDepthAttachment(internals.DepthTexture);
    internals.AttachmentsValid = true;
  }
  fbo->ActivateDrawBuffers(internals.NumberOfAttachments);
  internals.AllocatedChannels = channelMask;
  internals.LeftOutTargets = leftOut;
  internals.Size[0] = width;
  internals.Size[1] = height;
  const char* status = nullptr;
  if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, status))
  {
    internals.LastError =
      std::string("the framebuffer is incomplete (") + (status ? status : "?") + ")";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkGBufferTargets::UpdateOrWarn(vtkObject* reporter, vtkOpenGLRenderWindow* renWin,
  int channelMask, int width, int height, bool& layoutChanged, int leftOutTargets)
{
  vtkInternals& internals = *this->Internals;
  if (this->Update(renWin, channelMask, width, height, layoutChanged, leftOutTargets))
  {
    internals.WarnedUpdate = false;
    return true;
  }
  if (!internals.WarnedUpdate)
  {
    vtkWarningWithObjectMacro(reporter,
      "The G-buffer cannot be made at " << width << "x" << height << ": " << internals.LastError
                                        << "; frames draw nothing until it can.");
    internals.WarnedUpdate = true;
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkGBufferTargets::Clear()
{
  // Each target has its own neutral value (a plain glClear would put the
  // background colour in every one of them).
  const vtkInternals& internals = *this->Internals;
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (internals.Attachment[t] >= 0)
    {
      glClearBufferfv(GL_COLOR, internals.Attachment[t], TargetFormats[t].Clear.data());
    }
  }
  const float farDepth = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &farDepth);
  this->Internals->Cost.AddBytes(0.0, this->GetBytesPerPixel());
}

//------------------------------------------------------------------------------
void vtkGBufferTargets::ClearAndDraw(
  vtkOpenGLState* ostate, int width, int height, const std::function<void()>& draw)
{
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglScissor savedScissor(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglScissor(0, 0, width, height);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglDepthMask(GL_TRUE);
  this->Clear();
  draw();
}

//------------------------------------------------------------------------------
int vtkGBufferTargets::GetAttachment(int target) const
{
  return target >= 0 && target < NUMBER_OF_TARGETS ? this->Internals->Attachment[target] : -1;
}

void vtkGBufferTargets::GetAttachments(int attachments[]) const
{
  std::copy(
    this->Internals->Attachment, this->Internals->Attachment + NUMBER_OF_TARGETS, attachments);
}

std::string vtkGBufferTargets::GetOutputAssignments(
  const std::vector<std::pair<int, const char*>>& values) const
{
  std::string lines;
  for (const auto& value : values)
  {
    const int attachment = this->GetAttachment(value.first);
    if (attachment >= 0)
    {
      lines += "  gl_FragData[" + std::to_string(attachment) + "] = " + value.second + ";\n";
    }
  }
  return lines;
}

const char* vtkGBufferTargets::GetLastError() const
{
  return this->Internals->LastError.c_str();
}

int vtkGBufferTargets::GetNumberOfAttachments() const
{
  return this->Internals->NumberOfAttachments;
}

int vtkGBufferTargets::GetAllocatedChannels() const
{
  return this->Internals->AllocatedChannels;
}

int vtkGBufferTargets::GetLeftOutTargets() const
{
  return this->Internals->LeftOutTargets;
}

vtkTextureObject* vtkGBufferTargets::GetTexture(int target)
{
  return target >= 0 && target < NUMBER_OF_TARGETS ? this->Internals->Textures[target].Get()
                                                   : nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferTargets::GetChannelTexture(int channel, int index)
{
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (GetTargetChannel(t) == channel && index-- == 0)
    {
      return this->GetTexture(t);
    }
  }
  return nullptr;
}

vtkTextureObject* vtkGBufferTargets::GetDepthTexture()
{
  return this->Internals->DepthTexture;
}

vtkOpenGLFramebufferObject* vtkGBufferTargets::GetFramebuffer()
{
  return this->Internals->Framebuffer;
}

//------------------------------------------------------------------------------
std::vector<float> vtkGBufferTargets::Read(int target, int components)
{
  vtkInternals& internals = *this->Internals;
  if (this->GetAttachment(target) < 0 || components < 1 || components > 4)
  {
    return {};
  }
  const int w = internals.Size[0];
  const int h = internals.Size[1];
  std::vector<float> data(static_cast<size_t>(w) * h * components);
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(internals.Framebuffer->GetContext());
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushReadFramebufferBinding();
  internals.Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  internals.Framebuffer->ActivateReadBuffer(internals.Attachment[target]);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const GLenum formats[5] = { 0, GL_RED, GL_RG, GL_RGB, GL_RGBA };
  glReadPixels(0, 0, w, h, formats[components], GL_FLOAT, data.data());
  ostate->PopReadFramebufferBinding();
  return data;
}

//------------------------------------------------------------------------------
std::vector<float> vtkGBufferTargets::ReadDepth()
{
  vtkInternals& internals = *this->Internals;
  if (!internals.Framebuffer || !internals.DepthTexture)
  {
    return {};
  }
  const int w = internals.Size[0];
  const int h = internals.Size[1];
  std::vector<float> data(static_cast<size_t>(w) * h);
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(internals.Framebuffer->GetContext());
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->PushReadFramebufferBinding();
  internals.Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, data.data());
  ostate->PopReadFramebufferBinding();
  return data;
}

//------------------------------------------------------------------------------
double vtkGBufferTargets::GetBytesPerPixel(bool depth) const
{
  const vtkInternals& internals = *this->Internals;
  double bytes = depth && internals.DepthTexture ? DepthBytesPerPixel : 0.0;
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    bytes += internals.Textures[t] ? TargetFormats[t].BytesPerPixel : 0.0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
vtkDeferredStageCost& vtkGBufferTargets::GetCost()
{
  return this->Internals->Cost;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferTargets::GetAllocatedBytes() const
{
  const vtkInternals& internals = *this->Internals;
  const vtkTypeInt64 pixels = static_cast<vtkTypeInt64>(internals.Size[0]) * internals.Size[1];
  vtkTypeInt64 bytes = internals.DepthTexture ? pixels * DepthBytesPerPixel : 0;
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (internals.Textures[t])
    {
      bytes += pixels * TargetFormats[t].BytesPerPixel;
    }
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkGBufferTargets::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  internals.MaxSize[0] = internals.MaxSize[1] = 0;
  if (internals.Framebuffer)
  {
    internals.Framebuffer->ReleaseGraphicsResources(w);
    internals.Framebuffer = nullptr;
  }
  if (internals.DepthTexture)
  {
    internals.DepthTexture->ReleaseGraphicsResources(w);
    internals.DepthTexture = nullptr;
  }
  for (auto& texture : internals.Textures)
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(w);
      texture = nullptr;
    }
  }
  std::fill(internals.Attachment, internals.Attachment + NUMBER_OF_TARGETS, -1);
  internals.NumberOfAttachments = 0;
  internals.AttachmentsValid = false;
  internals.AllocatedChannels = 0;
  internals.LeftOutTargets = 0;
  internals.Size[0] = internals.Size[1] = 0;
}

//------------------------------------------------------------------------------
void vtkGBufferTargets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Internals->Size[0] << " x " << this->Internals->Size[1] << "\n";
  os << indent << "Attachments:";
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (this->Internals->Attachment[t] >= 0)
    {
      os << " " << TargetFormats[t].Name;
    }
    else if (this->Internals->LeftOutTargets & (1 << t))
    {
      os << " (" << TargetFormats[t].Name << " left out)";
    }
  }
  os << "\n" << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}

//------------------------------------------------------------------------------
namespace
{
vtkSmartPointer<vtkFloatArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

//------------------------------------------------------------------------------
bool vtkGBufferTargets::ReadChannel(int channel, int width, int height,
  const double drawnProjection[16], vtkImageData* output, std::string& why)
{
  if (!output || channel < 0 || channel >= vtkGBufferChannels::NUMBER_OF_CHANNELS)
  {
    why = !output ? "no output image given" : "unknown channel " + std::to_string(channel);
    return false;
  }
  vtkOpenGLRenderWindow* renWin = this->GetFramebuffer()
    ? vtkOpenGLRenderWindow::SafeDownCast(this->GetFramebuffer()->GetContext())
    : nullptr;
  if (!renWin || this->GetAttachment(GetFirstTarget(channel)) < 0)
  {
    why = std::string("channel ") + vtkGBufferChannels::GetName(channel) +
      " was not rendered (request it before Render())";
    return false;
  }
  if (width < 1 || height < 1)
  {
    why = "the last frame's G-buffer could not be made";
    return false;
  }
  renWin->MakeCurrent();
  vtkOpenGLClearErrorMacro();
  const int w = width;
  const vtkIdType n = static_cast<vtkIdType>(w) * height;
  output->Initialize();
  output->SetDimensions(w, height, 1);
  vtkPointData* pd = output->GetPointData();
  auto read = [&](int target, int components) { return this->Read(target, components); };

  switch (channel)
  {
    case vtkGBufferChannels::ALBEDO:
    {
      const std::vector<float> diffuse = read(vtkGBufferTargets::DIFFUSE, 4);
      std::vector<float> ambient = read(vtkGBufferTargets::AMBIENT, 4);
      if (ambient.empty()) // left out: zero everywhere
      {
        ambient.assign(diffuse.size(), 0.f);
      }
      auto albedo = NewArray("Albedo", 3, n);
      auto amb = NewArray("Ambient", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        albedo->SetTypedTuple(i, &diffuse[4 * i]);
        amb->SetTypedTuple(i, &ambient[4 * i]);
      }
      pd->SetScalars(albedo);
      pd->AddArray(amb);
      break;
    }
    case vtkGBufferChannels::NORMAL:
    {
      const std::vector<float> encoded = read(vtkGBufferTargets::NORMAL, 2);
      auto normals = NewArray("Normal", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const double e[2] = { encoded[2 * i], encoded[2 * i + 1] };
        double v[3];
        vtkGBufferCodec::DecodeNormal(e, v);
        normals->SetTuple(i, v);
      }
      pd->SetScalars(normals);
      break;
    }
    case vtkGBufferChannels::DEPTH:
    {
      const std::vector<float> viewDepth = read(vtkGBufferTargets::VIEW_DEPTH, 1);
      const std::vector<float> windowDepth = this->ReadDepth();
      auto depthArray = NewArray("Depth", 1, n);
      auto windowArray = NewArray("WindowDepth", 1, n);
      auto positions = NewArray("Position", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const bool covered = windowDepth[i] < 1.f;
        double p[3] = { 0.0, 0.0, 0.0 };
        if (covered)
        {
          vtkGBufferCodec::ReconstructViewPosition(
            drawnProjection, w, height, (i % w) + 0.5, (i / w) + 0.5, viewDepth[i], p);
        }
        depthArray->SetValue(i, covered ? viewDepth[i] : 0.f);
        windowArray->SetValue(i, windowDepth[i]);
        positions->SetTuple(i, p);
      }
      pd->SetScalars(depthArray);
      pd->AddArray(windowArray);
      pd->AddArray(positions);
      break;
    }
    case vtkGBufferChannels::MATERIAL:
    {
      const std::vector<float> material = read(vtkGBufferTargets::MATERIAL, 4);
      auto specular = NewArray("SpecularColor", 3, n);
      auto power = NewArray("SpecularPower", 1, n);
      auto lighting = NewArray("Lighting", 1, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        // C++ twin of the markers of gbIsOccludable() in vtkGBufferCommon.glsl.
        const float a = material[4 * i + 3];
        specular->SetTypedTuple(i, &material[4 * i]);
        power->SetValue(i, a >= 0.f ? a : 0.f);
        lighting->SetValue(i, a >= 0.f ? 1.f : (a > -1.5f ? 0.f : (a > -2.5f ? 2.f : 3.f)));
      }
      pd->SetScalars(specular);
      pd->AddArray(power);
      pd->AddArray(lighting);
      break;
    }
    default:
    {
      const std::vector<float> velocity = read(vtkGBufferTargets::VELOCITY, 2);
      auto array = NewArray("Velocity", 2, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        array->SetTypedTuple(i, &velocity[2 * i]);
      }
      pd->SetScalars(array);
      break;
    }
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferTargets::ReadChannel");
  return true;
}
