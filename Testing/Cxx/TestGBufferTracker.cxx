// The per-prop velocity tracker: removed, hidden and deleted props leave it,
// it never grows past the props of one frame, and a prop that comes back
// starts again with zero velocity.
#include "vtkDeferredMotionTracker.h"
#include "vtkGBufferTestUtilities.h"

int TestGBufferTracker(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 64, 48);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  auto a = vtkGBufferTest::MakeSquare(-1, 0, 0, 1.0, renderer);
  auto b = vtkGBufferTest::MakeSquare(1, 0, 0, 1.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
  renderer->SetPass(gbuffer);

  window->Render();
  check(gbuffer->GetMotionTracker()->GetNumberOfTrackedProps() == 2, "two drawn props are tracked");
  check(
    gbuffer->GetMotionTracker()->IsPropTracked(a) && gbuffer->GetMotionTracker()->IsPropTracked(b),
    "both props tracked");

  renderer->RemoveActor(b);
  window->Render();
  check(gbuffer->GetMotionTracker()->GetNumberOfTrackedProps() == 1,
    "a removed prop leaves the tracker");
  check(!gbuffer->GetMotionTracker()->IsPropTracked(b), "the removed prop is not tracked");

  // A hidden prop that moved while hidden comes back with zero velocity.
  a->VisibilityOff();
  window->Render();
  check(gbuffer->GetMotionTracker()->GetNumberOfTrackedProps() == 0,
    "a hidden prop leaves the tracker");
  a->SetPosition(0.5, 0, 0);
  a->VisibilityOn();
  window->Render();
  vtkNew<vtkImageData> velocity;
  gbuffer->ReadChannel(vtkGBufferPass::VELOCITY, velocity);
  double largest = 0.0;
  vtkDataArray* v = velocity->GetPointData()->GetScalars();
  for (vtkIdType k = 0; k < v->GetNumberOfTuples(); ++k)
  {
    largest = std::max(largest, std::abs(v->GetComponent(k, 0)) + std::abs(v->GetComponent(k, 1)));
  }
  check(largest == 0.0, "a prop back from hiding starts with zero velocity");

  // Deleting a prop (its last reference gone) leaves no dangling entry.
  renderer->RemoveActor(a);
  a = nullptr;
  window->Render();
  check(gbuffer->GetMotionTracker()->GetNumberOfTrackedProps() == 0,
    "a deleted prop leaves the tracker");

  // Thousands of frames, each with a new prop replacing the last.
  int most = 0;
  vtkSmartPointer<vtkActor> previous;
  for (int frame = 0; frame < 2000; ++frame)
  {
    auto current = vtkGBufferTest::MakeSquare(0, 0, 0, 1.0, renderer);
    if (previous)
    {
      renderer->RemoveActor(previous);
    }
    previous = current;
    window->Render();
    most = std::max(most, gbuffer->GetMotionTracker()->GetNumberOfTrackedProps());
  }
  std::printf("largest tracker size over 2000 frames: %d\n", most);
  check(most == 1, "the tracker holds only the props of the current frame");

  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
