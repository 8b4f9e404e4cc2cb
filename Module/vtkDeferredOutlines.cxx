#include "vtkDeferredOutlines.h"

#include "vtkCamera.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredFrameContext.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferChannels.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkDeferredOutlinesFS.h"
#include "vtkGBufferCommon.h"

#include <cmath>

class vtkDeferredOutlines::vtkInternals
{
public:
  vtkDeferredStageCost Cost; // of the last Render()
};

vtkStandardNewMacro(vtkDeferredOutlines);

//------------------------------------------------------------------------------
vtkDeferredOutlines::vtkDeferredOutlines()
  : Width(1)
  , Color{ 0.0, 0.0, 0.0 }
  , DepthThreshold(0.02)
  , CreaseAngle(40.0)
  , Internals(new vtkInternals)
{
  this->SetStageName("Outlines");
  this->ReadChannel(vtkGBufferChannels::DEPTH);
  this->ReadChannel(vtkGBufferChannels::NORMAL);
  this->ReadChannel(vtkGBufferChannels::MATERIAL);
}

//------------------------------------------------------------------------------
vtkDeferredOutlines::~vtkDeferredOutlines() = default;

//------------------------------------------------------------------------------
void vtkDeferredOutlines::SetDepthThreshold(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "DepthThreshold", this->DepthThreshold, value, 1e-6, 100.0);
}

//------------------------------------------------------------------------------
void vtkDeferredOutlines::SetCreaseAngle(double value)
{
  vtkDeferredPassUtilities::SetFinite(this, "CreaseAngle", this->CreaseAngle, value, 0.0, 180.0);
}

//------------------------------------------------------------------------------
std::string vtkDeferredOutlines::GetLeftOutReason(vtkDeferredFrameContext* context)
{
  return context->GetNumberOfGBufferDraws() > 0 ? std::string()
                                                : "nothing drawn into the G-buffer to outline";
}

//------------------------------------------------------------------------------
bool vtkDeferredOutlines::Render(vtkDeferredFrameContext* context)
{
  vtkOpenGLClearErrorMacro();
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkOpenGLRenderWindow* renWin = context->GetRenderWindow();
  int viewport[4];
  context->GetViewport(viewport);
  vtkTextureObject* viewDepth = context->GetChannelTexture(vtkGBufferChannels::DEPTH);
  vtkTextureObject* normals = context->GetChannelTexture(vtkGBufferChannels::NORMAL);
  vtkTextureObject* material = context->GetChannelTexture(vtkGBufferChannels::MATERIAL);
  vtkTextureObject* depth = context->GetDepthTexture();
  if (!renWin || !viewDepth || !normals || !material || !depth ||
    static_cast<int>(viewDepth->GetWidth()) != viewport[2] ||
    static_cast<int>(viewDepth->GetHeight()) != viewport[3] || viewport[2] < 1 || viewport[3] < 1)
  {
    return false;
  }
  static const std::string fs = []()
  {
    std::string source = vtkDeferredOutlinesFS;
    vtkShaderProgram::Substitute(source, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    return source;
  }();
  vtkShaderProgram* program = context->ReadyQuad(fs.c_str());
  if (!program)
  {
    return false;
  }
  for (vtkTextureObject* texture : { depth, viewDepth, normals, material })
  {
    texture->Activate();
  }
  program->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  program->SetUniformi("gbViewDepthTexture", viewDepth->GetTextureUnit());
  program->SetUniformi("gbNormalTexture", normals->GetTextureUnit());
  program->SetUniformi("gbMaterialTexture", material->GetTextureUnit());
  const float size[2] = { static_cast<float>(viewport[2]), static_cast<float>(viewport[3]) };
  program->SetUniform2f("gbSize", size);
  program->SetUniformi("width", this->Width);
  program->SetUniformf("depthThreshold", static_cast<float>(this->DepthThreshold));
  program->SetUniformf("creaseCosine",
    this->CreaseAngle >= 180.0 ? -2.f
                               : static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle))));
  program->SetUniformi("parallelProjection", context->GetCamera()->GetParallelProjection());
  const float color[3] = { static_cast<float>(this->Color[0]), static_cast<float>(this->Color[1]),
    static_cast<float>(this->Color[2]) };
  program->SetUniform3f("lineColor", color);
  program->SetUniformf("depthOffset", 2e-6f);
  // The lines replace the frame's colour (opaque), where it shows the
  // G-buffer's surface.
  context->RenderQuadOverFrame(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
  for (vtkTextureObject* texture : { depth, viewDepth, normals, material })
  {
    texture->Deactivate();
  }
  // One pass: depth, view depth, normals and material read (the neighbourhood's
  // fetches hit the same texels), the target's depth read and colour written.
  const double pixels = static_cast<double>(viewport[2]) * viewport[3];
  internals.Cost.AddPass(pixels, { depth, viewDepth, normals, material }, {},
    vtkDeferredStageCost::DrawTargetBytes(true) - vtkDeferredStageCost::DrawTargetBytes(),
    vtkDeferredStageCost::DrawTargetBytes());
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredOutlines::Render");
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredOutlines::GetStageCost(double cost[3])
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkDeferredOutlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2]
     << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
}
