/**
 * @class   vtkDeferredTemporalAntiAliasing
 * @brief   Temporal anti-aliasing of the deferred frame: jitter, reprojection, history.
 *
 * The G-buffer is single-sampled, so a deferred frame has the jagged edges
 * of a window without multisampling. This stage of vtkDeferredPipeline
 * spreads the samples over time instead: each frame the G-buffer is drawn
 * with a sub-pixel jitter of the projection (GetJitter(), a Halton 2, 3
 * sequence of JitterSequenceLength offsets; vtkGBufferPass::SetJitter()),
 * and Resolve() blends the frame into a history:
 *
 * - the history is fetched where the pixel's surface was last frame, with
 *   the G-buffer's velocity (which has no jitter: velocity, SSAO and motion
 *   blur see the same motion with or without this stage);
 * - it is rejected where it does not belong to the same surfaces: where
 *   last frame's velocity there disagrees with this pixel's (or its
 *   nearest neighbour's) by more than VelocityTolerance, or last frame's
 *   view depth there lies outside the range of the pixel's 3x3
 *   neighbourhood by more than DepthTolerance (disocclusions; the range,
 *   since the jitter moves edges across pixels);
 * - it is clamped to the colours of the pixel's 3x3 neighbourhood
 *   (NeighborhoodClamping), which removes ghosts of what moved away;
 * - the blend gives this frame 1 / n, n the frames accumulated at that
 *   pixel, up to MaximumHistoryFrames (MaximumMovingHistoryFrames where the
 *   pixel moves: its history is resampled each frame).
 *
 * On a still scene the history converges to the average of the jittered
 * frames (GetConverged()). The history restarts on a new size, after a
 * frame without it, on a camera cut (GetCameraCut(): see CameraCutAngle)
 * and on ResetHistory(). Overlays
 * (2D props, text) are drawn after the resolve, without jitter, so they
 * stay sharp.
 *
 * Limits: props VTK draws forward have zero velocity in the G-buffer, so
 * when they move their history trails (the colour clamp bounds it);
 * translucent props and volumes are drawn after the resolve against the
 * jittered depth, so where they meet opaque surfaces their edges move by up
 * to half a pixel from frame to frame; a renderer in a layer above others,
 * or one that does not erase, gets its whole viewport resolved (lower
 * layers included).
 */

#ifndef vtkDeferredTemporalAntiAliasing_h
#define vtkDeferredTemporalAntiAliasing_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkGBufferPass;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkRenderState;
class vtkTextureObject;
class vtkWindow;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredTemporalAntiAliasing : public vtkObject
{
public:
  static vtkDeferredTemporalAntiAliasing* New();
  vtkTypeMacro(vtkDeferredTemporalAntiAliasing, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Frames a still pixel accumulates (the blend gives the newest 1 / n).
   * Default 16: after 16 still frames the picture is the average of 16
   * jittered ones.
   */
  vtkSetClampMacro(MaximumHistoryFrames, int, 1, 256);
  vtkGetMacro(MaximumHistoryFrames, int);
  ///@}

  ///@{
  /**
   * Frames a moving pixel accumulates: its history is resampled and trails
   * what moved a little at every frame, so it is kept short. Default 2, the
   * lowest error of 2, 4 and 8 on the report's moving scenes
   * (Documentation/design.md).
   */
  vtkSetClampMacro(MaximumMovingHistoryFrames, int, 1, 256);
  vtkGetMacro(MaximumMovingHistoryFrames, int);
  ///@}

  ///@{
  /**
   * Length of the jitter sequence (Halton 2, 3), at least 1. Default 16.
   */
  vtkSetClampMacro(JitterSequenceLength, int, 1, 1024);
  vtkGetMacro(JitterSequenceLength, int);
  ///@}

  ///@{
  /**
   * History is kept where last frame's velocity at the reprojected pixel
   * is within VelocityTolerance pixels (plus 10 % of the speed) of this
   * pixel's, and its view depth within DepthTolerance (relative). Defaults
   * 0.5 pixel and 0.05.
   */
  virtual void SetVelocityTolerance(double value);
  vtkGetMacro(VelocityTolerance, double);
  virtual void SetDepthTolerance(double value);
  vtkGetMacro(DepthTolerance, double);
  ///@}

  ///@{
  /**
   * Clamp the history to the colours of the pixel's 3x3 neighbourhood
   * (their range, narrowed to mean +/- 1.25 standard deviations). Default on.
   */
  vtkSetMacro(NeighborhoodClamping, bool);
  vtkGetMacro(NeighborhoodClamping, bool);
  vtkBooleanMacro(NeighborhoodClamping, bool);
  ///@}

  ///@{
  /**
   * A camera cut restarts the history: the view direction turned by more
   * than this many degrees in one frame (default 45), or the point the
   * camera looks at was off last frame's screen.
   */
  virtual void SetCameraCutAngle(double value);
  vtkGetMacro(CameraCutAngle, double);
  ///@}

  ///@{
  /**
   * Jittered subframes the first frame of a history draws in one Render()
   * when vtkDeferredPipeline finishes it (in a multisampled window, or when
   * asked: vtkDeferredPipeline::SetFinishFirstFrame()), so that a picture
   * read back after one Render() is already smooth. Default 0, automatic:
   * in a multisampled window one at each of its sample positions (the
   * edges are covered as the window's own samples cover them) and one at
   * the pixel's centre, else 4 of the jitter sequence. N > 0: N of the
   * jitter sequence. The jitter sequence starts after them.
   */
  vtkSetClampMacro(FirstFrameSubFrames, int, 0, 64);
  vtkGetMacro(FirstFrameSubFrames, int);
  ///@}

  /**
   * Start a finished first frame in the framebuffer bound now: returns the
   * subframes to draw (see SetFirstFrameSubFrames()), and the next jitters
   * (GetJitter()) are theirs: the framebuffer's sample positions and the
   * pixel's centre, when automatic in a multisampled one.
   */
  int BeginFirstFrame(vtkOpenGLRenderWindow* window);

  /**
   * Whether the next Resolve() of renderer `s` starts a new history: none
   * yet, a new viewport size, or a camera cut since the frame `gbuffer`
   * tracked last. Draws nothing.
   */
  bool WillRestartHistory(const vtkRenderState* s, vtkGBufferPass* gbuffer);

  /**
   * The jitter of the next frame, in pixels: the sequence's point minus the
   * sequence's mean (the jitters average to the pixel's centre).
   */
  void GetJitter(double jitter[2]) const;

  /**
   * The k-th jitter of the sequence (k from 0), in pixels: Halton bases 2
   * and 3 of k + 1, minus 0.5. GL-free (tested in C++).
   */
  static void GetJitterOf(int k, double jitter[2]);

  /**
   * Blend the frame in the framebuffer bound now (the state's viewport,
   * drawn with GetJitter()) into the history and write the result back.
   * The G-buffer must hold this frame's view depth, and its velocity when
   * `moving` (nothing moved otherwise). Advances the jitter. When the
   * G-buffer does not match the viewport it draws nothing, restarts the
   * history and returns false; false too if its shaders do not build.
   */
  bool Resolve(const vtkRenderState* s, vtkGBufferPass* gbuffer, bool moving);

  /**
   * As Resolve(), where pixels moving faster than `freshSpeed` (pixels a
   * frame) take this frame alone, with no history: a motion blur after the
   * resolve smears them, and their history would only add its ghosts, while
   * still props keep their smoothing.
   */
  bool Resolve(
    const vtkRenderState* s, vtkGBufferPass* gbuffer, bool moving, double freshSpeed);

  /**
   * As Resolve(), for another jittered subframe of the frame resolved last
   * (the same instant and camera: vtkGBufferPass::RepeatMotion()): it is
   * averaged into the history, with no reprojection and no clamp, and the
   * result written back. Without a history it is Resolve() of a still frame.
   */
  bool AccumulateSubFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer);

