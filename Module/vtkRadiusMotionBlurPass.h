/**
 * @class   vtkRadiusMotionBlurPass
 * @brief   Motion blur as a post-process from the G-buffer's velocity.
 *
 * vtkRadiusMotionBlurPass blurs the frame its delegate draws with the
 * screen-space velocity and view depth of a vtkGBufferPass: moving actors
 * and a moving camera are smeared along their motion without rendering the
 * scene several times and without masking objects.
 *
 * Use: in vtkDeferredPipeline (`pipeline->SetMotionBlur(true)`), which
 * shares its G-buffer with the blur and draws translucent props, volumes
 * and overlays after it; or on its own, `blur->SetDelegatePass(steps);
 * renderer->SetPass(blur);`, where it fills a G-buffer of its own (DEPTH
 * and VELOCITY, SetGBufferPass() to give one) and blurs the whole frame
 * its delegate draws.
 *
 * Methods (SetMethod(); derivations and measurements in
 * Documentation/design.md):
 * - RADIUS: the design notes' radius gather, corrected and bounded
 *   (coverage weights, surface-aware depth test).
 * - CAMERA_ONLY: GPU Gems 3, chapter 27; camera motion only.
 * - RECONSTRUCTION: McGuire et al. 2012's reconstruction filter.
 * - COVERAGE (default): this module's depth-layered filter, the most
 *   accurate against accumulated subframes at RECONSTRUCTION's cost.
 *
 * Cost: the delegate draws into the target as usual; its colour is copied
 * into a texture (one blit), and the blur is drawn as one quad per tile of
 * the velocity maxima, with tiles whose neighbourhood moves by less than
 * half a pixel left out, so still parts of a moving frame cost nothing
 * (rather than an early return in the shader, which a software rasteriser
 * does not skip). The target's depth is the delegate's.
 *
 * The shutter is a fraction of the frame interval (default 0.5); blur
 * vectors are clamped to the maximum radius; NaN and infinite velocities
 * count as no motion. A frame in which nothing moved
 * (camera and prop matrices unchanged, see vtkDeferredMotionTracker::PredictMotion)
 * is drawn by the delegate straight into the target, bit-identical to an
 * unblurred frame and at no extra cost (an own G-buffer is not drawn
 * either); GetBlurApplied() tells. Velocity is written on moving frames
 * only and dropped after 8 still ones (a change of channels makes the
 * mappers rebuild their shaders), so a still scene allocates none.
 */

#ifndef vtkRadiusMotionBlurPass_h
#define vtkRadiusMotionBlurPass_h

#include "vtkRenderPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkGBufferPass;
class vtkGBufferVolumeFront;
class vtkTextureObject;

