// The motion tracker without any window or GL: velocities from its matrices
// against positions projected by hand, 1e7 offsets in float, first frames,
// removed, hidden and deleted props, static frames, parts kept over frames
// whose draws were not looked at, and motion prediction.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDeferredMotionTracker.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPropCollection.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
struct Checker
{
  int Failures = 0;
  void operator()(bool ok, const char* what)
  {
    if (!ok)
    {
      ++this->Failures;
      std::printf("FAILED: %s\n", what);
    }
  }
};

const double Size[2] = { 400.0, 300.0 };

// The camera matrices as VTK's mappers use them (row-major).
void Matrices(vtkCamera* camera, vtkMatrix4x4* view, vtkMatrix4x4* projection)
{
  view->DeepCopy(camera->GetModelViewTransformMatrix());
  projection->DeepCopy(camera->GetProjectionTransformMatrix(Size[0] / Size[1], -1, 1));
}

// Pixel of a homogeneous clip position.
void Pixel(const double clip[4], double pixel[2])
{
  for (int k = 0; k < 2; ++k)
  {
    pixel[k] = (clip[k] / clip[3] * 0.5 + 0.5) * Size[k];
  }
}

// Where a model-space point is drawn with these matrices.
void Project(vtkMatrix4x4* projection, vtkMatrix4x4* view, vtkMatrix4x4* model, const double p[3],
  double pixel[2])
{
  double point[4] = { p[0], p[1], p[2], 1.0 };
  model->MultiplyPoint(point, point);
  view->MultiplyPoint(point, point);
  projection->MultiplyPoint(point, point);
  Pixel(point, pixel);
}
}

