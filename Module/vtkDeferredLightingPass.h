/**
 * @class   vtkDeferredLightingPass
 * @brief   Light a renderer's opaque props from the G-buffer, as VTK would.
 *
 * vtkDeferredLightingPass draws a whole frame: it fills a vtkGBufferPass
 * with the opaque props, lights every covered pixel once with the formulas
 * of VTK's own forward shaders (headlight, camera and scene lights,
 * directional and positional, spot cones and exponents, attenuation,
 * intensity, colours, switched-off lights, the automatic headlight), then
 * lets VTK draw what the G-buffer does not hold: props it cannot represent
 * (emissive splats, mappers other than VTK's; drawn by VTK's forward path
 * against the G-buffer depth), translucent props, volumes and overlays.
 * PBR materials are held pre-lit: VTK's own shader lights them. An application
 * can switch it on without its images changing.
 *
 * Cost grows with lights x covered pixels, not lights x objects. Positional
 * lights whose attenuation falls off get a finite range (where their
 * contribution drops below 1/512 of full scale, see GetLightRange()); they
 * are binned per screen tile on the CPU each frame, so a pixel loops only
 * over the lights that reach its tile. A depth reduction of the G-buffer
 * gives each tile the depths of what it lights, read back (a few bytes a
 * tile), so lights are culled by depth as well (SetLightCulling()).
 * Directional lights and lights without a finite range reach every pixel.
 *
 * VTK 9.1's OpenGL2 mappers do not use the renderer's ambient colour
 * (vtkRenderer::SetAmbient), so neither does this pass.
 *
 * @sa vtkGBufferPass
 */

#ifndef vtkDeferredLightingPass_h
#define vtkDeferredLightingPass_h

