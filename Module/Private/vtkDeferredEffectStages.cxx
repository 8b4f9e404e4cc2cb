#include "vtkDeferredEffectStages.h"

#include "vtkDeferredEyeDomeLighting.h"
#include "vtkDeferredOutlines.h"
#include "vtkDeferredSSAOPass.h"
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

// As NeedsGBuffer, and `empty` when nothing was drawn into it.
std::function<std::string()> NeedsDrawnGBuffer(
  const vtkDeferredStageFrame& frame, const std::string& empty)
{
  const std::function<std::string()> needsGBuffer = NeedsGBuffer(frame);
  vtkGBufferPass* gbuffer = frame.GBuffer;
  return [needsGBuffer, gbuffer, empty]()
  {
    const std::string why = needsGBuffer();
    return !why.empty() || gbuffer->GetNumberOfGBufferDraws() > 0 ? why : empty;
  };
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
  stage.Reads = Graph::Bit(Graph::VOLUME_FRONT);
  stage.Writes = overFrame ? 0 : Graph::Bit(Graph::AMBIENT_OCCLUSION);
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [ssao, frame, overFrame]()
  {
    Bind(frame);
    if (!ssao->ComputeAmbientOcclusion(frame.State, frame.GBuffer, frame.Graph->GetVolumeFront()))
    {
      return std::string("the occlusion could not be computed");
    }
    frame.Graph->SetAmbientOcclusion(ssao->GetAmbientOcclusion(frame.GBuffer));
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
Stage vtkDeferredEffectStages::EyeDomeLighting(
  vtkDeferredEyeDomeLighting* edl, const vtkDeferredStageFrame& frame, const std::string& leftOut)
{
  Stage stage;
  stage.Name = "Eye-dome lighting";
  stage.Channels = vtkGBufferChannels::GetBit(vtkGBufferChannels::DEPTH);
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsDrawnGBuffer(frame, "nothing drawn into the G-buffer to shade");
  stage.Execute = [edl, frame]()
  {
    Bind(frame);
    return std::string(edl->Shade(frame.State, frame.GBuffer) ? "" : "the depth could not be read");
  };
  stage.Cost = Graph::CountsOf(edl);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::Outlines(
  vtkDeferredOutlines* outlines, const vtkDeferredStageFrame& frame, const std::string& leftOut)
{
  Stage stage;
  stage.Name = "Outlines";
  stage.Channels = vtkGBufferChannels::GetBit(vtkGBufferChannels::DEPTH) |
    vtkGBufferChannels::GetBit(vtkGBufferChannels::NORMAL) |
    vtkGBufferChannels::GetBit(vtkGBufferChannels::MATERIAL);
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsDrawnGBuffer(frame, "nothing drawn into the G-buffer to outline");
  stage.Execute = [outlines, frame]()
  {
    Bind(frame);
    return std::string(
      outlines->Draw(frame.State, frame.GBuffer) ? "" : "the depth and normals could not be read");
  };
  stage.Cost = Graph::CountsOf(outlines);
  return stage;
}

//------------------------------------------------------------------------------
Stage vtkDeferredEffectStages::AntiAliasing(vtkDeferredTemporalAntiAliasing* antiAliasing,
  const vtkDeferredStageFrame& frame, const std::string& leftOut, int channels,
  std::function<bool()> moving, std::function<void()> skip)
{
  Stage stage;
  stage.Name = "Anti-aliasing";
  stage.Channels = channels;
  stage.LeftOut = leftOut;
  stage.Offers = Graph::Bit(Graph::FRAME_COLOR); // the resolved frame, for the blur
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [antiAliasing, frame, moving]()
  {
    Bind(frame);
    const bool resolved = antiAliasing->Resolve(frame.State, frame.GBuffer, moving());
    frame.Graph->SetFrameColor(resolved ? antiAliasing->GetResolvedColor() : nullptr);
    return std::string(resolved ? "" : "the history could not be resolved");
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(antiAliasing);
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
  stage.Reads = Graph::Bit(Graph::VOLUME_FRONT) | Graph::Bit(Graph::FRAME_COLOR);
  stage.LeftOut = leftOut;
  stage.LateLeftOut = NeedsGBuffer(frame);
  stage.Execute = [blur, frame, blurred, nothingMoved]()
  {
    Bind(frame);
    *blurred = blur->BlurFrame(frame.State, frame.GBuffer, frame.Graph->GetVolumeFront(),
      frame.Graph->GetFrameColor());
    return *blurred ? std::string() : nothingMoved;
  };
  stage.Skip = std::move(skip);
  stage.Cost = Graph::CountsOf(blur);
  return stage;
}
