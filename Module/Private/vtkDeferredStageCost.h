// vtkDeferredStageCost: what a stage's full-screen passes read and write
// (private).
//
// Counts that carry over to any GPU: the full-screen passes a stage drew
// last frame and the bytes they read and wrote, a pixel of the frame. Each
// texture or target a pass reads or writes counts once a pass, whole (a
// gather that reads several texels of a texture a pixel counts it once: the
// texture cache holds its neighbours; a half-resolution target counts a
// quarter). Geometry the G-buffer draws is not a full-screen pass: its
// attachments count once as written (the clear; overdraw is not counted).
#ifndef vtkDeferredStageCost_h
#define vtkDeferredStageCost_h

#include "vtkDeferredPassUtilities.h" // for TextureBytes()
#include "vtkOpenGLFramebufferObject.h"
#include "vtkTextureObject.h"

#include <initializer_list>

struct vtkDeferredStageCost
{
  int FullScreenPasses = 0;
  double BytesRead = 0.0;    ///< a pixel of the frame
  double BytesWritten = 0.0; ///< a pixel of the frame

  void Clear() { *this = vtkDeferredStageCost(); }

  /// As a pass's GetStageCost() gives it: { passes, bytes read, bytes written }.
  static void Get(const vtkDeferredStageCost& cost, double values[3])
  {
    values[0] = cost.FullScreenPasses;
    values[1] = cost.BytesRead;
    values[2] = cost.BytesWritten;
  }

  /// Bytes a pixel of a frame of `pixels` pixels that a texture holds.
  static double PerPixel(vtkTextureObject* texture, double pixels)
  {
    return pixels > 0.0 ? vtkDeferredPassUtilities::TextureBytes(texture) / pixels : 0.0;
  }

  /// Add bytes read and written (a pixel of the frame) without a pass: a
  /// clear, a blit.
  void AddBytes(double read, double written)
  {
    this->BytesRead += read;
    this->BytesWritten += written;
  }

  /// One full-screen pass over a frame of `pixels` pixels that reads the
  /// textures `read` and writes the textures `written`, and `targetRead`,
  /// `targetWritten` bytes a pixel of a target that is not one of them
  /// (the window's framebuffer: DrawTargetBytes()).
  void AddPass(double pixels, std::initializer_list<vtkTextureObject*> read,
    std::initializer_list<vtkTextureObject*> written, double targetRead = 0.0,
    double targetWritten = 0.0)
  {
    ++this->FullScreenPasses;
    for (vtkTextureObject* texture : read)
    {
      this->BytesRead += PerPixel(texture, pixels);
    }
    for (vtkTextureObject* texture : written)
    {
      this->BytesWritten += PerPixel(texture, pixels);
    }
    this->AddBytes(targetRead, targetWritten);
  }

  /// Bytes a pixel of the colour buffer the bound draw framebuffer draws
  /// into first, and of its depth buffer when `depth` (0 when GL cannot
  /// tell). Needs the context current.
  static double DrawTargetBytes(bool depth = false)
  {
    GLint framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    GLint buffer = GL_BACK;
    glGetIntegerv(GL_DRAW_BUFFER0, &buffer);
    if (buffer == GL_NONE)
    {
      return 0.0;
    }
    // The default framebuffer names its buffers (GL_BACK is GL_BACK_LEFT).
    const GLenum colour =
      framebuffer == 0 && buffer == GL_BACK ? GL_BACK_LEFT : static_cast<GLenum>(buffer);
    // A query of an attachment that holds nothing is a GL error: ask first.
    const auto holds = [](GLenum attachment)
    {
      GLint type = GL_NONE;
      glGetFramebufferAttachmentParameteriv(
        GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
      return type != GL_NONE;
    };
    if (!holds(colour))
    {
      return 0.0;
    }
    const GLenum sizes[4] = { GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
      GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE, GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE,
      GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE };
    GLint bits = 0;
    for (GLenum size : sizes)
    {
      GLint value = 0;
      glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, colour, size, &value);
      bits += value;
    }
    const GLenum depthAttachment = framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
    if (depth && holds(depthAttachment))
    {
      GLint value = 0;
      glGetFramebufferAttachmentParameteriv(
        GL_DRAW_FRAMEBUFFER, depthAttachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &value);
      bits += value;
    }
    return bits / 8.0;
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredStageCost.h
