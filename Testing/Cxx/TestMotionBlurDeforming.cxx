// Deforming data: a plane warped by vtkWarpVector whose scale changes at
// every frame moves its points, not its actor. The G-buffer's velocity
// follows each point (vtkGBufferDeformation), so motion blur comes closer
// to 64 accumulated subframes than the sharp frame does; the same with the
// whole mesh offset by 1e7 (no NaN, still blurred). A contour whose value
// changes (a new topology every frame) gets no velocity and does not stop a
// moving ball beside it from being blurred. For every method, alone and
// with subframes, points that jump by 1e7 in one frame, and NaN points,
// leave the velocity finite and no pixel black.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkContourFilter.h"
#include "vtkDeferredPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkReferenceMotionBlur.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkWarpVector.h"

#include <cmath>

namespace
{
// A plane in z = 0 with the vector field (sin(2 y), 0, 0) on its points.
vtkSmartPointer<vtkPolyData> MakeField(double offset)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  plane->SetOrigin(offset - 3, -3, 0);
  plane->SetPoint1(offset + 3, -3, 0);
  plane->SetPoint2(offset - 3, 3, 0);
  plane->SetResolution(30, 30);
  plane->Update();
  auto field = vtkSmartPointer<vtkPolyData>::New();
  field->DeepCopy(plane->GetOutput());
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("shift");
  vectors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
  {
    double p[3];
    field->GetPoint(i, p);
    const double v[3] = { std::sin(2.0 * p[1]), 0.0, 0.0 };
    vectors->InsertNextTuple(v);
  }
  field->GetPointData()->SetVectors(vectors);
  return field;
}
}

