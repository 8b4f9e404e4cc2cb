#include "vtkDeferredEyeDomeLighting.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredFrameContext.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferChannels.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkDeferredEyeDomeLightingFS.h"

class vtkDeferredEyeDomeLighting::vtkInternals
{
public:
  vtkDeferredStageCost Cost; // of the last Render()
};

vtkStandardNewMacro(vtkDeferredEyeDomeLighting);

//------------------------------------------------------------------------------
vtkDeferredEyeDomeLighting::vtkDeferredEyeDomeLighting()
  : Strength(20.0)
  , Radius(2.0)
  , Internals(new vtkInternals)
{
  this->SetStageName("Eye-dome lighting");
  this->ReadChannel(vtkGBufferChannels::DEPTH);
}

//------------------------------------------------------------------------------
vtkDeferredEyeDomeLighting::~vtkDeferredEyeDomeLighting() = default;

//------------------------------------------------------------------------------
void vtkDeferredEyeDomeLighting::SetStrength(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "Strength", this->Strength, value, 0.0, 1e6);
}

//------------------------------------------------------------------------------
void vtkDeferredEyeDomeLighting::SetRadius(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "Radius", this->Radius, value, 0.5, 64.0);
}

//------------------------------------------------------------------------------
std::string vtkDeferredEyeDomeLighting::GetLeftOutReason(vtkDeferredFrameContext* context)
{
  return context->GetNumberOfGBufferDraws() > 0 ? std::string()
                                                : "nothing drawn into the G-buffer to shade";
}

//------------------------------------------------------------------------------
bool vtkDeferredEyeDomeLighting::Render(vtkDeferredFrameContext* context)
{
  vtkOpenGLClearErrorMacro();
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkOpenGLRenderWindow* renWin = context->GetRenderWindow();
  int viewport[4];
  context->GetViewport(viewport);
  vtkTextureObject* viewDepth = context->GetChannelTexture(vtkGBufferChannels::DEPTH);
  vtkTextureObject* depth = context->GetDepthTexture();
  if (!renWin || !viewDepth || !depth || static_cast<int>(viewDepth->GetWidth()) != viewport[2] ||
    static_cast<int>(viewDepth->GetHeight()) != viewport[3] || viewport[2] < 1 || viewport[3] < 1)
  {
    return false;
  }
  vtkShaderProgram* program = context->ReadyQuad(vtkDeferredEyeDomeLightingFS);
  if (!program)
  {
    return false;
  }
  depth->Activate();
  viewDepth->Activate();
  program->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  program->SetUniformi("gbViewDepthTexture", viewDepth->GetTextureUnit());
  const float size[2] = { static_cast<float>(viewport[2]), static_cast<float>(viewport[3]) };
  program->SetUniform2f("gbSize", size);
  program->SetUniformf("radius", static_cast<float>(this->Radius));
  program->SetUniformf("strength", static_cast<float>(this->Strength));
  program->SetUniformf("depthOffset", 2e-6f);
  // The frame's colour times the shade, where the frame shows the
  // G-buffer's surface or background; alpha as black of coverage
  // 1 - shade laid over it (a transparent background gets the rim too).
  context->RenderQuadOverFrame(GL_ZERO, GL_SRC_COLOR, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  viewDepth->Deactivate();
  depth->Deactivate();
  // One pass: the depths read, the target's colour and depth read (blend,
  // test) and its colour written.
  const double pixels = static_cast<double>(viewport[2]) * viewport[3];
  internals.Cost.AddPass(pixels, { depth, viewDepth }, {},
    vtkDeferredStageCost::DrawTargetBytes(true), vtkDeferredStageCost::DrawTargetBytes());
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredEyeDomeLighting::Render");
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredEyeDomeLighting::GetStageCost(double cost[3])
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkDeferredEyeDomeLighting::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
}
