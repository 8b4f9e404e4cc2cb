#include "vtkDeferredEffectStages.h"

#include "vtkDeferredFrameReport.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredStage.h"
#include "vtkDeferredStageList.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkGBufferChannels.h"
#include "vtkGBufferPass.h"
#include "vtkRadiusMotionBlurPass.h"

namespace
{
using Graph = vtkDeferredFrameGraph;
using Stage = vtkDeferredFrameGraph::Stage;

std::function<std::string()> NeedsGBuffer(const vtkDeferredStageFrame& frame)
{
  const bool* have = frame.HaveGBuffer;
  return [have]() { return std::string(have && *have ? "" : "no G-buffer this frame"); };
}

void Bind(const vtkDeferredStageFrame& frame)
{
  if (frame.BindTarget)
  {
    frame.BindTarget();
  }
}
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::SSAO(vtkDeferredSSAOPass* ssao, const vtkDeferredStageFrame& frame,
  const std::string& leftOut, bool overFrame, std::function<void()> skip)
{
  Stage stage;
  stage.Name = "SSAO";
  stage.Channels = vtkGBufferChannels::GetBit(vtkGBufferChannels::NORMAL) |
    vtkGBufferChannels::GetBit(vtkGBufferChannels::DEPTH) |
    (ssao->GetOccludeUnlitProps() ? 0 : vtkGBufferChannels::GetBit(vtkGBufferChannels::MATERIAL));
  stage.Reads = { Graph::VolumeFront().Name };
  if (!overFrame)
  {
    stage.Writes = { Graph::AmbientOcclusion().Name };
  }
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [ssao, frame, overFrame]()
  {
    Bind(frame);
    if (!ssao->ComputeAmbientOcclusion(
          frame.State, frame.GBuffer, frame.Context->Get(Graph::VolumeFront())))
    {
      return std::string("the occlusion could not be computed");
    }
    if (!overFrame)
    {
      ssao->WriteAmbientOcclusion(frame.Context, frame.GBuffer);
    }
    if (overFrame)
    {
      Bind(frame);
      if (!ssao->ApplyToTarget(frame.State, frame.GBuffer))
      {
        return std::string("the occlusion could not be applied");
      }
    }
    return std::string();
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(ssao);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::SSAODisplay(vtkDeferredSSAOPass* ssao, const vtkDeferredStageFrame& frame)
{
  Stage stage;
  stage.Name = "SSAO display";
  stage.Reads = { Graph::AmbientOcclusion().Name };
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [ssao, frame]()
  {
    return std::string(ssao->DisplayAmbientOcclusion(frame.State, frame.GBuffer)
        ? ""
        : "no occlusion to show");
  };
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::CompositedGBuffer(
  vtkGBufferPass* gbuffer, std::function<std::string()> fill, std::function<void()> skip)
{
  Stage stage;
  stage.Name = "Composited G-buffer";
  stage.WritesChannels = true;
  stage.Cost = Graph::CountsOf(gbuffer);
  stage.Execute = std::move(fill);
  stage.Skip = std::move(skip);
  return stage;
}

//------------------------------------------------------------------------------
void vtkDeferredEffectStages::ReportNothingToDraw(vtkDeferredFrameReport* report, bool composited)
{
  report->AddStage(composited ? "Composited G-buffer" : "G-buffer", false,
    "nothing to draw into (see the warning)");
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::Registered(vtkDeferredStage* registered,
  const vtkDeferredStageFrame& frame, const std::string& disabled, vtkWindow* window)
{
  Stage stage;
  stage.Name = registered->GetStageName();
  stage.Channels = registered->GetReadChannels();
  stage.Reads = registered->GetReadProducts();
  stage.Writes = registered->GetWrittenProducts();
  stage.LeftOut = registered->GetEnabled() ? "" : disabled;
  stage.StateKey = registered;
  const std::function<std::string()> needsGBuffer = NeedsGBuffer(frame);
  vtkDeferredFrameContext* context = frame.Context;
  stage.LateLeftOut = [needsGBuffer, registered, context]()
  {
    const std::string why = registered->GetReadChannels() != 0 ? needsGBuffer() : "";
    return why.empty() ? registered->GetLeftOutReason(context) : why;
  };
  stage.Execute = [registered, frame]()
  {
    Bind(frame);
    return std::string(registered->Render(frame.Context) ? "" : "it could not draw");
  };
  vtkDeferredFrameContext::StateStore* states = frame.States;
  stage.Skip = [registered, window, states]()
  {
    // What it keeps for this renderer, and what it holds itself.
    if (states)
    {
      vtkDeferredStageList::ReleaseState(registered, *states, window);
    }
    if (window && registered->GetHoldsGraphicsResources())
    {
      registered->ReleaseGraphicsResources(window);
    }
  };
  stage.Cost = Graph::CountsOf(registered);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::AntiAliasing(vtkDeferredTemporalAntiAliasing* antiAliasing,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, int channels,
  std::function<bool()> moving, std::function<void()> skip, const std::string& note,
  std::function<bool()> subFrame, double freshSpeed)
{
  Stage stage;
  stage.Name = "Anti-aliasing";
  stage.Channels = channels;
  stage.LeftOut = leftOut;
  stage.Offers = { Graph::FrameColor().Name }; // the resolved frame, for the blur
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [antiAliasing, frame, moving, subFrame, freshSpeed]()
  {
    Bind(frame);
    const bool resolved = subFrame && subFrame()
      ? antiAliasing->AccumulateSubFrame(frame.State, frame.GBuffer)
      : antiAliasing->Resolve(frame.State, frame.GBuffer, moving(), freshSpeed);
    frame.Context->Set(Graph::FrameColor(), resolved ? antiAliasing->GetResolvedColor() : nullptr);
    return std::string(resolved ? "" : "the history could not be resolved");
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(antiAliasing);
  if (!note.empty())
  {
    stage.Note = [note]() { return note; };
  }
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::MotionBlur(vtkRadiusMotionBlurPass* blur,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, bool* blurred,
  const std::string& nothingMoved, std::function<void()> skip)
{
  Stage stage;
  stage.Name = "Motion blur";
  stage.Channels = vtkGBufferChannels::GetBit(vtkGBufferChannels::DEPTH) |
    vtkGBufferChannels::GetBit(vtkGBufferChannels::VELOCITY);
  stage.Reads = { Graph::VolumeFront().Name, Graph::FrameColor().Name };
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [blur, frame, blurred, nothingMoved]()
  {
    Bind(frame);
    *blurred = blur->BlurFrame(frame.State, frame.GBuffer, frame.Context->Get(Graph::VolumeFront()),
      frame.Context->Get(Graph::FrameColor()));
    return *blurred ? std::string() : nothingMoved;
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(blur);
  return stage;
}
