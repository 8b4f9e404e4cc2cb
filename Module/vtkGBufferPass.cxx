#include "vtkGBufferPass.h"

#include "vtkDeferredPassUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLightsPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLCamera.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOverlayPass.h"
#include "vtkPointData.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferDisplayFS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

namespace
{
// Physical render targets. A logical channel owns one or two of them.
enum Target
{
  TARGET_DIFFUSE = 0,
  TARGET_AMBIENT,
  TARGET_NORMAL,
  TARGET_VIEW_DEPTH,
  TARGET_MATERIAL,
  TARGET_VELOCITY,
  NUMBER_OF_TARGETS
};

struct TargetFormat
{
  int Channel;
  const char* Name;
  unsigned int InternalFormat;
  unsigned int Format;
  unsigned int DataType;
  int Components;
  int VTKType;
  std::array<float, 4> Clear;
};

// Diffuse and ambient colours are coefficients (at most 1) times colours in
// [0,1], so RGBA16 unorm holds them: exactly for VTK's 8-bit colours
// (n/255 = 257n/65535), within 1/65535 for property colours such as 0.7
// (8 bits would round those by half a step, visible as 1/255 differences
// from VTK's picture on a quarter of the pixels). Specular power exceeds 1,
// hence RGBA16F for the material (RGBA: RGB16F is not required to be
// colour-renderable).
const TargetFormat TargetFormats[NUMBER_OF_TARGETS] = {
  { vtkGBufferPass::ALBEDO, "diffuse", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 4,
    VTK_UNSIGNED_SHORT, { { 0.f, 0.f, 0.f, 0.f } } },
  { vtkGBufferPass::ALBEDO, "ambient", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 4,
    VTK_UNSIGNED_SHORT, { { 0.f, 0.f, 0.f, 0.f } } },
  // (0.5, 0.5) decodes to (0,0,1): background and unlit fragments face the camera.
  { vtkGBufferPass::NORMAL, "normal", GL_RG16, GL_RG, GL_UNSIGNED_SHORT, 2, VTK_UNSIGNED_SHORT,
    { { 0.5f, 0.5f, 0.f, 0.f } } },
  { vtkGBufferPass::DEPTH, "viewDepth", GL_R32F, GL_RED, GL_FLOAT, 1, VTK_FLOAT,
    { { 0.f, 0.f, 0.f, 0.f } } },
  { vtkGBufferPass::MATERIAL, "material", GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT,
    { { 0.f, 0.f, 0.f, -1.f } } },
  { vtkGBufferPass::VELOCITY, "velocity", GL_RG32F, GL_RG, GL_FLOAT, 2, VTK_FLOAT,
    { { 0.f, 0.f, 0.f, 0.f } } },
};

const char* const ChannelNames[vtkGBufferPass::NUMBER_OF_CHANNELS] = { "Albedo", "Normal",
  "Depth", "Material", "Velocity" };

using Matrix = std::array<double, 16>; // row-major

Matrix ToArray(vtkMatrix4x4* m)
{
  Matrix a;
  std::copy(m->GetData(), m->GetData() + 16, a.begin());
  return a;
}

Matrix Transposed(const Matrix& m)
{
  Matrix t;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      t[i * 4 + j] = m[j * 4 + i];
    }
  }
  return t;
}

Matrix Multiply(const Matrix& a, const Matrix& b)
{
  Matrix c;
  vtkMatrix4x4::Multiply4x4(a.data(), b.data(), c.data());
  return c;
}

Matrix Inverted(const Matrix& m)
{
  Matrix inv;
  vtkMatrix4x4::Invert(m.data(), inv.data());
  return inv;
}

Matrix Identity()
{
  Matrix m{};
  m[0] = m[5] = m[10] = m[15] = 1.0;
  return m;
}

// One prop of the velocity tracker.
struct TrackedProp
{
  vtkWeakPointer<vtkProp> Prop;
  Matrix Model;           // model matrix when last drawn
  vtkTypeUInt64 Frame = 0; // frame in which Model was recorded
  bool HasPrevious = false;
  Matrix PreviousModel;
  std::array<float, 16> PrevVCToClip; // for this frame, GL column-major
  bool Moving = false;                 // moved on screen since last frame
  bool TopLevel = false; // one of the render state's props (else a part, an LOD's own actor)
};

// The very view and projection matrices VTK's mappers use (row-major; VTK
// hands them transposed for GL).
void CameraMatrices(vtkRenderer* ren, Matrix& view, Matrix& projection)
{
  vtkOpenGLCamera* camera = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  vtkMatrix4x4* wcvc = nullptr;
  vtkMatrix3x3* normalMatrix = nullptr;
  vtkMatrix4x4* vcdc = nullptr;
  vtkMatrix4x4* wcdc = nullptr;
  camera->GetKeyMatrices(ren, wcvc, normalMatrix, vcdc, wcdc);
  view = Transposed(ToArray(wcvc));
  projection = Transposed(ToArray(vcdc));
}

void InsertBeforeMain(std::string& source, const std::string& declarations)
{
  const std::string::size_type pos = source.find("void main()");
  if (pos != std::string::npos)
  {
    source.insert(pos, declarations + "\n");
  }
}

bool Contains(const std::string& source, const char* token)
{
  return source.find(token) != std::string::npos;
}
}

