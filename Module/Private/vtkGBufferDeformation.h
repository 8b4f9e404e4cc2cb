/**
 * @class   vtkGBufferDeformation
 * @brief   Last frame's points of deforming data, for the G-buffer's velocity.
 *
 * Scientific data mostly moves by changing its points (a time step of a
 * simulation, a warp whose scale changes), not by actor matrices. For each
 * VTK poly-data mapper the G-buffer draws, vtkGBufferDeformation keeps a
 * copy of the points of its last frame's input. When the input's points
 * change and their number does not, the mapper's shaders get the previous
 * points as the vertex attribute gbPrevVertexMC and the matrix taking them
 * to last frame's clip coordinates (gbPrevMCToClip, composed in double with
 * the points taken relative to their centre, so offsets of 1e7 keep their
 * precision); velocity then follows every point. When their number changes
 * (new topology), the prop gets no velocity for that frame.
 *
 * It costs a copy of the points and an upload per deforming mapper and
 * frame, and nothing for data that does not deform (the points' modified
 * time is all that is looked at).
 */

#ifndef vtkGBufferDeformation_h
#define vtkGBufferDeformation_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkMapper;
class vtkMatrix4x4;
class vtkOpenGLVertexArrayObject;
class vtkPolyData;
class vtkShaderProgram;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkGBufferDeformation : public vtkObject
{
public:
  static vtkGBufferDeformation* New();
  vtkTypeMacro(vtkGBufferDeformation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum State
  {
    STILL = 0,            ///< the points did not change since the last frame
    DEFORMED = 1,         ///< they moved, their number kept: previous points available
    TOPOLOGY_CHANGED = 2, ///< their number changed: no velocity this frame
    NEW = 3,              ///< not seen in the last frame: rigid motion only
  };

  /**
   * Look at a mapper's input for frame `frame` (the motion tracker's frame
   * count; once per frame: later calls in the same frame return the same
   * state).
   */
  int Update(vtkMapper* mapper, vtkPolyData* input, vtkTypeUInt64 frame);

  /**
   * Whether the input's points changed since the mapper's last Update(),
   * for motion prediction (false for a mapper not seen before).
   */
  bool Changed(vtkMapper* mapper, vtkPolyData* input) const;

  /**
   * Count a frame in which nothing moved: the points kept stay the last
   * frame's.
   */
  void MarkStaticFrame(vtkTypeUInt64 frame);

  /**
   * For a DEFORMED mapper: bind its previous points to the program's
   * gbPrevVertexMC in `vao`, and set gbPrevMCToClip from `previousMCToClip`
   * (last frame's model to clip, row-major, double) and the points'
   * centre. Returns false if it could not.
   */
  bool Bind(vtkMapper* mapper, vtkShaderProgram* program, vtkOpenGLVertexArrayObject* vao,
    vtkMatrix4x4* previousMCToClip);

  /**
   * Forget the mappers not looked at in `frame`.
   */
  void EndFrame(vtkTypeUInt64 frame);

  /**
   * Forget every mapper and give the points and buffers back.
   */
  void Clear(vtkWindow* w);

  /**
   * Number of mappers whose points are kept.
   */
  int GetNumberOfMappers() const;

  /**
   * GPU memory of the buffers of previous points, in bytes.
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  /**
   * Release the buffers of previous points.
   */
  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkGBufferDeformation();
  ~vtkGBufferDeformation() override;

private:
  vtkGBufferDeformation(const vtkGBufferDeformation&) = delete;
  void operator=(const vtkGBufferDeformation&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
