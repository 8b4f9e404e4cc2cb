#include "vtkPVDeferredRenderView.h"

#include "vtkDeferredPipeline.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkRenderState.h"
#include "vtkSmartPointer.h"

#include <sstream>

namespace
{
/// The view's per-rank pass: the pipeline, then FXAA where the renderer asks
/// for it. VTK applies the renderer's UseFXAA inside vtkRenderer's own
/// geometry pass, which a render pass replaces; ParaView turns it on for
/// local rendering (1 rank, or data gathered to one) and, in parallel, turns
/// it off on the renderer during the render and applies FXAA once to the
/// composited image (vtkSynchronizedRenderers). Without this, a 1-rank
/// picture had no FXAA and a 2-rank one had it (up to 75/255 apart on
/// silhouettes).
class vtkPVDeferredViewPass : public vtkRenderPass
{
public:
  static vtkPVDeferredViewPass* New();
  vtkTypeMacro(vtkPVDeferredViewPass, vtkRenderPass);

  vtkSmartPointer<vtkDeferredPipeline> Pipeline;

  void Render(const vtkRenderState* s) override
  {
    this->NumberOfRenderedProps = 0;
    this->Pipeline->Render(s);
    this->NumberOfRenderedProps = this->Pipeline->GetNumberOfRenderedProps();
    vtkOpenGLRenderer* renderer = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
    // As vtkRenderer: no FXAA while picking (the selector's buffers hold ids).
    if (renderer && renderer->GetUseFXAA() && !renderer->GetSelector())
    {
      if (!this->FXAA)
      {
        this->FXAA = vtkSmartPointer<vtkOpenGLFXAAFilter>::New();
      }
      this->FXAA->UpdateConfiguration(renderer->GetFXAAOptions());
      this->FXAA->Execute(renderer);
    }
  }

  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Pipeline->ReleaseGraphicsResources(w);
    if (this->FXAA)
    {
      this->FXAA->ReleaseGraphicsResources();
    }
  }

private:
  vtkSmartPointer<vtkOpenGLFXAAFilter> FXAA;
};
vtkStandardNewMacro(vtkPVDeferredViewPass);
}

vtkStandardNewMacro(vtkPVDeferredRenderView);

//------------------------------------------------------------------------------
vtkPVDeferredRenderView::vtkPVDeferredRenderView()
  : Pipeline(vtkDeferredPipeline::New())
{
  // The per-rank geometry pass: IceT composites what it draws (as
  // vtkPVRenderViewWithEDL does with its EDL pass).
  vtkNew<vtkPVDeferredViewPass> pass;
  pass->Pipeline = this->Pipeline;
  this->SynchronizedRenderers->SetRenderPass(pass);
}

//------------------------------------------------------------------------------
vtkPVDeferredRenderView::~vtkPVDeferredRenderView()
{
  this->SynchronizedRenderers->SetRenderPass(nullptr);
  this->Pipeline->Delete();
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
  int vtkPVDeferredRenderView::Get##name() { return this->Pipeline->Get##pipelineName() ? 1 : 0; }

vtkPVDeferredRenderViewSwitch(DeferredLighting, Lighting);
vtkPVDeferredRenderViewSwitch(SSAO, SSAO);
vtkPVDeferredRenderViewSwitch(MotionBlur, MotionBlur);
vtkPVDeferredRenderViewSwitch(AntiAliasing, AntiAliasing);
#undef vtkPVDeferredRenderViewSwitch

//------------------------------------------------------------------------------
// The settings: the stages' setters refuse NaN and infinities with a warning
// (and keep their value) and clamp out-of-range values.
void vtkPVDeferredRenderView::SetSSAORadius(double radius)
{
  const double before = this->GetSSAORadius();
  this->Pipeline->GetSSAOPass()->SetRadius(radius);
  if (this->GetSSAORadius() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetSSAORadius()
{
  return this->Pipeline->GetSSAOPass()->GetRadius();
}

void vtkPVDeferredRenderView::SetSSAOIntensity(double intensity)
{
  const double before = this->GetSSAOIntensity();
  this->Pipeline->GetSSAOPass()->SetIntensity(intensity);
  if (this->GetSSAOIntensity() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetSSAOIntensity()
{
  return this->Pipeline->GetSSAOPass()->GetIntensity();
}

void vtkPVDeferredRenderView::SetMotionBlurShutter(double shutter)
{
  const double before = this->GetMotionBlurShutter();
  this->Pipeline->GetMotionBlurPass()->SetShutter(shutter);
  if (this->GetMotionBlurShutter() != before)
  {
    this->Modified();
  }
}

double vtkPVDeferredRenderView::GetMotionBlurShutter()
{
  return this->Pipeline->GetMotionBlurPass()->GetShutter();
}

void vtkPVDeferredRenderView::SetMotionBlurSamples(int samples)
{
  const int before = this->GetMotionBlurSamples();
  this->Pipeline->GetMotionBlurPass()->SetNumberOfSamples(samples);
  if (this->GetMotionBlurSamples() != before)
  {
    this->Modified();
  }
}

int vtkPVDeferredRenderView::GetMotionBlurSamples()
{
  return this->Pipeline->GetMotionBlurPass()->GetNumberOfSamples();
}

//------------------------------------------------------------------------------
const char* vtkPVDeferredRenderView::GetFrameReportText()
{
  std::ostringstream text;
  vtkDeferredFrameReport* report = this->Pipeline->GetFrameReport();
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
}
