// Velocity of a static square under camera motion against the analytic
// screen displacement: dolly, pan, and pan with a parallel projection.
#include "vtkGBufferTestUtilities.h"

int TestGBufferVelocityCamera(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer);
  vtkGBufferTest::MakeSquare(0, 0, 0, 40.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->SetChannels(vtkGBufferPass::GetChannelBit(vtkGBufferPass::VELOCITY) |
    vtkGBufferPass::GetChannelBit(vtkGBufferPass::DEPTH));
  renderer->SetPass(gbuffer);
  vtkCamera* camera = renderer->GetActiveCamera();
  const double cx = 200.0, cy = 150.0;

  // Dolly from distance 10 to 9.5: a point drawn at offset s from the centre
  // was drawn at s * 9.5 / 10 before.
  vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
  window->Render();
  vtkGBufferTest::SetCamera(renderer, 0, 0, 9.5, 30.0, 1.0, 100.0);
  window->Render();
  int covered = 0;
  double error = vtkGBufferTest::MaxVelocityError(
    gbuffer,
    [&](double x, double y, double e[2]) {
      e[0] = (x - cx) * (1.0 - 9.5 / 10.0);
      e[1] = (y - cy) * (1.0 - 9.5 / 10.0);
    },
    &covered);
  std::printf("dolly: max error %g px over %d pixels\n", error, covered);
  check(covered == 400 * 300, "the square covers the window");
  check(error <= 0.05, "dolly velocity within 0.05 px");
  check(gbuffer->GetMotionDetected(), "camera motion detected");

  // Pan by (0.25, 0.1): everything moves the other way by d * pixels/unit.
  const double ppu = vtkGBufferTest::PixelsPerUnit(renderer, 9.5);
  vtkGBufferTest::SetCamera(renderer, 0.25, 0.1, 9.5, 30.0, 1.0, 100.0);
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [&](double, double, double e[2]) {
    e[0] = -0.25 * ppu;
    e[1] = -0.1 * ppu;
  });
  std::printf("pan: expected (%g, %g) px, max error %g px\n", -0.25 * ppu, -0.1 * ppu, error);
  check(error <= 0.05, "pan velocity within 0.05 px");

  // Parallel projection: pan by 0.5 with parallel scale 5.
  camera->ParallelProjectionOn();
  camera->SetParallelScale(5.0);
  window->Render();
  const double pppu = vtkGBufferTest::PixelsPerUnit(renderer, 0.0);
  vtkGBufferTest::SetCamera(renderer, 0.75, 0.1, 9.5, 30.0, 1.0, 100.0);
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [&](double, double, double e[2]) {
    e[0] = -0.5 * pppu;
    e[1] = 0.0;
  });
  std::printf("parallel pan: expected %g px, max error %g px\n", -0.5 * pppu, error);
  check(error <= 0.05, "parallel-projection pan velocity within 0.05 px");

  // Zoom of the parallel scale from 5 to 4: offsets grow by 5/4.
  camera->SetParallelScale(4.0);
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [&](double x, double y, double e[2]) {
    e[0] = (x - cx) * (1.0 - 4.0 / 5.0);
    e[1] = (y - cy) * (1.0 - 4.0 / 5.0);
  });
  std::printf("parallel zoom: max error %g px\n", error);
  check(error <= 0.05, "parallel-projection zoom velocity within 0.05 px");

  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
