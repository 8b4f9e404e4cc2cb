/**
 * @class   vtkDeferredFrameContext
 * @brief   What a stage of the deferred frame may read and where it draws.
 *
 * The frame graph hands one context to each vtkDeferredStage it runs
 * (vtkDeferredStage::Render()). The context holds:
 * - the G-buffer textures of the channels the stage declared
 *   (vtkDeferredStage::ReadChannel()), and nothing else: asking for a
 *   channel or product the stage did not declare is an error and gives
 *   nullptr;
 * - the products stages hand each other, by name (GetProduct(),
 *   SetProduct()), or in C++ by a typed handle (vtkDeferredProduct<T>);
 * - the render state, the camera, the sub-pixel jitter the G-buffer was
 *   drawn with, the viewport, and the target to draw into (BindTarget(),
 *   RenderQuad());
 * - the state the stage keeps for this window and renderer (GetState(),
 *   SetState()): a pipeline shared by several renderers gives each its own.
 *
 * A context lives for one frame: hold none of its pointers across frames.
 *
 * @sa vtkDeferredStage vtkDeferredPipeline
 */

#ifndef vtkDeferredFrameContext_h
#define vtkDeferredFrameContext_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

#include "vtkSmartPointer.h" // for the state store

#include <map>      // for the state store
#include <memory>   // for std::unique_ptr
#include <string>   // for the product names
#include <typeinfo> // for the typed handles
#include <vector>   // for the declarations

class vtkCamera;
class vtkDeferredStage;
class vtkGBufferPass;
class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderState;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;

/**
 * A typed handle of a product: its name and, in C++, its type. A stage
 * declares the name (vtkDeferredStage::ReadProduct()), and reads it with
 * vtkDeferredFrameContext::Get(handle). New products are new handles.
 */
template <typename T>
struct vtkDeferredProduct
{
  const char* Name;
};

