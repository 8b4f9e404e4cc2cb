/**
 * @class   vtkDeferredSSAOPass
 * @brief   Screen-space ambient occlusion from the G-buffer.
 *
 * vtkDeferredSSAOPass estimates, for every covered pixel, the cosine-weighted
 * fraction of the hemisphere above the surface that is not blocked within a
 * world-space radius, from the G-buffer's view depth and normals. It uses a
 * horizon-based estimator (after GTAO, Jimenez et al. 2016): a few
 * screen-space slices around the view vector, per-pixel rotation noise, the
 * visible arc of each slice integrated analytically, then a depth-aware
 * separable blur; optionally at half resolution with an upsampling that
 * follows depth and normal edges. The quantity is the one a ray tracer measures with the same
 * radius (a hit closer than the radius occludes), which is how the project
 * checks it (Testing/Reference, Testing/Benchmarks/ReportSSAO). Since the
 * depth buffer only holds the front of what is seen, a sampled occluder
 * keeps full weight up to one radius and fades out by two: the hidden
 * underside of a sphere on a floor is closer than its visible front.
 *
 * Use:
 * - `lighting->SetAmbientOcclusionPass(ssao)` applies it inside
 *   vtkDeferredLightingPass, sharing its G-buffer: it darkens the ambient
 *   and diffuse light, or the whole colour (SetDarkenWholeColor()), as
 *   vtkSSAOPass does.
 * - `renderer->SetPass(ssao)` alone draws the occlusion as a grey image
 *   (1 = unoccluded), from a G-buffer of its own: for debugging and for
 *   the error reports.
 *
 * The radius is in world units, by default a fraction of the visible props'
 * bounding-box diagonal (SetRadiusRelativeToScene()), so data in
 * micrometres and in kilometres look alike without tuning.
 *
 * @sa vtkDeferredLightingPass vtkGBufferPass
 */

#ifndef vtkDeferredSSAOPass_h
#define vtkDeferredSSAOPass_h

