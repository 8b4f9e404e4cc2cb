// vtkDeferredFrameGraph: the one runner of a frame's stages (private).
//
// An orchestrator (vtkDeferredPipeline, vtkDeferredCompositedEffects) lists
// the stages of a frame in the order they run. Each stage declares what it
// reads (G-buffer channels and named products, open: any name), what it writes (products,
// or the G-buffer's channels, or the frame's colour when it names none),
// and whether it runs this frame and why not. The runner then culls the
// stages whose products no running stage reads, gives the union of the
// channels the running stages read, executes the stages in order (each
// timed on the GPU when asked, each entered in the frame report), and calls
// the Skip of every stage that does not run, which gives back what that
// stage holds. Products are handed from stage to stage through the frame
// context (vtkDeferredFrameContext), which lets a stage reach only what it
// declared: a reader sees the product, never the stage that wrote it.
//
// The model is Filament's frame graph (filament/src/fg); see
// Documentation/design.md, "The frame graph".
#ifndef vtkDeferredFrameGraph_h
#define vtkDeferredFrameGraph_h

#include "vtkDeferredFrameContext.h"    // for the products
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWeakPointer.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDeferredFrameReport;
class vtkGBufferVolumeFront;
class vtkOpenGLRenderTimer;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
struct vtkDeferredAmbientOcclusion;

class VTKRENDERINGDEFERRED_NO_EXPORT vtkDeferredFrameGraph
{
public:
  ///@{
  /// The products the built-in stages hand each other (vtkDeferredFrameContext
  /// holds them; a user's stage names its own).
  static vtkDeferredProduct<const vtkDeferredAmbientOcclusion> AmbientOcclusion()
  {
    return { "ao" }; // SSAO's occlusion
  }
  static vtkDeferredProduct<vtkGBufferVolumeFront> VolumeFront()
  {
    return { "volumeFront" }; // the volumes' nearest surface
  }
  /// A texture of the frame as drawn now (the resolve's): valid until a
  /// later stage draws into the frame (the runner then drops it).
  static vtkDeferredProduct<vtkTextureObject> FrameColor() { return { "frameColor" }; }
  ///@}

  /// What a stage that ran drew: its full-screen passes and the bytes they
  /// read and wrote a pixel of the frame (see vtkDeferredStageCost).
  struct Counts
  {
    int FullScreenPasses = -1;
    double BytesRead = -1.0;
    double BytesWritten = -1.0;
  };
  /// The counts a pass keeps of its last stage (its GetStageCost()).
  template <typename Pass>
  static std::function<Counts()> CountsOf(Pass* pass)
  {
    return [pass]()
    {
      double cost[3];
      pass->GetStageCost(cost);
      return Counts{ static_cast<int>(cost[0]), cost[1], cost[2] };
    };
  }

  /// One stage of a frame.
  struct Stage
  {
    std::string Name;
    int Channels = 0;                ///< G-buffer channels it reads (bits)
    std::vector<std::string> Reads;  ///< products it reads; it runs without them too
    std::vector<std::string> Writes; ///< products it writes; none: it draws into the frame
    std::vector<std::string>
      Offers;                    ///< products it writes as well as drawing (never culled for them)
    bool WritesChannels = false; ///< it fills the G-buffer: culled when no one reads a channel
    std::string LeftOut;         ///< why it does not run this frame; "" when it runs
    const void* StateKey = nullptr; ///< the key of its per-renderer state in the context
    /// A reason to leave it out known only once the stages before it ran.
    std::function<std::string()> LateLeftOut;
    /// Its work: "" when done, else why it ran and found nothing to do.
    std::function<std::string()> Execute;
    /// When it does not run: give back what it holds (or keep its history).
    std::function<void()> Skip;
    /// After it ran: what it drew (none: not counted, VTK's own drawing).
    std::function<Counts()> Cost;
    /// After it ran: a note for the report ("" none).
    std::function<std::string()> Note;
  };

  vtkDeferredFrameGraph();
  ~vtkDeferredFrameGraph();
  vtkDeferredFrameGraph(const vtkDeferredFrameGraph&) = delete;
  vtkDeferredFrameGraph& operator=(const vtkDeferredFrameGraph&) = delete;

  /// Start a frame's list: no stages.
  void Clear();
  /// Add a stage; returns its position in the list.
  int Add(Stage stage);

  /// After Execute(): the report's index of the stage at `position`.
  int GetReportIndex(int position) const;

  /// Run the stages from `first` to `last` (positions) `count` times in
  /// one Execute(): subframes of one frame (the first frame's jittered
  /// samples). `begin(k)` is called before pass k (from 0); each stage is
  /// one entry of the report, its time the sum of its passes, its cost that
  /// of one pass. A count below 2 runs every stage once (the default, and
  /// after Clear()).
  void SetSubFrames(int first, int last, int count, std::function<void(int)> begin);
  /// Cull the stages whose products no running stage after them reads, and
  /// return the channels the running stages read.
  int Compile();

  /// Run the compiled list: first the Skip of the stages left out, then
  /// each stage in order into the report, timed on the GPU of `window` when
  /// `timing` (and the Skip of a stage left out late). Each stage runs
  /// between the context's BeginStage() and EndStage(), with what it
  /// declared; the products pass through the context.
  void Execute(vtkDeferredFrameReport* report, vtkOpenGLRenderWindow* window, bool timing,
    vtkDeferredFrameContext* context);

  /// The GPU times of the last Execute() with timing into `report` (the
  /// window's context is made current, and waited for); once a frame.
  void ResolveTimes(vtkDeferredFrameReport* report);

  /// Release the timers.
  void ReleaseGraphicsResources();

private:
  // Run the stage at `position`, pass `pass` of its subframes (its report
  // entry is made on pass 0).
  void RunStage(size_t position, int pass, vtkDeferredFrameReport* report, bool timing,
    vtkDeferredFrameContext* context);
  std::vector<Stage> Stages;
  int SubFrameFirst = 0;
  int SubFrameLast = -1;
  int SubFrameCount = 1;
  std::function<void(int)> SubFrameBegin;
  std::vector<int> ReportIndices; // by position, of the last Execute()

  struct Timer;
  std::vector<std::unique_ptr<Timer>> Timers; // by report index
  vtkWeakPointer<vtkOpenGLRenderWindow> TimerWindow;
  bool TimesPending = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredFrameGraph.h
