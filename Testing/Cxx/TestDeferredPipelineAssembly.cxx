// The parts of a vtkAssembly (and a vtkFollower beside it) go into the
// G-buffer, lit as VTK lights them,
// and their motion is seen: a part moving inside its assembly (the
// assembly's own matrix unchanged) is predicted, blurred and given velocity
// from its whole matrix path, while the still part keeps zero velocity.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkAssembly.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPipeline.h"
#include "vtkFollower.h"
#include "vtkPropAssembly.h"
#include "vtkPropCollection.h"
#include "vtkVolume.h"

int TestDeferredPipelineAssembly(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  auto left = vtkGBufferTest::MakeSquare(-1.2, 0, 0, 1.5, nullptr);
  auto right = vtkGBufferTest::MakeSquare(1.2, 0, 0, 1.5, nullptr);
  vtkNew<vtkAssembly> assembly;
  assembly->AddPart(left);
  assembly->AddPart(right);
  assembly->SetPosition(0, 0.5, 0);
  assembly->RotateZ(10);
  renderer->AddActor(assembly);
  check(vtkGBufferPass::CanHold(assembly), "an assembly of actors can be held");
  // A follower (it faces the camera) beside it, held too.
  vtkNew<vtkFollower> follower;
  follower->SetMapper(vtkGBufferTest::MakeSquare(0, 0, 0, 0.8, nullptr)->GetMapper());
  follower->SetPosition(0, -1.6, 0);
  follower->SetCamera(renderer->GetActiveCamera());
  renderer->AddActor(follower);
  check(vtkGBufferPass::CanHold(follower), "a follower can be held");
  // A vtkPropAssembly of actors can be held too; of a volume, not.
  vtkNew<vtkPropAssembly> props;
  props->AddPart(vtkGBufferTest::MakeSquare(0, 0, 0, 1.0, nullptr));
  check(vtkGBufferPass::CanHold(props), "a vtkPropAssembly of actors can be held");
  vtkNew<vtkVolume> volume;
  props->AddPart(volume);
  check(!vtkGBufferPass::CanHold(props), "a vtkPropAssembly with a volume is not");

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "assembly");
  check(lighting->GetForwardProps()->GetNumberOfItems() == 0,
    "the assembly and the follower are in the G-buffer");
  check(d.Covered > 2000 && d.Mean <= 0.5 && d.Max <= 3.0, "its parts look as VTK draws them");
  lighting->ReleaseGraphicsResources(window);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  pipeline->MotionBlurOn();
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  check(!report->GetStageRan(report->FindStage("Motion blur")), "still: no blur");
  vtkGBufferPass* gbuffer = pipeline->GetGBufferPass();
  check(gbuffer->GetMotionTracker()->IsPropTracked(left), "the parts are tracked");

  left->AddPosition(0.2, 0, 0); // inside the assembly
  window->Render();
  report = pipeline->GetFrameReport();
  check(report->GetStageRan(report->FindStage("Motion blur")),
    "a part moving inside its assembly is blurred");
  vtkNew<vtkImageData> velocity;
  check(gbuffer->ReadChannel(vtkGBufferPass::VELOCITY, velocity), "velocity written");
  // Expected: the part's shift through the assembly's rotation, in pixels.
  const double pixels = 0.2 * vtkGBufferTest::PixelsPerUnit(renderer, 10.0);
  double leftSpeed = 0.0;
  double rightSpeed = 0.0;
  vtkDataArray* v = velocity->GetPointData()->GetScalars();
  const int w = velocity->GetDimensions()[0];
  for (vtkIdType k = 0; k < v->GetNumberOfTuples(); ++k)
  {
    const double speed = std::hypot(v->GetComponent(k, 0), v->GetComponent(k, 1));
    double& side = (k % w) < w / 2 ? leftSpeed : rightSpeed;
    side = std::max(side, speed);
  }
  std::printf("part moved %.2f px: left part's largest velocity %.3f px, right part's %.3f px\n",
    pixels, leftSpeed, rightSpeed);
  check(std::abs(leftSpeed - pixels) < 0.05 * pixels, "the moving part has its velocity");
  check(rightSpeed == 0.0, "the still part has none");

  assembly->AddPosition(0, 0.2, 0); // the whole assembly
  window->Render();
  report = pipeline->GetFrameReport();
  check(report->GetStageRan(report->FindStage("Motion blur")), "a moving assembly is blurred");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
