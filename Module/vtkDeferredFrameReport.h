/**
 * @class   vtkDeferredFrameReport
 * @brief   What a vtkDeferredPipeline frame ran, what it left out and why, its cost.
 *
 * vtkDeferredFrameReport describes the last Render() of a
 * vtkDeferredPipeline: its stages in the order they run, whether each ran,
 * why one was left out ("disabled", "nothing moved since the last frame",
 * "no translucent props", ...), each stage's GPU time from GL timer queries
 * (with vtkDeferredPipeline::SetStageTiming(); -1 without, where the
 * driver has none, or for a stage that did not run), the full-screen
 * passes of each stage that ran and the bytes they read and wrote a pixel
 * (counts that carry over to any GPU), the G-buffer channels that existed,
 * and the GPU memory the pipeline holds.
 *
 * @code{.cpp}
 * renderer->SetPass(pipeline);
 * window->Render();
 * vtkDeferredFrameReport* report = pipeline->GetFrameReport();
 * for (int i = 0; i < report->GetNumberOfStages(); ++i)
 *   cout << report->GetStageName(i) << (report->GetStageRan(i) ? " ran" : " left out: ")
 *        << report->GetStageReason(i) << "\n";
 * @endcode
 *
 * @sa vtkDeferredPipeline
 */

#ifndef vtkDeferredFrameReport_h
#define vtkDeferredFrameReport_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredFrameReport : public vtkObject
{
public:
  static vtkDeferredFrameReport* New();
  vtkTypeMacro(vtkDeferredFrameReport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The stages of the frame, in the order they run: the reason of a stage
   * left out, and a note on one that ran for a reason of the pipeline's own
   * (anti-aliasing in a multisampled window) or left part of its work out
   * (the G-buffer's ambient colour, when no prop has one), "" otherwise. Out-of-range
   * indices give "", false, "", "" and -1.
   */
  int GetNumberOfStages() const;
  const char* GetStageName(int i) const;
  bool GetStageRan(int i) const;
  const char* GetStageReason(int i) const;
  const char* GetStageNote(int i) const;
  double GetStageMilliseconds(int i) const;
  ///@}

  ///@{
  /**
   * What a stage that ran drew last frame: its full-screen passes, and the
   * bytes they read and wrote a pixel of the frame, each texture or target
   * counted once a pass (a half-resolution one a quarter; the G-buffer's
   * geometry is no full-screen pass, its attachments count once as
   * written). -1 where the stage does not count them (VTK's own drawing:
   * forward lighting and props, translucent props, volumes, overlays), or
   * for out-of-range indices. Documentation/design.md says how each
   * stage's counts come about.
   */
  int GetStageFullScreenPasses(int i) const;
  double GetStageBytesRead(int i) const;
  double GetStageBytesWritten(int i) const;
  ///@}

  /**
   * Index of the stage with this name, or -1.
   */
  int FindStage(const char* name) const;

  /**
   * Sum of the stage times that were measured (0 if none was).
   */
  double GetTotalMilliseconds() const;

  /**
   * GPU memory the pipeline's stages hold after the frame, in bytes: the
   * textures and vertex buffers this module allocates (G-buffers, effect
   * targets and histories, deforming points' buffers). Not counted: what
   * VTK's own passes hold while the pipeline drives them (the translucent
   * props' depth peeling or blending targets) and shader programs.
   */
  vtkGetMacro(AllocatedBytes, vtkTypeInt64);

  ///@{
  /**
   * The G-buffer channels allocated after the frame, as vtkGBufferPass
   * channel bits, and whether one of them is there.
   */
  vtkGetMacro(Channels, int);
  bool HasChannel(int channel) const;
  ///@}

  ///@{
  /**
   * The props of the frame that the effects (SSAO, motion blur) could not
   * reach, because the G-buffer cannot hold them: each described as its
   * class and mapper ("vtkActor (vtkOpenGLSphereMapper)"). Listed only when
   * an effect is on.
   */
  int GetNumberOfForwardProps() const;
  const char* GetForwardProp(int i) const;
  ///@}

  ///@{
  /**
   * The props that moved on screen in the frame (their own motion or the
   * camera's) with motion blur on, and that the blur could not reach: each
   * as "DESCRIPTION: moving, not blurred (REASON)". The pipeline warns once
   * for each kind.
   */
  int GetNumberOfUnblurredProps() const;
  const char* GetUnblurredProp(int i) const;
  ///@}

  /**
   * Whether GL timer queries gave the stage times (stage timing on and
   * supported).
   */
  vtkGetMacro(TimingAvailable, bool);

  ///@{
  /**
   * For the pipeline that fills the report.
   */
  void Clear();
  int AddStage(const char* name, bool ran, const char* reason);
  void SetStageNote(int i, const char* note);
  void SetStageLeftOut(int i, const char* reason); // it ran, and found nothing to do
  void SetStageMilliseconds(int i, double ms);
  void SetStageCost(int i, int fullScreenPasses, double bytesRead, double bytesWritten);
  void AddForwardProp(const char* description);
  void AddUnblurredProp(const char* description);
  vtkSetMacro(AllocatedBytes, vtkTypeInt64);
  vtkSetMacro(Channels, int);
  vtkSetMacro(TimingAvailable, bool);
  ///@}

protected:
  vtkDeferredFrameReport();
  ~vtkDeferredFrameReport() override;

  vtkTypeInt64 AllocatedBytes;
  int Channels;
  bool TimingAvailable;

private:
  vtkDeferredFrameReport(const vtkDeferredFrameReport&) = delete;
  void operator=(const vtkDeferredFrameReport&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
