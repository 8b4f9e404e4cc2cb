// Passes destroyed or replaced without ReleaseGraphicsResources() give back
// what they hold, quietly: a pipeline with every effect taken off its
// renderer and deleted; a G-buffer replaced on the lighting, SSAO and blur
// passes (and deleted with it); a pass outliving its window. No error is
// printed, and SSAO no longer reads a G-buffer that was replaced and freed
// (ReadAmbientOcclusion says so instead).
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredTestOutput.h"
#include "vtkImageData.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkTestErrorObserver.h"

#include <string>

int TestReleaseOnDestruction(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10, 30, 1, 100);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 2, renderer);
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SSAOOn();
    pipeline->MotionBlurOn();
    pipeline->AntiAliasingOn();
    renderer->SetPass(pipeline);
    for (int frame = 0; frame < 3; ++frame)
    {
      square->AddPosition(0.2, 0, 0);
      window->Render();
    }
    renderer->SetPass(nullptr); // and deleted at the end of the scope
  }
  window->Render();
  check(output->Errors == 0,
    ("a pipeline taken off and deleted: no error (" + output->Last + ")").c_str());

  // A G-buffer replaced after it has rendered, on each pass.
  {
    vtkNew<vtkDeferredSSAOPass> ssao;
    vtkGBufferPass* first = vtkGBufferPass::New();
    ssao->SetGBufferPass(first);
    bool freed = false;
    vtkNew<vtkCallbackCommand> onDelete;
    onDelete->SetClientData(&freed);
    onDelete->SetCallback(
      [](vtkObject*, unsigned long, void* flag, void*) { *static_cast<bool*>(flag) = true; });
    first->AddObserver(vtkCommand::DeleteEvent, onDelete);
    first->Delete(); // the pass holds it
    renderer->SetPass(ssao);
    window->Render();
    vtkNew<vtkImageData> image;
    check(ssao->ReadAmbientOcclusion(image), "SSAO reads its occlusion");
    vtkNew<vtkGBufferPass> replacement;
    ssao->SetGBufferPass(replacement);
    // The props keep the passes that drew them until they are drawn again.
    renderer->SetPass(nullptr);
    window->Render();
    check(freed, "the replaced G-buffer is freed");
    vtkNew<vtkTest::ErrorObserver> warnings;
    ssao->AddObserver(vtkCommand::WarningEvent, warnings);
    check(!ssao->ReadAmbientOcclusion(image) && warnings->GetWarning(),
      "SSAO does not read a replaced, freed G-buffer");
    vtkNew<vtkDeferredLightingPass> lighting;
    renderer->SetPass(lighting);
    window->Render();
    vtkNew<vtkGBufferPass> other;
    lighting->SetGBufferPass(other);
    vtkNew<vtkRadiusMotionBlurPass> blur;
    vtkNew<vtkDeferredLightingPass> delegate;
    blur->SetDelegatePass(delegate);
    renderer->SetPass(blur);
    square->AddPosition(0.2, 0, 0);
    window->Render();
    square->AddPosition(0.2, 0, 0);
    window->Render();
    vtkNew<vtkGBufferPass> third;
    blur->SetGBufferPass(third);
    renderer->SetPass(nullptr);
  }
  window->Render();
  check(output->Errors == 0,
    ("G-buffers replaced and passes deleted: no error (" + output->Last + ")").c_str());

  // A pass that outlives its window.
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    {
      vtkNew<vtkRenderer> other;
      auto otherWindow = vtkGBufferTest::MakeWindow(other, 64, 48);
      vtkGBufferTest::MakeSquare(0, 0, 0, 2, other);
      pipeline->SSAOOn();
      other->SetPass(pipeline);
      otherWindow->Render();
      other->SetPass(nullptr);
    } // the window goes first
  }
  check(
    output->Errors == 0, ("a pass outliving its window: no error (" + output->Last + ")").c_str());
  return check.ExitCode();
}
