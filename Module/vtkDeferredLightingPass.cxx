#include "vtkDeferredLightingPass.h"

#include "vtkDeferredEffectStages.h"
#include "vtkDeferredFrameGraph.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipelineStages.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkDeferredSelectionRender.h"

#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredStageCost.h"

#include "vtkCamera.h"
#include "vtkDeferredAmbientOcclusion.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredLightBinning.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkGBufferPass.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTransform.h"
#include "vtkWeakPointer.h"

#include "vtkDeferredLightingFS.h"
#include "vtkGBufferCommon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace
{
// Light data are four RGBA32F texels per light (one row each).
constexpr int TexelsPerLight = 4;
// Row length of the tile index texture.
constexpr int TileIndexWidth = 4096;
// A light's contribution is negligible below this fraction of full scale.
constexpr double NegligibleContribution = 1.0 / 512.0;

struct LightRecord
{
  std::array<float, 16> Texels;
  double Range; // < 0: everywhere
  double PositionVC[3];
};

void Upload(vtkTextureObject* texture, int width, int height, int components, float* data)
{
  static const unsigned int formats[5] = { 0, GL_R32F, GL_RG32F, GL_RGB32F, GL_RGBA32F };
  texture->SetInternalFormat(formats[components]);
  texture->Create2DFromRaw(width, height, components, VTK_FLOAT, data);
}
}

class vtkDeferredLightingPass::vtkInternals
{
public:
  vtkDeferredSelectionRender Selection; // its picks and selections, which are no frames
  // On its own: the frame graph it runs, its report and context.
  vtkDeferredFrameGraph Graph;
  vtkNew<vtkDeferredFrameReport> Report;
  vtkNew<vtkDeferredFrameContext> Context;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkWeakPointer<vtkWindow> LastWindow; // the window it last drew in
  vtkSmartPointer<vtkTextureObject> LightTexture;
  vtkSmartPointer<vtkTextureObject> TileTexture;
  vtkSmartPointer<vtkTextureObject> TileIndexTexture;
  std::vector<LightRecord> Lights;
  std::vector<float> LightTexels;
  vtkNew<vtkDeferredLightBinning> Binning;
  std::vector<float> TileRanges;
  std::vector<float> TileIndices;
  int Complexity = 0;
  int QuadVariant = -1;
  int TilesX = 0;
  int TilesY = 0;
  bool WarnedEmptyViewport = false;
  vtkDeferredStageCost Cost; // of the last RenderLighting()
};

vtkStandardNewMacro(vtkDeferredLightingPass);
vtkCxxSetObjectMacro(vtkDeferredLightingPass, AmbientOcclusionPass, vtkDeferredSSAOPass);

//------------------------------------------------------------------------------
vtkDeferredLightingPass::vtkDeferredLightingPass()
  : GBufferPass(nullptr)
  , AmbientOcclusionPass(nullptr)
  , DrawNonOpaqueProps(true)
  , TileSize(16)
  , NumberOfLights(0)
  , NumberOfGlobalLights(0)
  , NumberOfTiledLights(0)
  , NumberOfTileEntries(0)
  , Internals(new vtkInternals)
{
  this->GBufferPass = vtkGBufferPass::New();
}

