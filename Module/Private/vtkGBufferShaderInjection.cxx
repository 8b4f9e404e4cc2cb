#include "vtkGBufferShaderInjection.h"

#include "vtkGBufferTargets.h"
#include "vtkObject.h"
#include "vtkShaderProgram.h"

#include "vtkGBufferCommon.h"
#include "vtkGBufferVelocityFS.h"
#include "vtkGBufferWindowPositionFS.h"

namespace
{
// VTK's tags this injection hangs its code on.
const char* const VertexTag = "//VTK::PositionVC::Impl";
const char* const LightTag = "//VTK::Light::Impl";
const char* const CoincidentTag = "//VTK::Coincident::Impl";
// What VTK writes where a fragment shader has the view-space position.
const char* const HaveVertexVC = "vec4 vertexVC = vertexVCVSOutput;";

void InsertBeforeMain(std::string& source, const std::string& declarations)
{
  const std::string::size_type pos = source.find("void main()");
  if (pos != std::string::npos)
  {
    source.insert(pos, declarations + "\n");
  }
}

bool Contains(const std::string& source, const char* token)
{
  return source.find(token) != std::string::npos;
}
}

//------------------------------------------------------------------------------
std::string vtkGBufferShaderInjection::GetMissingTags(
  const std::string& vertexShader, const std::string& fragmentShader)
{
  std::string missing;
  auto need = [&](const std::string& source, const char* stage, const char* tag)
  {
    if (!Contains(source, tag))
    {
      missing += std::string(missing.empty() ? "" : " ") + stage + ":" + tag;
    }
  };
  need(fragmentShader, "fragment", LightTag);
  need(fragmentShader, "fragment", CoincidentTag);
  need(vertexShader, "vertex", "void main()");
  need(fragmentShader, "fragment", "void main()");
  return missing;
}

//------------------------------------------------------------------------------
std::string vtkGBufferShaderInjection::AddTags(
  std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader)
{
  const std::string missing = GetMissingTags(vertexShader, fragmentShader);
  // Own tags, filled by Fill() once VTK has written its code: after the
  // position (gl_Position is set), after the lighting (to capture the
  // texture that VTK multiplies in afterwards), and at the very end.
  vtkShaderProgram::Substitute(
    vertexShader, VertexTag, std::string(VertexTag) + "\n  //VTK::GBuffer::Impl\n", false);
  // A geometry shader (wide lines) must pass our varyings on by itself; its
  // PositionVC tag sits in the per-vertex loop, where `i` indexes the input.
  vtkShaderProgram::Substitute(
    geometryShader, VertexTag, std::string(VertexTag) + "\n    //VTK::GBuffer::Impl\n", false);
  vtkShaderProgram::Substitute(
    fragmentShader, LightTag, std::string(LightTag) + "\n  //VTK::GBufferLight::Impl\n", false);
  vtkShaderProgram::Substitute(fragmentShader, CoincidentTag,
    std::string(CoincidentTag) + "\n  //VTK::GBuffer::Impl\n", false);
  return missing;
}

