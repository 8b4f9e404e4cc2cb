// vtkDeferredAmbientOcclusion: the "ao" product of a frame (private).
//
// What vtkDeferredSSAOPass computed, as a later stage samples it: the
// occlusion texture, its scale to the G-buffer, and how it darkens. The
// SSAO pass writes it, the frame graph hands it on (vtkDeferredFrameGraph),
// and a reader (the deferred lighting, SSAO's own display) binds it on its
// program with the GLSL it gives. No reader sees the SSAO pass.
#ifndef vtkDeferredAmbientOcclusion_h
#define vtkDeferredAmbientOcclusion_h

#include "vtkRenderingDeferredModule.h" // for export macro

#include <string>

class vtkShaderProgram;
class vtkTextureObject;

struct VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredAmbientOcclusion
{
  vtkTextureObject* Texture = nullptr; ///< (visibility, view depth); nullptr: none computed
  float Scale[2] = { 1.f, 1.f };       ///< occlusion texels per G-buffer pixel
  float Intensity = 1.f;               ///< exponent applied to the visibility
  bool DarkenWholeColor = false;       ///< the whole colour, not ambient and diffuse light
  bool OccludeUnlitProps = false;      ///< unlit props are darkened too

  /// GLSL defining `float gbAmbientOcclusion(ivec2 gbufferPixel)` for a
  /// full-screen pass (needs `uniform sampler2D gbViewDepthTexture`).
  static std::string GetShaderCode();

  /// Bind the texture and set the uniforms of GetShaderCode() on `program`
  /// (made current); with no texture, the code darkens nothing.
  void Bind(vtkShaderProgram* program) const;
  void Unbind() const;
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredAmbientOcclusion.h