//------------------------------------------------------------------------------
vtkDeferredLightingPass::~vtkDeferredLightingPass()
{
  // Destroyed while its window lives (a renderer given another pass, say):
  // give back what it holds, quietly. A window already gone took the GL
  // objects with its context.
  if (this->Internals->LastWindow)
  {
    this->ReleaseGraphicsResources(this->Internals->LastWindow);
  }
  if (this->GBufferPass)
  {
    this->GBufferPass->Delete();
  }
  this->SetAmbientOcclusionPass(nullptr);
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::SetGBufferPass(vtkGBufferPass* gbuffer)
{
  if (!vtkDeferredPassUtilities::SwapGBuffer(this, this->GBufferPass, gbuffer))
  {
    vtkWarningMacro("SetGBufferPass(nullptr) ignored: the lighting pass needs a G-buffer.");
  }
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkDeferredLightingPass::GetForwardProps()
{
  return this->GBufferPass->GetForwardProps();
}

//------------------------------------------------------------------------------
double vtkDeferredLightingPass::GetLightRange(vtkLight* light)
{
  if (!light || !light->GetPositional())
  {
    return -1.0;
  }
  const double* a = light->GetAttenuationValues();
  const double* color = light->GetDiffuseColor();
  const double strength =
    std::max(0.0, std::max(color[0], std::max(color[1], color[2])) * light->GetIntensity());
  if (a[0] < 0.0 || a[1] < 0.0 || a[2] < 0.0)
  {
    return -1.0; // not a fall-off VTK users mean: keep it everywhere
  }
  // Diffuse plus specular at full colour add up to at most 2 x attenuation x
  // strength; find where attenuation = 1 / (a0 + a1 d + a2 d^2) makes that
  // fall below the negligible fraction.
  const double k = 2.0 * strength / NegligibleContribution;
  if (k <= a[0])
  {
    return 0.0; // negligible everywhere
  }
  if (a[1] <= 0.0 && a[2] <= 0.0)
  {
    return -1.0; // no fall-off with distance
  }
  if (a[2] <= 0.0)
  {
    return (k - a[0]) / a[1];
  }
  const double c = a[0] - k;
  return (-a[1] + std::sqrt(a[1] * a[1] - 4.0 * a[2] * c)) / (2.0 * a[2]);
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::UpdateLights(
  vtkRenderer* ren, vtkGBufferPass* gbuffer, int width, int height)
{
  vtkInternals& internals = *this->Internals;
  vtkOpenGLRenderer* glRen = vtkOpenGLRenderer::SafeDownCast(ren);
  internals.Complexity = glRen ? glRen->GetLightingComplexity() : 0;

  // The same quantities VTK's renderer hands its shaders
  // (vtkOpenGLRenderer::UpdateLightingUniforms), in view coordinates.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkTransform* view = camera->GetModelViewTransformObject();
  vtkTransform* userTransform = glRen ? glRen->GetUserLightTransform() : nullptr;
  internals.Lights.clear();
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() <= 0)
    {
      continue;
    }
    LightRecord record;
    const double* color = light->GetDiffuseColor();
    const double intensity = light->GetIntensity();
    const double* focalPoint = light->GetTransformedFocalPoint();
    const double* position = light->GetTransformedPosition();
    double direction[3];
    vtkMath::Subtract(focalPoint, position, direction);
    vtkMath::Normalize(direction);
    double directionVC[3];
    view->TransformNormal(direction, directionVC);
    double positionVC[3];
    view->TransformPoint(position, positionVC);
    if (!light->LightTypeIsSceneLight() && userTransform)
    {
      userTransform->TransformNormal(directionVC, directionVC);
      userTransform->TransformPoint(positionVC, positionVC);
    }
    const double* attenuation = light->GetAttenuationValues();
    // In VTK's complexity 2 every light is directional.
    const bool positional = internals.Complexity >= 3 && light->GetPositional();
    record.Texels = { static_cast<float>(color[0] * intensity),
      static_cast<float>(color[1] * intensity), static_cast<float>(color[2] * intensity),
      positional ? 1.f : 0.f, static_cast<float>(directionVC[0]),
      static_cast<float>(directionVC[1]), static_cast<float>(directionVC[2]),
      static_cast<float>(light->GetConeAngle()), static_cast<float>(positionVC[0]),
      static_cast<float>(positionVC[1]), static_cast<float>(positionVC[2]),
      static_cast<float>(light->GetExponent()), static_cast<float>(attenuation[0]),
      static_cast<float>(attenuation[1]), static_cast<float>(attenuation[2]), 0.f };
    record.Range = positional ? vtkDeferredLightingPass::GetLightRange(light) : -1.0;
    std::copy(positionVC, positionVC + 3, record.PositionVC);
    internals.Lights.push_back(record);
  }
  this->NumberOfLights = static_cast<int>(internals.Lights.size());

  // Global lights first (the shader loops over 0 .. n-1), then the binned
  // ones; negligible lights are dropped. The headlight shortcut
  // (complexity 1) reads light 0.
  const bool tiling = this->TileSize > 0 && internals.Complexity >= 3;
  std::stable_partition(internals.Lights.begin(), internals.Lights.end(),
    [&](const LightRecord& l) { return !tiling || l.Range < 0.0; });
  this->NumberOfGlobalLights = 0;
  while (this->NumberOfGlobalLights < this->NumberOfLights &&
    (!tiling || internals.Lights[this->NumberOfGlobalLights].Range < 0.0))
  {
    ++this->NumberOfGlobalLights;
  }

  internals.LightTexels.assign(
    static_cast<size_t>(std::max<size_t>(internals.Lights.size(), 1)) * 4 * TexelsPerLight, 0.f);
  for (size_t i = 0; i < internals.Lights.size(); ++i)
  {
    std::copy(internals.Lights[i].Texels.begin(), internals.Lights[i].Texels.end(),
      internals.LightTexels.begin() + i * 4 * TexelsPerLight);
  }

  // Bin ranged lights into screen tiles by the projected bounds of their
  // sphere of influence.
  vtkDeferredLightBinning* binning = internals.Binning;
  binning->RemoveAllLights();
  if (tiling)
  {
    for (int i = this->NumberOfGlobalLights; i < this->NumberOfLights; ++i)
    {
      binning->AddLight(internals.Lights[i].PositionVC, internals.Lights[i].Range, i);
    }
  }
  vtkNew<vtkMatrix4x4> projectionMatrix;
  gbuffer->GetProjectionMatrix(projectionMatrix);
  double clipping[2];
  camera->GetClippingRange(clipping);
  binning->Bin(projectionMatrix->GetData(), clipping, tiling ? width : 1, tiling ? height : 1,
    tiling ? this->TileSize : 1);
  internals.TilesX = binning->GetNumberOfTilesX();
  internals.TilesY = binning->GetNumberOfTilesY();
  this->NumberOfTiledLights = binning->GetNumberOfBinnedLights();
  internals.TileRanges.assign(static_cast<size_t>(internals.TilesX) * internals.TilesY * 2, 0.f);
  internals.TileIndices.clear();
  for (int ty = 0; ty < internals.TilesY; ++ty)
  {
    for (int tx = 0; tx < internals.TilesX; ++tx)
    {
      const size_t t = static_cast<size_t>(ty) * internals.TilesX + tx;
      const int n = binning->GetNumberOfTileLights(tx, ty);
      internals.TileRanges[2 * t] = static_cast<float>(internals.TileIndices.size());
      internals.TileRanges[2 * t + 1] = static_cast<float>(n);
      for (int k = 0; k < n; ++k)
      {
        internals.TileIndices.push_back(static_cast<float>(binning->GetTileLight(tx, ty, k)));
      }
    }
  }
  this->NumberOfTileEntries = static_cast<int>(internals.TileIndices.size());
  const size_t rows =
    std::max<size_t>(1, (internals.TileIndices.size() + TileIndexWidth - 1) / TileIndexWidth);
  internals.TileIndices.resize(rows * TileIndexWidth, 0.f);
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (this->Internals->Selection.Render(s, this->Internals->Report, &this->NumberOfRenderedProps))
  {
    return; // a pick: VTK's selection render, no frame
  }
  vtkInternals& internals = *this->Internals;
  int viewport[4];
  vtkOpenGLRenderWindow* renWin =
    vtkDeferredPassUtilities::BeginFrame(this, s, viewport, internals.WarnedEmptyViewport);
  if (!renWin)
  {
    return;
  }
  // Drawn in another window before: what it and its G-buffer hold there
  // goes first, before its G-buffer draws here.
  vtkDeferredPassUtilities::MoveToWindow(this, internals.LastWindow, renWin);
  // On its own, the pass is a front of the frame graph, with the records
  // the pipeline runs: its G-buffer (the channels the stages read, added to
  // those the G-buffer was asked for), SSAO's occlusion when it has an SSAO
  // pass, the lighting, then what the G-buffer does not hold.
  vtkGBufferPass* gbuffer = this->GBufferPass;
  vtkDeferredSSAOPass* ssao = this->AmbientOcclusionPass;
  int* rendered = &this->NumberOfRenderedProps;
  bool haveGBuffer = false;
  int channels = 0;
  vtkDeferredFrameGraph& graph = internals.Graph;
  graph.Clear();
  graph.Add(vtkDeferredPipelineStages::RequestedGBuffer(
    gbuffer, s, viewport, &channels, &haveGBuffer, rendered));
  vtkDeferredStageFrame frame;
  frame.State = s;
  frame.GBuffer = gbuffer;
  frame.Context = internals.Context;
  frame.HaveGBuffer = &haveGBuffer;
  if (ssao)
  {
    graph.Add(vtkDeferredEffectStages::SSAO(ssao, frame, "", false, nullptr));
  }
  graph.Add(vtkDeferredPipelineStages::DeferredLighting(this, frame, "", nullptr));
  graph.Add(vtkDeferredPipelineStages::Draw(
    "Forward props", "", [gbuffer, s]() { return gbuffer->RenderForwardOpaqueProps(s); },
    rendered));
  graph.Add(vtkDeferredPipelineStages::Draw("Translucent, volumes and overlays",
    this->DrawNonOpaqueProps ? "" : "DrawNonOpaqueProps is off",
    [gbuffer, s]() { return gbuffer->RenderNonOpaqueProps(s); }, rendered));
  vtkDeferredPipelineStages::RunOnItsOwn(
    graph, internals.Report, internals.Context, s, gbuffer, viewport, renWin, &channels);
  vtkOpenGLCheckErrorMacro("failed after vtkDeferredLightingPass::Render");
}

//------------------------------------------------------------------------------
bool vtkDeferredLightingPass::RenderLighting(
  const vtkRenderState* s, vtkGBufferPass* gbuffer, vtkDeferredFrameContext* context)
{
  const vtkDeferredAmbientOcclusion* ao =
    context ? context->Get(vtkDeferredFrameGraph::AmbientOcclusion()) : nullptr;
  vtkInternals& internals = *this->Internals;
  internals.Cost.Clear();
  vtkRenderer* ren = s->GetRenderer();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkDeferredPassUtilities::MoveToWindow(this, this->Internals->LastWindow, renWin);
  int viewport[4];
  vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
  if (!renWin || !gbuffer || gbuffer->GetWidth() != viewport[2] ||
    gbuffer->GetHeight() != viewport[3] || !gbuffer->GetChannelTexture(vtkGBufferPass::MATERIAL) ||
    !gbuffer->GetChannelTexture(vtkGBufferPass::NORMAL) ||
    !gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH) ||
    !gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO))
  {
    return false; // the G-buffer warned, or lacks a channel lighting reads
  }
  this->UpdateLights(ren, gbuffer, viewport[2], viewport[3]);

  vtkOpenGLState* ostate = renWin->GetState();
  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);

  const bool tiled = this->NumberOfTiledLights > 0;
  ao = ao && ao->Texture ? ao : nullptr; // none computed: no darkening
  const int occlusion = ao ? (ao->DarkenWholeColor ? 2 : 1) : 0;
  const bool occludeUnlit = ao && ao->OccludeUnlitProps;
  // A G-buffer without an ambient target (no prop has an ambient term).
  vtkTextureObject* ambient = gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 1);
  const int variant =
    2 * (2 * (2 * (3 * internals.Complexity + occlusion) + (occludeUnlit ? 1 : 0)) + (tiled ? 1 : 0)) +
    (ambient ? 1 : 0);
  if (internals.Quad && internals.QuadVariant != variant)
  {
    // The shader cache keeps the other variant's program.
    internals.Quad.reset();
  }
  if (!internals.Quad)
  {
    std::string fs = vtkDeferredLightingFS;
    vtkShaderProgram::Substitute(fs, "//VTK::LightingConfig::Dec",
      "#define GB_LIGHTING_COMPLEXITY " + std::to_string(internals.Complexity) +
        "\n#define GB_TILED " + (tiled ? "1" : "0") + "\n#define GB_AMBIENT " +
        (ambient ? "1" : "0") + "\n");
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    vtkShaderProgram::Substitute(fs, "//VTK::AmbientOcclusion::Dec",
      occlusion ? vtkDeferredAmbientOcclusion::GetShaderCode() : std::string());
    std::string occlude = occlusion == 1
      ? "ambientFactor = diffuseFactor = gbAmbientOcclusion(pixel);"
      : (occlusion == 2 ? "colorFactor = gbAmbientOcclusion(pixel);" : "");
    if (occlusion && !occludeUnlit)
    {
      occlude = "if (gbIsOccludable(material.a)) { " + occlude + " }"; // unlit keeps its colour
    }
    vtkShaderProgram::Substitute(fs, "//VTK::AmbientOcclusion::Impl", occlude);
    internals.Quad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, fs.c_str(), ""));
    internals.QuadVariant = variant;
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(internals.Quad->Program);
  }
  vtkShaderProgram* program = internals.Quad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the deferred lighting shader.");
    return false;
  }

  if (!internals.LightTexture)
  {
    internals.LightTexture = vtkDeferredPassUtilities::NewNearestTexture(renWin);
    internals.TileTexture = vtkDeferredPassUtilities::NewNearestTexture(renWin);
    internals.TileIndexTexture = vtkDeferredPassUtilities::NewNearestTexture(renWin);
  }
  Upload(internals.LightTexture, TexelsPerLight, std::max(this->NumberOfLights, 1), 4,
    internals.LightTexels.data());
  Upload(internals.TileTexture, internals.TilesX, internals.TilesY, 2, internals.TileRanges.data());
  Upload(internals.TileIndexTexture, TileIndexWidth,
    static_cast<int>(internals.TileIndices.size() / TileIndexWidth), 1,
    internals.TileIndices.data());

  struct Binding
  {
    const char* Name;
    vtkTextureObject* Texture;
  };
  const Binding bindings[] = {
    { "gbDepthTexture", gbuffer->GetDepthTexture() },
    { "gbDiffuseTexture", gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 0) },
    { "gbAmbientTexture", ambient },
    { "gbNormalTexture", gbuffer->GetChannelTexture(vtkGBufferPass::NORMAL) },
    { "gbViewDepthTexture", gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH) },
    { "gbMaterialTexture", gbuffer->GetChannelTexture(vtkGBufferPass::MATERIAL) },
    { "lightTexture", internals.LightTexture },
    { "tileTexture", internals.TileTexture },
    { "tileIndexTexture", internals.TileIndexTexture },
  };
  for (const Binding& binding : bindings)
  {
    if (!binding.Texture)
    {
      continue; // (the ambient target, left out; the shader does not read it)
    }
    binding.Texture->Activate();
    program->SetUniformi(binding.Name, binding.Texture->GetTextureUnit());
  }
  if (ao)
  {
    ao->Bind(program);
  }
  vtkDeferredPassUtilities::SetProjectionRows(program, gbuffer);
  const float size[2] = { static_cast<float>(viewport[2]), static_cast<float>(viewport[3]) };
  program->SetUniform2f("gbSize", size);
  program->SetUniformi("numberOfGlobalLights", this->NumberOfGlobalLights);
  program->SetUniformi("tileSize", std::max(this->TileSize, 1));
  program->SetUniformi("tileIndexWidth", TileIndexWidth);

  vtkDeferredPassUtilities::RenderWithDepth(renWin, internals.Quad.get());
  // The clear (as the renderer's), then one pass that writes colour and
  // depth; the light tables count too (a few bytes a pixel at most).
  const double pixels = static_cast<double>(viewport[2]) * viewport[3];
  const double target = vtkDeferredStageCost::DrawTargetBytes(true);
  internals.Cost.AddBytes(0.0, renWin->GetErase() && ren->GetErase() ? target : 0.0);
  internals.Cost.AddPass(pixels, {}, {}, 0.0, target);
  for (const Binding& binding : bindings)
  {
    if (binding.Texture)
    {
      internals.Cost.AddBytes(vtkDeferredStageCost::PerPixel(binding.Texture, pixels), 0.0);
      binding.Texture->Deactivate();
    }
  }
  internals.Cost.AddBytes(ao ? vtkDeferredStageCost::PerPixel(ao->Texture, pixels) : 0.0, 0.0);
  if (ao)
  {
    ao->Unbind();
  }

  return true;
}

