/**
 * @class   vtkDeferredMotionTracker
 * @brief   Per-prop previous-frame matrices for screen-space velocity (no GL).
 *
 * vtkDeferredMotionTracker remembers, from one frame to the next, the
 * camera's view and projection matrices and the model matrix of every prop
 * drawn, and gives for each prop the matrix that takes this frame's view
 * coordinates to last frame's clip coordinates:
 * `prevProjection * prevView * prevModel * inverse(model) * inverse(view)`,
 * composed in double precision, so that 1e7 offsets cancel before the cast
 * to float. vtkGBufferPass applies it to the view-space position its
 * shaders already have to write the VELOCITY channel.
 *
 * A frame is BeginFrame(), then Track() for each prop drawn (the render
 * state's props and the parts and LOD actors that mappers draw), then
 * EndFrame(). A prop drawn in one frame and not in the next leaves the
 * tracker, so it never grows beyond the props of one frame; props are held
 * by weak pointers, so a new prop that reuses a deleted one's address
 * starts again with zero velocity, as does a prop's first frame.
 *
 * PredictMotion() tells, without rendering, whether the next frame would
 * show motion; MarkStaticFrame() counts a frame in which nothing moved
 * without tracking it, so a pipeline can skip drawing on still frames and
 * still have the right previous matrices on the next moving one. View
 * and model matrices count as moved when they differ at all; projections
 * when an entry differs by more than 1e-6 relative (VTK recomputes a tiled
 * viewport's aspect in float, e.g. for vtkWindowToImageFilter's re-render:
 * some 1e-5 pixel, not motion).
 *
 * Matrices are given and returned in VTK's row-major convention
 * (view = world to view, projection = view to clip as VTK's mappers use
 * them: vtkOpenGLCamera::GetKeyMatrices(), transposed).
 *
 * @sa vtkGBufferPass
 */

#ifndef vtkDeferredMotionTracker_h
#define vtkDeferredMotionTracker_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkMatrix4x4;
class vtkProp;

class vtkPropCollection;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredMotionTracker : public vtkObject
{
public:
  static vtkDeferredMotionTracker* New();
  vtkTypeMacro(vtkDeferredMotionTracker, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Start a frame with the camera's matrices (row-major). The first frame
   * (and the first after Reset()) has no previous camera.
   */
  void BeginFrame(vtkMatrix4x4* view, vtkMatrix4x4* projection);

  /**
   * Record a prop drawn in this frame (again in the same frame: no-op).
   * `topLevel` marks one of the render state's props (others are parts of
   * assemblies or the actors LOD props draw). Returns whether the prop
   * moved on screen since the last frame (itself or the camera).
   */
  bool Track(vtkProp* prop, bool topLevel = true);

  /**
   * Record the parts of an assembly (vtkAssembly, vtkPropAssembly) drawn
   * in this frame, each with the whole matrix of its path, as VTK draws
   * it; PredictMotion() then sees a part that moves inside its assembly.
   * Returns the number of parts (0 for a prop that is no assembly).
   */
  int TrackParts(vtkProp* prop);

  /**
   * End the frame: props not drawn in it leave the tracker. With
   * `keepParts` the parts tracked in the last frame but not in this one
   * (a frame whose mapper draws were not looked at) stay, as on a static
   * frame.
   */
  void EndFrame(bool keepParts = false);

  /**
   * This frame's view coordinates to last frame's clip coordinates for a
   * prop tracked in this frame, as a GL (column-major) float matrix; the
   * projection when the prop is new or did not move. Returns false (and
   * the projection) for a prop not tracked in this frame.
   */
  bool GetPreviousViewToClip(vtkProp* prop, float glMatrix[16]) const;

  /**
   * The same matrix in double precision, row-major.
   */
  bool GetPreviousViewToClip(vtkProp* prop, vtkMatrix4x4* matrix) const;

  /**
   * This frame's view coordinates to last frame's clip coordinates for what
   * did not move in the world: the camera's motion alone (double precision,
   * row-major). The projection on a first frame.
   */
  void GetCameraPreviousViewToClip(vtkMatrix4x4* matrix) const;

  /**
   * Whether a prop tracked in this frame moved on screen (itself or the
   * camera) since the last frame.
   */
  bool IsPropMoving(vtkProp* prop) const;

  ///@{
  /**
   * Whether the next frame would show motion: the camera's matrices differ
   * from this frame's, or one of `props` tracked in this frame has another
   * model matrix now. False before the first frame.
   */
  bool PredictMotion(vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkPropCollection* props);
  bool PredictMotion(vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkProp** props, int count);
  ///@}

  /**
   * Count a frame in which nothing moved (PredictMotion() said so) without
   * tracking it: the camera and the props keep their matrices, and the
   * next frame's velocities are as if this one had been tracked.
   */
  void MarkStaticFrame();

  /**
   * Forget everything: the next frame is a first frame.
   */
  void Reset();

  /**
   * Whether anything moved in the current frame: the camera, or a
   * tracked prop's model matrix. False on the first frame.
   */
  vtkGetMacro(MotionDetected, bool);

  /**
   * Whether the camera's matrices changed since the last frame.
   */
  bool GetCameraMoved() const;

  /**
   * Frames begun (or marked static) since construction or Reset().
   */
  vtkGetMacro(FrameCount, vtkTypeUInt64);

  ///@{
  /**
   * The props held now, and whether one is among them.
   */
  int GetNumberOfTrackedProps() const;
  bool IsPropTracked(vtkProp* prop) const;
  ///@}

  ///@{
  /**
   * The camera matrices of this frame and of the last (row-major). Before
   * the second frame the previous ones equal the current ones.
   */
  void GetViewMatrix(vtkMatrix4x4* m) const;
  void GetProjectionMatrix(vtkMatrix4x4* m) const;
  void GetPreviousViewMatrix(vtkMatrix4x4* m) const;
  void GetPreviousProjectionMatrix(vtkMatrix4x4* m) const;
  ///@}

protected:
  vtkDeferredMotionTracker();
  ~vtkDeferredMotionTracker() override;

  bool MotionDetected;
  vtkTypeUInt64 FrameCount;

private:
  vtkDeferredMotionTracker(const vtkDeferredMotionTracker&) = delete;
  // Track with a model matrix given (GL order, 16 values).
  bool TrackWithMatrix(vtkProp* prop, bool topLevel, const double model[16]);
  void operator=(const vtkDeferredMotionTracker&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
