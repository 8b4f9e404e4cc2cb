// SetSubFrames(K): the application renders K times per output frame, at K
// evenly spaced times; each render is blurred over its own part of the
// shutter and every K-th render shows their average. Against 64
// accumulated subframes of a ball crossing a checkered wall, K blurred
// subframes have less error than vtkSimpleMotionBlurPass with the same K
// renders, for K = 1, 2, 4, and more subframes mean less error; a render
// that does not complete an output frame shows the last one. In the
// pipeline and with the blur pass on its own.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkReferenceMotionBlur.h"
#include "vtkRenderStepsPass.h"
#include "vtkSimpleMotionBlurPass.h"
#include "vtkSphereSource.h"

int TestMotionBlurSubFrames(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 12, 30, 1, 100);
  for (int i = -3; i <= 3; ++i)
  {
    for (int j = -2; j <= 2; ++j)
    {
      auto tile = vtkGBufferTest::MakeSquare(1.2 * i, 1.2 * j, -1, 1.2, renderer);
      tile->GetProperty()->SetColor((i + j) % 2 ? 0.9 : 0.2, 0.5, (i + j) % 2 ? 0.2 : 0.9);
    }
  }
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> ball;
  ball->SetMapper(mapper);
  ball->GetProperty()->SetColor(1.0, 1.0, 0.3);
  renderer->AddActor(ball);
  // The ball crosses 2.5 units (about 60 pixels) in a frame.
  auto setTime = [&](double t) { ball->SetPosition(-2.0 + 2.5 * t, 0.3 * t, 0); };
  const std::vector<float> reference = vtkReferenceMotionBlur::Accumulate(window, setTime, 1.0, 64);

  // The K render times of the output frame at t = 1, and the one before.
  auto subTime = [](int k, int K) { return 1.0 + (k + 0.5) / K - 0.5; };
  std::vector<double> ours, simple;
  for (const int K : { 1, 2, 4 })
  {
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->LightingOff();
    pipeline->MotionBlurOn();
    pipeline->GetMotionBlurPass()->SetShutter(1.0);
    pipeline->GetMotionBlurPass()->SetSubFrames(K);
    renderer->SetPass(pipeline);
    for (int k = -K; k < 0; ++k) // an output frame before: motion, and a last output
    {
      setTime(subTime(k, K));
      window->Render();
    }
    const std::vector<float> before = vtkReferenceMotionBlur::Capture(window);
    for (int k = 0; k < K; ++k)
    {
      setTime(subTime(k, K));
      window->Render();
      if (K > 1 && k == 0)
      {
        check(vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), before) < 1e-6,
          "a render that completes no output frame shows the last one");
      }
    }
    ours.push_back(
      vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference));
    pipeline->ReleaseGraphicsResources(window);

    vtkNew<vtkSimpleMotionBlurPass> accumulation;
    vtkNew<vtkRenderStepsPass> steps;
    accumulation->SetDelegatePass(steps);
    accumulation->SetSubFrames(K);
    renderer->SetPass(accumulation);
    for (int k = 0; k < K; ++k)
    {
      setTime(subTime(k, K));
      window->Render();
    }
    simple.push_back(
      vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference));
    accumulation->ReleaseGraphicsResources(window);
    std::printf("K = %d: RMSE against 64 subframes: blurred subframes %.4f, "
                "vtkSimpleMotionBlurPass %.4f\n",
      K, ours.back(), simple.back());
    check(ours.back() < simple.back(), "less error than vtkSimpleMotionBlurPass with K renders");
  }
  check(ours[2] < ours[1] && ours[1] < ours[0], "more subframes, less error");

  // The blur pass on its own over VTK's passes, 4 subframes.
  vtkNew<vtkRadiusMotionBlurPass> blur;
  vtkNew<vtkRenderStepsPass> steps;
  blur->SetDelegatePass(steps);
  blur->SetShutter(1.0);
  blur->SetSubFrames(4);
  renderer->SetPass(blur);
  for (int k = -4; k < 4; ++k)
  {
    setTime(subTime(k, 4));
    window->Render();
  }
  const double alone =
    vtkReferenceMotionBlur::RMSE(vtkReferenceMotionBlur::Capture(window), reference);
  std::printf("the blur pass on its own, K = 4: RMSE %.4f\n", alone);
  check(alone < simple[2], "on its own too, less error than vtkSimpleMotionBlurPass");
  blur->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
