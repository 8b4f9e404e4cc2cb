// Velocity of moving actors against the analytic screen displacement:
// a translated square, a square rotated about the view axis, and a square
// in its first frame (zero velocity even while the camera moves).
#include "vtkGBufferTestUtilities.h"

int TestGBufferVelocityActor(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer);
  const double distance = 10.0;
  vtkGBufferTest::SetCamera(renderer, 0, 0, distance, 30.0, 1.0, 100.0);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 4.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
  gbuffer->RequestChannel(vtkGBufferPass::DEPTH);
  renderer->SetPass(gbuffer);

  // First frame: no history, zero velocity everywhere.
  window->Render();
  int covered = 0;
  double error = vtkGBufferTest::MaxVelocityError(
    gbuffer, [](double, double, double e[2]) { e[0] = e[1] = 0.0; }, &covered);
  std::printf("first frame: max |v| = %g px over %d pixels\n", error, covered);
  check(covered > 10000, "the square covers the view");
  check(error == 0.0, "first frame has exactly zero velocity");
  check(!gbuffer->GetMotionDetected(), "no motion detected on the first frame");

  // Static second frame: still exactly zero, no motion.
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [](double, double, double e[2]) {
    e[0] = e[1] = 0.0;
  });
  check(error == 0.0, "static frame has exactly zero velocity");
  check(!gbuffer->GetMotionDetected(), "no motion detected on a static frame");

  // Translation by (0.3, -0.2, 0) world units at distance 10.
  const double ppu = vtkGBufferTest::PixelsPerUnit(renderer, distance);
  square->SetPosition(0.3, -0.2, 0.0);
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [&](double, double, double e[2]) {
    e[0] = 0.3 * ppu;
    e[1] = -0.2 * ppu;
  });
  std::printf("translation: expected (%g, %g) px, max error %g px\n", 0.3 * ppu, -0.2 * ppu,
    error);
  check(error <= 0.05, "translated actor velocity within 0.05 px");
  check(gbuffer->GetMotionDetected(), "motion detected for a moved actor");

  // Rotation by 7 degrees about the view axis through the screen centre.
  square->SetPosition(0, 0, 0);
  window->Render();
  const double angle = vtkMath::RadiansFromDegrees(7.0);
  square->RotateZ(7.0);
  window->Render();
  error = vtkGBufferTest::MaxVelocityError(gbuffer, [&](double x, double y, double e[2]) {
    // Where the point now at (x, y) was: rotated back by the angle.
    const double cx = 200.0, cy = 150.0;
    const double dx = x - cx, dy = y - cy;
    const double px = cx + std::cos(-angle) * dx - std::sin(-angle) * dy;
    const double py = cy + std::sin(-angle) * dx + std::cos(-angle) * dy;
    e[0] = x - px;
    e[1] = y - py;
  });
  std::printf("rotation: max error %g px\n", error);
  check(error <= 0.05, "rotated actor velocity within 0.05 px");

  // A new actor enters while the camera pans: its first frame is zero,
  // while the square behind it gets the camera's velocity.
  window->Render();
  auto newcomer = vtkGBufferTest::MakeSquare(0, 0, 2.0, 1.0, renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.1, 0, distance);
  camera->SetFocalPoint(0.1, 0, distance - 1.0);
  window->Render();
  vtkNew<vtkImageData> velocity;
  gbuffer->ReadChannel(vtkGBufferPass::VELOCITY, velocity);
  const float* centre = static_cast<float*>(velocity->GetScalarPointer(200, 150, 0));
  const float* corner = static_cast<float*>(velocity->GetScalarPointer(120, 150, 0));
  std::printf("newcomer centre (%g, %g), square (%g, %g) expected (%g, 0)\n", centre[0],
    centre[1], corner[0], corner[1], -0.1 * ppu);
  check(centre[0] == 0.f && centre[1] == 0.f, "an actor's first frame has zero velocity");
  check(std::abs(corner[0] + 0.1 * ppu) <= 0.05 && std::abs(corner[1]) <= 0.05,
    "camera pan velocity on the tracked square");

  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