class VTKRENDERINGDEFERRED_EXPORT vtkDeferredFrameContext : public vtkObject
{
public:
  static vtkDeferredFrameContext* New();
  vtkTypeMacro(vtkDeferredFrameContext, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The texture of a G-buffer channel (vtkGBufferChannels) the running
   * stage declared; nullptr, with an error, for one it did not declare, and
   * nullptr when the G-buffer has not got it this frame.
   */
  vtkTextureObject* GetChannelTexture(int channel);

  /**
   * The G-buffer's depth attachment (window depth), for a stage that
   * declared DEPTH; as GetChannelTexture() otherwise.
   */
  vtkTextureObject* GetDepthTexture();

  /**
   * The G-buffer's projection (with the jitter), to reconstruct view
   * positions from DEPTH; identity without a G-buffer.
   */
  void GetProjectionMatrix(vtkMatrix4x4* matrix);

  ///@{
  /**
   * A product by name, as an object: one the running stage declared it
   * reads (GetProduct) or writes (SetProduct); else an error and nullptr.
   * nullptr too when no stage wrote it this frame.
   */
  vtkObject* GetProduct(const char* name);
  void SetProduct(const char* name, vtkObject* value);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * A product by typed handle (C++): as GetProduct()/SetProduct(), and
   * nullptr, with an error, when the product was written with another type.
   */
  template <typename T>
  T* Get(const vtkDeferredProduct<T>& product)
  {
    return static_cast<T*>(const_cast<void*>(this->Find(product.Name, typeid(T*).name())));
  }
  template <typename T>
  void Set(const vtkDeferredProduct<T>& product, T* value)
  {
    this->Store(product.Name, typeid(T*).name(), value, nullptr);
  }
  ///@}
#endif

  ///@{
  /**
   * The state the running stage keeps for this window and renderer
   * (nullptr until it sets one). It is released with the renderer's state
   * (vtkDeferredStage::ReleaseState()).
   */
  vtkObject* GetState();
  void SetState(vtkObject* state);
  ///@}

  /**
   * The renderer, its window and camera, and the render state of the frame.
   */
  vtkRenderer* GetRenderer();
  vtkOpenGLRenderWindow* GetRenderWindow();
  vtkCamera* GetCamera();
  const vtkRenderState* GetRenderState()
  {
    return this->RenderState;
  }

  ///@{
  /**
   * The viewport the frame draws into (x, y, width, height) and its size.
   */
  void GetViewport(int viewport[4]);
  int GetWidth();
  int GetHeight();
  ///@}

  /**
   * The sub-pixel jitter (pixels) the G-buffer was drawn with this frame.
   */
  void GetJitter(double jitter[2]);

  /**
   * Number of props drawn into the G-buffer this frame (0: it is empty).
   */
  int GetNumberOfGBufferDraws();

  /**
   * Bind the target the stage draws into (the frame's framebuffer). The
   * runner binds it before Render(); a stage that drew elsewhere binds it
   * again.
   */
  void BindTarget();

  /**
   * The running stage's full-screen program for this window and renderer,
   * made current: built from `fragmentShader` on first use (and again when
   * the source changes), kept with the stage's state and released with it.
   * Set its uniforms, then draw it with RenderQuad() or
   * RenderQuadOverFrame(). nullptr (with an error) when it does not compile.
   */
  vtkShaderProgram* ReadyQuad(const char* fragmentShader);

  /**
   * Draw the running stage's quad (ReadyQuad()) into the target's
   * viewport, blended with the given factors (colour, then alpha; GL
   * enums), depth test and scissor off. The GL state is restored after.
   */
  void RenderQuad(
    unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha, unsigned int dstAlpha);

  /**
   * The blends of RenderQuad(int) and RenderQuadOverFrame(int), for stages
   * that include no GL header:
   * - REPLACE: the quad's colour and alpha replace the frame's;
   * - OVER: the quad's premultiplied colour over the frame's
   *   (ONE, ONE_MINUS_SRC_ALPHA), the frame's alpha kept;
   * - MULTIPLY: the frame's colour times the quad's, the frame's alpha kept.
   */
  enum Blend
  {
    REPLACE = 0,
    OVER = 1,
    MULTIPLY = 2
  };
  void RenderQuad(int blend);
  void RenderQuadOverFrame(int blend);

  /**
   * As RenderQuad(), depth tested (LEQUAL, no depth writes) against the
   * frame's depth: for a fragment shader that writes gl_FragDepth from the
   * G-buffer's depth, it lands only where the frame shows the G-buffer's
   * surface (not on what was drawn in front of it).
   */
  void RenderQuadOverFrame(
    unsigned int srcColor, unsigned int dstColor, unsigned int srcAlpha, unsigned int dstAlpha);

#ifndef __VTK_WRAP__
  /// What a stage keeps for one window and renderer: its state object and
  /// its full-screen quad.
  struct StageState
  {
    vtkSmartPointer<vtkObject> Object;
    std::shared_ptr<vtkOpenGLQuadHelper> Quad;
    std::string QuadSource;
  };
  /// The stages' states of one renderer, by stage.
  using StateStore = std::map<const void*, StageState>;

  ///@{
  /**
   * For the orchestrators (vtkDeferredPipeline, vtkDeferredCompositedEffects):
   * the frame this context describes (`target` nullptr: the framebuffer
   * bound at the frame's start), the store of the renderer's stage states,
   * and the stage that runs now. BeginStage() declares what the stage may
   * read and write, and under which key its state is kept; EndStage() ends
   * it. Between two stages nothing is checked (the runner's own access).
   */
  void BeginFrame(const vtkRenderState* s, vtkGBufferPass* gbuffer, const int viewport[4],
    const double jitter[2], vtkOpenGLFramebufferObject* target, StateStore* states);
  void BeginStage(const std::string& name, int channels, const std::vector<std::string>& reads,
    const std::vector<std::string>& writes, const void* stateKey);
  void EndStage();
  /// Another jitter for the stages that follow (the first frame's subframes).
  void SetJitter(const double jitter[2]);
  /// Forget the products (a new frame, or one left out late).
  void ClearProducts();
  /// Drop one product (FRAME_COLOR once a stage drew into the frame).
  void RemoveProduct(const char* name);
  ///@}
#endif

  /// The running stage's name ("" between stages).
  const char* GetStageName();

protected:
  vtkDeferredFrameContext();
  ~vtkDeferredFrameContext() override;

  const void* Find(const char* name, const char* type);
  vtkOpenGLQuadHelper* GetQuad(); // the running stage's (ReadyQuad())
  void Store(const char* name, const char* type, const void* value, vtkObject* object);

  const vtkRenderState* RenderState = nullptr;

private:
  vtkDeferredFrameContext(const vtkDeferredFrameContext&) = delete;
  void operator=(const vtkDeferredFrameContext&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