class VTKRENDERINGDEFERRED_EXPORT vtkRadiusMotionBlurPass : public vtkRenderPass
{
public:
  static vtkRadiusMotionBlurPass* New();
  vtkTypeMacro(vtkRadiusMotionBlurPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Method
  {
    RADIUS = 0,
    CAMERA_ONLY = 1,
    RECONSTRUCTION = 2,
    COVERAGE = 3
  };

  ///@{
  /**
   * The blur method; see the class description. Default COVERAGE, the most
   * accurate on the report's scenes (Documentation/design.md); RADIUS is
   * the design notes' method. An unknown value is refused with a warning.
   */
  virtual void SetMethod(int method);
  vtkGetMacro(Method, int);
  ///@}

  ///@{
  /**
   * The pass that draws the frame to blur (nullptr: nothing is drawn).
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * The G-buffer whose velocity and depth the pass fills and uses on its own
   * (one is created by default). The pass sets its channels (DEPTH, and
   * VELOCITY while things move): give it one that no other pass changes.
   */
  virtual void SetGBufferPass(vtkGBufferPass* gbuffer);
  vtkGetObjectMacro(GBufferPass, vtkGBufferPass);
  ///@}

  ///@{
  /**
   * Fraction of the frame interval the shutter is open. Default 0.5.
   */
  virtual void SetShutter(double value);
  vtkGetMacro(Shutter, double);
  ///@}

  ///@{
  /**
   * Largest blur radius in pixels (half a streak); faster motion is
   * clamped. Also the tile size of the velocity maxima (8 at the least).
   * Default 32: with COVERAGE closer to accumulation than 16 on four of the
   * six report scenes at about the same cost (Documentation/design.md).
   */
  vtkSetClampMacro(MaximumRadius, int, 1, 64);
  vtkGetMacro(MaximumRadius, int);
  ///@}

  ///@{
  /**
   * Samples per pixel in moving tiles. Default 16.
   */
  vtkSetClampMacro(NumberOfSamples, int, 1, 128);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * In vtkDeferredPipeline: also smear translucent props and volumes (the
   * blur then runs after them; overlays are never blurred). On its own the
   * pass blurs whatever its delegate draws. Default off.
   */
  vtkSetMacro(BlurNonOpaqueProps, bool);
  vtkGetMacro(BlurNonOpaqueProps, bool);
  vtkBooleanMacro(BlurNonOpaqueProps, bool);
  ///@}

  ///@{
  /**
   * Hold the last blurred frame's motion until something moves again. A
   * re-render of an unchanged scene is a still frame, so without this a
   * screenshot taken with vtkWindowToImageFilter's default re-render shows
   * the unblurred picture; with it, each still frame after a blurred one
   * is blurred with that frame's motion again, until the camera or a prop
   * moves (then the new motion counts) or HoldMotion is turned off.
   * For capturing, examples and tools; interactive views want it off (a
   * stopped object would stay blurred). Default off.
   */
  vtkSetMacro(HoldMotion, bool);
  vtkGetMacro(HoldMotion, bool);
  vtkBooleanMacro(HoldMotion, bool);
  ///@}

  ///@{
  /**
   * Subframes per output frame (default 1). As with
   * vtkSimpleMotionBlurPass, the application renders K times per output
   * frame, moving the scene to K evenly spaced times; each render is
   * blurred over its own part of the shutter with the motion since the
   * previous render, and every K-th Render() shows their average (the
   * others show the last average). The count starts at the first render
   * after this is set. Velocity is per render, so each render is blurred
   * over Shutter of the interval since the previous one: for the K renders
   * to tile an output frame's shutter, space them evenly across the whole
   * frame interval with Shutter 1, or across the shutter with no gap
   * between output frames. Clamped to 1..64. See vtkMotionBlurSubFrames.
   */
  virtual void SetSubFrames(int subFrames);
  vtkGetMacro(SubFrames, int);
  ///@}

  /**
   * Add the picture of the framebuffer bound now as one of SubFrames
   * subframes (vtkDeferredPipeline's last stage; Render() does it itself).
   * Returns true on renders that completed an output frame (always with
   * one subframe).
   */
  bool AccumulateSubFrame(const vtkRenderState* s);

  /**
   * Whether the last Render() blurred (false on a static frame).
   */
  vtkGetMacro(BlurApplied, bool);

  /**
   * Draw the delegate's frame, blurred; see the class description.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Blur the colour of the framebuffer bound now (the state's viewport)
   * with the velocity and depth of `gbuffer`, filled this frame at the
   * viewport's size with DEPTH and VELOCITY, or, with `front` rendered this
   * frame, those of the nearest things, volume fronts included (volumes
   * drawn in the colour are then blurred with their own motion). With
   * `frameColor`, a texture of the viewport's size that holds what the
   * framebuffer holds now (the anti-aliasing's resolved frame), the blur
   * reads that instead of copying the framebuffer: one full-screen pass
   * fewer. This is the stage vtkDeferredPipeline runs; Render() is it plus
   * its delegate and own G-buffer. Returns whether it blurred
   * (GetBlurApplied()).
   */
  bool BlurFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer,
    vtkGBufferVolumeFront* front = nullptr, vtkTextureObject* frameColor = nullptr);

  /**
   * GPU memory held by the colour copy and the tile maxima, in bytes.
   */
  vtkTypeInt64 GetAllocatedBytes();

  /**
   * What its last stage (BlurFrame() or AccumulateSubFrame()) drew: the
   * full-screen passes, and the bytes they read and wrote a pixel of the
   * frame, each texture or target counted once a pass (see
   * vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  /**
   * Release textures, framebuffers and shaders (and the delegate's).
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * Take the settings of `other`, not its state, results or GPU resources
   * (vtkDeferredPipeline keeps an instance for each renderer, all with the
   * settings last changed on any of them).
   */
  void CopySettings(vtkRadiusMotionBlurPass* other);

protected:
  vtkRadiusMotionBlurPass();
  ~vtkRadiusMotionBlurPass() override;

  // Release the colour copy and the tile maxima (not the shaders).
  void ReleaseOwnTargets(vtkWindow* w);

  vtkRenderPass* DelegatePass;
  vtkGBufferPass* GBufferPass;
  int Method;
  double Shutter;
  int MaximumRadius;
  int NumberOfSamples;
  bool BlurNonOpaqueProps;
  bool HoldMotion;
  int SubFrames;
  bool BlurApplied;

private:
  vtkRadiusMotionBlurPass(const vtkRadiusMotionBlurPass&) = delete;
  void operator=(const vtkRadiusMotionBlurPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
