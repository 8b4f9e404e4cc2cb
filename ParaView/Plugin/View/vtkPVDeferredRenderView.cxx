#include "vtkPVDeferredRenderView.h"

#include "vtkDeferredCompositedEffects.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkImageProcessingPass.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"

#include <sstream>
#include <string>

namespace
{
/// FXAA where the renderer asks for it, in the per-rank pass when no
/// image-processing pass follows. VTK applies the renderer's UseFXAA inside
/// vtkRenderer's own geometry pass, which a render pass replaces; ParaView
/// turns it on for local rendering (1 rank, or data gathered to one) and, in
/// parallel, turns it off on the renderer during the render and applies FXAA
/// once to the composited image. Without this, a 1-rank picture had no FXAA
/// and a 2-rank one had it (up to 75/255 apart on silhouettes). With an
/// image-processing pass (the effects), ParaView applies FXAA after it at
/// every rank count; FXAA here as well (before the effects at 1 rank) put
/// SSAO's edges up to 45/255 apart from 2 ranks'.
class vtkPVDeferredFXAA
{
public:
  void Apply(const vtkRenderState* s)
  {
    vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
    // As vtkRenderer: no FXAA while picking (the selector's buffers hold ids).
    if (renderer && renderer->GetUseFXAA() && !renderer->GetSelector())
    {
      if (!this->Filter)
      {
        this->Filter = vtkSmartPointer<vtkOpenGLFXAAFilter>::New();
      }
      this->Filter->UpdateConfiguration(renderer->GetFXAAOptions());
      this->Filter->Execute(renderer);
    }
  }
  void Release()
  {
    if (this->Filter)
    {
      this->Filter->ReleaseGraphicsResources();
    }
  }

private:
  vtkSmartPointer<vtkOpenGLFXAAFilter> Filter;
};

/// The view's per-rank pass: the pipeline, then FXAA when no effects come
/// after compositing.
class vtkPVDeferredViewPass : public vtkRenderPass
{
public:
  static vtkPVDeferredViewPass* New();
  vtkTypeMacro(vtkPVDeferredViewPass, vtkRenderPass);

  vtkSmartPointer<vtkDeferredPipeline> Pipeline;
  bool EffectsFollow = false;

  void Render(const vtkRenderState* s) override
  {
    this->NumberOfRenderedProps = 0;
    this->Pipeline->Render(s);
    this->NumberOfRenderedProps = this->Pipeline->GetNumberOfRenderedProps();
    if (!this->EffectsFollow)
    {
      this->FXAA.Apply(s);
    }
  }

  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Pipeline->ReleaseGraphicsResources(w);
    this->FXAA.Release();
  }

private:
  vtkPVDeferredFXAA FXAA;
};
vtkStandardNewMacro(vtkPVDeferredViewPass);

/// The image-processing pass ParaView runs on the composited image: the
/// effects (ParaView applies FXAA after it).
class vtkPVDeferredEffectsPass : public vtkImageProcessingPass
{
public:
  static vtkPVDeferredEffectsPass* New();
  vtkTypeMacro(vtkPVDeferredEffectsPass, vtkImageProcessingPass);

  vtkSmartPointer<vtkDeferredCompositedEffects> Effects;

  void SetDelegatePass(vtkRenderPass* delegate) override
  {
    this->Effects->SetDelegatePass(delegate);
    this->Modified();
  }

  void Render(const vtkRenderState* s) override
  {
    this->Effects->Render(s);
    this->NumberOfRenderedProps = this->Effects->GetNumberOfRenderedProps();
  }

  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Effects->ReleaseGraphicsResources(w);
  }
};
vtkStandardNewMacro(vtkPVDeferredEffectsPass);
}

vtkStandardNewMacro(vtkPVDeferredRenderView);

//------------------------------------------------------------------------------
vtkPVDeferredRenderView::vtkPVDeferredRenderView()
  : Pipeline(vtkDeferredPipeline::New())
  , Effects(vtkDeferredCompositedEffects::New())
{
  // The per-rank geometry pass: IceT composites what it draws (as
  // vtkPVRenderViewWithEDL does with its EDL pass). It does what is local to
  // a pixel: the G-buffer and deferred lighting.
  vtkNew<vtkPVDeferredViewPass> pass;
  pass->Pipeline = this->Pipeline;
  this->SynchronizedRenderers->SetRenderPass(pass);
  this->RenderPass = pass;
  vtkNew<vtkPVDeferredEffectsPass> effectsPass;
  effectsPass->Effects = this->Effects;
  this->EffectsPass = effectsPass;
  this->UpdateEffects();
}

