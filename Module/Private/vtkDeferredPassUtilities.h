// vtkDeferredPassUtilities.h: small helpers shared by the full-screen passes
// of vtkDeferred (not installed).
#ifndef vtkDeferredPassUtilities_h
#define vtkDeferredPassUtilities_h

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkLightsPass.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>

namespace vtkDeferredPassUtilities
{
/// Replace the G-buffer (a vtkGBufferPass) a pass holds a reference to.
/// Returns false for nullptr (passes always need one; the caller warns).
template <typename GBuffer>
inline bool SwapGBuffer(vtkObject* owner, GBuffer*& member, GBuffer* gbuffer)
{
  if (!gbuffer)
  {
    return false;
  }
  if (gbuffer != member)
  {
    gbuffer->Register(owner);
    if (member)
    {
      member->UnRegister(owner);
    }
    member = gbuffer;
    owner->Modified();
  }
  return true;
}

/// VTK's lights then its opaque pass: what draws opaque props forward.
inline vtkSmartPointer<vtkSequencePass> NewLightsAndOpaquePass()
{
  vtkNew<vtkLightsPass> lights;
  vtkNew<vtkOpaquePass> opaque;
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(lights);
  passes->AddItem(opaque);
  auto sequence = vtkSmartPointer<vtkSequencePass>::New();
  sequence->SetPasses(passes);
  return sequence;
}

/// Texture units a frame of the module needs at most at once (the lighting
/// pass reads seven textures; GL 3.2 guarantees 16).
constexpr int MinimumTextureUnits = 8;

/// The pixel rectangle a render state draws into: its framebuffer's whole
/// size, or the renderer's tile in the window (origin, size).
inline void GetRenderViewport(const vtkRenderState* s, int viewport[4])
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

/// The OpenGL window and pixel rectangle (GetRenderViewport()) a state
/// draws into, or nullptr when there is no OpenGL window, the rectangle is
/// empty, or the window has too few texture units (VTK 9.1 leaves none after
/// the window's own ReleaseGraphicsResources()); then `pass` warns once
/// until a frame can be drawn again.
inline vtkOpenGLRenderWindow* BeginFrame(
  vtkObject* pass, const vtkRenderState* s, int viewport[4], bool& warned)
{
  vtkOpenGLRenderWindow* renWin =
    vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  GetRenderViewport(s, viewport);
  vtkTextureUnitManager* units = renWin ? renWin->GetTextureUnitManager() : nullptr;
  const int unitCount = units ? units->GetNumberOfTextureUnits() : 0;
  if (renWin && viewport[2] > 0 && viewport[3] > 0 && unitCount < MinimumTextureUnits)
  {
    if (!warned)
    {
      vtkWarningWithObjectMacro(pass,
        "The render window has " << unitCount << " texture units (VTK 9.1 leaves none after "
                                 << "the window's ReleaseGraphicsResources(), and its own drawing "
                                 << "there is wrong too); " << pass->GetClassName()
                                 << " draws nothing in it.");
      warned = true;
    }
    return nullptr;
  }
  if (!renWin || viewport[2] < 1 || viewport[3] < 1)
  {
    if (!warned)
    {
      vtkWarningWithObjectMacro(pass,
        "Nothing to draw into (" << (renWin ? "" : "no OpenGL window, ") << "viewport "
                                 << viewport[2] << "x" << viewport[3] << "); "
                                 << pass->GetClassName() << " draws nothing.");
      warned = true;
    }
    return nullptr;
  }
  warned = false;
  return renWin;
}

/// Make a full-screen program current, building it on first use.
/// Returns nullptr if it does not compile.
inline vtkShaderProgram* ReadyQuad(
  std::unique_ptr<vtkOpenGLQuadHelper>& quad, vtkOpenGLRenderWindow* renWin, const std::string& fs)
{
  if (!quad)
  {
    quad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, fs.c_str(), ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  return (quad->Program && quad->Program->GetCompiled()) ? quad->Program : nullptr;
}

/// Rows of a (row-major) projection as uniforms gbProjRow<row>.
inline void SetProjectionRows(
  vtkShaderProgram* program, vtkMatrix4x4* projection, std::initializer_list<int> rows)
{
  for (int row : rows)
  {
    const float values[4] = { static_cast<float>(projection->GetElement(row, 0)),
      static_cast<float>(projection->GetElement(row, 1)),
      static_cast<float>(projection->GetElement(row, 2)),
      static_cast<float>(projection->GetElement(row, 3)) };
    program->SetUniform4f(("gbProjRow" + std::to_string(row)).c_str(), values);
  }
}

/// A (row-major) VTK matrix as a mat4 uniform (GL takes column-major).
inline void SetMatrixUniform(vtkShaderProgram* program, const char* name, vtkMatrix4x4* matrix)
{
  float values[16];
  for (int k = 0; k < 16; ++k)
  {
    values[k] = static_cast<float>(matrix->GetElement(k % 4, k / 4));
  }
  program->SetUniformMatrix4x4(name, values);
}

/// Rows 0, 1 and 3 of the G-buffer's (a vtkGBufferPass) projection, as
/// gbReconstructPositionVC() in vtkGBufferCommon.glsl takes them (uniforms
/// gbProjRow0/1/3).
template <typename GBuffer>
inline void SetProjectionRows(vtkShaderProgram* program, GBuffer* gbuffer)
{
  vtkNew<vtkMatrix4x4> projection;
  gbuffer->GetProjectionMatrix(projection);
  SetProjectionRows(program, projection, { 0, 1, 3 });
}

/// A texture read texel by texel: nearest filtering, clamped at the edges.
inline vtkSmartPointer<vtkTextureObject> NewNearestTexture(vtkOpenGLRenderWindow* renWin)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(renWin);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  return texture;
}

/// Copy the depth of the bound read framebuffer, one of this module's own
/// (single-sampled, the texture's format), from (0, 0) into `depth`.
/// vtkTextureObject::CopyFromFrameBuffer cannot: in a multisampled window
/// it takes the read framebuffer for the window's own and resolves it
/// through a 24-bit depth, a blit between depth formats (GL_INVALID_OPERATION).
inline void CopyReadDepth(vtkTextureObject* depth, int width, int height)
{
  depth->Activate();
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width, height);
  depth->Deactivate();
}

