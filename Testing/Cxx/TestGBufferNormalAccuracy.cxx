// The normal channel against the analytic view-space normal of squares in
// many orientations, front and back facing (two-sided flip included):
// angular error at most 0.005 degree everywhere (the README's bound).
#include "vtkGBufferTestUtilities.h"

#include "vtkMatrix4x4.h"
#include "vtkMinimalStandardRandomSequence.h"

int TestGBufferNormalAccuracy(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  // Camera turned away from the axes, so the view matrix is not trivial.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3, 4, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0.2, 1, 0);
  camera->OrthogonalizeViewUp();
  camera->SetClippingRange(1, 100);
  auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 30.0, renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->SetChannels(vtkGBufferPass::GetChannelBit(vtkGBufferPass::NORMAL));
  renderer->SetPass(gbuffer);

  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  double worst = 0.0;
  int tested = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    square->SetOrientation(0, 0, 0);
    square->RotateWXYZ(random->GetNextRangeValue(0, 360), random->GetNextRangeValue(-1, 1),
      random->GetNextRangeValue(-1, 1), random->GetNextRangeValue(-1, 1));
    // Analytic view-space normal: view * model applied to +z, flipped to
    // face the viewer when the back is seen (two-sided lighting).
    const double* p = square->GetMatrix()->GetData();
    const double world[3] = { p[2], p[6], p[10] };
    vtkMatrix4x4* view = camera->GetViewTransformMatrix();
    double n[3];
    for (int i = 0; i < 3; ++i)
    {
      n[i] = view->GetElement(i, 0) * world[0] + view->GetElement(i, 1) * world[1] +
        view->GetElement(i, 2) * world[2];
    }
    vtkMath::Normalize(n);
    // Facing: compare with the direction from the square's centre to the eye.
    double toEye[3];
    for (int i = 0; i < 3; ++i)
    {
      toEye[i] = camera->GetPosition()[i];
    }
    vtkMath::Normalize(toEye);
    const double facing = vtkMath::Dot(world, toEye);
    if (std::abs(facing) < 0.3)
    {
      continue; // grazing: a sliver of pixels, and the facing test is ambiguous
    }
    if (facing < 0)
    {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
    }
    window->Render();
    vtkNew<vtkImageData> normals;
    gbuffer->ReadChannel(vtkGBufferPass::NORMAL, normals);
    vtkDataArray* values = normals->GetPointData()->GetScalars();
    // The square covers the centre pixel block; sample it.
    for (int j = 65; j < 85; ++j)
    {
      for (int i = 90; i < 110; ++i)
      {
        double got[3];
        values->GetTuple(j * 200 + i, got);
        // atan2 of |a x b| and a . b: acos of a dot product near 1 would
        // measure float rounding of the length, not the angle.
        double cross[3];
        vtkMath::Cross(got, n, cross);
        const double angle =
          vtkMath::DegreesFromRadians(std::atan2(vtkMath::Norm(cross), vtkMath::Dot(got, n)));
        worst = std::max(worst, angle);
        ++tested;
      }
    }
  }
  std::printf("normal channel: max angular error %.5f degree over %d samples\n", worst, tested);
  check(tested >= 20 * 400, "enough orientations tested");
  check(worst <= 0.005, "normal angular error at most 0.005 degree");

  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
