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
#include "vtkOpenGLFramebufferObject.h"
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

#include "vtkDeferredLightDepthFS.h"
#include "vtkDeferredLightingFS.h"
#include "vtkGBufferCommon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// Light data are four RGBA32F texels per light (one row each).
constexpr int TexelsPerLight = 4;
// Row length of the tile index texture (the shader's 4095 and 12 bits), and
// of the point texture (2048 entries of two texels: its 2047 and 11 bits).
constexpr int TileIndexWidth = 4096;
// A light's contribution is negligible below this fraction of full scale.
constexpr double NegligibleContribution = 1.0 / 512.0;

struct LightRecord
{
  std::array<float, 16> Texels;
  double Range; // < 0: everywhere
  double PositionVC[3];
  // Binned with the general code: a cone narrower than 90 degrees, or no
  // quadratic fall-off (the point lights' code needs a2 > 0).
  bool General;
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
  vtkSmartPointer<vtkTextureObject> TilePointTexture;
  std::vector<LightRecord> Lights;
  std::vector<float> LightTexels;
  vtkNew<vtkDeferredLightBinning> Binning;
  std::vector<float> TileRanges;
  std::vector<float> TileIndices;
  std::vector<float> TilePoints; // the lists' point lights' two texels, by entry
  // The depth reduction: a record a tile (two RGBA32F targets), read back.
  std::unique_ptr<vtkOpenGLQuadHelper> DepthQuad;
  bool DepthQuadCells = false; // its variant: with the mask and slices
  vtkSmartPointer<vtkOpenGLFramebufferObject> DepthFramebuffer;
  vtkSmartPointer<vtkTextureObject> TileDepth;
  vtkSmartPointer<vtkTextureObject> TileSlices;
  std::vector<float> TileDepthRecords;
  std::vector<float> ReadBack;
  int Complexity = 0;
  int NumberOfDirectionalLights = 0; // the first global lights
  int FirstTiledSpot = 0; // binned lights from here on take the general code (spots, ...)
  std::string QuadVariant;           // the lighting shader's configuration
  int TilesX = 0;
  int TilesY = 0;
  bool WarnedEmptyViewport = false;
  bool Lit = false; // a frame was lit
  vtkDeferredStageCost Cost; // of the last RenderLighting()
};

vtkStandardNewMacro(vtkDeferredLightingPass);
vtkCxxSetObjectMacro(vtkDeferredLightingPass, AmbientOcclusionPass, vtkDeferredSSAOPass);

//------------------------------------------------------------------------------
vtkDeferredLightingPass::vtkDeferredLightingPass()
  : GBufferPass(nullptr)
  , AmbientOcclusionPass(nullptr)
  , DrawNonOpaqueProps(true)
  , TileSize(8)
  , LightCulling(TILE_DEPTH_BOUNDS)
  , NumberOfLights(0)
  , NumberOfGlobalLights(0)
  , NumberOfTiledLights(0)
  , NumberOfTileEntries(0)
  , MeanLightsPerPixel(0.0)
  , MaximumLightsPerPixel(0)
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
void vtkDeferredLightingPass::UpdateLights(vtkRenderer* ren)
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
    record.General = light->GetConeAngle() < 90.0 || !(attenuation[2] > 0.0);
    std::copy(positionVC, positionVC + 3, record.PositionVC);
    internals.Lights.push_back(record);
  }
  this->NumberOfLights = static_cast<int>(internals.Lights.size());

  // Global lights first (the shader loops over 0 .. n-1), directional ones
  // before the others, then the binned ones, point lights before spot
  // lights (so is every list). The shader loops over each kind with its own
  // code. Negligible lights are dropped. The headlight shortcut (complexity
  // 1) reads light 0.
  const bool tiling = this->TileSize > 0 && internals.Complexity >= 3;
  auto rank = [tiling](const LightRecord& l)
  {
    const bool positional = l.Texels[3] != 0.f;
    if (!tiling || l.Range < 0.0)
    {
      return positional ? 1 : 0;
    }
    return l.General ? 3 : 2;
  };
  std::stable_sort(internals.Lights.begin(), internals.Lights.end(),
    [&rank](const LightRecord& a, const LightRecord& b) { return rank(a) < rank(b); });
  this->NumberOfGlobalLights = 0;
  internals.NumberOfDirectionalLights = 0;
  internals.FirstTiledSpot = this->NumberOfLights;
  for (int i = this->NumberOfLights - 1; i >= 0; --i)
  {
    const int r = rank(internals.Lights[i]);
    internals.NumberOfDirectionalLights += r == 0 ? 1 : 0;
    this->NumberOfGlobalLights += r <= 1 ? 1 : 0;
    internals.FirstTiledSpot = r == 3 ? i : internals.FirstTiledSpot;
  }

  internals.LightTexels.assign(
    static_cast<size_t>(std::max<size_t>(internals.Lights.size(), 1)) * 4 * TexelsPerLight, 0.f);
  for (size_t i = 0; i < internals.Lights.size(); ++i)
  {
    float* texels = &internals.LightTexels[i * 4 * TexelsPerLight];
    std::copy(internals.Lights[i].Texels.begin(), internals.Lights[i].Texels.end(), texels);
    if (static_cast<int>(i) >= this->NumberOfGlobalLights &&
      static_cast<int>(i) < internals.FirstTiledSpot)
    {
      // A binned point light, in two texels for gbAddPointLight():
      // (colour / a2, a0 / a2), (position, a1 / a2).
      const std::array<float, 16>& t = internals.Lights[i].Texels;
      const float a2 = t[14];
      const float packed[8] = { t[0] / a2, t[1] / a2, t[2] / a2, t[12] / a2, t[8], t[9], t[10],
        t[13] / a2 };
      std::copy(packed, packed + 8, texels);
    }
  }

}

