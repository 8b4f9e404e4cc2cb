#include "vtkDeferredSelectionRender.h"

#include "vtkCamera.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPassUtilities.h"
#include "vtkDeferredRendererAccess.h"
#include "vtkHardwareSelector.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"

#include <string>
#include <vector>

namespace
{
/// A pick frees and makes nothing: the report keeps what the last frame held.
void ClearReport(vtkDeferredFrameReport* report)
{
  const vtkTypeInt64 bytes = report->GetAllocatedBytes();
  const int channels = report->GetChannels();
  report->Clear();
  report->SetAllocatedBytes(bytes);
  report->SetChannels(channels);
}
}

//------------------------------------------------------------------------------
bool vtkDeferredSelectionRender::IsSelecting(const vtkRenderState* s)
{
  return s && s->GetRenderer() && s->GetRenderer()->GetSelector();
}

//------------------------------------------------------------------------------
bool vtkDeferredSelectionRender::KeyOf(const vtkRenderState* s, Key& key)
{
  vtkRenderer* ren = s ? s->GetRenderer() : nullptr;
  vtkRenderWindow* renWin = ren ? ren->GetRenderWindow() : nullptr;
  if (!renWin)
  {
    return false;
  }
  double background[3];
  ren->GetBackground(background);
  key.Swap = renWin->GetSwapBuffers() != 0;
  key.Samples = renWin->GetMultiSamples();
  key.Black = background[0] == 0.0 && background[1] == 0.0 && background[2] == 0.0 &&
    !ren->GetGradientBackground() && !ren->GetPreserveDepthBuffer() &&
    !ren->GetPreserveColorBuffer();
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeferredSelectionRender::IsDepthPrepass(const vtkRenderState* s) const
{
  Key key;
  if (!this->HaveLastFrame || IsSelecting(s) || !KeyOf(s, key))
  {
    return false;
  }
  return !key.Swap && key.Samples == 0 && key.Black && this->LastFrame.Swap &&
    (!this->LastFrame.Black || this->LastFrame.Samples > 0);
}

//------------------------------------------------------------------------------
bool vtkDeferredSelectionRender::Render(
  const vtkRenderState* s, vtkDeferredFrameReport* report, int* rendered)
{
  *rendered = 0;
  const bool selecting = IsSelecting(s);
  if (!selecting && !this->IsDepthPrepass(s))
  {
    this->HaveLastFrame = KeyOf(s, this->LastFrame);
    return false;
  }
  vtkRenderer* ren = s->GetRenderer();
  vtkHardwareSelector* selector = ren->GetSelector();
  const char* name = selecting ? "Selection" : "Selection depth";
  if (report)
  {
    ClearReport(report);
  }
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    if (report)
    {
      report->AddStage(name, false, "no OpenGL window");
    }
    return true;
  }
  renWin->MakeCurrent();
  vtkOpenGLClearErrorMacro();

  // What vtkOpenGLRenderer draws with no pass: the viewport and the clear
  // (the selector's black background reads as a miss), the lights, then the
  // props.
  if (s->GetFrameBuffer())
  {
    int viewport[4];
    vtkDeferredPassUtilities::GetRenderViewport(s, viewport);
    vtkOpenGLState* ostate = renWin->GetState();
    ostate->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
    if (renWin->GetErase() && ren->GetErase())
    {
      ren->Clear();
    }
  }
  else
  {
    ren->GetActiveCamera()->Render(ren);
  }
  if (ren->GetLightFollowCamera())
  {
    ren->UpdateLightsGeometryToFollowCamera();
  }
  if (vtkOpenGLRenderer* oren = vtkOpenGLRenderer::SafeDownCast(ren))
  {
    oren->UpdateLights();
  }
  vtkOpenGLState::ScopedglEnableDisable depthTest(renWin->GetState(), GL_DEPTH_TEST);
  renWin->GetState()->vtkglEnable(GL_DEPTH_TEST);

  std::string note;
  if (selecting)
  {
    // The selector draws the props with their ids: the renderer's pick
    // list when it has one, as vtkRenderer::UpdateGeometry() does.
    std::vector<vtkProp*> props;
    if (vtkPropCollection* pickFrom = vtkDeferredRendererAccess::GetPickFromProps(ren))
    {
      vtkCollectionSimpleIterator it;
      pickFrom->InitTraversal(it);
      while (vtkProp* prop = pickFrom->GetNextProp(it))
      {
        if (prop->GetVisibility())
        {
          props.push_back(prop);
        }
      }
    }
    else
    {
      props.assign(s->GetPropArray(), s->GetPropArray() + s->GetPropArrayCount());
    }
    if (!props.empty())
    {
      *rendered = selector->Render(ren, props.data(), static_cast<int>(props.size()));
    }
    note = "VTK's selection render (" +
      selector->PassTypeToString(vtkHardwareSelector::PassTypes(selector->GetCurrentPass())) +
      ")";
  }
  else
  {
    // The frame a point selection renders first, for its depth only: the
    // opaque geometry, as VTK's frame writes depth (translucent props and
    // volumes write none), unjittered.
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      *rendered += s->GetPropArray()[i]->RenderOpaqueGeometry(ren);
    }
    note = "the frame a point selection renders for its depth: opaque geometry";
  }
  if (report)
  {
    const int i = report->AddStage(name, true, "");
    note += ", " + std::to_string(*rendered) + " props: no lighting, effect or history";
    report->SetStageNote(i, note.c_str());
  }
  vtkOpenGLCheckErrorMacro("failed after the selection render");
  return true;
}

//------------------------------------------------------------------------------
bool vtkDeferredSelectionRender::IsDelegated(
  const vtkRenderState* s, vtkDeferredFrameReport* report)
{
  if (!IsSelecting(s) && !this->IsDepthPrepass(s))
  {
    this->HaveLastFrame = KeyOf(s, this->LastFrame);
    return false;
  }
  ClearReport(report);
  const int i = report->AddStage("Selection", true, "");
  report->SetStageNote(i, "the delegate draws the selection's render: no effect after it");
  return true;
}
