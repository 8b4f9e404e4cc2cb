#include "vtkGBufferForwardDepth.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkGBufferTargets.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferForwardDepthFS.h"

#include <string>
#include <vector>

class vtkGBufferForwardDepth::vtkInternals
{
public:
  vtkSmartPointer<vtkTextureObject> Depth[2]; // before and after the forward props
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string QuadOutputs; // what the quad writes, for the attachments it was built for
  vtkNew<vtkOpaquePass> OpaquePass;

  void ReserveDepth(int k, vtkOpenGLRenderWindow* renWin, int width, int height)
  {
    vtkSmartPointer<vtkTextureObject>& texture = this->Depth[k];
    if (!texture)
    {
      texture = vtkDeferredPassUtilities::NewNearestTexture(renWin);
      texture->AllocateDepth(width, height, vtkTextureObject::Float32);
    }
    else if (static_cast<int>(texture->GetWidth()) != width ||
      static_cast<int>(texture->GetHeight()) != height)
    {
      texture->Resize(width, height);
    }
  }
};

vtkStandardNewMacro(vtkGBufferForwardDepth);

//------------------------------------------------------------------------------
vtkGBufferForwardDepth::vtkGBufferForwardDepth()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGBufferForwardDepth::~vtkGBufferForwardDepth() = default;

//------------------------------------------------------------------------------
int vtkGBufferForwardDepth::Render(const vtkRenderState* s, vtkPropCollection* props,
  vtkGBufferTargets* targets, vtkMatrix4x4* projection)
{
  // Volumes have no opaque geometry to speak of; 2D props are overlays.
  std::vector<vtkProp*> solid;
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (vtkProp3D::SafeDownCast(prop) && !prop->IsA("vtkVolume") && prop->HasOpaqueGeometry())
    {
      solid.push_back(prop);
    }
  }
  vtkOpenGLFramebufferObject* fbo = targets->GetFramebuffer();
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (solid.empty() || !fbo || !renWin)
  {
    if (renWin)
    {
      this->ReleaseGraphicsResources(renWin); // kept from first to last use only
    }
    return 0;
  }
  vtkInternals& internals = *this->Internals;
  int width = 0, height = 0;
  fbo->GetLastSize(width, height);
  internals.ReserveDepth(0, renWin, width, height);
  internals.ReserveDepth(1, renWin, width, height);
  vtkOpenGLState* ostate = renWin->GetState();
  fbo->Bind(GL_FRAMEBUFFER);
  vtkDeferredPassUtilities::CopyReadDepth(internals.Depth[0], width, height);
  const double pixels = static_cast<double>(width) * height;
  vtkDeferredStageCost& cost = targets->GetCost();
  cost.AddPass(pixels, { targets->GetDepthTexture() }, { internals.Depth[0] });

  // Depth only, with VTK's own shaders.
  vtkRenderState state(s->GetRenderer());
  state.SetPropArrayAndCount(solid.data(), static_cast<int>(solid.size()));
  state.SetFrameBuffer(fbo);
  {
    vtkOpenGLState::ScopedglColorMask savedMask(ostate);
    ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    internals.OpaquePass->Render(&state);
  }
  fbo->Bind(GL_READ_FRAMEBUFFER); // (VTK's passes may have bound another)
  vtkDeferredPassUtilities::CopyReadDepth(internals.Depth[1], width, height);
  cost.AddPass(pixels, { targets->GetDepthTexture() }, { internals.Depth[1] });

  // What the forward props' pixels hold, attachment by attachment.
  using Targets = vtkGBufferTargets;
  const std::string outputs = targets->GetOutputAssignments({
    { Targets::DIFFUSE, "vec4(0.0, 0.0, 0.0, 1.0)" },
    { Targets::AMBIENT, "vec4(0.0, 0.0, 0.0, 1.0)" },
    { Targets::NORMAL, "vec4(0.5, 0.5, 0.0, 1.0)" }, // encodes (0,0,1)
    { Targets::VIEW_DEPTH, "vec4(viewDepth, 0.0, 0.0, 1.0)" },
    { Targets::MATERIAL, "vec4(0.0, 0.0, 0.0, -3.0)" },
    { Targets::VELOCITY, "vec4(0.0, 0.0, 0.0, 1.0)" },
  });
  if (internals.Quad && internals.QuadOutputs != outputs)
  {
    internals.Quad.reset(); // the shader cache keeps the other layout's program
  }
  std::string fs; // the source is needed only to build the program
  if (!internals.Quad)
  {
    fs = vtkGBufferForwardDepthFS;
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferForward::Impl", outputs);
    internals.QuadOutputs = outputs;
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.Quad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the forward depth shader.");
    return internals.OpaquePass->GetNumberOfRenderedProps();
  }
  vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate);
  ostate->vtkglViewport(0, 0, width, height);
  fbo->ActivateDrawBuffers(targets->GetNumberOfAttachments());
  internals.Depth[0]->Activate();
  internals.Depth[1]->Activate();
  program->SetUniformi("depthBefore", internals.Depth[0]->GetTextureUnit());
  program->SetUniformi("depthAfter", internals.Depth[1]->GetTextureUnit());
  vtkDeferredPassUtilities::SetProjectionRows(program, projection, { 2, 3 });
  internals.Quad->Render();
  cost.AddPass(
    pixels, { internals.Depth[0], internals.Depth[1] }, {}, 0.0, targets->GetBytesPerPixel(false));
  internals.Depth[1]->Deactivate();
  internals.Depth[0]->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after vtkGBufferForwardDepth::Render");
  return internals.OpaquePass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkGBufferForwardDepth::GetAllocatedBytes() const
{
  return vtkDeferredPassUtilities::TextureBytes(this->Internals->Depth[0]) +
    vtkDeferredPassUtilities::TextureBytes(this->Internals->Depth[1]);
}

//------------------------------------------------------------------------------
void vtkGBufferForwardDepth::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  for (vtkSmartPointer<vtkTextureObject>& texture : internals.Depth)
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(w);
      texture = nullptr;
    }
  }
  if (internals.Quad)
  {
    internals.Quad->ReleaseGraphicsResources(w);
    internals.Quad.reset();
  }
  internals.OpaquePass->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkGBufferForwardDepth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}
