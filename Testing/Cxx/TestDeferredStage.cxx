// The public stage API (vtkDeferredStage, vtkDeferredFrameContext) through
// vtkDeferredPipeline:
// - reads are enforced: a stage that samples a channel or reads a product
//   it did not declare gets nullptr and an error; one that declared it gets it;
// - products are open: a user's product handed from one stage to another,
//   and its writer culled when no running stage reads it (and why);
// - the G-buffer allocates what the running stages declared;
// - state is kept per renderer: two renderers sharing one pipeline each
//   count their own frames; a deleted renderer's state is pruned;
// - AddStage/RemoveStage refuse what they should, a disabled stage is left
//   out ("disabled"), a stage's own reason is reported, and one left out
//   keeps nothing.
#include "vtkGBufferTestUtilities.h"

#include "vtkCommand.h"
#include "vtkDeferredFrameContext.h"
#include "vtkDeferredFrameReport.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredStage.h"
#include "vtkDeferredTestOutput.h"
#include "vtkGBufferChannels.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <string>
#include <vector>

namespace
{
// The errors the frame context raises, caught (an observed error is not
// printed); attached by the stages to the context they are given.
class ContextErrors : public vtkCommand
{
public:
  static ContextErrors* New() { return new ContextErrors; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages.emplace_back(static_cast<const char*>(data));
  }
  void Attach(vtkDeferredFrameContext* context)
  {
    if (!context->HasObserver(vtkCommand::ErrorEvent, this))
    {
      context->AddObserver(vtkCommand::ErrorEvent, this);
    }
  }
  int Count(const std::string& text) const
  {
    int n = 0;
    for (const std::string& message : this->Messages)
    {
      n += message.find(text) != std::string::npos ? 1 : 0;
    }
    return n;
  }
  std::vector<std::string> Messages;
};
vtkNew<ContextErrors> Errors;

// A stage that records what the context gave it.
class ProbeStage : public vtkDeferredStage
{
public:
  static ProbeStage* New();
  vtkTypeMacro(ProbeStage, vtkDeferredStage);
  bool Render(vtkDeferredFrameContext* context) override
  {
    Errors->Attach(context);
    ++this->Renders;
    this->GotDepth = context->GetChannelTexture(vtkGBufferChannels::DEPTH) != nullptr;
    this->GotNormal = context->GetChannelTexture(vtkGBufferChannels::NORMAL) != nullptr;
    this->GotWindowDepth = context->GetDepthTexture() != nullptr;
    this->Product = context->GetProduct("probe.value");
    this->Undeclared = context->GetProduct("somebody.else");
    // Its frames, counted for this renderer.
    vtkIntArray* frames = vtkIntArray::SafeDownCast(context->GetState());
    if (!frames)
    {
      vtkNew<vtkIntArray> made;
      made->InsertNextValue(0);
      context->SetState(made);
      frames = made;
    }
    frames->SetValue(0, frames->GetValue(0) + 1);
    this->Frames = frames->GetValue(0);
    return true;
  }
  std::string GetLeftOutReason(vtkDeferredFrameContext*) override { return this->Reason; }
  int Renders = 0;
  int Frames = 0;
  bool GotDepth = false;
  bool GotNormal = false;
  bool GotWindowDepth = false;
  vtkObject* Product = nullptr;
  vtkObject* Undeclared = nullptr;
  std::string Reason;
};
vtkStandardNewMacro(ProbeStage);

// A stage that writes a product ("probe.value") and draws nothing.
class WriterStage : public vtkDeferredStage
{
public:
  static WriterStage* New();
  vtkTypeMacro(WriterStage, vtkDeferredStage);
  bool Render(vtkDeferredFrameContext* context) override
  {
    Errors->Attach(context);
    ++this->Renders;
    context->SetProduct("probe.value", this->Value);
    context->SetProduct("probe.undeclared", this->Value); // refused
    return true;
  }
  int Renders = 0;
  vtkNew<vtkIntArray> Value;

protected:
  WriterStage() { this->WriteProduct("probe.value"); }
};
vtkStandardNewMacro(WriterStage);

std::string Reason(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const int index = report->FindStage(stage);
  return index < 0 ? "(not listed)" : report->GetStageReason(index);
}

bool Ran(vtkDeferredPipeline* pipeline, const char* stage)
{
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  return report->GetStageRan(report->FindStage(stage));
}
}

