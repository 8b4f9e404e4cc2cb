/**
 * @class   vtkGBufferShaderInjection
 * @brief   Adds the G-buffer outputs to VTK's own poly-data mapper shaders.
 *
 * vtkGBufferShaderInjection rewrites the shader sources that
 * vtkOpenGLPolyDataMapper builds, through the hooks of vtkOpenGLRenderPass
 * (vtkGBufferPass calls it): AddTags() before VTK fills its tags puts this
 * module's own tags after VTK's position, lighting and coincident-offset
 * code; Fill() afterwards writes one output per allocated target (see
 * vtkGBufferTargets) from the variables VTK's code leaves: diffuse and
 * ambient colours, the normal VTK lights with, the view-space position,
 * specular colour and power, and velocity (vtkGBufferVelocityFS.glsl).
 *
 * The injection points are VTK's tags; if a VTK version lacks one,
 * AddTags() names it (GetMissingTags()) so that the pass warns and the
 * injection test fails, instead of the G-buffer silently staying empty.
 */

#ifndef vtkGBufferShaderInjection_h
#define vtkGBufferShaderInjection_h

#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <set>    // for WarnMissingTags()
#include <string> // for std::string

class vtkObject;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkGBufferShaderInjection
{
public:
  /**
   * VTK's tags this injection needs, or "" if all are there, as a
   * space-separated list ("fragment://VTK::Light::Impl ..."). VTK's vertex
   * position tag is used where there is one, but not needed: without it
   * the position comes from the window position and depth.
   */
  static std::string GetMissingTags(
    const std::string& vertexShader, const std::string& fragmentShader);

  /**
   * Before VTK's substitutions: add this module's tags next to VTK's.
   * Returns GetMissingTags() of the sources given ("" on success).
   */
  static std::string AddTags(
    std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader);

  /**
   * Warn through `reporter` that a mapper's shader lacks the `missing`
   * tags, once per tag list (`warned` keeps the lists said). Returns
   * whether tags are missing.
   */
  static bool WarnMissingTags(vtkObject* reporter, const char* mapperClass,
    const std::string& missing, std::set<std::string>& warned);

  /**
   * After VTK's substitutions: write the outputs. `attachments` gives the
   * colour attachment of each vtkGBufferTargets::Target (-1: none).
   * `prelit`: VTK's own shader lights the fragment (PBR); its lit colour
   * is stored as the diffuse colour and the fragment marked pre-lit.
   * `deformable`: the mapper draws its input's points one to one (VTK's
   * plain poly-data mapper), so with velocity the shaders take last frame's
   * points as the attribute gbPrevVertexMC (uniforms gbPrevMCToClip, and
   * gbDeforming to use them; see vtkGBufferDeformation).
   */
  static void Fill(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, const int attachments[], bool prelit = false,
    bool deformable = false);
};

#endif
