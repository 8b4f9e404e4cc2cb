#include "vtkGBufferFromDepth.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferTargets.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferFromDepthFS.h"

#include <string>

class vtkGBufferFromDepth::vtkInternals
{
public:
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string QuadOutputs; // what the quad writes, for the attachments it was built for
};

vtkStandardNewMacro(vtkGBufferFromDepth);

//------------------------------------------------------------------------------
vtkGBufferFromDepth::vtkGBufferFromDepth()
  : Internals(new vtkInternals)
{
}

vtkGBufferFromDepth::~vtkGBufferFromDepth() = default;

//------------------------------------------------------------------------------
bool vtkGBufferFromDepth::Render(vtkOpenGLRenderWindow* renWin, vtkTextureObject* windowDepth,
  vtkGBufferTargets* targets, vtkMatrix4x4* drawnProjection, vtkMatrix4x4* projection,
  vtkMatrix4x4* viewToLastClip)
{
  vtkInternals& internals = *this->Internals;
  vtkOpenGLState* ostate = renWin->GetState();
  vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  ostate->vtkglDepthMask(GL_TRUE);
  targets->Clear();
  // What each target gets, attachment by attachment; albedo stays cleared.
  using Targets = vtkGBufferTargets;
  const std::string outputs = targets->GetOutputAssignments({
    { Targets::NORMAL, "vec4(gbEncodeNormal(normal), 0.0, 1.0)" },
    { Targets::VIEW_DEPTH, "vec4(viewDepth, 0.0, 0.0, 1.0)" },
    { Targets::MATERIAL, "vec4(0.0, 0.0, 0.0, 0.0)" }, // lit, no specular
    { Targets::VELOCITY, "vec4(velocity, 0.0, 1.0)" },
  });
  if (internals.Quad && internals.QuadOutputs != outputs)
  {
    internals.Quad.reset(); // the shader cache keeps the other layout's program
  }
  std::string fs; // the source is needed only to build the program
  if (!internals.Quad)
  {
    fs = vtkGBufferFromDepthFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferFromDepth::Impl", outputs);
    internals.QuadOutputs = outputs;
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.Quad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the G-buffer-from-depth shader.");
    return false;
  }
  ostate->vtkglViewport(
    0, 0, static_cast<int>(windowDepth->GetWidth()), static_cast<int>(windowDepth->GetHeight()));
  targets->GetFramebuffer()->ActivateDrawBuffers(targets->GetNumberOfAttachments());
  windowDepth->Activate();
  program->SetUniformi("windowDepth", windowDepth->GetTextureUnit());
  vtkDeferredPassUtilities::SetProjectionRows(program, drawnProjection, { 0, 1, 2, 3 });
  vtkDeferredPassUtilities::SetMatrixUniform(program, "viewToClip", projection);
  vtkDeferredPassUtilities::SetMatrixUniform(program, "viewToLastClip", viewToLastClip);
  vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.Quad.get());
  targets->GetCost().AddPass(
    static_cast<double>(windowDepth->GetWidth()) * windowDepth->GetHeight(), { windowDepth }, {},
    0.0, targets->GetBytesPerPixel());
  windowDepth->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferFromDepth::Render");
  return true;
}

//------------------------------------------------------------------------------
void vtkGBufferFromDepth::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Internals->Quad)
  {
    this->Internals->Quad->ReleaseGraphicsResources(w);
    this->Internals->Quad.reset();
  }
}

//------------------------------------------------------------------------------
void vtkGBufferFromDepth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