//------------------------------------------------------------------------------
void vtkGBufferShaderInjection::Fill(std::string& vertexShader, std::string& geometryShader,
  std::string& fragmentShader, const int attachments[], bool prelit, bool deformable)
{
  using Targets = vtkGBufferTargets;
  auto output = [&](int target) -> std::string
  { return "gl_FragData[" + std::to_string(attachments[target]) + "]"; };
  const bool wantDepth = attachments[Targets::VIEW_DEPTH] >= 0;
  const bool wantVelocity = attachments[Targets::VELOCITY] >= 0;

  // Depth and velocity come from the view-space position. Filling the
  // G-buffer is bound by per-fragment and per-triangle work on software
  // rasterizers, so no varying is added when VTK already interpolates that
  // position (lit shaders): last frame's clip position is then computed in
  // the fragment shader, exactly, since it is linear in the view position.
  // Imposters (spheres, sticks) compute the position of the surface they
  // draw in the fragment shader, as vertexVC. Where VTK's vertex (or
  // geometry) shader lacks the position tag (point-Gaussian splats), the
  // position comes back from the window position and depth.
  const bool needPosition = wantDepth || wantVelocity;
  const bool haveVertexVC = Contains(fragmentShader, HaveVertexVC);
  const bool vertexTagged = Contains(vertexShader, "//VTK::GBuffer::Impl") &&
    (geometryShader.empty() || Contains(geometryShader, "//VTK::GBuffer::Impl"));
  std::string fsDecl = vtkGBufferCommon;
  fsDecl += "uniform vec2 gbViewportSize;\n";
  std::string positionVC = "vertexVC.xyz";
  if (needPosition && !haveVertexVC && !vertexTagged)
  {
    fsDecl += vtkGBufferWindowPositionFS;
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBuffer::Impl",
      "vec3 gbPositionVC = gbWindowPositionVC(gbViewportSize);\n  //VTK::GBuffer::Impl", false);
    positionVC = "gbPositionVC";
  }
  else if (needPosition && !haveVertexVC)
  {
    std::string vsDecl = "out vec3 gbVertexVCVSOutput;\n";
    if (!Contains(vertexShader, "uniform mat4 MCVCMatrix"))
    {
      vsDecl += "uniform mat4 MCVCMatrix;\n";
    }
    InsertBeforeMain(vertexShader, vsDecl);
    vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl",
      "gbVertexVCVSOutput = (MCVCMatrix * vertexMC).xyz;\n  //VTK::GBuffer::Impl", false);
    if (!geometryShader.empty())
    {
      InsertBeforeMain(
        geometryShader, "in vec3 gbVertexVCVSOutput[];\nout vec3 gbVertexVCGSOutput;\n");
      vtkShaderProgram::Substitute(geometryShader, "//VTK::GBuffer::Impl",
        "gbVertexVCGSOutput = gbVertexVCVSOutput[i];\n    //VTK::GBuffer::Impl", false);
    }
    fsDecl += "in vec3 gbVertexVCVSOutput;\n";
    positionVC = "gbVertexVCVSOutput";
  }
  // A mapper whose points move (deforming data) gets last frame's points as
  // an attribute (vtkGBufferDeformation binds them); their clip position is
  // interpolated, which is exact: it is linear on each triangle.
  // Temporal anti-aliasing's sub-pixel jitter (gbJitterClip: 0 without
  // it) shifts what the vertex shader drew; velocity takes it off again.
  if (vertexTagged)
  {
    InsertBeforeMain(vertexShader, "uniform vec2 gbJitterClip;\n");
    vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl",
      "gl_Position.xy += gbJitterClip * gl_Position.w;\n  //VTK::GBuffer::Impl", false);
  }
  else if (Contains(geometryShader, "EmitVertex();"))
  {
    // Imposters and splats (VTK 9.1's sphere, stick and point-Gaussian
    // mappers) place their corners in a geometry shader without the
    // position tag: each emitted corner is shifted there, and the surface
    // the fragment shader computes from the interpolated view position
    // moves with it.
    InsertBeforeMain(geometryShader, "uniform vec2 gbJitterClip;\n");
    vtkShaderProgram::Substitute(geometryShader, "EmitVertex();",
      "gl_Position.xy += gbJitterClip * gl_Position.w;\n  EmitVertex();", true);
  }
  const bool deforming = wantVelocity && deformable && vertexTagged;
  if (deforming)
  {
    InsertBeforeMain(vertexShader,
      "in vec3 gbPrevVertexMC;\nuniform mat4 gbPrevMCToClip;\nout vec4 gbPrevClipVSOutput;\n");
    vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl",
      "gbPrevClipVSOutput = gbPrevMCToClip * vec4(gbPrevVertexMC, 1.0);\n  //VTK::GBuffer::Impl",
      false);
    if (!geometryShader.empty())
    {
      InsertBeforeMain(
        geometryShader, "in vec4 gbPrevClipVSOutput[];\nout vec4 gbPrevClipGSOutput;\n");
      vtkShaderProgram::Substitute(geometryShader, "//VTK::GBuffer::Impl",
        "gbPrevClipGSOutput = gbPrevClipVSOutput[i];\n    //VTK::GBuffer::Impl", false);
    }
    fsDecl += "in vec4 gbPrevClipVSOutput;\nuniform int gbDeforming;\n";
  }
  vtkShaderProgram::Substitute(vertexShader, "//VTK::GBuffer::Impl", "", false);
  vtkShaderProgram::Substitute(geometryShader, "//VTK::GBuffer::Impl", "", false);
  if (wantVelocity)
  {
    fsDecl += vtkGBufferVelocityFS;
  }
  InsertBeforeMain(fragmentShader, fsDecl);

  // What VTK's lighting multiplies by after lighting (the actor texture) is
  // caught by letting the texture code act on white. A pre-lit fragment
  // (VTK's own shader lights it: PBR) keeps VTK's lit colour instead, as
  // its diffuse colour, with no ambient.
  if (!prelit)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBufferLight::Impl",
      "gl_FragData[0] = vec4(1.0, 1.0, 1.0, gl_FragData[0].a);\n", false);
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBufferLight::Impl", "", false);

  // VTK declares a normal only when it lights the fragment (light
  // complexity > 0); without one VTK draws ambient + diffuse unlit.
  const bool lit = Contains(fragmentShader, "normalVCVSOutput");
  const bool hasSpecular =
    Contains(fragmentShader, "specularColor") && Contains(fragmentShader, "specularPower");
  std::string impl = "vec4 gbColor = gl_FragData[0];\n";
  if (attachments[Targets::DIFFUSE] >= 0)
  {
    impl += "  " + output(Targets::DIFFUSE) +
      (prelit ? " = vec4(gbColor.rgb, gbColor.a);\n"
              : " = vec4(diffuseColor * gbColor.rgb, opacity);\n");
  }
  if (attachments[Targets::AMBIENT] >= 0)
  {
    impl += "  " + output(Targets::AMBIENT) +
      (prelit ? " = vec4(0.0, 0.0, 0.0, 1.0);\n" : " = vec4(ambientColor * gbColor.rgb, 1.0);\n");
  }
  if (attachments[Targets::NORMAL] >= 0)
  {
    impl += "  " + output(Targets::NORMAL) + " = vec4(" +
      (lit ? "gbEncodeNormal(normalVCVSOutput)" : "vec2(0.5, 0.5)") + ", 0.0, 1.0);\n";
  }
  if (wantDepth)
  {
    impl += "  " + output(Targets::VIEW_DEPTH) + " = vec4(-" + positionVC + ".z, 0.0, 0.0, 1.0);\n";
  }
  if (attachments[Targets::MATERIAL] >= 0)
  {
    // The alpha marks how the fragment is lit (gbIsOccludable() in
    // vtkGBufferCommon.glsl): specular power, -1 unlit, -2 pre-lit.
    impl += "  " + output(Targets::MATERIAL) +
      (prelit ? " = vec4(0.0, 0.0, 0.0, -2.0);\n"
              : (lit && hasSpecular ? " = vec4(specularColor * gbColor.rgb, specularPower);\n"
                                    : (lit ? " = vec4(0.0, 0.0, 0.0, 1.0);\n"
                                           : " = vec4(0.0, 0.0, 0.0, -1.0);\n")));
  }
  if (wantVelocity)
  {
    const std::string rigid = "gbVelocity(" + positionVC + ")";
    impl += "  " + output(Targets::VELOCITY) + " = vec4(" +
      (deforming ? "gbDeforming != 0 ? gbVelocityOfClip(gbPrevClipVSOutput) : " + rigid : rigid) +
      ", 0.0, 1.0);\n";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::GBuffer::Impl", impl, false);
}

//------------------------------------------------------------------------------
bool vtkGBufferShaderInjection::WarnMissingTags(vtkObject* reporter, const char* mapperClass,
  const std::string& missing, std::set<std::string>& warned)
{
  if (missing.empty())
  {
    return false;
  }
  if (warned.insert(missing).second)
  {
    vtkWarningWithObjectMacro(reporter,
      "VTK's " << mapperClass << " shader lacks " << missing
               << ": its G-buffer outputs are incomplete.");
  }
  return true;
}