#include "vtkRenderPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkDeferredSSAOPass;
class vtkDeferredFrameContext;
class vtkGBufferPass;
class vtkLight;
class vtkOpenGLRenderWindow;
class vtkPropCollection;
class vtkRenderer;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredLightingPass : public vtkRenderPass
{
public:
  static vtkDeferredLightingPass* New();
  vtkTypeMacro(vtkDeferredLightingPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The G-buffer this pass fills and reads. One is created by default; set
   * another to share it with other passes. The pass requests the channels
   * it reads (ALBEDO, NORMAL, DEPTH, MATERIAL) and turns the G-buffer's own
   * display off. Setting nullptr is refused with a warning.
   */
  virtual void SetGBufferPass(vtkGBufferPass* gbuffer);
  vtkGetObjectMacro(GBufferPass, vtkGBufferPass);
  ///@}

  ///@{
  /**
   * Ambient occlusion applied where the light is computed (nullptr: none,
   * the default). It reads this pass's G-buffer and darkens the ambient and
   * diffuse light, or the whole colour (see vtkDeferredSSAOPass).
   */
  virtual void SetAmbientOcclusionPass(vtkDeferredSSAOPass* ssao);
  vtkGetObjectMacro(AmbientOcclusionPass, vtkDeferredSSAOPass);
  ///@}

  ///@{
  /**
   * Whether Render() also draws translucent props, volumes and overlays
   * after the opaque frame (default on). Off, the caller draws them (for a
   * post-process of the opaque frame only).
   */
  vtkSetMacro(DrawNonOpaqueProps, bool);
  vtkGetMacro(DrawNonOpaqueProps, bool);
  vtkBooleanMacro(DrawNonOpaqueProps, bool);
  ///@}

  ///@{
  /**
   * Size in pixels of the screen tiles that ranged lights are binned into.
   * 0 turns tiling off: every light is applied to every pixel (for tests
   * and comparisons). Default 8.
   */
  vtkSetClampMacro(TileSize, int, 0, 256);
  vtkGetMacro(TileSize, int);
  ///@}

  /**
   * How ranged lights are culled (see vtkDeferredLightBinning):
   * SCREEN_TILES, by the tiles their sphere's projection touches (and
   * tiles with nothing lit); TILE_DEPTH_BOUNDS, also by each tile's nearest
   * and farthest lit depth; TILE_DEPTH_MASK, also by its 2.5D depth mask;
   * CLUSTERS (the default), one list for each of 4 depth slices of a tile.
   * The choice is by cost: Documentation/design.md ("Many lights").
   */
  enum LightCullingModes
  {
    SCREEN_TILES = 0,
    TILE_DEPTH_BOUNDS = 1,
    TILE_DEPTH_MASK = 2,
    CLUSTERS = 3
  };
  vtkSetClampMacro(LightCulling, int, SCREEN_TILES, CLUSTERS);
  vtkGetMacro(LightCulling, int);
  void SetLightCullingToScreenTiles() { this->SetLightCulling(SCREEN_TILES); }
  void SetLightCullingToTileDepthBounds() { this->SetLightCulling(TILE_DEPTH_BOUNDS); }
  void SetLightCullingToTileDepthMask() { this->SetLightCulling(TILE_DEPTH_MASK); }
  void SetLightCullingToClusters() { this->SetLightCulling(CLUSTERS); }
  static const char* GetLightCullingAsString(int culling);

  /**
   * Draw the frame; see the class description.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Light the frame from a G-buffer its owner filled (with ALBEDO, NORMAL,
   * DEPTH and MATERIAL at the state's viewport size), into the framebuffer
   * bound now: clears the viewport as the renderer would, then writes the
   * lit colour and the G-buffer's depth. The product "ao" of `context`
   * (may be nullptr: none), SSAO's occlusion of the same G-buffer
   * (vtkDeferredSSAOPass::WriteAmbientOcclusion()), darkens the light.
   * Draws no other props (see vtkGBufferPass::RenderForwardOpaqueProps()).
   * This is the stage vtkDeferredPipeline runs; Render() is it plus its own
   * G-buffer. Returns false (drawing nothing) if the G-buffer lacks a
   * channel or the size.
   */
  bool RenderLighting(
    const vtkRenderState* s, vtkGBufferPass* gbuffer, vtkDeferredFrameContext* context);

  /**
   * GPU memory held by the light and tile textures, in bytes (the
   * G-buffer's is its own).
   */
  vtkTypeInt64 GetAllocatedBytes();

  /**
   * What its last stage drew: the full-screen passes, and the bytes they
   * read and wrote a pixel of the frame, each texture or target counted once
   * a pass (see vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  /**
   * Release the shaders and textures of this pass and of its G-buffer.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * The props of the last frame that were drawn by VTK's forward path
   * instead of the G-buffer (see vtkGBufferPass::CanHold()). Valid until the
   * next Render().
   */
  vtkPropCollection* GetForwardProps();

  /**
   * Distance beyond which a light's contribution stays below 1/512 of full
   * scale (diffuse plus specular at full colour), or a negative value for a
   * light that reaches everywhere (directional, or without distance
   * attenuation). Lights that contribute less than that anywhere get 0.
   */
  static double GetLightRange(vtkLight* light);

  ///@{
  /**
   * Lights of the last frame: in total, that reach every pixel, and binned
   * into tiles (with their total number of tile entries).
   */
  vtkGetMacro(NumberOfLights, int);
  vtkGetMacro(NumberOfGlobalLights, int);
  vtkGetMacro(NumberOfTiledLights, int);
  vtkGetMacro(NumberOfTileEntries, int);
  ///@}

  ///@{
  /**
   * Lights a lit pixel of the last frame loops over (the global ones and
   * its tile's or cluster's list): the mean over the lit pixels and the
   * most any has. The frame report's lighting stage says them too.
   */
  vtkGetMacro(MeanLightsPerPixel, double);
  vtkGetMacro(MaximumLightsPerPixel, int);
  ///@}

  /**
   * The last frame's lights in a line, as the frame report's lighting stage
   * gives them: how many, how they were culled, and the lights a pixel.
   * Empty before the first frame.
   */
  std::string GetLightsSummary() const;

  /**
   * Take the settings of `other`, not its state, results or GPU resources
   * (vtkDeferredPipeline keeps an instance for each renderer, all with the
   * settings last changed on any of them).
   */
  void CopySettings(vtkDeferredLightingPass* other);

protected:
  vtkDeferredLightingPass();
  ~vtkDeferredLightingPass() override;

  // Gather the renderer's lights into the light texture's data.
  void UpdateLights(vtkRenderer* ren);
  // The depth reduction: each tile's depths, read back for the binning.
  bool ReduceTileDepths(vtkOpenGLRenderWindow* renWin, vtkGBufferPass* gbuffer, int tilesX,
    int tilesY, int width, int height);
  // Bin the ranged lights into the tile (or cluster) lists.
  void BinLights(vtkRenderer* ren, vtkGBufferPass* gbuffer, int width, int height, bool depths);

  vtkGBufferPass* GBufferPass;
  vtkDeferredSSAOPass* AmbientOcclusionPass;
  bool DrawNonOpaqueProps;
  int TileSize;
  int LightCulling;
  int NumberOfLights;
  int NumberOfGlobalLights;
  int NumberOfTiledLights;
  int NumberOfTileEntries;
  double MeanLightsPerPixel;
  int MaximumLightsPerPixel;

private:
  vtkDeferredLightingPass(const vtkDeferredLightingPass&) = delete;
  void operator=(const vtkDeferredLightingPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
