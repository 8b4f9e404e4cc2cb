/**
 * @class   vtkGBufferPass
 * @brief   Render a renderer's opaque props once into a G-buffer.
 *
 * vtkGBufferPass draws the opaque geometry of a renderer into a multiple
 * render target framebuffer (the G-buffer) that deferred passes (lighting,
 * ambient occlusion, motion blur) read. It does so by shader replacement on
 * VTK's own poly-data mappers, so every ordinary actor (lookup-table colours,
 * textures, property colours, flat/Gouraud/Phong, lines, points, two-sided
 * surfaces, with or without normals) lands in it as VTK would have drawn it.
 *
 * Channels are allocated only when requested (RequestChannel(), SetChannels())
 * and follow the renderer's viewport size. The depth attachment always exists,
 * since the geometry needs a depth test.
 *
 * Conventions (all in the renderer's view coordinates, VC: camera at the
 * origin looking down -z, +y up, in world units):
 * - ALBEDO: diffuse colour (diffuse coefficient times diffuse colour, after
 *   lookup tables and textures) and ambient colour (ambient coefficient times
 *   ambient colour, after lookup tables and textures): what VTK's lighting
 *   adds as `ambientColor + diffuseColor * diffuseLight`. Both in RGBA16
 *   (unorm: exact for VTK's 8-bit colours). A frame whose props have no
 *   ambient term (ambient coefficient 0, no edges or vertices: VTK's
 *   default) leaves the ambient target out; see GetAmbientLeftOut().
 * - NORMAL: the view-space normal VTK lights with (after the two-sided flip),
 *   octahedral encoded in RG16 (angular error below 0.005 degree).
 *   Props without a usable normal store (0,0,1).
 * - DEPTH: a 32-bit float depth attachment plus the linear view depth
 *   (distance along -z, R32F). Position reconstruction from the linear depth
 *   (see ReconstructViewPosition()) is exact for perspective and parallel
 *   projections and keeps float precision at near/far ratios of 1e8.
 *   Background pixels have window depth 1 and view depth 0.
 * - MATERIAL: specular colour (coefficient times colour) and specular power,
 *   RGBA16F. A power of -1 marks a fragment that VTK draws unlit
 *   (lighting off, or lines and points without normals); VTK then shows
 *   ambient + diffuse colour. -2 marks a pre-lit fragment: VTK's own shader
 *   lit it (PBR materials), and ALBEDO's diffuse colour holds that colour.
 *   -3 marks a pixel of a prop VTK draws forward (vtkGBufferForwardDepth).
 * - VELOCITY: screen-space velocity in pixels per frame, +x right, +y up:
 *   where a surface point is drawn now minus where it was drawn in this
 *   pass's previous Render() (RG32F). Computed from the camera's previous
 *   view and projection and each prop's previous model matrix, all composed
 *   on the CPU in double precision and applied to the view-space position,
 *   so it is immune to VTK's coordinate shift/scale and to huge offsets.
 *   A prop's first frame (and its first after being hidden or removed) has
 *   zero velocity. Props are tracked on every Render(), with or without this
 *   channel, so a pass can request it on the first moving frame only.
 *
 * Only opaque geometry of props the G-buffer can hold (CanHold(): actors
 * drawn through VTK's poly-data mappers) goes into it; the
 * others keep VTK's forward path; their depth goes into it all the same
 * (vtkGBufferForwardDepth). After filling the G-buffer, the pass
 * shows one channel (SetDisplayChannel()) in the renderer's viewport and
 * writes the G-buffer depth there, then lets VTK draw the forward props,
 * translucent props, volumes and overlays on top, so nothing is lost.
 * Passes that compose the frame themselves (vtkDeferredLightingPass) turn
 * the display off.
 *
 * Textures: VTK multiplies the whole lit colour by an actor texture after
 * lighting (without clamping). The G-buffer folds that factor into the
 * diffuse, ambient and specular colours, which gives the same sum.
 */