int TestDeferredMotionTracker(int, char*[])
{
  Checker check;
  for (double offset : { 0.0, 1e7 })
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(offset, 0, 10);
    camera->SetFocalPoint(offset, 0, 0);
    camera->SetClippingRange(1, 100);
    vtkNew<vtkActor> actor;
    actor->SetPosition(offset, 0, 0);
    vtkNew<vtkMatrix4x4> view;
    vtkNew<vtkMatrix4x4> projection;
    vtkNew<vtkDeferredMotionTracker> tracker;

    Matrices(camera, view, projection);
    check(!tracker->PredictMotion(view, projection, nullptr, 0), "no motion before a first frame");
    tracker->BeginFrame(view, projection);
    check(!tracker->Track(actor), "a first frame does not move");
    tracker->EndFrame();
    float gl[16];
    vtkNew<vtkMatrix4x4> previous;
    tracker->GetPreviousViewToClip(actor, previous);
    bool isProjection = true;
    for (int i = 0; i < 16; ++i)
    {
      isProjection =
        isProjection && previous->GetElement(i / 4, i % 4) == projection->GetElement(i / 4, i % 4);
    }
    check(isProjection, "a first frame's matrix is the projection (zero velocity)");

    // Move both; keep the old matrices to project by hand.
    vtkNew<vtkMatrix4x4> oldView;
    vtkNew<vtkMatrix4x4> oldProjection;
    vtkNew<vtkMatrix4x4> oldModel;
    oldView->DeepCopy(view);
    oldProjection->DeepCopy(projection);
    oldModel->DeepCopy(actor->GetMatrix());
    vtkProp* props[1] = { actor };
    check(!tracker->PredictMotion(view, projection, props, 1), "unchanged frame predicted still");
    actor->AddPosition(0.25, -0.1, 0.3);
    actor->RotateZ(5.0);
    check(tracker->PredictMotion(view, projection, props, 1), "a moved prop is predicted");
    camera->Azimuth(3.0);
    Matrices(camera, view, projection);
    tracker->BeginFrame(view, projection);
    check(tracker->Track(actor), "a moved prop moves");
    check(
      tracker->GetMotionDetected() && tracker->GetCameraMoved(), "motion and camera motion seen");
    tracker->EndFrame();

    // Velocity at a few model points: by hand (double) and through the
    // tracker's matrix applied, in float, to the view-space position.
    tracker->GetPreviousViewToClip(actor, gl);
    double worst = 0.0;
    const double points[3][3] = { { 0.5, 0.5, 0 }, { -1, 0.2, 0.4 }, { 0.1, -0.7, -0.3 } };
    for (const auto& p : points)
    {
      double now[2];
      double before[2];
      Project(projection, view, actor->GetMatrix(), p, now);
      Project(oldProjection, oldView, oldModel, p, before);
      // The view-space position a shader has: small numbers near the camera,
      // computed in double then rounded to float, as VTK's shift does.
      double point[4] = { p[0], p[1], p[2], 1.0 };
      actor->GetMatrix()->MultiplyPoint(point, point);
      view->MultiplyPoint(point, point);
      float vc[4] = { float(point[0]), float(point[1]), float(point[2]), 1.f };
      double clip[4] = { 0, 0, 0, 0 };
      for (int r = 0; r < 4; ++r)
      {
        float sum = 0.f;
        for (int c = 0; c < 4; ++c)
        {
          sum += gl[c * 4 + r] * vc[c]; // column-major
        }
        clip[r] = sum;
      }
      double tracked[2];
      Pixel(clip, tracked);
      for (int k = 0; k < 2; ++k)
      {
        worst = std::max(worst, std::abs((now[k] - before[k]) - (now[k] - tracked[k])));
      }
    }
    std::printf("offset %g: largest velocity error %.2e px\n", offset, worst);
    check(worst < 1e-3, "velocity from the tracker's float matrix within 1e-3 px");

    // Still: predicted still, marked static, then a move is measured from
    // the marked frame's matrices.
    check(!tracker->PredictMotion(view, projection, props, 1), "still again");
    tracker->MarkStaticFrame();
    check(!tracker->GetMotionDetected(), "a static frame shows no motion");
    oldModel->DeepCopy(actor->GetMatrix());
    actor->AddPosition(0.5, 0, 0);
    tracker->BeginFrame(view, projection);
    check(tracker->Track(actor) && !tracker->GetCameraMoved(), "moving after a static frame");
    tracker->EndFrame();
    tracker->GetPreviousViewToClip(actor, previous);
    double p[4] = { 0, 0, 0, 1 };
    double now[4];
    actor->GetMatrix()->MultiplyPoint(p, now);
    view->MultiplyPoint(now, now);
    double before[4];
    previous->MultiplyPoint(now, before);
    double beforePixel[2];
    double expected[2];
    Pixel(before, beforePixel);
    Project(projection, view, oldModel, p, expected);
    check(std::abs(beforePixel[0] - expected[0]) < 1e-6 &&
        std::abs(beforePixel[1] - expected[1]) < 1e-6,
      "the previous position is the marked frame's");
  }

  // Membership: removed and deleted props leave, parts stay over frames
  // whose draws were not looked at, and never more than one frame's props.
  {
    vtkNew<vtkCamera> camera;
    vtkNew<vtkMatrix4x4> view;
    vtkNew<vtkMatrix4x4> projection;
    Matrices(camera, view, projection);
    vtkNew<vtkDeferredMotionTracker> tracker;
    vtkNew<vtkActor> a;
    vtkNew<vtkActor> part;
    auto b = vtkSmartPointer<vtkActor>::New();
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    tracker->Track(b);
    tracker->Track(part, false);
    tracker->EndFrame();
    check(tracker->GetNumberOfTrackedProps() == 3, "three props tracked");
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    tracker->EndFrame(true); // b not drawn; the part's draws not looked at
    check(!tracker->IsPropTracked(b), "a prop not drawn leaves");
    check(tracker->IsPropTracked(part), "a part stays over a frame whose draws were not looked at");
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    tracker->Track(b);
    b = nullptr; // deleted after being tracked
    tracker->EndFrame();
    check(tracker->GetNumberOfTrackedProps() == 1, "a deleted prop and an undrawn part leave");
    // A prop back after a frame away starts with zero velocity.
    vtkNew<vtkActor> c;
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    tracker->Track(c);
    tracker->EndFrame();
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    tracker->EndFrame();
    c->AddPosition(1, 0, 0);
    tracker->BeginFrame(view, projection);
    tracker->Track(a);
    check(!tracker->Track(c), "a prop back from a frame away does not move");
    tracker->EndFrame();
    int most = 0;
    for (int frame = 0; frame < 1000; ++frame)
    {
      vtkNew<vtkActor> fresh; // often at a reused address, somewhere else each time
      fresh->SetPosition(frame, 0, 0);
      tracker->BeginFrame(view, projection);
      check(!tracker->Track(fresh), "a new prop at a reused address has no motion");
      tracker->EndFrame();
      most = std::max(most, tracker->GetNumberOfTrackedProps());
    }
    check(most == 1, "the tracker holds one frame's props");
    tracker->Reset();
    check(tracker->GetNumberOfTrackedProps() == 0 && tracker->GetFrameCount() == 0, "reset");
  }
  return check.Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