#include "vtkRenderPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr
class vtkGBufferPass;
class vtkGBufferVolumeFront;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkDeferredFrameContext;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredSSAOPass : public vtkRenderPass
{
public:
  static vtkDeferredSSAOPass* New();
  vtkTypeMacro(vtkDeferredSSAOPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Occlusion radius. With RadiusRelativeToScene on (default) it is a
   * fraction of the diagonal of the bounds of the opaque props the G-buffer
   * holds (default 0.05);
   * off, it is in world units. 0 gives exactly no occlusion. A negative
   * value is refused with a warning.
   */
  virtual void SetRadius(double radius);
  vtkGetMacro(Radius, double);
  vtkSetMacro(RadiusRelativeToScene, bool);
  vtkGetMacro(RadiusRelativeToScene, bool);
  vtkBooleanMacro(RadiusRelativeToScene, bool);
  ///@}

  /**
   * The radius in world units used by the last frame.
   */
  vtkGetMacro(WorldRadius, double);

  ///@{
  /**
   * The bounds RadiusRelativeToScene measures the scene by. Unset (the
   * default, or after UnsetReferenceBounds()): the opaque props the
   * G-buffer holds, else the renderer's visible props. Set them where the
   * renderer sees only part of the data: in parallel rendering each
   * process holds its own piece, and the radius must come from all of them
   * (the ParaView view sets the global bounds). Bounds that are not finite
   * or inverted are refused with a warning.
   */
  void SetReferenceBounds(const double bounds[6]);
  void UnsetReferenceBounds();
  bool GetReferenceBounds(double bounds[6]) const;
  ///@}

  ///@{
  /**
   * Exponent applied to the visibility (1: the physical quantity; larger
   * darkens). Default 1.
   */
  virtual void SetIntensity(double value);
  vtkGetMacro(Intensity, double);
  ///@}

  ///@{
  /**
   * Slice directions per pixel and horizon samples per side of a slice.
   * Defaults 4 and 6 (48 depth samples a pixel).
   */
  vtkSetClampMacro(NumberOfDirections, int, 1, 32);
  vtkGetMacro(NumberOfDirections, int);
  vtkSetClampMacro(NumberOfSteps, int, 1, 64);
  vtkGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /**
   * Half-width in AO pixels of the depth-aware blur (0: none). Default 3.
   */
  vtkSetClampMacro(BlurRadius, int, 0, 16);
  vtkGetMacro(BlurRadius, int);
  ///@}

  ///@{
  /**
   * Temporal accumulation (default off): each frame samples with another
   * rotation, and on still frames the occlusion is the mean of the frames
   * so far, up to MaximumAccumulatedFrames (the newest weighs 1 / n), so
   * fewer samples a frame reach the error of more. It restarts when the
   * G-buffer's motion tracker sees the camera or a prop move, on a new
   * size, a frame without it, or a change of settings; points that move
   * inside their actor (deforming data) are not seen. With it, one
   * direction a frame and a blur radius of 1 (a quarter of the default
   * samples) reach after 16 still frames at most the default's error
   * (TestSSAOTemporal, ReportSSAO).
   */
  vtkSetMacro(TemporalAccumulation, bool);
  vtkGetMacro(TemporalAccumulation, bool);
  vtkBooleanMacro(TemporalAccumulation, bool);
  vtkSetClampMacro(MaximumAccumulatedFrames, int, 1, 1024);
  vtkGetMacro(MaximumAccumulatedFrames, int);
  ///@}

  /**
   * Frames in the occlusion of the last computation (1 without temporal
   * accumulation).
   */
  vtkGetMacro(NumberOfAccumulatedFrames, int);

  ///@{
  /**
   * Compute the occlusion at half resolution and upsample it by depth and
   * normal.
   * Default on: on the report's scenes it costs 35 to 55 % of full
   * resolution for the same error.
   */
  vtkSetMacro(HalfResolution, bool);
  vtkGetMacro(HalfResolution, bool);
  vtkBooleanMacro(HalfResolution, bool);
  ///@}

  ///@{
  /**
   * Inside the lighting pass, darken the whole lit colour (as vtkSSAOPass
   * does) instead of the ambient and diffuse light only. Default off.
   */
  vtkSetMacro(DarkenWholeColor, bool);
  vtkGetMacro(DarkenWholeColor, bool);
  vtkBooleanMacro(DarkenWholeColor, bool);
  ///@}

  ///@{
  /**
   * Whether unlit fragments (lines and points without normals, props with
   * lighting off) are darkened too. Default off, as vtkSSAOPass leaves
   * them: an unlit outline keeps its colour. Off, the pass reads the
   * G-buffer's MATERIAL channel, which marks them.
   */
  vtkSetMacro(OccludeUnlitProps, bool);
  vtkGetMacro(OccludeUnlitProps, bool);
  vtkBooleanMacro(OccludeUnlitProps, bool);
  ///@}

  ///@{
  /**
   * Longest screen-space search, in pixels, however large the radius
   * (keeps a huge radius finite in cost). Default 256.
   */
  virtual void SetMaximumPixelRadius(double value);
  vtkGetMacro(MaximumPixelRadius, double);
  ///@}

  ///@{
  /**
   * The G-buffer used when the pass draws on its own (one is created by
   * default). Inside a lighting pass the lighting pass's G-buffer is used.
   */
  virtual void SetGBufferPass(vtkGBufferPass* gbuffer);
  vtkGetObjectMacro(GBufferPass, vtkGBufferPass);
  ///@}

  /**
   * Draw the occlusion as a grey image from the pass's own G-buffer.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Release the shaders and textures.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * Compute the occlusion of the G-buffer's last frame into the AO texture
   * (for passes that apply it). The G-buffer must hold NORMAL and DEPTH.
   * With `front` (rendered this frame), occluders are the nearest things,
   * volume fronts included. Returns false if nothing could be computed.
   */
  bool ComputeAmbientOcclusion(
    const vtkRenderState* s, vtkGBufferPass* gbuffer, vtkGBufferVolumeFront* front = nullptr);

  /**
   * Darken the colour of the framebuffer bound now by the occlusion
   * computed last (ComputeAmbientOcclusion() with the same G-buffer):
   * colour x visibility where the G-buffer has geometry; its depth is left
   * alone. This is how vtkDeferredPipeline applies SSAO over VTK's forward
   * lighting. Returns false if nothing was computed for this size.
   */
  bool ApplyToTarget(const vtkRenderState* s, vtkGBufferPass* gbuffer);

  /**
   * GPU memory held by the occlusion targets, in bytes.
   */
  vtkTypeInt64 GetAllocatedBytes();

  /**
   * What its last stage drew: the full-screen passes, and the bytes they
   * read and wrote a pixel of the frame, each texture or target counted once
   * a pass (see vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  ///@{
  /**
   * Whether the last ComputeAmbientOcclusion() computed the occlusion of
   * `gbuffer` at its size; WriteAmbientOcclusion() hands it to the frame's
   * later stages as the product "ao" of `context` (what
   * vtkDeferredLightingPass::RenderLighting() reads), nullptr when there is
   * none. Both return whether there is one.
   */
  bool HasAmbientOcclusion(vtkGBufferPass* gbuffer);
  bool WriteAmbientOcclusion(vtkDeferredFrameContext* context, vtkGBufferPass* gbuffer);
  ///@}

  /**
   * Read the occlusion (visibility, 1 = open) of the last frame at the
   * G-buffer's size into `output` (scalars "AmbientOcclusion", float,
   * pixel (0,0) at the bottom left; background pixels 1). Returns false
   * before the first frame.
   */
  bool ReadAmbientOcclusion(vtkImageData* output);

  /**
   * Take the settings of `other`, not its state, results or GPU resources
   * (vtkDeferredPipeline keeps an instance for each renderer, all with the
   * settings last changed on any of them).
   */
  void CopySettings(vtkDeferredSSAOPass* other);

  /**
   * Clear the state's viewport as the renderer would and show the occlusion
   * of the last ComputeAmbientOcclusion() with `gbuffer` as grey, with the
   * G-buffer's depth: what Render() shows on its own. Returns false
   * (drawing nothing) when there is none for that G-buffer.
   */
  bool DisplayAmbientOcclusion(const vtkRenderState* s, vtkGBufferPass* gbuffer);

protected:
  vtkDeferredSSAOPass();
  ~vtkDeferredSSAOPass() override;

  // Draw the occlusion of the G-buffer's geometry into the bound
  // framebuffer: as grey with its depth, or multiplied into the colour.
  bool DrawOcclusion(const vtkRenderState* s, vtkGBufferPass* gbuffer, bool darkenTarget);

  // Temporal accumulation of the occlusion just computed (Targets[0]).
  void Accumulate(vtkGBufferPass* gbuffer, vtkOpenGLRenderWindow* renWin, double pixels);

  vtkGBufferPass* GBufferPass;
  double Radius;
  bool RadiusRelativeToScene;
  double WorldRadius;
  double ReferenceBounds[6];
  bool HasReferenceBounds;
  double Intensity;
  int NumberOfDirections;
  int NumberOfSteps;
  int BlurRadius;
  bool HalfResolution;
  bool TemporalAccumulation;
  int MaximumAccumulatedFrames;
  int NumberOfAccumulatedFrames;
  bool DarkenWholeColor;
  double MaximumPixelRadius;
  bool OccludeUnlitProps;

private:
  vtkDeferredSSAOPass(const vtkDeferredSSAOPass&) = delete;
  void operator=(const vtkDeferredSSAOPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
