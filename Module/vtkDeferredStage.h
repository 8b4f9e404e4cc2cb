/**
 * @class   vtkDeferredStage
 * @brief   A screen-space stage of the deferred frame: what it reads, what it writes, its work.
 *
 * A stage declares the G-buffer channels it reads (ReadChannel()) and the
 * products it reads and writes (ReadProduct(), WriteProduct()); a stage
 * that writes no product draws into the frame. The frame graph of
 * vtkDeferredPipeline (and of vtkDeferredCompositedEffects) allocates the
 * channels the running stages declared, culls a stage whose products no
 * running stage reads, and runs the rest in their order, each from a
 * vtkDeferredFrameContext that holds only what the stage declared.
 *
 * A stage of one's own:
 * @code{.cpp}
 * class MyFog : public vtkDeferredStage
 * {
 * public:
 *   static MyFog* New();
 *   vtkTypeMacro(MyFog, vtkDeferredStage);
 *   bool Render(vtkDeferredFrameContext* context) override
 *   {
 *     vtkTextureObject* depth = context->GetChannelTexture(vtkGBufferChannels::DEPTH);
 *     ... // a full-screen quad: context->RenderQuad(quad, ...)
 *     return true;
 *   }
 * protected:
 *   MyFog() { this->ReadChannel(vtkGBufferChannels::DEPTH); }
 * };
 * pipeline->AddStage(fog, vtkDeferredStage::AFTER_LIGHTING);
 * @endcode
 * Examples/CustomStage.cxx is a whole one. The frame report lists each
 * stage by GetStageName(), with why it was left out (disabled, no
 * G-buffer, GetLeftOutReason()).
 *
 * The built-in effects (eye-dome lighting, outlines) are stages too.
 *
 * @sa vtkDeferredFrameContext vtkDeferredPipeline vtkDeferredCompositedEffects
 */

#ifndef vtkDeferredStage_h
#define vtkDeferredStage_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include <string> // for GetLeftOutReason()
#include <vector> // for the declared products

class vtkDeferredFrameContext;
class vtkWindow;

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredStage : public vtkObject
{
public:
  vtkTypeMacro(vtkDeferredStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The points of the frame where a stage can be added
   * (vtkDeferredPipeline::AddStage()):
   * - AFTER_LIGHTING: the opaque frame is lit (and SSAO applied); before
   *   the anti-aliasing, so that its jittered frame is smoothed too
   *   (eye-dome lighting and outlines are here);
   * - AFTER_ANTI_ALIASING: the opaque frame is resolved; before the motion
   *   blur and what VTK draws forward;
   * - AFTER_OPAQUE: the forward opaque props are drawn; before translucent
   *   props and volumes;
   * - BEFORE_OVERLAYS: everything 3D is drawn (and blurred); before the
   *   2D props.
   */
  enum Point
  {
    AFTER_LIGHTING = 0,
    AFTER_ANTI_ALIASING = 1,
    AFTER_OPAQUE = 2,
    BEFORE_OVERLAYS = 3,
    NUMBER_OF_POINTS = 4
  };
  static const char* GetPointName(int point);

  ///@{
  /**
   * Whether the stage runs (default on). Off, it is left out ("disabled")
   * and gives back what it holds.
   */
  vtkSetMacro(Enabled, bool);
  vtkGetMacro(Enabled, bool);
  vtkBooleanMacro(Enabled, bool);
  ///@}

  ///@{
  /**
   * The name the frame report gives it (default: the class name).
   */
  vtkSetStringMacro(StageName);
  const char* GetStageName();
  ///@}

  ///@{
  /**
   * The G-buffer channels it reads, as bits (vtkGBufferChannels::GetBit()).
   */
  void ReadChannel(int channel);
  vtkSetMacro(ReadChannels, int);
  vtkGetMacro(ReadChannels, int);
  ///@}

  ///@{
  /**
   * The products it reads and writes, by name (a product no running stage
   * writes is nullptr; a stage that writes products nobody reads is culled).
   */
  void ReadProduct(const char* name);
  void WriteProduct(const char* name);
  int GetNumberOfReadProducts() { return static_cast<int>(this->Reads.size()); }
  const char* GetReadProduct(int i);
  int GetNumberOfWrittenProducts() { return static_cast<int>(this->Writes.size()); }
  const char* GetWrittenProduct(int i);
  ///@}

#ifndef __VTK_WRAP__
  const std::vector<std::string>& GetReadProducts() const
  {
    return this->Reads;
  }
  const std::vector<std::string>& GetWrittenProducts() const
  {
    return this->Writes;
  }
#endif

  /**
   * Why it does not run this frame, asked once the stages before it ran;
   * "" (the default) when it runs.
   */
  virtual std::string GetLeftOutReason(vtkDeferredFrameContext* context);

  /**
   * Its work: read what it declared from `context` and draw into the
   * target bound (or write its products). Returns false when it could not
   * (the report says so).
   */
  virtual bool Render(vtkDeferredFrameContext* context) = 0;

  /**
   * What the last Render() drew: { full-screen passes, bytes read a pixel,
   * bytes written a pixel }; -1 each (the default) when it does not say.
   */
  virtual void GetStageCost(double cost[3]);

  /**
   * GPU memory it holds in textures and buffers (not its shaders).
   */
  virtual vtkTypeInt64 GetAllocatedBytes();

  /**
   * Whether it holds any graphics resource (shader, buffer, texture).
   */
  virtual bool GetHoldsGraphicsResources();

  /**
   * Release what it holds in `w`'s context.
   */
  virtual void ReleaseGraphicsResources(vtkWindow* w);

  /**
   * Release a state it kept for one renderer (vtkDeferredFrameContext::SetState())
   * in `w`'s context, before the state is dropped (default: nothing).
   */
  virtual void ReleaseState(vtkObject* state, vtkWindow* w);

protected:
  vtkDeferredStage();
  ~vtkDeferredStage() override;

  bool Enabled;
  char* StageName;
  int ReadChannels;
  std::vector<std::string> Reads;
  std::vector<std::string> Writes;

private:
  vtkDeferredStage(const vtkDeferredStage&) = delete;
  void operator=(const vtkDeferredStage&) = delete;
};

#endif