/// For full-screen passes into a pass's own targets: saves the viewport,
/// depth test, blending and scissor test, and turns the three off.
class ScopedOwnTargetState
{
public:
  explicit ScopedOwnTargetState(vtkOpenGLState* state)
    : Viewport(state)
    , DepthTest(state, GL_DEPTH_TEST)
    , Blend(state, GL_BLEND)
    , Scissor(state, GL_SCISSOR_TEST)
  {
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_SCISSOR_TEST);
  }

private:
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable Scissor;
};

/// Draw a full-screen quad whose fragment shader writes gl_FragDepth: every
/// fragment lands (depth test "always", depth writes on); no blending, or
/// with `over` its premultiplied colour over what is there (ONE,
/// ONE_MINUS_SRC_ALPHA). The previous state is restored.
inline void RenderWithDepth(
  vtkOpenGLRenderWindow* renWin, vtkOpenGLQuadHelper* quad, bool over = false)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  if (over)
  {
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  else
  {
    ostate->vtkglDisable(GL_BLEND);
  }
  quad->Render();
}

/// Draw a full-screen quad over the frame in `viewport` where the frame
/// shows the G-buffer's surface or its background: depth test LEQUAL
/// against the frame's depth (the fragment shader writes the G-buffer's
/// depth moved a hair toward the camera), depth writes off, blending with
/// the given factors (colour, then alpha). The previous state is restored.
inline void RenderOverFrame(vtkOpenGLRenderWindow* renWin, const int viewport[4],
  vtkOpenGLQuadHelper* quad, unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha,
  unsigned int dstAlpha)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
  ostate->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(srcColor, dstColor, srcAlpha, dstAlpha);
  quad->Render();
}

/// Draw a full-screen quad into `viewport`, blended with the given factors
/// (colour, then alpha), depth test and scissor off. The previous state is
/// restored.
inline void RenderBlended(vtkOpenGLRenderWindow* renWin, const int viewport[4],
  vtkOpenGLQuadHelper* quad, unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha,
  unsigned int dstAlpha)
{
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedScissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
  ostate->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(srcColor, dstColor, srcAlpha, dstAlpha);
  quad->Render();
}

/// Set the viewport and scissor to a pass's pixel rectangle and clear it as
/// the renderer would (background, or depth only for a layered renderer).
inline void BeginViewport(vtkOpenGLRenderWindow* renWin, vtkRenderer* ren, const int viewport[4])
{
  vtkOpenGLState* ostate = renWin->GetState();
  ostate->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  ostate->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  if (renWin->GetErase() && ren->GetErase())
  {
    ren->Clear();
  }
}

/// Where drawing goes now: the draw framebuffer and its first draw buffer
/// (a pass that reads back the frame it was given, then writes over it).
struct DrawTarget
{
  int Framebuffer = 0;
  int Buffer = GL_BACK;
};

