#include "vtkDeferredFrameContext.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPassUtilities.h"
#include "vtkGBufferChannels.h"
#include "vtkGBufferPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

#include <algorithm>

class vtkDeferredFrameContext::vtkInternals
{
public:
  struct Product
  {
    const void* Value = nullptr;
    std::string Type;
    vtkSmartPointer<vtkObject> Object; // kept alive when set as an object
  };
  std::map<std::string, Product> Products;
  vtkGBufferPass* GBuffer = nullptr;
  vtkOpenGLFramebufferObject* Target = nullptr;
  StateStore* States = nullptr;
  int Viewport[4] = { 0, 0, 0, 0 };
  double Jitter[2] = { 0.0, 0.0 };
  // The running stage: what it declared, and its state's key.
  bool InStage = false;
  std::string Stage;
  int Channels = 0;
  std::vector<std::string> Reads;
  std::vector<std::string> Writes;
  const void* StateKey = nullptr;

  static bool Has(const std::vector<std::string>& names, const char* name)
  {
    return std::find(names.begin(), names.end(), name) != names.end();
  }
};

vtkStandardNewMacro(vtkDeferredFrameContext);

//------------------------------------------------------------------------------
vtkDeferredFrameContext::vtkDeferredFrameContext()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkDeferredFrameContext::~vtkDeferredFrameContext() = default;

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::BeginFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer,
  const int viewport[4], const double jitter[2], vtkOpenGLFramebufferObject* target,
  StateStore* states)
{
  vtkInternals& internals = *this->Internals;
  this->RenderState = s;
  internals.GBuffer = gbuffer;
  std::copy(viewport, viewport + 4, internals.Viewport);
  std::copy(jitter, jitter + 2, internals.Jitter);
  internals.Target = target;
  internals.States = states;
  internals.Products.clear();
  this->EndStage();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::BeginStage(const std::string& name, int channels,
  const std::vector<std::string>& reads, const std::vector<std::string>& writes,
  const void* stateKey)
{
  vtkInternals& internals = *this->Internals;
  internals.InStage = true;
  internals.Stage = name;
  internals.Channels = channels;
  internals.Reads = reads;
  internals.Writes = writes;
  internals.StateKey = stateKey;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::EndStage()
{
  vtkInternals& internals = *this->Internals;
  internals.InStage = false;
  internals.Stage.clear();
  internals.Channels = 0;
  internals.Reads.clear();
  internals.Writes.clear();
  internals.StateKey = nullptr;
}

//------------------------------------------------------------------------------
const char* vtkDeferredFrameContext::GetStageName()
{
  return this->Internals->Stage.c_str();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::ClearProducts()
{
  this->Internals->Products.clear();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::RemoveProduct(const char* name)
{
  this->Internals->Products.erase(name);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkDeferredFrameContext::GetChannelTexture(int channel)
{
  vtkInternals& internals = *this->Internals;
  const int bit = vtkGBufferChannels::GetBit(channel);
  if (internals.InStage && (bit == 0 || !(internals.Channels & bit)))
  {
    vtkErrorMacro(
      "The stage \"" << internals.Stage << "\" reads the G-buffer channel "
                     << vtkGBufferChannels::GetName(channel)
                     << ", which it did not declare (vtkDeferredStage::ReadChannel()).");
    return nullptr;
  }
  return internals.GBuffer && bit ? internals.GBuffer->GetChannelTexture(channel) : nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkDeferredFrameContext::GetDepthTexture()
{
  if (!this->GetChannelTexture(vtkGBufferChannels::DEPTH))
  {
    return nullptr;
  }
  return this->Internals->GBuffer->GetDepthTexture();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::GetProjectionMatrix(vtkMatrix4x4* matrix)
{
  if (this->Internals->GBuffer)
  {
    this->Internals->GBuffer->GetProjectionMatrix(matrix);
  }
  else
  {
    matrix->Identity();
  }
}

//------------------------------------------------------------------------------
const void* vtkDeferredFrameContext::Find(const char* name, const char* type)
{
  vtkInternals& internals = *this->Internals;
  if (!name)
  {
    return nullptr;
  }
  if (internals.InStage && !vtkInternals::Has(internals.Reads, name) &&
    !vtkInternals::Has(internals.Writes, name))
  {
    vtkErrorMacro("The stage \"" << internals.Stage << "\" reads the product \"" << name
                                 << "\", which it did not declare "
                                 << "(vtkDeferredStage::ReadProduct()).");
    return nullptr;
  }
  const auto found = internals.Products.find(name);
  if (found == internals.Products.end())
  {
    return nullptr;
  }
  if (found->second.Type != type)
  {
    vtkErrorMacro("The product \"" << name << "\" is not of the type asked for.");
    return nullptr;
  }
  return found->second.Value;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::Store(
  const char* name, const char* type, const void* value, vtkObject* object)
{
  vtkInternals& internals = *this->Internals;
  if (!name)
  {
    return;
  }
  if (internals.InStage && !vtkInternals::Has(internals.Writes, name))
  {
    vtkErrorMacro("The stage \"" << internals.Stage << "\" writes the product \"" << name
                                 << "\", which it did not declare "
                                 << "(vtkDeferredStage::WriteProduct()).");
    return;
  }
  if (!value)
  {
    internals.Products.erase(name);
    return;
  }
  vtkInternals::Product& product = internals.Products[name];
  product.Value = value;
  product.Type = type;
  product.Object = object;
}

//------------------------------------------------------------------------------
vtkObject* vtkDeferredFrameContext::GetProduct(const char* name)
{
  return static_cast<vtkObject*>(const_cast<void*>(this->Find(name, typeid(vtkObject*).name())));
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::SetProduct(const char* name, vtkObject* value)
{
  this->Store(name, typeid(vtkObject*).name(), value, value);
}

//------------------------------------------------------------------------------
vtkObject* vtkDeferredFrameContext::GetState()
{
  vtkInternals& internals = *this->Internals;
  if (!internals.States || !internals.StateKey)
  {
    return nullptr;
  }
  const auto found = internals.States->find(internals.StateKey);
  return found == internals.States->end() ? nullptr : found->second.Object.GetPointer();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::SetState(vtkObject* state)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.States || !internals.StateKey)
  {
    vtkErrorMacro("SetState() outside a stage's Render(): nothing to keep it for.");
    return;
  }
  (*internals.States)[internals.StateKey].Object = state;
}

//------------------------------------------------------------------------------
vtkRenderer* vtkDeferredFrameContext::GetRenderer()
{
  return this->RenderState ? this->RenderState->GetRenderer() : nullptr;
}

//------------------------------------------------------------------------------
vtkOpenGLRenderWindow* vtkDeferredFrameContext::GetRenderWindow()
{
  vtkRenderer* ren = this->GetRenderer();
  return ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
}

//------------------------------------------------------------------------------
vtkCamera* vtkDeferredFrameContext::GetCamera()
{
  vtkRenderer* ren = this->GetRenderer();
  return ren ? ren->GetActiveCamera() : nullptr;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::GetViewport(int viewport[4])
{
  std::copy(this->Internals->Viewport, this->Internals->Viewport + 4, viewport);
}

int vtkDeferredFrameContext::GetWidth()
{
  return this->Internals->Viewport[2];
}

int vtkDeferredFrameContext::GetHeight()
{
  return this->Internals->Viewport[3];
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::SetJitter(const double jitter[2])
{
  std::copy(jitter, jitter + 2, this->Internals->Jitter);
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::GetJitter(double jitter[2])
{
  std::copy(this->Internals->Jitter, this->Internals->Jitter + 2, jitter);
}

//------------------------------------------------------------------------------
int vtkDeferredFrameContext::GetNumberOfGBufferDraws()
{
  return this->Internals->GBuffer ? this->Internals->GBuffer->GetNumberOfGBufferDraws() : 0;
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::BindTarget()
{
  if (vtkOpenGLFramebufferObject* target = this->Internals->Target)
  {
    target->Bind(GL_FRAMEBUFFER);
    target->ActivateDrawBuffers(1);
  }
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkDeferredFrameContext::ReadyQuad(const char* fragmentShader)
{
  vtkInternals& internals = *this->Internals;
  vtkOpenGLRenderWindow* renWin = this->GetRenderWindow();
  if (!renWin || !fragmentShader || !internals.States || !internals.StateKey)
  {
    vtkErrorMacro("ReadyQuad() outside a stage's Render(), or without a window.");
    return nullptr;
  }
  StageState& state = (*internals.States)[internals.StateKey];
  if (state.Quad && state.QuadSource != fragmentShader)
  {
    state.Quad->ReleaseGraphicsResources(renWin);
    state.Quad.reset();
  }
  if (!state.Quad)
  {
    state.Quad = std::make_shared<vtkOpenGLQuadHelper>(renWin, nullptr, fragmentShader, "");
    state.QuadSource = fragmentShader;
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(state.Quad->Program);
  }
  vtkShaderProgram* program = state.Quad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro(
      "The full-screen program of the stage \"" << internals.Stage << "\" does not compile.");
    return nullptr;
  }
  return program;
}

//------------------------------------------------------------------------------
vtkOpenGLQuadHelper* vtkDeferredFrameContext::GetQuad()
{
  vtkInternals& internals = *this->Internals;
  if (!internals.States || !internals.StateKey)
  {
    return nullptr;
  }
  const auto found = internals.States->find(internals.StateKey);
  return found == internals.States->end() ? nullptr : found->second.Quad.get();
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::RenderQuad(
  unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha, unsigned int dstAlpha)
{
  vtkOpenGLRenderWindow* renWin = this->GetRenderWindow();
  vtkOpenGLQuadHelper* quad = this->GetQuad();
  if (!quad || !renWin)
  {
    vtkErrorMacro("RenderQuad() without a quad: call ReadyQuad() first.");
    return;
  }
  vtkDeferredPassUtilities::RenderBlended(
    renWin, this->Internals->Viewport, quad, srcColor, dstColor, srcAlpha, dstAlpha);
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::RenderQuadOverFrame(
  unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha, unsigned int dstAlpha)
{
  vtkOpenGLRenderWindow* renWin = this->GetRenderWindow();
  vtkOpenGLQuadHelper* quad = this->GetQuad();
  if (!quad || !renWin)
  {
    vtkErrorMacro("RenderQuadOverFrame() without a quad: call ReadyQuad() first.");
    return;
  }
  vtkDeferredPassUtilities::RenderOverFrame(
    renWin, this->Internals->Viewport, quad, srcColor, dstColor, srcAlpha, dstAlpha);
}

//------------------------------------------------------------------------------
namespace
{
// A Blend's factors: colour source and destination, alpha source and destination.
void BlendFactors(int blend, unsigned int factors[4])
{
  const unsigned int table[3][4] = { { GL_ONE, GL_ZERO, GL_ONE, GL_ZERO },
    { GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE },
    { GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE } };
  const int row = blend >= 0 && blend <= 2 ? blend : 0;
  std::copy(table[row], table[row] + 4, factors);
}
}

void vtkDeferredFrameContext::RenderQuad(int blend)
{
  unsigned int f[4];
  BlendFactors(blend, f);
  this->RenderQuad(f[0], f[1], f[2], f[3]);
}

void vtkDeferredFrameContext::RenderQuadOverFrame(int blend)
{
  unsigned int f[4];
  BlendFactors(blend, f);
  this->RenderQuadOverFrame(f[0], f[1], f[2], f[3]);
}

//------------------------------------------------------------------------------
void vtkDeferredFrameContext::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const vtkInternals& internals = *this->Internals;
  os << indent << "Stage: " << internals.Stage << "\n";
  os << indent << "Viewport: " << internals.Viewport[0] << " " << internals.Viewport[1] << " "
     << internals.Viewport[2] << " " << internals.Viewport[3] << "\n";
  os << indent << "Products:";
  for (const auto& product : internals.Products)
  {
    os << " " << product.first;
  }
  os << "\n";
}