int TestMotionBlurDeforming(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (const double offset : { 0.0, 1e7 })
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkGBufferTest::SetCamera(renderer, offset, 0, 12, 30, 1, 100);
    vtkNew<vtkWarpVector> warp;
    warp->SetInputData(MakeField(offset));
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(warp->GetOutputPort());
    vtkNew<vtkActor> sheet;
    sheet->SetMapper(mapper);
    sheet->GetProperty()->SetColor(0.9, 0.6, 0.2);
    sheet->GetProperty()->SetRepresentationToWireframe(); // stripes that move
    sheet->GetProperty()->SetLineWidth(2);
    renderer->AddActor(sheet);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->LightingOff();
    pipeline->MotionBlurOn();
    pipeline->GetMotionBlurPass()->SetShutter(1.0);
    renderer->SetPass(pipeline);
    // The scale at time t: frame 1 at t = 1; 0.4 a frame.
    auto setTime = [&](double t) { warp->SetScaleFactor(0.4 * t); };
    setTime(0.0);
    window->Render();
    setTime(1.0);
    window->Render();
    const std::vector<float> blurred = vtkReferenceMotionBlur::Capture(window);
    const bool applied = pipeline->GetMotionBlurApplied();
    check(pipeline->GetGBufferPass()->GetNumberOfFollowedMappers() == 1,
      "with motion blur the sheet's points are kept");
    if (offset == 0.0)
    {
      // The GPU memory counted includes the buffer of the sheet's previous
      // points (3 floats a point): against the same frame without a
      // deformation (the camera moves in both, so the channels are alike).
      vtkTypeInt64 bytes[2] = { 0, 0 };
      for (int deforming = 0; deforming < 2; ++deforming)
      {
        vtkNew<vtkDeferredPipeline> counted;
        counted->LightingOff();
        counted->MotionBlurOn();
        renderer->SetPass(counted);
        setTime(0.0);
        window->Render();
        setTime(deforming ? 1.0 : 0.0);
        renderer->GetActiveCamera()->Azimuth(1.0);
        window->Render();
        renderer->GetActiveCamera()->Azimuth(-1.0);
        bytes[deforming] = counted->GetFrameReport()->GetAllocatedBytes();
        renderer->SetPass(nullptr);
        counted->ReleaseGraphicsResources(window);
      }
      warp->Update();
      const vtkTypeInt64 points = warp->GetOutput()->GetNumberOfPoints();
      std::printf("allocated bytes: %lld with the deforming sheet, %lld without; %lld points\n",
        static_cast<long long>(bytes[1]), static_cast<long long>(bytes[0]),
        static_cast<long long>(points));
      check(bytes[1] - bytes[0] == 12 * points,
        "the report counts the previous points' buffer (12 bytes a point)");
      renderer->SetPass(pipeline);
      setTime(1.0);
    }
    vtkNew<vtkDeferredPipeline> plain;
    plain->LightingOff();
    renderer->SetPass(plain);
    window->Render();
    const std::vector<float> sharp = vtkReferenceMotionBlur::Capture(window);
    vtkNew<vtkDeferredPipeline> lit;
    lit->SetMaximumForwardLights(0); // a G-buffer, without motion blur
    renderer->SetPass(lit);
    window->Render();
    check(lit->GetGBufferPass()->GetNumberOfFollowedMappers() == 0,
      "without motion blur no one's points are kept");
    lit->ReleaseGraphicsResources(window);
    renderer->SetPass(plain);
    const std::vector<float> reference =
      vtkReferenceMotionBlur::Accumulate(window, setTime, 1.0, 64);
    const double blurError = vtkReferenceMotionBlur::RMSE(blurred, reference);
    const double sharpError = vtkReferenceMotionBlur::RMSE(sharp, reference);
    vtkNew<vtkImageData> velocity;
    pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::VELOCITY, velocity);
    vtkDataArray* speeds = velocity->GetPointData()->GetScalars();
    bool finite = speeds != nullptr;
    for (vtkIdType k = 0; finite && k < speeds->GetNumberOfValues(); ++k)
    {
      finite = std::isfinite(speeds->GetVariantValue(k).ToDouble());
    }
    std::printf("offset %g: deforming sheet, RMSE against 64 subframes: blurred %.4f, sharp %.4f\n",
      offset, blurError, sharpError);
    check(applied, "the deforming sheet is blurred");
    check(finite, "finite velocity");
    check(blurError < 0.75 * sharpError, "closer to the accumulated frame than the sharp one");

    // Stiff cases, every method, alone and with 3 subframes an output
    // frame: points that jump by 1e7 in one frame and back, then NaN
    // points. The velocity channel stays finite (it is read back as float:
    // the 8-bit picture could not show a NaN) and no pixel turns black: the
    // sheet is drawn as a surface (lit, as its wireframe is not everywhere)
    // over a blue background.
    renderer->SetBackground(0.2, 0.2, 0.3);
    sheet->GetProperty()->SetRepresentationToSurface();
    for (int method = 0; method <= vtkRadiusMotionBlurPass::COVERAGE; ++method)
    {
      for (const int subFrames : { 1, 3 })
      {
        vtkNew<vtkDeferredPipeline> stiff;
        stiff->LightingOff();
        stiff->MotionBlurOn();
        stiff->GetMotionBlurPass()->SetMethod(method);
        stiff->GetMotionBlurPass()->SetSubFrames(subFrames);
        renderer->SetPass(stiff);
        warp->SetInputData(MakeField(offset));
        int black = 0, notFinite = 0;
        for (int render = 0; render < 7; ++render)
        {
          const double scales[5] = { 0.4, 0.8, 1e7, 0.8, 1.2 };
          if (render < 5)
          {
            warp->SetScaleFactor(scales[render]);
          }
          else
          {
            vtkPolyData* field = vtkPolyData::SafeDownCast(warp->GetInput());
            field->GetPoints()->SetPoint(5 + render, std::nan(""), 0, 0);
            field->GetPoints()->Modified();
          }
          window->Render();
          black += vtkMotionBlurTest::BlackPixels(vtkDeferredLightingTest::Capture(window));
          if (!stiff->GetFrameReport()->HasChannel(vtkGBufferPass::VELOCITY))
          {
            continue; // (no motion: the NaN point stays where it is)
          }
          vtkNew<vtkImageData> velocity;
          stiff->GetGBufferPass()->ReadChannel(vtkGBufferPass::VELOCITY, velocity);
          vtkDataArray* v = velocity->GetPointData()->GetScalars();
          for (vtkIdType k = 0; v && k < v->GetNumberOfValues(); ++k)
          {
            notFinite += std::isfinite(v->GetVariantValue(k).ToDouble()) ? 0 : 1;
          }
        }
        if (black || notFinite)
        {
          std::printf("method %d, %d subframes: %d black pixels, %d non-finite velocities\n",
            method, subFrames, black, notFinite);
        }
        check(black == 0 && notFinite == 0,
          "a 1e7 jump of the points and NaN points: finite velocity, no black pixels");
        stiff->ReleaseGraphicsResources(window);
      }
    }
    pipeline->ReleaseGraphicsResources(window);
    plain->ReleaseGraphicsResources(window);
  }

  // A new topology every frame: no velocity for it, the ball beside it blurred.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    vtkNew<vtkRTAnalyticSource> wavelet;
    wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(wavelet->GetOutputPort());
    contour->SetValue(0, 150);
    vtkNew<vtkPolyDataMapper> contourMapper;
    contourMapper->SetInputConnection(contour->GetOutputPort());
    contourMapper->ScalarVisibilityOff();
    vtkNew<vtkActor> surface;
    surface->SetMapper(contourMapper);
    surface->SetPosition(-12, 0, 0);
    renderer->AddActor(surface);
    vtkNew<vtkSphereSource> ballSource;
    ballSource->SetRadius(4);
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(ballSource->GetOutputPort());
    vtkNew<vtkActor> ball;
    ball->SetMapper(ballMapper);
    ball->SetPosition(12, 0, 0);
    renderer->AddActor(ball);
    renderer->ResetCamera();
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->MotionBlurOn();
    renderer->SetPass(pipeline);
    window->Render();
    for (int frame = 1; frame <= 3; ++frame)
    {
      contour->SetValue(0, 150 + 10 * frame);
      ball->AddPosition(0, 1.0, 0);
      window->Render();
    }
    // The contour's pixels (left half) have no velocity; the ball's do.
    vtkNew<vtkImageData> velocity;
    check(pipeline->GetGBufferPass()->ReadChannel(vtkGBufferPass::VELOCITY, velocity),
      "velocity reads back");
    vtkDataArray* v = velocity->GetPointData()->GetScalars();
    double left = 0.0, right = 0.0;
    for (vtkIdType k = 0; v && k < v->GetNumberOfTuples(); ++k)
    {
      const double speed = std::hypot(v->GetComponent(k, 0), v->GetComponent(k, 1));
      (k % 200 < 100 ? left : right) = std::max(k % 200 < 100 ? left : right, speed);
    }
    std::printf("new topology every frame: largest speed %.3f px on the contour's side, %.3f on "
                "the ball's\n",
      left, right);
    check(left == 0.0, "a new topology gets no velocity");
    check(right > 1.0 && pipeline->GetMotionBlurApplied(), "the ball beside it is blurred");
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