inline DrawTarget GetDrawTarget(vtkOpenGLState* ostate)
{
  DrawTarget target;
  ostate->vtkglGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target.Framebuffer);
  ostate->vtkglGetIntegerv(GL_DRAW_BUFFER0, &target.Buffer);
  return target;
}

/// Copy the colour of `target` in `viewport` (x, y, w, h) to (0, 0) of the
/// draw framebuffer bound now; a blit, which also resolves a multisampled
/// target. The target's read buffer is kept.
inline void CopyTargetColor(vtkOpenGLState* ostate, const DrawTarget& target, const int viewport[4])
{
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(target.Framebuffer));
  int targetReadBuffer = GL_NONE;
  ostate->vtkglGetIntegerv(GL_READ_BUFFER, &targetReadBuffer);
  ostate->vtkglReadBuffer(static_cast<unsigned int>(target.Buffer));
  glBlitFramebuffer(viewport[0], viewport[1], viewport[0] + viewport[2], viewport[1] + viewport[3],
    0, 0, viewport[2], viewport[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
  ostate->vtkglReadBuffer(static_cast<unsigned int>(targetReadBuffer));
}

/// The body of a floating-point setter: a value that is not finite (NaN,
/// infinities) is refused with a warning and the member keeps its value;
/// one outside [lowest, highest] is clamped, with a warning. Modified() only
/// when the member changes.
inline void SetFinite(
  vtkObject* self, const char* name, double& member, double value, double lowest, double highest)
{
  if (!std::isfinite(value))
  {
    vtkWarningWithObjectMacro(self,
      "Set" << name << "(" << value << ") refused: not a finite number; " << name << " stays "
            << member << ".");
    return;
  }
  const double clamped = std::min(std::max(value, lowest), highest);
  if (clamped != value)
  {
    vtkWarningWithObjectMacro(self,
      "Set" << name << "(" << value << ") clamped to " << clamped << " (from " << lowest << " to "
            << highest << ").");
  }
  if (member != clamped)
  {
    member = clamped;
    self->Modified();
  }
}

/// GPU memory of a texture in bytes (0 for nullptr or one not allocated).
inline vtkTypeInt64 TextureBytes(vtkTextureObject* texture)
{
  if (!texture || !texture->GetHandle())
  {
    return 0;
  }
  const int type = texture->GetVTKDataType();
  int typeSize = type == VTK_FLOAT ? 4 : (type == VTK_UNSIGNED_SHORT ? 2 : 1);
  // Half floats are uploaded as VTK_FLOAT but stored in two bytes.
  const unsigned int format =
    texture->GetInternalFormat(type, static_cast<int>(texture->GetComponents()), false);
  if (format == GL_RGBA16F || format == GL_RG16F || format == GL_R16F || format == GL_RGB16F)
  {
    typeSize = 2;
  }
  return static_cast<vtkTypeInt64>(texture->GetWidth()) * texture->GetHeight() *
    texture->GetComponents() * typeSize;
}

/// A pass about to draw in `renWin`: when it last drew in another window,
/// what it holds is given back there first (its textures and shaders belong
/// to that window's context), and made anew in this one. `last` becomes
/// `renWin`.
template <typename Pass>
inline void MoveToWindow(Pass* pass, vtkWeakPointer<vtkWindow>& last, vtkOpenGLRenderWindow* renWin)
{
  if (last && last != renWin)
  {
    vtkWindow* old = last;
    old->MakeCurrent();
    pass->ReleaseGraphicsResources(old);
    renWin->MakeCurrent();
  }
  last = renWin;
}

/// Allocate a colour target of the given formats, or resize it. A texture
/// of another window's context is given back there and made anew in this one.
inline void ReserveTarget(vtkSmartPointer<vtkTextureObject>& texture, vtkOpenGLRenderWindow* renWin,
  int width, int height, unsigned int internalFormat, unsigned int format, unsigned int glType,
  int components, int vtkType)
{
  if (texture && texture->GetContext() != renWin)
  {
    if (vtkOpenGLRenderWindow* old = texture->GetContext())
    {
      old->MakeCurrent();
      texture->ReleaseGraphicsResources(old);
      renWin->MakeCurrent();
    }
    texture = nullptr;
  }
  if (!texture)
  {
    texture = NewNearestTexture(renWin);
    texture->SetInternalFormat(internalFormat);
    texture->SetFormat(format);
    texture->SetDataType(glType);
    texture->Allocate2D(width, height, components, vtkType);
  }
  else if (static_cast<int>(texture->GetWidth()) != width ||
    static_cast<int>(texture->GetHeight()) != height)
  {
    texture->Resize(width, height);
  }
}
}

#endif