//------------------------------------------------------------------------------
vtkPVDeferredRenderView::~vtkPVDeferredRenderView()
{
  this->SynchronizedRenderers->SetImageProcessingPass(nullptr);
  this->SynchronizedRenderers->SetRenderPass(nullptr);
  this->Pipeline->Delete();
  this->Effects->Delete();
}

//------------------------------------------------------------------------------
void vtkPVDeferredRenderView::Render(bool interactive, bool skip_rendering)
{
  if (this->GeometryBounds.IsValid())
  {
    double bounds[6];
    this->GeometryBounds.GetBounds(bounds);
    this->Effects->GetSSAOPass()->SetReferenceBounds(bounds);
  }
  else
  {
    this->Effects->GetSSAOPass()->UnsetReferenceBounds(); // no data: nothing to measure by
  }
  // With volumes or translucent geometry on several ranks ParaView
  // composites in order, and IceT then hands over no depth: the effects
  // after compositing cannot run (the volume was not drawn at all with them).
  const bool ordered = this->GetUseOrderedCompositing();
  if (ordered != this->OrderedCompositing)
  {
    this->OrderedCompositing = ordered;
    this->UpdateEffects();
  }
  this->Superclass::Render(interactive, skip_rendering);
}

//------------------------------------------------------------------------------
void vtkPVDeferredRenderView::UpdateEffects()
{
  // What reads neighbouring pixels (SSAO, motion blur) runs once on the
  // composited image, from its colour and depth (IceT hands the depth over
  // only when asked); anti-aliasing too (its jitter moves every rank's
  // camera alike, its resolve reads neighbours). With neither on, no image-processing pass: the
  // view composites as a plain render view does.
  const bool wanted = this->Effects->GetSSAO() || this->Effects->GetEyeDomeLighting() ||
    this->Effects->GetOutlines() || this->Effects->GetMotionBlur() ||
    this->Effects->GetAntiAliasing();
  if (wanted && this->OrderedCompositing && !this->WarnedOrderedCompositing)
  {
    vtkWarningMacro("SSAO, eye-dome lighting, outlines, anti-aliasing and motion blur are left "
                    "out while ParaView composites in order (volumes or translucent geometry "
                    "on several ranks): IceT gives no depth then.");
    this->WarnedOrderedCompositing = true;
  }
  this->WarnedOrderedCompositing = this->WarnedOrderedCompositing && this->OrderedCompositing;
  const bool effects = wanted && !this->OrderedCompositing;
  if (!effects && this->SynchronizedRenderers->GetImageProcessingPass() && this->GetRenderWindow())
  {
    this->Effects->ReleaseGraphicsResources(this->GetRenderWindow()); // holds nothing when off
  }
  static_cast<vtkPVDeferredViewPass*>(this->RenderPass.Get())->EffectsFollow = effects;
  this->SynchronizedRenderers->SetUseDepthBuffer(effects);
  this->SynchronizedRenderers->SetImageProcessingPass(
    effects ? static_cast<vtkImageProcessingPass*>(this->EffectsPass) : nullptr);
}

//------------------------------------------------------------------------------
vtkDeferredPipeline* vtkPVDeferredRenderView::GetPipeline()
{
  return this->Pipeline;
}