//------------------------------------------------------------------------------
vtkTypeInt64 vtkDeferredLightingPass::GetAllocatedBytes()
{
  vtkInternals& internals = *this->Internals;
  return vtkDeferredPassUtilities::TextureBytes(internals.LightTexture) +
    vtkDeferredPassUtilities::TextureBytes(internals.TileTexture) +
    vtkDeferredPassUtilities::TextureBytes(internals.TileIndexTexture);
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkInternals& internals = *this->Internals;
  if (internals.LastWindow == w)
  {
    internals.LastWindow = nullptr; // it holds nothing there any more
  }
  internals.Graph.ReleaseGraphicsResources();
  if (internals.Quad)
  {
    internals.Quad->ReleaseGraphicsResources(w);
    internals.Quad.reset();
  }
  for (auto* texture :
    { &internals.LightTexture, &internals.TileTexture, &internals.TileIndexTexture })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      *texture = nullptr;
    }
  }
  this->GBufferPass->ReleaseGraphicsResources(w);
  if (this->AmbientOcclusionPass)
  {
    this->AmbientOcclusionPass->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TileSize: " << this->TileSize << "\n";
  os << indent << "NumberOfLights: " << this->NumberOfLights << "\n";
  os << indent << "NumberOfGlobalLights: " << this->NumberOfGlobalLights << "\n";
  os << indent << "NumberOfTiledLights: " << this->NumberOfTiledLights << "\n";
  os << indent << "NumberOfTileEntries: " << this->NumberOfTileEntries << "\n";
  os << indent << "GBufferPass:\n";
  this->GBufferPass->PrintSelf(os, indent.GetNextIndent());
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::GetStageCost(double cost[3]) const
{
  vtkDeferredStageCost::Get(this->Internals->Cost, cost);
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::CopySettings(vtkDeferredLightingPass* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->SetDrawNonOpaqueProps(other->DrawNonOpaqueProps);
  this->SetTileSize(other->TileSize);
}
