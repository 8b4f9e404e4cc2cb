// View-space position reconstruction from the depth channel at a near/far
// ratio of 1e8 (1e-3 to 1e5), perspective and parallel: squares at view
// depths from 0.01 to 10000, each filling a quarter of the window, are
// reconstructed with a relative error below 1e-5 of their depth.
#include "vtkGBufferTestUtilities.h"

namespace
{
// Largest |reconstructed - analytic| / depth over covered pixels, where the
// analytic position is the pixel centre's ray (or parallel line) at the
// depth of the square that covers it.
double MaxRelativeError(vtkGBufferPass* gbuffer, vtkRenderer* renderer, int* covered)
{
  vtkNew<vtkImageData> depth;
  gbuffer->ReadChannel(vtkGBufferPass::DEPTH, depth);
  vtkDataArray* positions = depth->GetPointData()->GetArray("Position");
  vtkDataArray* viewDepth = depth->GetPointData()->GetScalars();
  vtkCamera* camera = renderer->GetActiveCamera();
  const double halfHeight = camera->GetParallelProjection()
    ? camera->GetParallelScale()
    : std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  double worst = 0.0;
  *covered = vtkGBufferTest::ForEachCovered(gbuffer, [&](int i, int j, vtkIdType k) {
    const double ndcX = 2.0 * (i + 0.5) / 400.0 - 1.0;
    const double ndcY = 2.0 * (j + 0.5) / 300.0 - 1.0;
    // The square behind this pixel (by quadrant) and its exact depth.
    const double squareDepth = (i < 200 ? (j < 150 ? 0.01 : 1.0) : (j < 150 ? 100.0 : 1e4));
    const double scale = camera->GetParallelProjection() ? 1.0 : squareDepth;
    const double exact[3] = { ndcX * halfHeight * (400.0 / 300.0) * scale,
      ndcY * halfHeight * scale, -squareDepth };
    double got[3];
    positions->GetTuple(k, got);
    const double error = std::sqrt(vtkMath::Distance2BetweenPoints(got, exact)) / squareDepth;
    const double depthError = std::abs(viewDepth->GetComponent(k, 0) - squareDepth) / squareDepth;
    worst = std::max(worst, std::max(error, depthError));
    if (std::isnan(error))
    {
      worst = 1e30;
    }
  });
  return worst;
}

void AddQuadrantSquares(vtkRenderer* renderer, bool parallel)
{
  const double depths[4] = { 0.01, 1.0, 100.0, 1e4 };
  const double signs[4][2] = { { -1, -1 }, { -1, 1 }, { 1, -1 }, { 1, 1 } };
  for (int q = 0; q < 4; ++q)
  {
    // Each square fills its quadrant (and a little more toward the edge).
    const double extent = parallel ? 4.0 : depths[q] * 0.6;
    vtkGBufferTest::MakeSquare(signs[q][0] * extent / 2, signs[q][1] * extent / 2, -depths[q],
      extent, renderer);
  }
}
}

int TestGBufferPositionReconstruction(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (int parallel = 0; parallel < 2; ++parallel)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer);
    AddQuadrantSquares(renderer, parallel != 0);
    vtkGBufferTest::SetCamera(renderer, 0, 0, 0, 30.0, 1e-3, 1e5);
    renderer->GetActiveCamera()->SetParallelProjection(parallel);
    renderer->GetActiveCamera()->SetParallelScale(1.5);
    vtkNew<vtkGBufferPass> gbuffer;
    gbuffer->SetChannels(vtkGBufferPass::GetChannelBit(vtkGBufferPass::DEPTH));
    renderer->SetPass(gbuffer);
    window->Render();
    int covered = 0;
    const double error = MaxRelativeError(gbuffer, renderer, &covered);
    std::printf("%s, near/far 1e-3/1e5: max relative position error %g over %d pixels\n",
      parallel ? "parallel" : "perspective", error, covered);
    check(covered == 400 * 300, "the four squares cover the window");
    check(error <= 1e-5, "position reconstruction within 1e-5 of the depth");
    gbuffer->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
