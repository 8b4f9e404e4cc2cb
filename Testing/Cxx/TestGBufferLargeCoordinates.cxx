// Huge coordinates and tiny scales: data and camera offset by 1e7, and a
// scene scaled by 1e-6. Position reconstruction stays within 1e-5 of the
// depth and the velocity of a small translation within 0.05 px, because
// velocity is composed in double on the CPU and applied to view-space
// positions (VTK's coordinate shift/scale included).
#include "vtkGBufferTestUtilities.h"

namespace
{
bool RunCase(vtkGBufferTest::Checker& check, double offset, double scale)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer);
  const double distance = 10.0 * scale;
  auto square = vtkGBufferTest::MakeSquare(offset, offset, offset, 6.0 * scale, renderer);
  vtkGBufferTest::SetCamera(
    renderer, offset, offset, offset + distance, 30.0, 0.1 * scale, 100.0 * scale);
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->RequestChannel(vtkGBufferPass::VELOCITY);
  gbuffer->RequestChannel(vtkGBufferPass::DEPTH);
  renderer->SetPass(gbuffer);
  window->Render();

  // Position: every covered pixel lies on the square, at depth `distance`.
  vtkNew<vtkImageData> depth;
  gbuffer->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkDataArray* positions = depth->GetPointData()->GetArray("Position");
  const double halfHeight = std::tan(vtkMath::RadiansFromDegrees(15.0)) * distance;
  double worst = 0.0;
  const int covered = vtkGBufferTest::ForEachCovered(gbuffer, [&](int i, int j, vtkIdType k) {
    const double exact[3] = { (2.0 * (i + 0.5) / 400.0 - 1.0) * halfHeight * 400.0 / 300.0,
      (2.0 * (j + 0.5) / 300.0 - 1.0) * halfHeight, -distance };
    double got[3];
    positions->GetTuple(k, got);
    const double e = std::sqrt(vtkMath::Distance2BetweenPoints(got, exact)) / distance;
    worst = std::isnan(e) ? 1e30 : std::max(worst, e);
  });

  // Velocity of a translation by 0.02 scene units.
  const double ppu = vtkGBufferTest::PixelsPerUnit(renderer, distance);
  square->SetPosition(0.02 * scale, -0.01 * scale, 0);
  window->Render();
  const double velocityError =
    vtkGBufferTest::MaxVelocityError(gbuffer, [&](double, double, double e[2]) {
      e[0] = 0.02 * scale * ppu;
      e[1] = -0.01 * scale * ppu;
    });
  std::printf("offset %g, scale %g: %d pixels, position error %g (relative), velocity "
              "expected (%g, %g) px, error %g px\n",
    offset, scale, covered, worst, 0.02 * scale * ppu, -0.01 * scale * ppu, velocityError);
  check(covered > 50000, "the square covers most of the window");
  check(worst <= 1e-5, "position within 1e-5 of the depth");
  check(velocityError <= 0.05, "velocity within 0.05 px");
  gbuffer->ReleaseGraphicsResources(window);
  return true;
}
}

int TestGBufferLargeCoordinates(int, char*[])
{
  vtkGBufferTest::Checker check;
  RunCase(check, 0.0, 1.0);
  RunCase(check, 1e7, 1.0);
  RunCase(check, 0.0, 1e-6);
  RunCase(check, 1e7, 1e-3);
  return check.ExitCode();
}