#ifndef vtkGBufferPass_h
#define vtkGBufferPass_h

#include "vtkGBufferChannels.h" // for Channel
#include "vtkOpenGLRenderPass.h"
#include "vtkRenderingDeferredModule.h" // for export macro
#include "vtkWrappingHints.h"           // for VTK_WRAPEXCLUDE

#include <memory> // for std::unique_ptr

class vtkDeferredMotionTracker;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkProp;
class vtkPropCollection;
class vtkRenderer;
class vtkTextureObject;

class VTKRENDERINGDEFERRED_EXPORT vtkGBufferPass : public vtkOpenGLRenderPass
{
public:
  static vtkGBufferPass* New();
  vtkTypeMacro(vtkGBufferPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The logical channels of the G-buffer.
   */
  enum Channel
  {
    ALBEDO = vtkGBufferChannels::ALBEDO,
    NORMAL = vtkGBufferChannels::NORMAL,
    DEPTH = vtkGBufferChannels::DEPTH,
    MATERIAL = vtkGBufferChannels::MATERIAL,
    VELOCITY = vtkGBufferChannels::VELOCITY,
    NUMBER_OF_CHANNELS = vtkGBufferChannels::NUMBER_OF_CHANNELS
  };

  /**
   * Bit of a channel in the mask of SetChannels(): 1 << channel.
   * Returns 0 (with a warning) for an unknown channel.
   */
  static int GetChannelBit(int channel);

  /**
   * Name of a channel ("Albedo", "Normal", ...), or "Unknown".
   */
  static const char* GetChannelName(int channel);

  ///@{
  /**
   * Which channels are allocated and written, as a mask of channel bits.
   * Default: ALBEDO only. Unknown bits are dropped with a warning.
   */
  void SetChannels(int mask);
  vtkGetMacro(Channels, int);
  ///@}

  /**
   * Add one channel to the ones allocated and written (passes call this for
   * what they read). An unknown channel is ignored with a warning.
   */
  void RequestChannel(int channel);

  /**
   * Whether a channel is requested.
   */
  bool HasChannel(int channel) const;

  ///@{
  /**
   * The channel shown in the viewport after the G-buffer is filled:
   * albedo as is, normals as RGB (n * 0.5 + 0.5), depth as grey (near
   * black, far white over the camera's clipping range), material as
   * (specular intensity, power / 128, lit), velocity as a colour wheel
   * (hue = direction, saturation = speed / VelocityDisplayScale).
   * The displayed channel is requested automatically. Default ALBEDO.
   * An unknown channel is ignored with a warning.
   */
  void SetDisplayChannel(int channel);
  vtkGetMacro(DisplayChannel, int);
  ///@}

  ///@{
  /**
   * Speed in pixels per frame shown fully saturated in the velocity display.
   * Default 16.
   */
  virtual void SetVelocityDisplayScale(double value);
  vtkGetMacro(VelocityDisplayScale, double);
  ///@}

  ///@{
  /**
   * Whether Render() shows the display channel and then draws translucent
   * props, volumes and overlays. Passes that consume the G-buffer turn this
   * off and compose the frame themselves. Default on.
   */
  vtkSetMacro(DisplayEnabled, bool);
  vtkGetMacro(DisplayEnabled, bool);
  vtkBooleanMacro(DisplayEnabled, bool);
  ///@}

  ///@{
  /**
   * The pass that draws the geometry into the G-buffer. By default the pass
   * updates the lights and draws the opaque props itself; a delegate given
   * here replaces that (it is called with the G-buffer bound).
   */
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  /**
   * Fill the G-buffer for s's renderer; see the class description.
   */
  void Render(const vtkRenderState* s) override;

  /**
   * Release the G-buffer textures, framebuffer and shaders.
   */
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /**
   * Whether the G-buffer can hold a prop's opaque geometry: a vtkActor with
   * a vtkOpenGLPolyDataMapper (sphere and stick imposters included; PBR
   * materials are held pre-lit), a vtkDataSetMapper, a vtkGlyph3DMapper, a
   * vtkMoleculeMapper, or a vtkPointGaussianMapper drawing opaque points or
   * splats; an opaque vtkImageSlice with VTK's image slice mapper; or a
   * vtkAssembly or vtkPropAssembly all of whose parts are held. Other props
   * keep VTK's forward path: they are left out of the G-buffer and drawn by
   * its compositor (GetForwardProps()).
   */
  static bool CanHold(vtkProp* prop);

  /**
   * The props of the last frame left to VTK's forward path (see CanHold())
   * that have opaque geometry. Valid until the next Render().
   */
  vtkPropCollection* GetForwardProps();

  ///@{
  /**
   * For the passes that read the G-buffer: the bounds of the props the
   * last frame held (false when it held none); and the props it did not
   * hold drawn over a frame made from it, forward opaque ones, and the
   * translucent ones, volumes and overlays (each returns the props drawn).
   */
  bool GetHeldPropBounds(double bounds[6]);
  int RenderForwardOpaqueProps(const vtkRenderState* s);
  int RenderNonOpaqueProps(const vtkRenderState* s);
  ///@}

  /**
   * Read a channel of the last frame back into `output` as float point data,
   * pixel (0,0) at the bottom left, one point per pixel:
   * - ALBEDO: scalars "Albedo" (diffuse RGB), array "Ambient" (RGB; zero
   *   where the frame left it out).
   * - NORMAL: scalars "Normal" (decoded unit view-space normal).
   * - DEPTH: scalars "Depth" (linear view depth, 0 on the background),
   *   arrays "WindowDepth" (the depth attachment) and "Position"
   *   (reconstructed view-space position, 0 on the background).
   * - MATERIAL: scalars "SpecularColor" (RGB), arrays "SpecularPower" and
   *   "Lighting" (1 lit, 0 unlit, 2 pre-lit: VTK's own shader lit it,
   *   3 a forward prop's depth, see vtkGBufferForwardDepth).
   * - VELOCITY: scalars "Velocity" (pixels per frame, +x right, +y up).
   * Returns false with a warning when the channel is unknown, was not
   * requested, or nothing has been rendered yet. Needs the render window's
   * context (call after Render()).
   */
  bool ReadChannel(int channel, vtkImageData* output);

  /**
   * Make this frame's G-buffer from a window depth texture instead of
   * drawing props: for effects that run on a composited image (see
   * vtkDeferredCompositedEffects), where only colour and depth exist. The
   * channels requested get: DEPTH the view depth (and the depth attachment
   * `windowDepth`'s values), NORMAL the normal of the surface the depth
   * describes, MATERIAL lit everywhere covered, VELOCITY the camera's motion
   * (the tracker follows the camera alone); ALBEDO stays cleared.
   * `windowDepth` must be of the state's viewport size. Returns false, with
   * a warning, when it cannot (then the G-buffer has size 0).
   */
  bool FillFromDepth(const vtkRenderState* s, vtkTextureObject* windowDepth);

  /**
   * View-space position of the pixel centre (x, y) (in G-buffer pixels,
   * possibly fractional) at linear view depth `depth`, using the projection
   * of the last frame. The GLSL twin is gbReconstructPositionVC() in
   * vtkGBufferCommon.glsl. Works for perspective, parallel and off-axis
   * projections.
   */
  void ReconstructViewPosition(double x, double y, double depth, double position[3]) const;

  ///@{
  /**
   * Size in pixels of the G-buffer of the last frame (0 before the first,
   * and after a frame whose G-buffer could not be made).
   */
  int GetWidth() const { return this->Size[0]; }
  int GetHeight() const { return this->Size[1]; }
  ///@}

  /**
   * Textures of the last frame, for passes that read the G-buffer.
   * `index` picks the texture within a channel (ALBEDO: 0 diffuse,
   * 1 ambient). nullptr if the channel is not allocated.
   */
  vtkTextureObject* GetChannelTexture(int channel, int index = 0);

  /**
   * The 32-bit float depth attachment of the last frame.
   */
  vtkTextureObject* GetDepthTexture();

  /**
   * The framebuffer holding the G-buffer (bound while the geometry is drawn).
   */
  vtkOpenGLFramebufferObject* GetFramebuffer();

  /**
   * The projection (row-major, view to clip coordinates) the last frame's
   * G-buffer was drawn with, Jitter included: what a reader reconstructs
   * positions with. The camera matrices without the jitter, this frame's and
   * the last one's, are the tracker's (GetMotionTracker()).
   */
  void GetProjectionMatrix(vtkMatrix4x4* m) const;

  ///@{
  /**
   * A sub-pixel shift of what the G-buffer draws, in pixels (temporal
   * anti-aliasing: vtkDeferredTemporalAntiAliasing), applied to the
   * projection of the mapper shaders it rewrites. Velocity does not see
   * it. Default (0, 0). Props drawn forward, translucent props and volumes
   * are not shifted, nor are point-Gaussian splats and sphere and stick
   * imposters (no VTK position tag to shift at, or a surface computed per
   * fragment): readers rebuild their positions up to the jitter off.
   */
  virtual void SetJitter(double x, double y);
  void SetJitter(const double jitter[2]) { this->SetJitter(jitter[0], jitter[1]); }
  vtkGetVector2Macro(Jitter, double);
  ///@}

  ///@{
  /**
   * Follow deforming data: keep a copy of the points of each actor drawn by
   * VTK's plain poly-data mapper, so that points that move (a warp, a time
   * step) predict motion and get velocity (vtkGBufferDeformation). Off by
   * default, and then only frames that write VELOCITY keep them: a
   * G-buffer without motion blur holds no copy of anyone's points.
   * vtkDeferredPipeline turns it on with motion blur, and
   * vtkRadiusMotionBlurPass for the G-buffer it reads.
   */
  virtual void SetFollowDeformation(bool follow);
  virtual bool GetFollowDeformation();
  vtkBooleanMacro(FollowDeformation, bool);
  ///@}

  /**
   * Number of mappers whose points the G-buffer keeps (see
   * SetFollowDeformation()).
   */
  int GetNumberOfFollowedMappers();

  /**
   * Whether anything moved on screen in the last frame: the camera, or a
   * tracked prop's model matrix. False on a static frame and on the first
   * frame. Motion blur uses this to skip static frames.
   */
  bool GetMotionDetected();

  /**
   * The tracker of camera and prop matrices behind the VELOCITY channel;
   * see vtkDeferredMotionTracker. It keeps each drawn prop's previous model
   * matrix; a prop leaves it after a frame in which it was not drawn
   * (removed, hidden or deleted), so it never holds a dangling pointer.
   */
  vtkDeferredMotionTracker* GetMotionTracker();

  ///@{
  /**
   * For the passes that read velocity, the motion of the next frame, asked
   * once a frame before it is drawn: DecideMotion() returns MOVED when the
   * camera or a prop moved, MOTION when the frame writes velocity (what
   * moved, or with `holdLastBlur` the last frame's motion again) and
   * KEEP_VELOCITY while velocity stays allocated (over a few still frames).
   * ResetMotion() makes the next frame a first one; TrackFrame() counts a
   * frame not drawn into the G-buffer (its matrices for the next one);
   * MarkStaticFrame() a still frame not drawn. RepeatMotion() makes the
   * next Render() another subframe of the frame drawn last (the same
   * instant, another jitter): the tracker does not advance, and velocity is
   * the last frame's again.
   */
  enum MotionFlags
  {
    MOVED = 1,
    MOTION = 2,
    KEEP_VELOCITY = 4
  };
  int DecideMotion(const vtkRenderState* s, bool holdLastBlur);
  bool KeepVelocity(bool moving);
  void ResetMotion();
  void RepeatMotion();
  void TrackFrame(const vtkRenderState* s);
  void MarkStaticFrame();
  ///@}

  /**
   * GPU memory the G-buffer holds now, in bytes: its targets, the forward
   * props' depth target, and the buffers of deforming points' previous
   * positions.
   */
  vtkTypeInt64 GetAllocatedBytes() const;

  /**
   * What its last fill drew: the full-screen passes (FillFromDepth(), the
   * forward props' depth), and the bytes read and written a pixel of the
   * frame, each texture or target counted once a pass; the attachments count
   * once as written (the clear: the geometry's overdraw is not counted; see
   * vtkDeferredFrameReport::GetStageFullScreenPasses()).
   * As { full-screen passes, bytes read a pixel, bytes written a pixel }.
   */
  void GetStageCost(double cost[3]) const;

  /**
   * The channels allocated by the last Render() (a mask of channel bits;
   * the requested ones plus the displayed one).
   */
  int GetAllocatedChannels() const;

  /**
   * Mapper shaders that lacked one of VTK's tags the G-buffer outputs hang
   * on (each is warned about): 0 unless VTK's shaders changed.
   */
  vtkGetMacro(NumberOfInjectionFailures, int);

  /**
   * Whether the last frame left the ALBEDO channel's ambient target out:
   * no prop had an ambient term (vtkProperty::GetAmbient() above 0, front
   * or back, or edges or vertices shown, which VTK colours through it), so
   * the ambient colour is zero everywhere and takes no memory or bandwidth.
   * FillFromDepth() always leaves it out. False without ALBEDO.
   */
  bool GetAmbientLeftOut() const;

  /**
   * Number of Render() calls that filled the G-buffer.
   */
  vtkGetMacro(FrameCount, vtkTypeUInt64);

  /**
   * Number of draw calls of the last frame that wrote the G-buffer.
   */
  vtkGetMacro(NumberOfGBufferDraws, int);

  /**
   * Number of those draws whose prop moved on screen since the last frame
   * (itself or the camera): 0 means every velocity written is zero.
   */
  vtkGetMacro(NumberOfMovingDraws, int);

  ///@{
  /**
   * vtkOpenGLRenderPass API: the G-buffer outputs are added to VTK's
   * poly-data mapper shaders, and their uniforms set per draw.
   */
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;
  ///@}

protected:
  vtkGBufferPass();
  ~vtkGBufferPass() override;

  // Draw the opaque geometry into the bound G-buffer.
  void RenderGeometry(const vtkRenderState* s);

  // Show the display channel in the viewport (x, y, w, h) of the current
  // framebuffer, with the G-buffer depth, then draw translucent props,
  // volumes and overlays.
  void RenderDisplay(const vtkRenderState* s, int x, int y);

  // Make the targets exist at the size and bind them (false, size 0 and one
  // warning when they cannot be made); then this frame's camera matrices.
  // `leftOutTargets`: vtkGBufferTargets::Update()'s.
  bool BeginTargets(vtkOpenGLRenderWindow* renWin, int channels, int width, int height,
    bool& layoutChanged, int leftOutTargets);
  void BeginCamera(vtkRenderer* ren, vtkMatrix4x4* view);

  vtkRenderPass* DelegatePass;
  int Channels;
  int DisplayChannel;
  double VelocityDisplayScale;
  bool DisplayEnabled;
  vtkTypeUInt64 FrameCount;
  int NumberOfGBufferDraws;
  int NumberOfMovingDraws;
  int NumberOfInjectionFailures;
  int Size[2];
  double Jitter[2];
  vtkTimeStamp ShaderStageTime; // when the mapper shaders must change

private:
  vtkGBufferPass(const vtkGBufferPass&) = delete;
  void operator=(const vtkGBufferPass&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