class vtkGBufferPass::vtkInternals
{
public:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> DepthTexture;
  vtkSmartPointer<vtkTextureObject> Textures[NUMBER_OF_TARGETS];
  int Attachment[NUMBER_OF_TARGETS]; // colour attachment of each target, -1 if none
  int NumberOfAttachments = 0;
  bool AttachmentsValid = false; // the framebuffer holds the current textures

  std::unique_ptr<vtkOpenGLQuadHelper> DisplayQuad;

  vtkSmartPointer<vtkSequencePass> DefaultGeometryPass;
  vtkSmartPointer<vtkOpaquePass> ForwardOpaquePass;
  vtkSmartPointer<vtkTranslucentPass> TranslucentPass;
  vtkSmartPointer<vtkOrderIndependentTranslucentPass> BlendedTranslucentPass;
  vtkSmartPointer<vtkDualDepthPeelingPass> DepthPeelingPass;
  vtkSmartPointer<vtkVolumetricPass> VolumetricPass;
  vtkSmartPointer<vtkOverlayPass> OverlayPass;

  Matrix View = Identity();
  Matrix Projection = Identity();
  Matrix PreviousView = Identity();
  Matrix PreviousProjection = Identity();
  Matrix InverseView = Identity();
  bool HasPreviousCamera = false;
  bool CameraMoved = false;
  double ClippingRange[2] = { 0.0, 1.0 };

  std::unordered_map<vtkProp*, TrackedProp> Tracker;
  std::vector<vtkProp*> HeldPropArray;    // drawn into the G-buffer this frame
  std::vector<vtkProp*> ForwardPropArray; // left to VTK's forward path
  vtkSmartPointer<vtkPropCollection> ForwardProps;
  bool WarnedEmptyViewport = false;

  vtkInternals()
  {
    std::fill(this->Attachment, this->Attachment + NUMBER_OF_TARGETS, -1);
    auto lights = vtkSmartPointer<vtkLightsPass>::New();
    auto opaque = vtkSmartPointer<vtkOpaquePass>::New();
    auto passes = vtkSmartPointer<vtkRenderPassCollection>::New();
    passes->AddItem(lights);
    passes->AddItem(opaque);
    this->DefaultGeometryPass = vtkSmartPointer<vtkSequencePass>::New();
    this->DefaultGeometryPass->SetPasses(passes);
    this->ForwardOpaquePass = vtkSmartPointer<vtkOpaquePass>::New();
    this->ForwardProps = vtkSmartPointer<vtkPropCollection>::New();
    this->TranslucentPass = vtkSmartPointer<vtkTranslucentPass>::New();
    this->VolumetricPass = vtkSmartPointer<vtkVolumetricPass>::New();
    this->OverlayPass = vtkSmartPointer<vtkOverlayPass>::New();
  }

  TrackedProp& Track(vtkProp* prop, vtkTypeUInt64 frame, bool& motion);
};

// Look up (or enter) a prop at its first draw of a frame and compute the
// matrix that takes this frame's view coordinates to last frame's clip
// coordinates: prevProj * prevView * prevModel * inv(model) * inv(view).
// Composed in double, so huge world coordinates cancel before the cast to float.
TrackedProp& vtkGBufferPass::vtkInternals::Track(
  vtkProp* prop, vtkTypeUInt64 frame, bool& motion)
{
  TrackedProp& entry = this->Tracker[prop];
  if (entry.Frame == frame && entry.Prop == prop)
  {
    return entry; // already drawn this frame (several draw calls per prop)
  }
  // Seen in the frame just before, by this very object (not a new prop that
  // reuses the address of a deleted one): it has a previous matrix.
  const bool continuing = entry.Prop == prop && entry.Frame + 1 == frame;
  vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop);
  const Matrix model = prop3D ? ToArray(prop3D->GetMatrix()) : Identity();
  entry.HasPrevious = continuing && this->HasPreviousCamera;
  entry.PreviousModel = continuing ? entry.Model : model;
  entry.Model = model;
  if (entry.Prop != prop)
  {
    entry.TopLevel = false;
  }
  entry.Prop = prop;
  entry.Frame = frame;

  Matrix prevVCToClip = this->Projection; // a first frame has zero velocity
  entry.Moving = false;
  if (entry.HasPrevious)
  {
    if (entry.PreviousModel != model)
    {
      motion = true;
    }
    if (entry.PreviousModel != model || this->CameraMoved)
    {
      const Matrix previousModelView = Multiply(this->PreviousView, entry.PreviousModel);
      const Matrix viewToModel = Multiply(Inverted(model), this->InverseView);
      prevVCToClip =
        Multiply(this->PreviousProjection, Multiply(previousModelView, viewToModel));
      entry.Moving = prevVCToClip != this->Projection;
    }
  }
  const Matrix gl = Transposed(prevVCToClip);
  std::transform(gl.begin(), gl.end(), entry.PrevVCToClip.begin(),
    [](double v) { return static_cast<float>(v); });
  return entry;
}

vtkStandardNewMacro(vtkGBufferPass);

