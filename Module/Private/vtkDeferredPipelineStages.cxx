#include "vtkDeferredPipelineStages.h"

#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPropCompositor.h"
#include "vtkGBufferChannels.h"
#include "vtkGBufferPass.h"
#include "vtkGBufferVolumeFront.h"
#include "vtkRadiusMotionBlurPass.h"

namespace
{
using Graph = vtkDeferredFrameGraph;
using Stage = vtkDeferredFrameGraph::Stage;

int Bit(int channel)
{
  return vtkGBufferChannels::GetBit(channel);
}

bool HaveGBuffer(const vtkDeferredStageFrame& frame)
{
  return frame.HaveGBuffer && *frame.HaveGBuffer;
}

// A stage that draws a kind of prop with the compositor.
Stage DrawStage(
  const char* name, const std::string& leftOut, std::function<int()> draw, int* rendered)
{
  Stage stage;
  stage.Name = name;
  stage.LeftOut = leftOut;
  stage.Execute = [draw, rendered]()
  {
    *rendered += draw();
    return std::string();
  };
  return stage;
}
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::GBuffer(vtkGBufferPass* gbuffer, std::function<void()> fill,
  std::function<void()> skip, std::function<std::string()> note)
{
  Stage stage;
  stage.Name = "G-buffer";
  stage.WritesChannels = true;
  stage.Cost = Graph::CountsOf(gbuffer);
  stage.Execute = [fill]()
  {
    fill();
    return std::string();
  };
  stage.Skip = std::move(skip);
  stage.Note = std::move(note);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::RequestedGBuffer(vtkGBufferPass* gbuffer, const vtkRenderState* s,
  const int viewport[4], const int* channels, bool* have, int* rendered)
{
  const int width = viewport[2];
  const int height = viewport[3];
  return GBuffer(
    gbuffer,
    [=]()
    {
      for (int channel = 0; channel < vtkGBufferChannels::NUMBER_OF_CHANNELS; ++channel)
      {
        if (*channels & vtkGBufferChannels::GetBit(channel))
        {
          gbuffer->RequestChannel(channel);
        }
      }
      gbuffer->DisplayEnabledOff();
      gbuffer->Render(s);
      *rendered += gbuffer->GetNumberOfRenderedProps();
      *have = gbuffer->GetWidth() == width && gbuffer->GetHeight() == height;
    },
    nullptr, nullptr);
}

//------------------------------------------------------------------------------
void vtkDeferredPipelineStages::RunOnItsOwn(vtkDeferredFrameGraph& graph,
  vtkDeferredFrameReport* report, vtkDeferredFrameContext* context, const vtkRenderState* s,
  vtkGBufferPass* gbuffer, const int viewport[4], vtkOpenGLRenderWindow* renWin, int* channels)
{
  *channels = graph.Compile();
  const double noJitter[2] = { 0.0, 0.0 };
  context->BeginFrame(s, gbuffer, viewport, noJitter, nullptr, nullptr);
  graph.Execute(report, renWin, false, context);
  context->BeginFrame(nullptr, nullptr, viewport, noJitter, nullptr, nullptr); // held by none
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::Draw(
  const char* name, const std::string& leftOut, std::function<int()> draw, int* rendered)
{
  return DrawStage(name, leftOut, std::move(draw), rendered);
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::ForwardLighting(
  const std::string& leftOut, std::function<int()> draw, int* rendered)
{
  return DrawStage("Forward lighting", leftOut, std::move(draw), rendered);
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::VolumeFront(vtkGBufferVolumeFront* front,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, bool velocity,
  std::function<void()> skip)
{
  Stage stage;
  stage.Name = "Volume front";
  stage.Channels =
    Bit(vtkGBufferChannels::DEPTH) | (velocity ? Bit(vtkGBufferChannels::VELOCITY) : 0);
  stage.Writes = { Graph::VolumeFront().Name };
  stage.LeftOut = leftOut;
  stage.Execute = [front, frame]()
  {
    if (HaveGBuffer(frame) && front->RenderFront(frame.State, frame.GBuffer))
    {
      frame.Context->Set(Graph::VolumeFront(), front);
    }
    return std::string();
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(front);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::DeferredLighting(vtkDeferredLightingPass* lighting,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, std::function<void()> skip)
{
  Stage stage;
  stage.Name = "Deferred lighting";
  stage.LeftOut = leftOut;
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(lighting);
  stage.Channels = Bit(vtkGBufferChannels::NORMAL) | Bit(vtkGBufferChannels::DEPTH) |
    Bit(vtkGBufferChannels::ALBEDO) | Bit(vtkGBufferChannels::MATERIAL);
  stage.Reads = { Graph::AmbientOcclusion().Name };
  stage.Execute = [lighting, frame]()
  {
    if (HaveGBuffer(frame))
    {
      lighting->RenderLighting(frame.State, frame.GBuffer, frame.Context);
    }
    return std::string();
  };
  stage.Note = [lighting]() { return lighting->GetLightsSummary(); };
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::ForwardProps(vtkDeferredPropCompositor* compositor,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, int* rendered)
{
  return DrawStage(
    "Forward props", leftOut,
    [compositor, frame]()
    { return HaveGBuffer(frame) ? compositor->RenderForwardOpaque(frame.State) : 0; },
    rendered);
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::Translucent(vtkDeferredPropCompositor* compositor,
  const vtkDeferredStageFrame& frame, vtkWindow* w, int* rendered)
{
  const vtkRenderState* s = frame.State;
  Stage stage = DrawStage(
    "Translucent", vtkDeferredPropCompositor::HasTranslucent(s) ? "" : "no translucent props",
    [compositor, s]() { return compositor->RenderTranslucent(s); }, rendered);
  stage.Skip = [compositor, w]() { compositor->ReleaseTranslucentResources(w); };
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::Volumes(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame, int* rendered)
{
  const vtkRenderState* s = frame.State;
  return DrawStage(
    "Volumes", vtkDeferredPropCompositor::HasVolumes(s) ? "" : "no volumes",
    [compositor, s]() { return compositor->RenderVolumes(s); }, rendered);
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::Overlays(
  vtkDeferredPropCompositor* compositor, const vtkDeferredStageFrame& frame, int* rendered)
{
  const vtkRenderState* s = frame.State;
  return DrawStage(
    "Overlays", vtkDeferredPropCompositor::HasOverlays(s) ? "" : "no 2D props",
    [compositor, s]() { return compositor->RenderOverlays(s); }, rendered);
}

//------------------------------------------------------------------------------
Stage vtkDeferredPipelineStages::SubFrames(
  vtkRadiusMotionBlurPass* blur, const vtkDeferredStageFrame& frame, const std::string& leftOut)
{
  Stage stage;
  stage.Name = "Subframes";
  stage.LeftOut = leftOut;
  const vtkRenderState* s = frame.State;
  stage.Execute = [blur, s]()
  {
    blur->AccumulateSubFrame(s);
    return std::string();
  };
  stage.Cost = Graph::CountsOf(blur);
  return stage;
}
