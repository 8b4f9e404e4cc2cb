// vtkGBufferMotion: what moves in a G-buffer's frames (private).
//
// The motion front end of vtkGBufferPass, one per G-buffer (so per
// renderer): the motion tracker (the props' and camera's matrices, in
// double precision), the deforming data (vtkGBufferDeformation), and the
// velocity uniforms of each draw. The G-buffer pass fills its targets and
// hooks VTK's shaders; this says what moved and by how much.
#ifndef vtkGBufferMotion_h
#define vtkGBufferMotion_h

#include "vtkNew.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkType.h"

#include <unordered_map>

class vtkAbstractMapper;
class vtkDeferredMotionTracker;
class vtkGBufferDeformation;
class vtkInformation;
class vtkMatrix4x4;
class vtkOpenGLVertexArrayObject;
class vtkProp;
class vtkRenderState;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

class VTKRENDERINGDEFERRED_NO_EXPORT vtkGBufferMotion
{
public:
  vtkGBufferMotion();
  ~vtkGBufferMotion();
  vtkGBufferMotion(const vtkGBufferMotion&) = delete;
  vtkGBufferMotion& operator=(const vtkGBufferMotion&) = delete;

  vtkDeferredMotionTracker* GetTracker() { return this->Tracker; }
  int GetNumberOfFollowedMappers() const;

  /// What it follows, set by the G-buffer pass: deforming points when asked
  /// (vtkGBufferPass::SetFollowDeformation()) or when velocity is written;
  /// and whether velocity is allocated now (for KeepVelocity()).
  void SetFollowDeformation(bool follow) { this->FollowDeformation = follow; }
  bool GetFollowDeformation() const { return this->FollowDeformation; }
  void SetWritesVelocity(bool writes) { this->WritesVelocity = writes; }
  void SetVelocityAllocated(bool allocated) { this->VelocityAllocated = allocated; }
  bool FollowsPoints() const { return this->FollowDeformation || this->WritesVelocity; }
  vtkTypeInt64 GetAllocatedBytes() const; // the deforming points' buffers

  /// The very view and projection matrices VTK's mappers use (row-major;
  /// VTK hands them transposed for GL).
  static void CameraMatrices(vtkRenderer* ren, vtkMatrix4x4* view, vtkMatrix4x4* projection);

  /// The projection with a sub-pixel jitter (pixels) of a width x height
  /// image: normalized device x and y move by 2 jitter / size.
  static void JitteredProjection(vtkMatrix4x4* projection, const double jitter[2], int width,
    int height, vtkMatrix4x4* jittered);

  /// Whether a mapper is VTK's plain poly-data mapper, whose vertices are
  /// its input's points one to one (deforming data is followed through them).
  static bool IsDeformable(vtkAbstractMapper* mapper);

  /// Whether the next drawn frame of this state would show motion: the
  /// camera's matrices differ from the last frame's, a prop drawn then has
  /// another model matrix, or (when followed) its points moved. Draws
  /// nothing; false before the second frame.
  bool PredictMotion(const vtkRenderState* s);

  /// A frame with nothing drawn: the matrices (and points) for the next
  /// one, so that the next drawn frame's velocities are right.
  void TrackFrame(const vtkRenderState* s);

  /// Make the next drawn frame a repeat of the last one's motion: the
  /// tracker does not start a new frame, so every prop still there gets the
  /// last frame's velocity (a new one none). For a still re-render that
  /// shows the last blur (vtkRadiusMotionBlurPass::SetHoldMotion()).
  void RepeatLastMotion() { this->RepeatNext = true; }

  /// The start of a drawn frame: the tracker's frame begins (unless it
  /// repeats the last one's motion, RepeatLastMotion(): then it returns
  /// true), every prop of the state is tracked, and deforming points are
  /// recorded when followed.
  bool BeginFrame(const vtkRenderState* s, vtkMatrix4x4* view, vtkMatrix4x4* projection);

  /// Index the held props by their keys while they draw (ClearHeldProps()
  /// after), so that a draw through an actor of VTK's own counts as its prop.
  void IndexHeldProps(vtkProp** props, int count);
  void ClearHeldProps() { this->PropsByKeys.clear(); }

  /// A frame filled from a depth image: only the camera moves what it
  /// shows. `viewToLastClip`: this frame's view to last frame's clip
  /// coordinates. Returns whether the camera moved.
  bool TrackCamera(vtkMatrix4x4* view, vtkMatrix4x4* projection, vtkMatrix4x4* viewToLastClip);

  /// A G-buffer draw's frame uniforms: the jitter (pixels) of a `size`
  /// frame, for what VTK's vertex shader drew (its position tag), and the
  /// projection's inverse (gbJitterClip, gbJitterPixels, gbClipToVC).
  void SetFrameUniforms(vtkShaderProgram* program, const double jitter[2], const int size[2]);

  /// The end of a drawn frame; `withoutVelocity`: the draws were not looked
  /// at (the parts of assemblies keep their entries).
  void EndFrame(bool repeat, bool withoutVelocity);

  /// Forget everything: the next frame is a first frame.
  void Reset();

  /// Whether velocity should be written this frame, given whether something
  /// moves (`moving`, once a frame): on moving frames, and over a few still
  /// frames after one while velocity is allocated, so that a pause in an
  /// interaction does not change the channels (every mapper would rebuild
  /// its shader). The one hysteresis the pipeline and the blur pass share.
  bool KeepVelocity(bool moving);

  /// The motion policy of a frame, the one the pipeline and the blur pass
  /// share: whether something moved (PredictMotion()), whether the frame
  /// writes velocity as if it did (`holdLastBlur`: a still re-render after a
  /// blurred frame repeats the last motion, RepeatLastMotion()), and whether
  /// velocity stays allocated (KeepVelocity()). Once a frame.
  struct Decision
  {
    bool Moved = false;        ///< something really moved
    bool Motion = false;       ///< velocity is written: what moved, or the held blur's
    bool KeepVelocity = false; ///< velocity stays over a few still frames
  };
  Decision Decide(const vtkRenderState* s, bool holdLastBlur);

  /// Count a frame in which nothing moved (PredictMotion() false) without
  /// drawing it: the camera and the props keep their matrices, so the next
  /// frame's velocities are as if this one had been drawn.
  void MarkStaticFrame();

  /// A draw's velocity uniforms (gbPrevVCToClip, gbMoving, gbDeforming).
  /// Returns whether the draw moves.
  bool SetDrawUniforms(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO);

  void ReleaseGraphicsResources(vtkWindow* w);

private:
  // Record the deforming points of the state's props (or drop them all).
  void TrackDeformation(const vtkRenderState* s);
  // What a draw is tracked as (see the .cxx).
  vtkProp* TrackedProp(vtkProp* drawn) const;

  vtkNew<vtkDeferredMotionTracker> Tracker;
  vtkNew<vtkGBufferDeformation> Deformation;
  std::unordered_map<vtkInformation*, vtkProp*> PropsByKeys;
  int StillFrames = 0; // consecutive frames without motion
  bool FollowDeformation = false;
  bool WritesVelocity = false;
  bool VelocityAllocated = false;
  bool RepeatNext = false; // the next drawn frame repeats the last one's motion
};

#endif
// VTK-HeaderTest-Exclude: vtkGBufferMotion.h