int TestDeferredStage(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scoped(output);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 64, 48);
  vtkGBufferTest::MakeSquare(0.0, 0.0, 0.0, 1.0, renderer);
  renderer->ResetCamera();
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetLighting(false); // forward: the G-buffer holds only what the stages read
  renderer->SetPass(pipeline);

  vtkNew<ProbeStage> probe;
  probe->SetStageName("Probe");
  probe->ReadChannel(vtkGBufferChannels::DEPTH);
  probe->ReadProduct("probe.value");
  vtkNew<WriterStage> writer;
  writer->SetStageName("Writer");
  check(pipeline->AddStage(probe, vtkDeferredStage::BEFORE_OVERLAYS), "a stage is added");
  check(!pipeline->AddStage(probe, vtkDeferredStage::AFTER_LIGHTING), "not twice");
  check(!pipeline->AddStage(writer, 99), "not at a point that is not there");
  check(!pipeline->AddStage(nullptr, vtkDeferredStage::AFTER_LIGHTING), "nor none");
  check(pipeline->AddStage(writer, vtkDeferredStage::AFTER_LIGHTING), "the writer is added");
  check(pipeline->GetNumberOfStages() == 4 && pipeline->GetStage(3) == writer.GetPointer(),
    "listed after the built-in eye-dome lighting and outlines, in the order added");
  output->Clear();

  // Declared: DEPTH, and the writer's product. Not declared: NORMAL, another product.
  window->Render();
  check(Ran(pipeline, "Probe") && Ran(pipeline, "Writer"), "both run, and are listed");
  check(probe->GotDepth && probe->GotWindowDepth, "a declared channel is there");
  check(!probe->GotNormal, "an undeclared channel is not");
  check(Errors->Count("reads the G-buffer channel Normal, which it did not declare") == 1,
    "and sampling it is an error");
  check(probe->Product == writer->Value.GetPointer(), "the writer's product reaches the reader");
  check(probe->Undeclared == nullptr && Errors->Count("reads the product \"somebody.else\"") == 1,
    "an undeclared product read is an error");
  check(Errors->Count("writes the product \"probe.undeclared\"") == 1,
    "an undeclared product write is an error");
  check(output->Errors == 0 && Errors->Messages.size() == 3, "and no other");
  check(pipeline->GetGBufferPass()->GetAllocatedChannels() ==
      vtkGBufferChannels::GetBit(vtkGBufferChannels::DEPTH),
    "the G-buffer allocates the channel the stages declared, and no other");

  // The writer is culled when its reader does not run.
  probe->EnabledOff();
  output->Clear();
  window->Render();
  std::printf("probe off: probe \"%s\", writer \"%s\"\n", Reason(pipeline, "Probe").c_str(),
    Reason(pipeline, "Writer").c_str());
  check(Reason(pipeline, "Probe") == "disabled", "a disabled stage is left out, and why");
  check(!Ran(pipeline, "Writer") &&
      Reason(pipeline, "Writer") == "no running stage reads its probe.value",
    "its writer is culled, and why");
  check(writer->Renders == 1, "the culled writer did not run");
  check(pipeline->GetNumberOfStageStates() == 0, "stages left out keep nothing");
  check(output->Errors == 0 && Errors->Messages.size() == 3, "no error");

  // A stage's own reason.
  probe->EnabledOn();
  probe->Reason = "nothing to probe";
  window->Render();
  check(Reason(pipeline, "Probe") == "nothing to probe", "a stage's own reason is reported");
  probe->Reason.clear();

  // Per renderer: a second renderer in the same window shares the pipeline.
  renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  auto second = vtkSmartPointer<vtkRenderer>::New();
  second->SetViewport(0.5, 0.0, 1.0, 1.0);
  vtkGBufferTest::MakeSquare(0.0, 0.0, 0.0, 1.0, second);
  second->ResetCamera();
  second->SetPass(pipeline);
  window->AddRenderer(second);
  probe->Renders = 0;
  writer->EnabledOff(); // (its refused write would be an error each frame)
  for (int frame = 0; frame < 3; ++frame)
  {
    window->Render();
  }
  // (The first renderer's count went on from before; the probe was last
  // drawn by the second, which started at 1.)
  check(probe->Renders == 6, "the stage runs for each renderer");
  check(probe->Frames == 3, "each renderer keeps its own state (the second counted 3)");
  check(pipeline->GetNumberOfStageStates() == 2, "one state for each renderer");
  window->RemoveRenderer(second);
  second->SetPass(nullptr);
  second = nullptr;
  window->Render();
  check(pipeline->GetNumberOfStageStates() == 1, "a deleted renderer's state is pruned");

  // Removed: it runs no more, and what it kept is given back.
  check(pipeline->RemoveStage(probe) && !pipeline->RemoveStage(probe), "removed once");
  check(!pipeline->RemoveStage(pipeline->GetEyeDomeLightingPass()), "a built-in stage stays");
  check(pipeline->GetNumberOfStageStates() == 0, "removed: its state is released");
  window->Render();
  check(Reason(pipeline, "Probe") == "(not listed)", "removed: not in the report");
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