//------------------------------------------------------------------------------
// The switches: the pipeline's own, so a change marks the view modified.
#define vtkPVDeferredRenderViewSwitch(name, pipelineName)                                          \
  void vtkPVDeferredRenderView::Set##name(int on)                                                  \
  {                                                                                                \
    if (this->Pipeline->Get##pipelineName() != (on != 0))                                          \
    {                                                                                              \
      this->Pipeline->Set##pipelineName(on != 0);                                                  \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int vtkPVDeferredRenderView::Get##name()                                                         \
  {                                                                                                \
    return this->Pipeline->Get##pipelineName() ? 1 : 0;                                            \
  }

vtkPVDeferredRenderViewSwitch(DeferredLighting, Lighting);
#undef vtkPVDeferredRenderViewSwitch

// The effects after compositing.
#define vtkPVDeferredRenderViewEffect(name)                                                        \
  void vtkPVDeferredRenderView::Set##name(int on)                                                  \
  {                                                                                                \
    if (this->Effects->Get##name() != (on != 0))                                                   \
    {                                                                                              \
      this->Effects->Set##name(on != 0);                                                           \
      this->UpdateEffects();                                                                       \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  int vtkPVDeferredRenderView::Get##name()                                                         \
  {                                                                                                \
    return this->Effects->Get##name() ? 1 : 0;                                                     \
  }

vtkPVDeferredRenderViewEffect(SSAO);
vtkPVDeferredRenderViewEffect(EyeDomeLighting);
vtkPVDeferredRenderViewEffect(Outlines);
vtkPVDeferredRenderViewEffect(MotionBlur);
vtkPVDeferredRenderViewEffect(AntiAliasing);
#undef vtkPVDeferredRenderViewEffect

//------------------------------------------------------------------------------
// The settings: the stages' setters refuse NaN and infinities with a warning
// (and keep their value) and clamp out-of-range values.
void vtkPVDeferredRenderView::SetSSAORadius(double radius)
{
  const double before = this->GetSSAORadius();
  this->Effects->GetSSAOPass()->SetRadius(radius);
  if (this->GetSSAORadius() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetSSAORadius()
{
  return this->Effects->GetSSAOPass()->GetRadius();
}

void vtkPVDeferredRenderView::SetSSAOIntensity(double intensity)
{
  const double before = this->GetSSAOIntensity();
  this->Effects->GetSSAOPass()->SetIntensity(intensity);
  if (this->GetSSAOIntensity() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetSSAOIntensity()
{
  return this->Effects->GetSSAOPass()->GetIntensity();
}

void vtkPVDeferredRenderView::SetMotionBlurShutter(double shutter)
{
  const double before = this->GetMotionBlurShutter();
  this->Effects->GetMotionBlurPass()->SetShutter(shutter);
  if (this->GetMotionBlurShutter() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetMotionBlurShutter()
{
  return this->Effects->GetMotionBlurPass()->GetShutter();
}

void vtkPVDeferredRenderView::SetMotionBlurSamples(int samples)
{
  const int before = this->GetMotionBlurSamples();
  this->Effects->GetMotionBlurPass()->SetNumberOfSamples(samples);
  if (this->GetMotionBlurSamples() != before)
  {
    this->Modified();
  }
}

int vtkPVDeferredRenderView::GetMotionBlurSamples()
{
  return this->Effects->GetMotionBlurPass()->GetNumberOfSamples();
}

//------------------------------------------------------------------------------
const char* vtkPVDeferredRenderView::GetFrameReportText()
{
  std::ostringstream text;
  // This rank's pipeline, then the effects after compositing (prefixed).
  vtkDeferredFrameReport* report = this->Pipeline->GetFrameReport();
  vtkDeferredFrameReport* after = this->Effects->GetFrameReport();
  if (!this->SynchronizedRenderers->GetImageProcessingPass())
  {
    // The pass is not in the view then: its last report is of another frame.
    const char* why = this->OrderedCompositing ? "ordered compositing (no depth)" : "switched off";
    text << "Composited SSAO: left out: " << (this->Effects->GetSSAO() ? why : "switched off")
         << "\n"
         << "Composited Anti-aliasing: left out: "
         << (this->Effects->GetAntiAliasing() ? why : "switched off") << "\n"
         << "Composited Motion blur: left out: "
         << (this->Effects->GetMotionBlur() ? why : "switched off") << "\n";
  }
  for (int i = 0;
       this->SynchronizedRenderers->GetImageProcessingPass() && i < after->GetNumberOfStages(); ++i)
  {
    // The effects' own G-buffer stage is named "Composited G-buffer" already.
    const std::string name = after->GetStageName(i);
    text << (name.rfind("Composited ", 0) == 0 ? "" : "Composited ") << name << ": ";
    if (after->GetStageRan(i))
    {
      text << "ran";
    }
    else
    {
      text << "left out: " << after->GetStageReason(i);
    }
    text << "\n";
  }
  for (int i = 0; i < report->GetNumberOfStages(); ++i)
  {
    text << report->GetStageName(i) << ": ";
    if (report->GetStageRan(i))
    {
      text << "ran";
    }
    else
    {
      text << "left out: " << report->GetStageReason(i);
    }
    text << "\n";
  }
  if (report->GetNumberOfStages() > 0)
  {
    text << "AllocatedBytes: " << report->GetAllocatedBytes() << "\n";
  }
  this->FrameReportText = text.str();
  return this->FrameReportText.c_str();
}

//------------------------------------------------------------------------------
void vtkPVDeferredRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pipeline:\n";
  this->Pipeline->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Effects (after compositing):\n";
  this->Effects->PrintSelf(os, indent.GetNextIndent());
}
