#include "vtkMotionBlurSubFrames.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include "vtkMotionBlurSubFramesFS.h"

class vtkMotionBlurSubFrames::vtkInternals
{
public:
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Copy;   // this render's picture
  vtkSmartPointer<vtkTextureObject> Sum;    // of the subframes so far
  vtkSmartPointer<vtkTextureObject> Output; // the last average
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Pending = 0;
  bool HaveOutput = false;
};

vtkStandardNewMacro(vtkMotionBlurSubFrames);

//------------------------------------------------------------------------------
vtkMotionBlurSubFrames::vtkMotionBlurSubFrames()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkMotionBlurSubFrames::~vtkMotionBlurSubFrames() = default;

//------------------------------------------------------------------------------
bool vtkMotionBlurSubFrames::Accumulate(
  const vtkRenderState* s, int subFrames, vtkDeferredStageCost* cost)
{
  vtkDeferredStageCost unused;
  cost = cost ? cost : &unused;
  vtkInternals& internals = *this->Internals;
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  const int w = viewport[2];
  const int h = viewport[3];
  if (!renWin || w < 1 || h < 1 || subFrames < 2)
  {
    return true;
  }
  using vtkDeferredPassUtilities::ReserveTarget;
  for (auto* texture : { &internals.Copy, &internals.Sum, &internals.Output })
  {
    const bool resized = *texture &&
      (static_cast<int>((*texture)->GetWidth()) != w ||
        static_cast<int>((*texture)->GetHeight()) != h);
    ReserveTarget(*texture, renWin, w, h, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
    if (resized)
    {
      this->Restart(); // a new size: the sum so far is of other pixels
      internals.HaveOutput = false;
    }
  }
  if (!internals.Framebuffer)
  {
    internals.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.Framebuffer->SetContext(renWin);
  }
  std::string fs; // the source is needed only to build the program
  if (!internals.Quad)
  {
    fs = vtkMotionBlurSubFramesFS;
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.Quad, renWin, fs);
  if (!program)
  {
    vtkErrorMacro("Could not build the subframe shader.");
    return true;
  }

  vtkOpenGLState* ostate = renWin->GetState();
  const vtkDeferredPassUtilities::DrawTarget target =
    vtkDeferredPassUtilities::GetDrawTarget(ostate);
  vtkOpenGLFramebufferObject* fbo = internals.Framebuffer;
  // Draw `source` x `scale` into the bound framebuffer's (x, y, w, h),
  // which is `written` (nullptr: the target) and read too with `blend`.
  const double pixels = static_cast<double>(w) * h;
  const double targetBytes = vtkDeferredStageCost::DrawTargetBytes();
  auto draw =
    [&](vtkTextureObject* source, float scale, int x, int y, vtkTextureObject* written, bool blend)
  {
    cost->AddPass(
      pixels, { source, blend ? written : nullptr }, { written }, 0.0, written ? 0.0 : targetBytes);
    ostate->vtkglViewport(x, y, w, h);
    source->Activate();
    program->SetUniformi("source", source->GetTextureUnit());
    program->SetUniformf("scale", scale);
    internals.Quad->Render();
    source->Deactivate();
  };

  bool completed = false;
  {
    vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate); // depth, blend, scissor off
    vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
    ostate->PushFramebufferBindings();
    // This render's picture.
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->AddColorAttachment(0, internals.Copy);
    fbo->ActivateDrawBuffers(1);
    vtkDeferredPassUtilities::CopyTargetColor(ostate, target, viewport);
    cost->AddPass(pixels, {}, { internals.Copy }, targetBytes);
    // Into the sum.
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->AddColorAttachment(0, internals.Sum);
    fbo->ActivateDrawBuffers(1);
    if (internals.Pending == 0)
    {
      draw(internals.Copy, 1.f, 0, 0, internals.Sum, false);
    }
    else
    {
      ostate->vtkglEnable(GL_BLEND);
      ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      draw(internals.Copy, 1.f, 0, 0, internals.Sum, true);
      ostate->vtkglDisable(GL_BLEND);
    }
    ++internals.Pending;
    if (internals.Pending >= subFrames)
    {
      fbo->AddColorAttachment(0, internals.Output);
      fbo->ActivateDrawBuffers(1);
      draw(
        internals.Sum, 1.f / static_cast<float>(internals.Pending), 0, 0, internals.Output, false);
      internals.Pending = 0;
      internals.HaveOutput = true;
      completed = true;
    }
    fbo->RemoveColorAttachments(1);
    ostate->PopFramebufferBindings();
  }
  if (internals.HaveOutput)
  {
    // The frame shows the last output frame (this one's, if it completed).
    vtkDeferredPassUtilities::ScopedOwnTargetState saved(ostate);
    draw(internals.Output, 1.f, viewport[0], viewport[1], nullptr, false);
  }
  vtkOpenGLCheckErrorMacro("failed after vtkMotionBlurSubFrames::Accumulate");
  return completed;
}

//------------------------------------------------------------------------------
int vtkMotionBlurSubFrames::GetNumberOfPendingSubFrames() const
{
  return this->Internals->Pending;
}

//------------------------------------------------------------------------------
void vtkMotionBlurSubFrames::Restart()
{
  this->Internals->Pending = 0;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkMotionBlurSubFrames::GetAllocatedBytes() const
{
  const vtkInternals& internals = *this->Internals;
  return vtkDeferredPassUtilities::TextureBytes(internals.Copy) +
    vtkDeferredPassUtilities::TextureBytes(internals.Sum) +
    vtkDeferredPassUtilities::TextureBytes(internals.Output);
}

//------------------------------------------------------------------------------
void vtkMotionBlurSubFrames::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  for (auto* texture : { &internals.Copy, &internals.Sum, &internals.Output })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      *texture = nullptr;
    }
  }
  if (internals.Framebuffer)
  {
    internals.Framebuffer->ReleaseGraphicsResources(w);
    internals.Framebuffer = nullptr;
  }
  if (internals.Quad)
  {
    internals.Quad->ReleaseGraphicsResources(w);
    internals.Quad.reset();
  }
  internals.Pending = 0;
  internals.HaveOutput = false;
}

//------------------------------------------------------------------------------
void vtkMotionBlurSubFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PendingSubFrames: " << this->Internals->Pending << "\n";
  os << indent << "AllocatedBytes: " << this->GetAllocatedBytes() << "\n";
}
