/**
 * @class   vtkMotionBlurSubFrames
 * @brief   Averages K blurred subframes into one output frame.
 *
 * As with vtkSimpleMotionBlurPass, the application renders K times per
 * output frame, moving the scene to K evenly spaced times. Each render is
 * blurred over its own part of the shutter with the motion since the
 * previous render (the blur's velocity is per render), and
 * vtkMotionBlurSubFrames sums the pictures: every K-th Accumulate() writes
 * their average into the target; the others show the last average (or,
 * before there is one, their own picture). The sum is kept in float.
 */

#ifndef vtkMotionBlurSubFrames_h
#define vtkMotionBlurSubFrames_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkRenderState;
struct vtkDeferredStageCost;
class vtkWindow;

class VTK_WRAPEXCLUDE VTKRENDERINGDEFERRED_EXPORT vtkMotionBlurSubFrames : public vtkObject
{
public:
  static vtkMotionBlurSubFrames* New();
  vtkTypeMacro(vtkMotionBlurSubFrames, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Add the picture in the framebuffer bound now (the state's viewport) as
   * one of `subFrames` subframes, and put what the frame shows into it.
   * Returns true on the renders that completed an output frame. Its
   * full-screen passes and their bytes are added to `cost`, if given.
   */
  bool Accumulate(const vtkRenderState* s, int subFrames, vtkDeferredStageCost* cost = nullptr);

  /**
   * Subframes summed since the last output frame.
   */
  int GetNumberOfPendingSubFrames() const;

  /**
   * Drop the sum (the next render starts a new output frame).
   */
  void Restart();

  /**
   * GPU memory of the sum, the output and the copy.
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkMotionBlurSubFrames();
  ~vtkMotionBlurSubFrames() override;

private:
  vtkMotionBlurSubFrames(const vtkMotionBlurSubFrames&) = delete;
  void operator=(const vtkMotionBlurSubFrames&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