  /**
   * The frame the last successful Resolve() wrote back (the viewport's
   * size, RGBA16F): a stage that reads the frame's colour right after it
   * (the motion blur) takes it instead of copying the framebuffer.
   * nullptr before, and after ReleaseGraphicsResources().
   */
  vtkTextureObject* GetResolvedColor();

  /**
   * Forget the history: the next Resolve() starts again.
   */
  void ResetHistory();

  /**
   * Frames resolved since the history last restarted without anything
   * moving (0 after a reset or a moving frame). A finished first frame
   * counts once, with all its subframes.
   */
  vtkGetMacro(StillFrames, int);

  /**
   * Whether the history has converged: MaximumHistoryFrames still frames.
   */
  bool GetConverged() const { return this->StillFrames >= this->MaximumHistoryFrames; }

  /**
   * Times the history restarted (a new size, a gap, a camera cut, a
   * reset) since construction.
   */
  vtkGetMacro(NumberOfHistoryResets, int);

  /**
   * Whether the last Resolve() found a camera cut.
   */
  vtkGetMacro(CameraCut, bool);

  /**
   * GPU memory of the history and the copy of the frame.
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  /**
   * What its last stage drew: the full-screen passes, and the bytes they
   * read and wrote a pixel of the frame, each texture or target counted once
   * a pass (see vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  /**
   * Release the textures and shaders (the history restarts).
   */
  void ReleaseGraphicsResources(vtkWindow* w);

  /**
   * Take the settings of `other`, not its state, results or GPU resources
   * (vtkDeferredPipeline keeps an instance for each renderer, all with the
   * settings last changed on any of them).
   */
  void CopySettings(vtkDeferredTemporalAntiAliasing* other);

protected:
  vtkDeferredTemporalAntiAliasing();
  ~vtkDeferredTemporalAntiAliasing() override;

  int MaximumHistoryFrames;
  int MaximumMovingHistoryFrames;
  int JitterSequenceLength;
  double VelocityTolerance;
  double DepthTolerance;
  bool NeighborhoodClamping;
  double CameraCutAngle;
  int FirstFrameSubFrames;
  int StillFrames;
  int NumberOfHistoryResets;
  bool CameraCut;

private:
  vtkDeferredTemporalAntiAliasing(const vtkDeferredTemporalAntiAliasing&) = delete;
  void operator=(const vtkDeferredTemporalAntiAliasing&) = delete;

  bool IsCameraCut(vtkMatrix4x4* view, vtkMatrix4x4* previousView,
    vtkMatrix4x4* previousProjection, double distance) const;
  bool ResolveFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer, bool moving,
    bool accumulate, double freshSpeed);

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