//------------------------------------------------------------------------------
vtkGBufferPass::vtkGBufferPass()
  : DelegatePass(nullptr)
  , Channels(1 << ALBEDO)
  , AllocatedChannels(0)
  , DisplayChannel(ALBEDO)
  , VelocityDisplayScale(16.0)
  , DisplayEnabled(true)
  , MotionDetected(false)
  , FrameCount(0)
  , NumberOfGBufferDraws(0)
  , Size{ 0, 0 }
  , Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferPass::~vtkGBufferPass()
{
  this->SetDelegatePass(nullptr);
  if (this->Internals->Framebuffer || this->Internals->DisplayQuad)
  {
    vtkErrorMacro("ReleaseGraphicsResources() was not called before destruction.");
  }
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetChannelBit(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkGenericWarningMacro("vtkGBufferPass: unknown channel " << channel << " (valid: 0 to "
                                                              << NUMBER_OF_CHANNELS - 1 << ").");
    return 0;
  }
  return 1 << channel;
}

//------------------------------------------------------------------------------
const char* vtkGBufferPass::GetChannelName(int channel)
{
  return (channel >= 0 && channel < NUMBER_OF_CHANNELS) ? ChannelNames[channel] : "Unknown";
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetChannels(int mask)
{
  const int valid = (1 << NUMBER_OF_CHANNELS) - 1;
  if (mask & ~valid)
  {
    vtkWarningMacro("SetChannels: dropping unknown channel bits 0x" << std::hex << (mask & ~valid)
                                                                    << std::dec << ".");
    mask &= valid;
  }
  if (mask != this->Channels)
  {
    this->Channels = mask;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RequestChannel(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("RequestChannel: unknown channel " << channel << ", ignored.");
    return;
  }
  this->SetChannels(this->Channels | (1 << channel));
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::HasChannel(int channel) const
{
  return channel >= 0 && channel < NUMBER_OF_CHANNELS && (this->Channels & (1 << channel));
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetDisplayChannel(int channel)
{
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("SetDisplayChannel: unknown channel " << channel << ", keeping "
                                                          << GetChannelName(this->DisplayChannel)
                                                          << ".");
    return;
  }
  if (channel != this->DisplayChannel)
  {
    this->DisplayChannel = channel;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::SetDelegatePass(vtkRenderPass* delegatePass)
{
  vtkSetObjectBodyMacro(DelegatePass, vtkRenderPass, delegatePass);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::UpdateTargets(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  vtkInternals& internals = *this->Internals;
  int wanted = this->Channels;
  if (this->DisplayEnabled)
  {
    wanted |= 1 << this->DisplayChannel;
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
  }
  else if (static_cast<int>(internals.DepthTexture->GetWidth()) != width ||
    static_cast<int>(internals.DepthTexture->GetHeight()) != height)
  {
    internals.DepthTexture->Resize(width, height);
  }

  bool layoutChanged = wanted != this->AllocatedChannels;
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    const TargetFormat& format = TargetFormats[t];
    vtkSmartPointer<vtkTextureObject>& texture = internals.Textures[t];
    if (!(wanted & (1 << format.Channel)))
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
      layoutChanged = true;
    }
    else if (static_cast<int>(texture->GetWidth()) != width ||
      static_cast<int>(texture->GetHeight()) != height)
    {
      texture->Resize(width, height);
      layoutChanged = true;
    }
  }

  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  fbo->Bind(GL_FRAMEBUFFER);
  if (layoutChanged || !internals.AttachmentsValid)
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
  if (wanted != this->AllocatedChannels)
  {
    // The mapper shaders write one output per attachment: rebuild them.
    this->AllocatedChannels = wanted;
    this->ShaderStageTime.Modified();
  }
  const char* status = nullptr;
  if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(GL_FRAMEBUFFER, status))
  {
    vtkErrorMacro("G-buffer framebuffer is incomplete: " << (status ? status : "?"));
    return false;
  }
  this->Size[0] = width;
  this->Size[1] = height;
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::UpdateCameraMatrices(vtkRenderer* ren)
{
  vtkInternals& internals = *this->Internals;
  Matrix view;
  Matrix projection;
  CameraMatrices(ren, view, projection);

  internals.HasPreviousCamera = this->FrameCount > 1; // counted already
  internals.PreviousView = internals.HasPreviousCamera ? internals.View : view;
  internals.PreviousProjection = internals.HasPreviousCamera ? internals.Projection : projection;
  internals.View = view;
  internals.Projection = projection;
  internals.InverseView = Inverted(view);
  internals.CameraMoved = internals.HasPreviousCamera &&
    (internals.PreviousView != view || internals.PreviousProjection != projection);
  ren->GetActiveCamera()->GetClippingRange(internals.ClippingRange);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PredictMotion(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  if (this->FrameCount == 0)
  {
    return false;
  }
  Matrix view;
  Matrix projection;
  CameraMatrices(s->GetRenderer(), view, projection);
  if (view != internals.View || projection != internals.Projection)
  {
    return true;
  }
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    auto it = internals.Tracker.find(prop);
    vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop);
    if (it != internals.Tracker.end() && it->second.Prop == prop && prop3D &&
      it->second.Frame == this->FrameCount && ToArray(prop3D->GetMatrix()) != it->second.Model)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::MarkStaticFrame()
{
  vtkInternals& internals = *this->Internals;
  if (this->FrameCount == 0)
  {
    return; // nothing tracked yet: the next Render() is a first frame anyway
  }
  ++this->FrameCount;
  internals.PreviousView = internals.View;
  internals.PreviousProjection = internals.Projection;
  internals.CameraMoved = false;
  this->MotionDetected = false;
  for (auto& entry : internals.Tracker)
  {
    if (entry.second.Frame + 1 == this->FrameCount)
    {
      entry.second.Frame = this->FrameCount; // still where it was
    }
  }
}

//------------------------------------------------------------------------------
void vtkGBufferPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->NumberOfGBufferDraws = 0;
  vtkInternals& internals = *this->Internals;

  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkWarningMacro("vtkGBufferPass needs an OpenGL render window; nothing drawn.");
    return;
  }
  vtkOpenGLState* ostate = renWin->GetState();

  int viewport[4];
  vtkGBufferPass::GetRenderViewport(s, viewport);
  const int x = viewport[0];
  const int y = viewport[1];
  const int width = viewport[2];
  const int height = viewport[3];
  if (width < 1 || height < 1)
  {
    if (!internals.WarnedEmptyViewport)
    {
      vtkWarningMacro("Renderer viewport is " << width << "x" << height
                                              << " pixels; the G-buffer pass draws nothing.");
      internals.WarnedEmptyViewport = true;
    }
    return;
  }
  internals.WarnedEmptyViewport = false;

  ++this->FrameCount;
  this->MotionDetected = false;
  this->UpdateCameraMatrices(ren);
  if (internals.CameraMoved)
  {
    this->MotionDetected = true;
  }

  // Every prop of the frame is tracked, whether or not velocity is written
  // this frame: a motion blur pass leaves the velocity channel out on
  // static frames, and the first moving frame after them still needs last
  // frame's matrices (the draws below find their entry already computed).
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    internals.Track(s->GetPropArray()[i], this->FrameCount, this->MotionDetected).TopLevel = true;
  }

  ostate->PushFramebufferBindings();
  if (!this->UpdateTargets(renWin, width, height))
  {
    ostate->PopFramebufferBindings();
    return;
  }

  {
    vtkOpenGLState::ScopedglViewport savedViewport(ostate);
    vtkOpenGLState::ScopedglScissor savedScissor(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
    // Blending would mix packed data (powers, encoded normals) with what
    // lies behind; the G-buffer holds the nearest opaque surface only.
    vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglScissor(0, 0, width, height);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    // Each target has its own neutral value (a plain glClear would put the
    // background colour in every one of them).
    for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
    {
      if (internals.Attachment[t] >= 0)
      {
        glClearBufferfv(GL_COLOR, internals.Attachment[t], TargetFormats[t].Clear.data());
      }
    }
    const float farDepth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &farDepth);

    this->RenderGeometry(s);
  }
  ostate->PopFramebufferBindings();

  // Props not drawn this frame (removed, hidden, deleted) leave the tracker.
  // Without velocity, what the mappers draw is not looked at: the parts of
  // assemblies and the actors LOD props draw (tracked only when drawn with
  // velocity) keep last frame's entry, as on a frame MarkStaticFrame()
  // counts, so the next frame with velocity still finds their matrices.
  const bool velocityWritten = internals.Attachment[TARGET_VELOCITY] >= 0;
  for (auto it = internals.Tracker.begin(); it != internals.Tracker.end();)
  {
    TrackedProp& entry = it->second;
    if (entry.Prop && !velocityWritten && !entry.TopLevel && entry.Frame + 1 == this->FrameCount)
    {
      entry.Frame = this->FrameCount;
    }
    if (entry.Frame != this->FrameCount || !entry.Prop)
    {
      it = internals.Tracker.erase(it);
    }
    else
    {
      ++it;
    }
  }

  if (this->DisplayEnabled)
  {
    this->RenderDisplay(s, x, y);
  }
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::Render");
}

//------------------------------------------------------------------------------
void vtkGBufferPass::GetRenderViewport(const vtkRenderState* s, int viewport[4])
{
  viewport[0] = viewport[1] = viewport[2] = viewport[3] = 0;
  if (s->GetFrameBuffer())
  {
    s->GetFrameBuffer()->GetLastSize(viewport[2], viewport[3]);
  }
  else
  {
    s->GetRenderer()->GetTiledSizeAndOrigin(viewport + 2, viewport + 3, viewport, viewport + 1);
  }
}

//------------------------------------------------------------------------------
int vtkGBufferPass::RenderNonOpaqueProps(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  bool translucent = false;
  for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
  {
    translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
  }
  int rendered = 0;
  if (translucent)
  {
    // As VTK's renderer does: depth peeling if asked for, otherwise its
    // order-independent blending, both against the depth written before.
    vtkRenderPass* pass = nullptr;
    if (ren->GetUseDepthPeeling())
    {
      if (!internals.DepthPeelingPass)
      {
        internals.DepthPeelingPass = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
        internals.DepthPeelingPass->SetTranslucentPass(internals.TranslucentPass);
      }
      internals.DepthPeelingPass->SetMaximumNumberOfPeels(ren->GetMaximumNumberOfPeels());
      internals.DepthPeelingPass->SetOcclusionRatio(ren->GetOcclusionRatio());
      pass = internals.DepthPeelingPass;
    }
    else
    {
      if (!internals.BlendedTranslucentPass)
      {
        internals.BlendedTranslucentPass =
          vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
        internals.BlendedTranslucentPass->SetTranslucentPass(internals.TranslucentPass);
      }
      pass = internals.BlendedTranslucentPass;
    }
    pass->Render(s);
    rendered += pass->GetNumberOfRenderedProps();
  }
  internals.VolumetricPass->Render(s);
  internals.OverlayPass->Render(s);
  rendered += internals.VolumetricPass->GetNumberOfRenderedProps() +
    internals.OverlayPass->GetNumberOfRenderedProps();
  return rendered;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::CanHold(vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (!actor || !actor->GetMapper() || actor->GetProperty()->GetInterpolation() == VTK_PBR)
  {
    return false;
  }
  // Imposter mappers (spheres, sticks) write their own depth and normals
  // with shaders of their own.
  vtkMapper* mapper = actor->GetMapper();
  return vtkOpenGLPolyDataMapper::SafeDownCast(mapper) && !mapper->IsA("vtkOpenGLSphereMapper") &&
    !mapper->IsA("vtkOpenGLStickMapper");
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkGBufferPass::GetForwardProps()
{
  return this->Internals->ForwardProps;
}

//------------------------------------------------------------------------------
int vtkGBufferPass::RenderForwardProps(const vtkRenderState* s)
{
  vtkInternals& internals = *this->Internals;
  if (internals.ForwardPropArray.empty())
  {
    return 0;
  }
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(
    internals.ForwardPropArray.data(), static_cast<int>(internals.ForwardPropArray.size()));
  state.SetFrameBuffer(s->GetFrameBuffer());
  internals.ForwardOpaquePass->Render(&state);
  return internals.ForwardOpaquePass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RenderGeometry(const vtkRenderState* s)
{
  // Props the G-buffer cannot hold keep VTK's forward path (see CanHold()).
  vtkInternals& internals = *this->Internals;
  internals.HeldPropArray.clear();
  internals.ForwardPropArray.clear();
  internals.ForwardProps->RemoveAllItems();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (this->DelegatePass || vtkGBufferPass::CanHold(prop))
    {
      internals.HeldPropArray.push_back(prop);
    }
    else
    {
      internals.ForwardPropArray.push_back(prop);
      if (prop->HasOpaqueGeometry())
      {
        internals.ForwardProps->AddItem(prop);
      }
    }
  }
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(
    internals.HeldPropArray.data(), static_cast<int>(internals.HeldPropArray.size()));
  state.SetFrameBuffer(this->Internals->Framebuffer);
  state.SetRequiredKeys(s->GetRequiredKeys());

  vtkRenderPass* geometryPass =
    this->DelegatePass ? this->DelegatePass : this->Internals->DefaultGeometryPass.Get();
  this->PreRender(&state);
  geometryPass->Render(&state);
  this->PostRender(&state);
  this->NumberOfRenderedProps += geometryPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::RenderDisplay(const vtkRenderState* s, int x, int y)
{
  vtkInternals& internals = *this->Internals;
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();

  const int viewport[4] = { x, y, this->Size[0], this->Size[1] };
  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);

  if (!internals.DisplayQuad)
  {
    std::string fs = vtkGBufferDisplayFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    internals.DisplayQuad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, fs.c_str(), ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(internals.DisplayQuad->Program);
  }
  vtkShaderProgram* program = internals.DisplayQuad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the G-buffer display shader.");
    return;
  }

  // The channel's first target holds what the display shows.
  static const int displayTarget[NUMBER_OF_CHANNELS] = { TARGET_DIFFUSE, TARGET_NORMAL,
    TARGET_VIEW_DEPTH, TARGET_MATERIAL, TARGET_VELOCITY };
  vtkTextureObject* channelTexture = internals.Textures[displayTarget[this->DisplayChannel]];
  internals.DepthTexture->Activate();
  channelTexture->Activate();
  program->SetUniformi("gbDepthTexture", internals.DepthTexture->GetTextureUnit());
  program->SetUniformi("gbChannelTexture", channelTexture->GetTextureUnit());
  program->SetUniformi("gbDisplayMode", this->DisplayChannel);
  const float depthRange[2] = { static_cast<float>(internals.ClippingRange[0]),
    static_cast<float>(internals.ClippingRange[1]) };
  program->SetUniform2f("gbDepthRange", depthRange);
  program->SetUniformf("gbVelocityScale", static_cast<float>(this->VelocityDisplayScale));

  vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.DisplayQuad.get());
  channelTexture->Deactivate();
  internals.DepthTexture->Deactivate();

  // What the G-buffer does not hold is drawn by VTK, depth tested against it.
  this->NumberOfRenderedProps += this->RenderForwardProps(s);
  this->NumberOfRenderedProps += this->RenderNonOpaqueProps(s);
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PreReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader, std::string& fragmentShader, vtkAbstractMapper* mapper,
  vtkProp* vtkNotUsed(prop))
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    return true;
  }
  // Own tags, filled in PostReplaceShaderValues once VTK has written its code:
  // after the position (gl_Position is set), after the lighting (to capture
  // the texture that VTK multiplies in afterwards), and at the very end.
  vtkShaderProgram::Substitute(vertexShader, "//VTK::PositionVC::Impl",
    "//VTK::PositionVC::Impl\n  //VTK::GBuffer::Impl\n", false);
  // A geometry shader (wide lines) must pass our varyings on by itself; its
  // PositionVC tag sits in the per-vertex loop, where `i` indexes the input.
  vtkShaderProgram::Substitute(geometryShader, "//VTK::PositionVC::Impl",
    "//VTK::PositionVC::Impl\n    //VTK::GBuffer::Impl\n", false);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl",
    "//VTK::Light::Impl\n  //VTK::GBufferLight::Impl\n", false);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Coincident::Impl",
    "//VTK::Coincident::Impl\n  //VTK::GBuffer::Impl\n", false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::PostReplaceShaderValues(std::string& vertexShader,
  std::string& geometryShader, std::string& fragmentShader, vtkAbstractMapper* mapper,
  vtkProp* vtkNotUsed(prop))
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    return true;
  }
  const vtkInternals& internals = *this->Internals;
  auto output = [&](int target) -> std::string {
    return "gl_FragData[" + std::to_string(internals.Attachment[target]) + "]";
  };
  const bool wantDepth = internals.Attachment[TARGET_VIEW_DEPTH] >= 0;
  const bool wantVelocity = internals.Attachment[TARGET_VELOCITY] >= 0;

  // Depth and velocity come from the view-space position. Filling the
  // G-buffer is bound by per-fragment and per-triangle work on software
  // rasterizers, so no varying is added when VTK already interpolates that
  // position (lit shaders): last frame's clip position is then computed in
  // the fragment shader, exactly, since it is linear in the view position.
  const bool needPosition = wantDepth || wantVelocity;
  const bool haveVertexVC = Contains(fragmentShader, "vec4 vertexVC = vertexVCVSOutput;");
  std::string fsDecl = vtkGBufferCommon;
  std::string positionVC = "vertexVC.xyz";
  if (needPosition && !haveVertexVC)
  {
    std::string vsDecl = "out vec3 gbVertexVCVSOutput;\n";
    if (!Contains(vertexShader, "uniform mat4 MCVCMatrix"))
    {
      vsDecl += "uniform mat4 MCVCMatrix;\n";
    }
    InsertBeforeMain(vertexShader, vsDecl);
    vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl",
      "gbVertexVCVSOutput = (MCVCMatrix * vertexMC).xyz;\n", false);
    if (!geometryShader.empty())
    {
      InsertBeforeMain(geometryShader, "in vec3 gbVertexVCVSOutput[];\nout vec3 gbVertexVCGSOutput;\n");
      vtkShaderProgram::Substitute(geometryShader, "//VTK::GBuffer::Impl",
        "gbVertexVCGSOutput = gbVertexVCVSOutput[i];\n", false);
    }
    fsDecl += "in vec3 gbVertexVCVSOutput;\n";
    positionVC = "gbVertexVCVSOutput";
  }
  vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl", "", false);
  vtkShaderProgram::Substitute(geometryShader, "//VTK::GBuffer::Impl", "", false);
  if (wantVelocity)
  {
    fsDecl += "uniform mat4 gbPrevVCToClip;\nuniform int gbMoving;\nuniform vec2 gbViewportSize;\n";
  }
  InsertBeforeMain(fragmentShader, fsDecl);

  // What VTK's lighting multiplies by after lighting (the actor texture) is
  // caught by letting the texture code act on white.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBufferLight::Impl",
    "gl_FragData[0] = vec4(1.0, 1.0, 1.0, gl_FragData[0].a);\n", false);

  // VTK declares a normal only when it lights the fragment (light
  // complexity > 0); without one VTK draws ambient + diffuse unlit.
  const bool lit = Contains(fragmentShader, "normalVCVSOutput");
  const bool hasSpecular = Contains(fragmentShader, "specularColor") &&
    Contains(fragmentShader, "specularPower");
  std::string impl = "vec3 gbModulation = gl_FragData[0].rgb;\n";
  if (internals.Attachment[TARGET_DIFFUSE] >= 0)
  {
    impl += "  " + output(TARGET_DIFFUSE) + " = vec4(diffuseColor * gbModulation, opacity);\n";
  }
  if (internals.Attachment[TARGET_AMBIENT] >= 0)
  {
    impl += "  " + output(TARGET_AMBIENT) + " = vec4(ambientColor * gbModulation, 1.0);\n";
  }
  if (internals.Attachment[TARGET_NORMAL] >= 0)
  {
    impl += "  " + output(TARGET_NORMAL) + " = vec4(" +
      (lit ? "gbEncodeNormal(normalVCVSOutput)" : "vec2(0.5, 0.5)") + ", 0.0, 1.0);\n";
  }
  if (wantDepth)
  {
    impl += "  " + output(TARGET_VIEW_DEPTH) + " = vec4(-" + positionVC + ".z, 0.0, 0.0, 1.0);\n";
  }
  if (internals.Attachment[TARGET_MATERIAL] >= 0)
  {
    impl += "  " + output(TARGET_MATERIAL) +
      (lit && hasSpecular ? " = vec4(specularColor * gbModulation, specularPower);\n"
                          : (lit ? " = vec4(0.0, 0.0, 0.0, 1.0);\n"
                                 : " = vec4(0.0, 0.0, 0.0, -1.0);\n"));
  }
  if (wantVelocity)
  {
    // Props that did not move (relative to the camera) skip the work and get
    // exactly zero. A point on last frame's camera plane (w = 0) had no
    // screen position: no velocity rather than infinity.
    impl += "  vec2 gbVelocity = vec2(0.0);\n"
            "  if (gbMoving != 0)\n"
            "  {\n"
            "    vec4 gbPrevClip = gbPrevVCToClip * vec4(" +
      positionVC +
      ", 1.0);\n"
            "    if (abs(gbPrevClip.w) > 1e-30)\n"
            "    {\n"
            "      vec2 gbPrevPixel = (gbPrevClip.xy / gbPrevClip.w * 0.5 + 0.5) * gbViewportSize;\n"
            "      gbVelocity = gl_FragCoord.xy - gbPrevPixel;\n"
            "    }\n"
            "  }\n"
            "  " +
      output(TARGET_VELOCITY) + " = vec4(gbVelocity, 0.0, 1.0);\n";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBuffer::Impl", impl, false);
  return true;
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* vtkNotUsed(VAO))
{
  vtkInternals& internals = *this->Internals;
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    // Mappers whose shaders this pass does not rewrite write one output.
    internals.Framebuffer->ActivateDrawBuffers(1);
    return true;
  }
  internals.Framebuffer->ActivateDrawBuffers(internals.NumberOfAttachments);
  ++this->NumberOfGBufferDraws;
  if (program->IsUniformUsed("gbPrevVCToClip"))
  {
    TrackedProp& entry = internals.Track(prop, this->FrameCount, this->MotionDetected);
    program->SetUniformMatrix4x4("gbPrevVCToClip", entry.PrevVCToClip.data());
    program->SetUniformi("gbMoving", entry.Moving ? 1 : 0);
    const float size[2] = { static_cast<float>(this->Size[0]), static_cast<float>(this->Size[1]) };
    program->SetUniform2f("gbViewportSize", size);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkGBufferPass::GetShaderStageMTime()
{
  return this->ShaderStageTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkGBufferPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  internals.DefaultGeometryPass->ReleaseGraphicsResources(w);
  internals.ForwardOpaquePass->ReleaseGraphicsResources(w);
  internals.TranslucentPass->ReleaseGraphicsResources(w);
  if (internals.BlendedTranslucentPass)
  {
    internals.BlendedTranslucentPass->ReleaseGraphicsResources(w);
  }
  if (internals.DepthPeelingPass)
  {
    internals.DepthPeelingPass->ReleaseGraphicsResources(w);
  }
  internals.VolumetricPass->ReleaseGraphicsResources(w);
  internals.OverlayPass->ReleaseGraphicsResources(w);
  if (internals.DisplayQuad)
  {
    internals.DisplayQuad->ReleaseGraphicsResources(w);
    internals.DisplayQuad.reset();
  }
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
  this->AllocatedChannels = 0;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferPass::GetChannelTexture(int channel, int index)
{
  for (int t = 0; t < NUMBER_OF_TARGETS; ++t)
  {
    if (TargetFormats[t].Channel == channel && index-- == 0)
    {
      return this->Internals->Textures[t];
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkGBufferPass::GetDepthTexture()
{
  return this->Internals->DepthTexture;
}

//------------------------------------------------------------------------------
vtkOpenGLFramebufferObject* vtkGBufferPass::GetFramebuffer()
{
  return this->Internals->Framebuffer;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::ReconstructViewPosition(
  double x, double y, double depth, double position[3]) const
{
  // C++ twin of gbReconstructPositionVC() in vtkGBufferCommon.glsl.
  const Matrix& p = this->Internals->Projection;
  const double ndcX = 2.0 * x / std::max(this->Size[0], 1) - 1.0;
  const double ndcY = 2.0 * y / std::max(this->Size[1], 1) - 1.0;
  const double z = -depth;
  const double w = p[14] * z + p[15];
  const double vy = (ndcY * w - p[6] * z - p[7]) / p[5];
  const double vx = (ndcX * w - p[1] * vy - p[2] * z - p[3]) / p[0];
  position[0] = vx;
  position[1] = vy;
  position[2] = z;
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

// C++ twin of gbDecodeNormal() in vtkGBufferCommon.glsl.
void DecodeNormal(float ex, float ey, float n[3])
{
  const float fx = ex * 2.f - 1.f;
  const float fy = ey * 2.f - 1.f;
  n[0] = fx;
  n[1] = fy;
  n[2] = 1.f - std::abs(fx) - std::abs(fy);
  const float t = std::max(-n[2], 0.f);
  n[0] -= t * (n[0] >= 0.f ? 1.f : -1.f);
  n[1] -= t * (n[1] >= 0.f ? 1.f : -1.f);
  const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int i = 0; i < 3; ++i)
  {
    n[i] /= length;
  }
}
}

bool vtkGBufferPass::ReadChannel(int channel, vtkImageData* output)
{
  if (!output)
  {
    vtkWarningMacro("ReadChannel: no output image given.");
    return false;
  }
  if (channel < 0 || channel >= NUMBER_OF_CHANNELS)
  {
    vtkWarningMacro("ReadChannel: unknown channel " << channel << ".");
    return false;
  }
  vtkInternals& internals = *this->Internals;
  const int firstTarget[NUMBER_OF_CHANNELS] = { TARGET_DIFFUSE, TARGET_NORMAL, TARGET_VIEW_DEPTH,
    TARGET_MATERIAL, TARGET_VELOCITY };
  if (!internals.Framebuffer || internals.Attachment[firstTarget[channel]] < 0)
  {
    vtkWarningMacro("ReadChannel: channel " << GetChannelName(channel)
                                            << " was not rendered (request it before Render()).");
    return false;
  }
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(internals.Framebuffer->GetContext());
  if (!renWin)
  {
    return false;
  }
  renWin->MakeCurrent();
  vtkOpenGLState* ostate = renWin->GetState();

  const int w = this->Size[0];
  const int h = this->Size[1];
  const vtkIdType n = static_cast<vtkIdType>(w) * h;
  output->Initialize();
  output->SetDimensions(w, h, 1);
  vtkPointData* pd = output->GetPointData();

  ostate->PushReadFramebufferBinding();
  internals.Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  auto read = [&](int target, int components) {
    std::vector<float> data(static_cast<size_t>(n) * 4);
    const GLenum formats[5] = { 0, GL_RED, GL_RG, GL_RGB, GL_RGBA };
    internals.Framebuffer->ActivateReadBuffer(internals.Attachment[target]);
    glReadPixels(0, 0, w, h, formats[components], GL_FLOAT, data.data());
    return data;
  };

  switch (channel)
  {
    case ALBEDO:
    {
      const std::vector<float> diffuse = read(TARGET_DIFFUSE, 4);
      const std::vector<float> ambient = read(TARGET_AMBIENT, 4);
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
    case NORMAL:
    {
      const std::vector<float> encoded = read(TARGET_NORMAL, 2);
      auto normals = NewArray("Normal", 3, n);
      float v[3];
      for (vtkIdType i = 0; i < n; ++i)
      {
        DecodeNormal(encoded[2 * i], encoded[2 * i + 1], v);
        normals->SetTypedTuple(i, v);
      }
      pd->SetScalars(normals);
      break;
    }
    case DEPTH:
    {
      const std::vector<float> viewDepth = read(TARGET_VIEW_DEPTH, 1);
      std::vector<float> windowDepth(static_cast<size_t>(n));
      glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, windowDepth.data());
      auto depthArray = NewArray("Depth", 1, n);
      auto windowArray = NewArray("WindowDepth", 1, n);
      auto positions = NewArray("Position", 3, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const bool covered = windowDepth[i] < 1.f;
        double p[3] = { 0.0, 0.0, 0.0 };
        if (covered)
        {
          this->ReconstructViewPosition((i % w) + 0.5, (i / w) + 0.5, viewDepth[i], p);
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
    case MATERIAL:
    {
      const std::vector<float> material = read(TARGET_MATERIAL, 4);
      auto specular = NewArray("SpecularColor", 3, n);
      auto power = NewArray("SpecularPower", 1, n);
      auto lighting = NewArray("Lighting", 1, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const bool lit = material[4 * i + 3] >= 0.f;
        specular->SetTypedTuple(i, &material[4 * i]);
        power->SetValue(i, lit ? material[4 * i + 3] : 0.f);
        lighting->SetValue(i, lit ? 1.f : 0.f);
      }
      pd->SetScalars(specular);
      pd->AddArray(power);
      pd->AddArray(lighting);
      break;
    }
    default:
    {
      const std::vector<float> velocity = read(TARGET_VELOCITY, 2);
      auto array = NewArray("Velocity", 2, n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        array->SetTypedTuple(i, &velocity[2 * i]);
      }
      pd->SetScalars(array);
      break;
    }
  }
  ostate->PopReadFramebufferBinding();
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferPass::ReadChannel");
  return true;
}

//------------------------------------------------------------------------------
namespace
{
void CopyToMatrix(const Matrix& a, vtkMatrix4x4* m)
{
  if (m)
  {
    m->DeepCopy(a.data());
  }
}
}

void vtkGBufferPass::GetViewMatrix(vtkMatrix4x4* m) const
{
  CopyToMatrix(this->Internals->View, m);
}

void vtkGBufferPass::GetProjectionMatrix(vtkMatrix4x4* m) const
{
  CopyToMatrix(this->Internals->Projection, m);
}

void vtkGBufferPass::GetPreviousViewMatrix(vtkMatrix4x4* m) const
{
  CopyToMatrix(this->Internals->PreviousView, m);
}

void vtkGBufferPass::GetPreviousProjectionMatrix(vtkMatrix4x4* m) const
{
  CopyToMatrix(this->Internals->PreviousProjection, m);
}

//------------------------------------------------------------------------------
int vtkGBufferPass::GetNumberOfTrackedProps() const
{
  return static_cast<int>(this->Internals->Tracker.size());
}

//------------------------------------------------------------------------------
bool vtkGBufferPass::IsPropTracked(vtkProp* prop) const
{
  auto it = this->Internals->Tracker.find(prop);
  return it != this->Internals->Tracker.end() && it->second.Prop == prop;
}

//------------------------------------------------------------------------------
void vtkGBufferPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Channels:";
  for (int c = 0; c < NUMBER_OF_CHANNELS; ++c)
  {
    if (this->Channels & (1 << c))
    {
      os << " " << GetChannelName(c);
    }
  }
  os << "\n";
  os << indent << "DisplayChannel: " << GetChannelName(this->DisplayChannel) << "\n";
  os << indent << "DisplayEnabled: " << this->DisplayEnabled << "\n";
  os << indent << "VelocityDisplayScale: " << this->VelocityDisplayScale << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "FrameCount: " << this->FrameCount << "\n";
  os << indent << "MotionDetected: " << this->MotionDetected << "\n";
  os << indent << "NumberOfTrackedProps: " << this->GetNumberOfTrackedProps() << "\n";
  os << indent << "DelegatePass: ";
  if (this->DelegatePass)
  {
    this->DelegatePass->PrintSelf(os, indent.GetNextIndent());
  }
  else
  {
    os << "(none: lights and opaque props)\n";
  }
}
