#include "vtkGBufferDisplay.h"

#include "vtkDeferredPassUtilities.h"
#include "vtkGBufferTargets.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferDisplayFS.h"

//------------------------------------------------------------------------------
vtkGBufferDisplay::vtkGBufferDisplay() = default;

//------------------------------------------------------------------------------
vtkGBufferDisplay::~vtkGBufferDisplay() = default;

//------------------------------------------------------------------------------
bool vtkGBufferDisplay::Render(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren,
  const int viewport[4], vtkGBufferTargets* targets, int channel, const double clippingRange[2],
  double velocityScale)
{
  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);
  std::string fs; // the source is needed only to build the program
  if (!this->Quad)
  {
    fs = vtkGBufferDisplayFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(this->Quad, renWin, fs);
  if (!program)
  {
    return false;
  }
  // The channel's first target holds what the display shows.
  vtkTextureObject* channelTexture =
    targets->GetTexture(vtkGBufferTargets::GetFirstTarget(channel));
  vtkTextureObject* depth = targets->GetDepthTexture();
  depth->Activate();
  channelTexture->Activate();
  program->SetUniformi("gbDepthTexture", depth->GetTextureUnit());
  program->SetUniformi("gbChannelTexture", channelTexture->GetTextureUnit());
  program->SetUniformi("gbDisplayMode", channel);
  const float depthRange[2] = { static_cast<float>(clippingRange[0]),
    static_cast<float>(clippingRange[1]) };
  program->SetUniform2f("gbDepthRange", depthRange);
  program->SetUniformf("gbVelocityScale", static_cast<float>(velocityScale));
  vtkDeferredPassUtilities::RenderWithDepth(renWin, this->Quad.get());
  channelTexture->Deactivate();
  depth->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferDisplay::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(w);
    this->Quad.reset();
  }
}