//------------------------------------------------------------------------------
bool vtkDeferredLightingPass::ReduceTileDepths(vtkOpenGLRenderWindow* renWin,
  vtkGBufferPass* gbuffer, int tilesX, int tilesY, int width, int height)
{
  vtkInternals& internals = *this->Internals;
  vtkTextureObject* viewDepth = gbuffer->GetChannelTexture(vtkGBufferPass::DEPTH);
  // The mask and the slices' counts take a second loop over the tile:
  // only for the cullings that read them.
  const bool cells = this->LightCulling == TILE_DEPTH_MASK || this->LightCulling == CLUSTERS;
  if (internals.DepthQuad && internals.DepthQuadCells != cells)
  {
    internals.DepthQuad->ReleaseGraphicsResources(renWin);
    internals.DepthQuad.reset();
  }
  std::string fs; // the source is needed only to build the program
  if (!internals.DepthQuad)
  {
    fs = vtkDeferredLightDepthFS;
    vtkShaderProgram::Substitute(fs, "//VTK::LightDepthConfig::Dec",
      std::string("#define GB_LIGHT_CELLS ") + (cells ? "1" : "0") + "\n");
    vtkShaderProgram::Substitute(fs, "//VTK::GBufferCommon::Dec", vtkGBufferCommon);
    internals.DepthQuadCells = cells;
  }
  vtkShaderProgram* program = vtkDeferredPassUtilities::ReadyQuad(internals.DepthQuad, renWin, fs);
  if (!program || !viewDepth)
  {
    vtkErrorMacro("Could not build the lighting's depth reduction; lights are culled by "
                  "screen tiles only.");
    return false;
  }
  for (auto* target : { &internals.TileDepth, &internals.TileSlices })
  {
    vtkDeferredPassUtilities::ReserveTarget(
      *target, renWin, tilesX, tilesY, GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, VTK_FLOAT);
  }
  if (!internals.DepthFramebuffer)
  {
    internals.DepthFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    internals.DepthFramebuffer->SetContext(renWin);
  }
  vtkOpenGLFramebufferObject* fbo = internals.DepthFramebuffer;
  vtkOpenGLState* ostate = renWin->GetState();
  const size_t tiles = static_cast<size_t>(tilesX) * tilesY;
  internals.ReadBack.resize(tiles * 8);
  internals.TileDepthRecords.resize(tiles * vtkDeferredLightBinning::RecordSize);
  {
    vtkDeferredPassUtilities::ScopedOwnTargetState savedState(ostate);
    ostate->PushFramebufferBindings();
    fbo->Bind(GL_FRAMEBUFFER);
    fbo->AddColorAttachment(0, internals.TileDepth);
    fbo->AddColorAttachment(1, internals.TileSlices);
    fbo->ActivateDrawBuffers(2);
    ostate->vtkglViewport(0, 0, tilesX, tilesY);
    viewDepth->Activate();
    program->SetUniformi("viewDepthTexture", viewDepth->GetTextureUnit());
    const int sourceSize[2] = { width, height };
    const int targetSize[2] = { tilesX, tilesY };
    program->SetUniform2i("sourceSize", sourceSize);
    program->SetUniform2i("targetSize", targetSize);
    program->SetUniformi("tileSize", std::max(this->TileSize, 1));
    internals.DepthQuad->Render();
    viewDepth->Deactivate();
    // Read back: the binning is on the CPU (a few bytes a tile).
    fbo->Bind(GL_READ_FRAMEBUFFER);
    for (int k = 0; k < 2; ++k)
    {
      fbo->ActivateReadBuffer(k);
      glReadPixels(
        0, 0, tilesX, tilesY, GL_RGBA, GL_FLOAT, internals.ReadBack.data() + k * tiles * 4);
    }
    fbo->RemoveColorAttachments(2);
    ostate->PopFramebufferBindings();
  }
  const double pixels = static_cast<double>(width) * height;
  // One loop over the tile reads the view depth, or two.
  internals.Cost.AddPass(pixels, { viewDepth },
    { internals.TileDepth, internals.TileSlices });
  if (cells)
  {
    internals.Cost.AddBytes(vtkDeferredStageCost::PerPixel(viewDepth, pixels), 0.0);
  }
  for (size_t t = 0; t < tiles; ++t)
  {
    float* record = &internals.TileDepthRecords[t * vtkDeferredLightBinning::RecordSize];
    std::copy_n(&internals.ReadBack[4 * t], 4, record);
    std::copy_n(&internals.ReadBack[4 * (tiles + t)], 4, record + 4);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkDeferredLightingPass::BinLights(
  vtkRenderer* ren, vtkGBufferPass* gbuffer, int width, int height, bool depths)
{
  // Bin ranged lights into screen tiles by the projected bounds of their
  // sphere of influence, and by the depths of what the tiles hold.
  vtkInternals& internals = *this->Internals;
  const bool tiling = this->TileSize > 0 && internals.Complexity >= 3;
  vtkDeferredLightBinning* binning = internals.Binning;
  binning->RemoveAllLights();
  if (tiling)
  {
    for (int i = this->NumberOfGlobalLights; i < this->NumberOfLights; ++i)
    {
      binning->AddLight(internals.Lights[i].PositionVC, internals.Lights[i].Range, i);
    }
  }
  const int tile = tiling ? this->TileSize : 1;
  const int tilesX = tiling ? (width + tile - 1) / tile : 1;
  const int tilesY = tiling ? (height + tile - 1) / tile : 1;
  binning->SetTileDepths(depths ? internals.TileDepthRecords.data() : nullptr, tilesX, tilesY);
  vtkNew<vtkMatrix4x4> projectionMatrix;
  gbuffer->GetProjectionMatrix(projectionMatrix);
  double clipping[2];
  ren->GetActiveCamera()->GetClippingRange(clipping);
  binning->Bin(projectionMatrix->GetData(), clipping, tiling ? width : 1, tiling ? height : 1,
    tile, this->LightCulling);
  const int slices = binning->GetNumberOfTileSlices();
  internals.TilesX = binning->GetNumberOfTilesX();
  internals.TilesY = binning->GetNumberOfTilesY();
  this->NumberOfTiledLights = binning->GetNumberOfBinnedLights();
  this->MeanLightsPerPixel = this->NumberOfGlobalLights + binning->GetMeanLightsPerPixel();
  this->MaximumLightsPerPixel = this->NumberOfGlobalLights + binning->GetMaximumLightsPerPixel();
  internals.TileRanges.assign(
    static_cast<size_t>(internals.TilesX) * slices * internals.TilesY * 3, 0.f);
  // The lists in the binning's order: row ty, column tx * slices + slice.
  const int firstGeneral = internals.FirstTiledSpot;
  const int* offsets = binning->GetListOffsets();
  const int* entries = binning->GetListEntries();
  const size_t lists = static_cast<size_t>(internals.TilesX) * slices * internals.TilesY;
  internals.TileIndices.assign(entries, entries + (lists > 0 ? offsets[lists] : 0));
  for (size_t t = 0; t < lists; ++t)
  {
    int points = 0; // (a list is in light order: its point lights first)
    while (offsets[t] + points < offsets[t + 1] && entries[offsets[t] + points] < firstGeneral)
    {
      ++points;
    }
    internals.TileRanges[3 * t] = static_cast<float>(offsets[t]);
    internals.TileRanges[3 * t + 1] = static_cast<float>(offsets[t + 1] - offsets[t]);
    internals.TileRanges[3 * t + 2] = static_cast<float>(points);
  }
  this->NumberOfTileEntries = static_cast<int>(internals.TileIndices.size());
  const size_t rows =
    std::max<size_t>(1, (internals.TileIndices.size() + TileIndexWidth - 1) / TileIndexWidth);
  internals.TileIndices.resize(rows * TileIndexWidth, 0.f);
  // A point light's texels in its list's entry: the shader reads them
  // without going through its index.
  const size_t pointRows = std::max<size_t>(
    1, (static_cast<size_t>(this->NumberOfTileEntries) * 2 + TileIndexWidth - 1) / TileIndexWidth);
  internals.TilePoints.assign(pointRows * TileIndexWidth * 4, 0.f);
  for (size_t t = 0; t < lists; ++t)
  {
    const int points = static_cast<int>(internals.TileRanges[3 * t + 2]);
    for (int k = offsets[t]; k < offsets[t] + points; ++k)
    {
      const size_t light = static_cast<size_t>(entries[k]);
      const float* texels = &internals.LightTexels[light * 4 * TexelsPerLight];
      std::copy(texels, texels + 8, &internals.TilePoints[static_cast<size_t>(k) * 8]);
    }
  }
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
  this->UpdateLights(ren);
  internals.Lit = true;
  // Ranged lights to bin: each tile's depths first.
  const bool tiling = this->TileSize > 0 && internals.Complexity >= 3 &&
    this->NumberOfLights > this->NumberOfGlobalLights;
  const int tilesX = (viewport[2] + std::max(this->TileSize, 1) - 1) / std::max(this->TileSize, 1);
  const int tilesY = (viewport[3] + std::max(this->TileSize, 1) - 1) / std::max(this->TileSize, 1);
  const bool depths =
    tiling && this->ReduceTileDepths(renWin, gbuffer, tilesX, tilesY, viewport[2], viewport[3]);
  this->BinLights(ren, gbuffer, viewport[2], viewport[3], depths);

  vtkDeferredPassUtilities::BeginViewport(renWin, ren, viewport);

  const bool tiled = this->NumberOfTiledLights > 0;
  const int tiledMode = !tiled ? 0 : (internals.Binning->GetNumberOfTileSlices() > 1 ? 2 : 1);
  ao = ao && ao->Texture ? ao : nullptr; // none computed: no darkening
  const int occlusion = ao ? (ao->DarkenWholeColor ? 2 : 1) : 0;
  const bool occludeUnlit = ao && ao->OccludeUnlitProps;
  // A G-buffer without an ambient target (no prop has an ambient term).
  vtkTextureObject* ambient = gbuffer->GetChannelTexture(vtkGBufferPass::ALBEDO, 1);
  // (A kind of light the frame lacks is left out: a loop's body runs once
  // even for no light on a software rasterizer.)
  const bool tiledSpots = tiled && internals.FirstTiledSpot < this->NumberOfLights;
  const std::string config = "#define GB_LIGHTING_COMPLEXITY " +
    std::to_string(internals.Complexity) + "\n#define GB_TILED " + std::to_string(tiledMode) +
    "\n#define GB_TILED_GENERAL " + (tiledSpots ? "1" : "0") + "\n#define GB_GLOBAL_DIRECTIONAL " +
    (internals.NumberOfDirectionalLights > 0 ? "1" : "0") + "\n#define GB_GLOBAL_OTHER " +
    (this->NumberOfGlobalLights > internals.NumberOfDirectionalLights ? "1" : "0") +
    "\n#define GB_AMBIENT " + (ambient ? "1" : "0") + "\n";
  const std::string variant = config + std::to_string(occlusion) + (occludeUnlit ? "u" : "");
  if (internals.Quad && internals.QuadVariant != variant)
  {
    // The shader cache keeps the other variant's program.
    internals.Quad.reset();
  }
  if (!internals.Quad)
  {
    std::string fs = vtkDeferredLightingFS;
    vtkShaderProgram::Substitute(fs, "//VTK::LightingConfig::Dec", config);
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
    internals.TilePointTexture = vtkDeferredPassUtilities::NewNearestTexture(renWin);
  }
  Upload(internals.LightTexture, TexelsPerLight, std::max(this->NumberOfLights, 1), 4,
    internals.LightTexels.data());
  Upload(internals.TileTexture, internals.TilesX * internals.Binning->GetNumberOfTileSlices(),
    internals.TilesY, 3, internals.TileRanges.data());
  Upload(internals.TileIndexTexture, TileIndexWidth,
    static_cast<int>(internals.TileIndices.size() / TileIndexWidth), 1,
    internals.TileIndices.data());
  // (No binned point light: two texels, not a row.)
  Upload(internals.TilePointTexture, this->NumberOfTileEntries > 0 ? TileIndexWidth : 2,
    static_cast<int>(internals.TilePoints.size() / (4 * TileIndexWidth)), 4,
    internals.TilePoints.data());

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
    { "tilePointTexture", internals.TilePointTexture },
    { "tileDepthTexture", tiledMode == 2 ? internals.TileDepth.Get() : nullptr },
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
  program->SetUniformi("numberOfDirectionalLights", internals.NumberOfDirectionalLights);
  program->SetUniformi("tileSize", std::max(this->TileSize, 1));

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
    vtkDeferredPassUtilities::TextureBytes(internals.TileIndexTexture) +
    vtkDeferredPassUtilities::TextureBytes(internals.TilePointTexture) +
    vtkDeferredPassUtilities::TextureBytes(internals.TileDepth) +
    vtkDeferredPassUtilities::TextureBytes(internals.TileSlices);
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
  for (auto* quad : { &internals.Quad, &internals.DepthQuad })
  {
    if (*quad)
    {
      (*quad)->ReleaseGraphicsResources(w);
      quad->reset();
    }
  }
  if (internals.DepthFramebuffer)
  {
    internals.DepthFramebuffer->ReleaseGraphicsResources(w);
    internals.DepthFramebuffer = nullptr;
  }
  for (auto* texture : { &internals.LightTexture, &internals.TileTexture,
         &internals.TileIndexTexture, &internals.TilePointTexture, &internals.TileDepth,
         &internals.TileSlices })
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
  os << indent << "LightCulling: " << GetLightCullingAsString(this->LightCulling) << "\n";
  os << indent << "MeanLightsPerPixel: " << this->MeanLightsPerPixel << "\n";
  os << indent << "MaximumLightsPerPixel: " << this->MaximumLightsPerPixel << "\n";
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
  this->SetLightCulling(other->LightCulling);
}

//------------------------------------------------------------------------------
std::string vtkDeferredLightingPass::GetLightsSummary() const
{
  const vtkInternals& internals = *this->Internals;
  if (!internals.Lit)
  {
    return std::string();
  }
  char line[256];
  const int binned = this->NumberOfLights - this->NumberOfGlobalLights;
  if (binned <= 0)
  {
    std::snprintf(line, sizeof(line), "%d light%s reaching every pixel", this->NumberOfLights,
      this->NumberOfLights == 1 ? "" : "s, each");
    return line;
  }
  std::snprintf(line, sizeof(line),
    "%d lights: %d reach%s every pixel, %d ranged (%d in view) culled by %s of %d pixels; "
    "lights a covered pixel: mean %.2f, max %d",
    this->NumberOfLights, this->NumberOfGlobalLights, this->NumberOfGlobalLights == 1 ? "es" : "",
    binned, this->NumberOfTiledLights,
    GetLightCullingAsString(internals.Binning->GetCulling()), this->TileSize,
    this->MeanLightsPerPixel, this->MaximumLightsPerPixel);
  return line;
}

//------------------------------------------------------------------------------
const char* vtkDeferredLightingPass::GetLightCullingAsString(int culling)
{
  switch (culling)
  {
    case SCREEN_TILES:
      return "screen tiles";
    case TILE_DEPTH_BOUNDS:
      return "tile depth bounds";
    case TILE_DEPTH_MASK:
      return "tile depth mask";
    case CLUSTERS:
      return "clusters";
    default:
      return "unknown";
  }
}
