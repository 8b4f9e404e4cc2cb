// A prop the G-buffer cannot hold (here an image slice through
// vtkImageResliceMapper, which VTK draws with shaders of its own) still
// puts its depth into it (vtkGBufferForwardDepth): the G-buffer marks its
// pixels as forward with the prop's view depth, SSAO leaves them alone
// while it darkens the held wall just behind the slice's edge (which only
// the slice's depth can occlude), and a ball moving behind the slice does
// not smear over it under motion blur. The picture matches VTK's.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkMatrix4x4.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSphereSource.h"

int TestGBufferForwardDepth(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 220);
  vtkGBufferTest::SetCamera(renderer, 0, 0, 20, 30, 1, 100);
  // A held wall at z = 0.6 and, just in front, an image slice in the plane
  // z = 1 (through the middle of the image) covering the left half of the view.
  auto wall = vtkGBufferTest::MakeSquare(0, 0, 0.6, 16, renderer);
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 0, -10, 10, 0, 4);
  vtkNew<vtkImageResliceMapper> resliceMapper;
  resliceMapper->SetInputConnection(wavelet->GetOutputPort());
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 1);
  plane->SetNormal(0, 0, 1);
  resliceMapper->SetSlicePlane(plane);
  vtkNew<vtkImageSlice> slice;
  slice->SetMapper(resliceMapper);
  slice->GetProperty()->SetColorWindow(200);
  slice->GetProperty()->SetColorLevel(150);
  slice->SetScale(0.5);
  renderer->AddViewProp(slice);
  check(!vtkGBufferPass::CanHold(slice), "the reslice mapper's slice is drawn forward");

  // Its depth in the G-buffer.
  vtkNew<vtkDeferredLightingPass> lighting;
  lighting->GetGBufferPass()->RequestChannel(vtkGBufferPass::MATERIAL);
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "forward slice");
  check(d.FrameMax <= 3.0, "the picture matches VTK's");
  check(lighting->GetForwardProps()->IsItemPresent(slice) != 0, "the slice is listed forward");
  vtkGBufferPass* gbuffer = lighting->GetGBufferPass();
  vtkNew<vtkImageData> depth, material;
  gbuffer->ReadChannel(vtkGBufferPass::DEPTH, depth);
  gbuffer->ReadChannel(vtkGBufferPass::MATERIAL, material);
  vtkDataArray* viewDepth = depth->GetPointData()->GetScalars();
  vtkDataArray* marks = material->GetPointData()->GetArray("Lighting");
  int forward = 0;
  double worst = 0.0;
  for (vtkIdType k = 0; k < viewDepth->GetNumberOfTuples(); ++k)
  {
    if (marks->GetComponent(k, 0) == 3.0)
    {
      ++forward;
      worst = std::max(worst, std::abs(viewDepth->GetComponent(k, 0) - 19.0)); // z = 1
    }
  }
  std::printf("forward pixels %d, view depth off by at most %.2e\n", forward, worst);
  check(forward > 5000, "the slice's pixels are marked forward");
  check(worst < 1e-3, "with the slice's view depth");
  lighting->ReleaseGraphicsResources(window);

  // The slice's pixels, from VTK's own picture of it alone.
  renderer->SetPass(nullptr);
  wall->VisibilityOff();
  renderer->SetBackground(0, 0, 1); // a colour no grey slice pixel has
  window->Render();
  const std::vector<unsigned char> alone = vtkDeferredLightingTest::Capture(window);
  renderer->SetBackground(0, 0, 0);
  wall->VisibilityOn();
  std::vector<bool> onSlice(alone.size() / 3);
  for (size_t k = 0; k < onSlice.size(); ++k)
  {
    onSlice[k] = alone[3 * k] != 0 || alone[3 * k + 1] != 0 || alone[3 * k + 2] != 255;
  }

  // SSAO leaves the slice alone; the held wall darkens beside it.
  vtkNew<vtkDeferredPipeline> plain;
  plain->SetMaximumForwardLights(0);
  plain->GlobalWarningDisplayOff(); // (they warn that the slice gets no effects)
  const std::vector<unsigned char> sharp =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  vtkNew<vtkDeferredPipeline> occluded;
  occluded->GlobalWarningDisplayOff();
  occluded->SSAOOn();
  const std::vector<unsigned char> withSSAO =
    vtkDeferredLightingTest::RenderWith(window, renderer, occluded);
  int sliceWorst = 0;
  for (size_t k = 0; k < onSlice.size(); ++k)
  {
    if (onSlice[k])
    {
      for (int c = 0; c < 3; ++c)
      {
        sliceWorst =
          std::max(sliceWorst, std::abs(int(withSSAO[3 * k + c]) - int(sharp[3 * k + c])));
      }
    }
  }
  // The wall beside the slice's edge: occluded by the slice only.
  int wallDarkened = 0;
  for (size_t k = 0; k < onSlice.size(); ++k)
  {
    const int x = static_cast<int>(k % 300);
    const bool nearEdge = !onSlice[k] && x > 0 && onSlice[k - std::min<size_t>(k, 12)];
    for (int c = 0; c < 3; ++c)
    {
      wallDarkened += nearEdge && withSSAO[3 * k + c] + 4 < sharp[3 * k + c] ? 1 : 0;
    }
  }
  std::printf("slice pixels %d; SSAO changes them by at most %d/255, darkens %d values of the "
              "wall beside the slice\n",
    static_cast<int>(std::count(onSlice.begin(), onSlice.end(), true)), sliceWorst, wallDarkened);
  check(sliceWorst <= 1, "SSAO leaves the forward slice alone");
  check(wallDarkened > 300, "the slice occludes the held wall beside it");

  // A ball moving fast behind the slice, from under it to the right.
  wall->VisibilityOff();
  vtkNew<vtkSphereSource> ballSource;
  ballSource->SetRadius(2.0);
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(ballSource->GetOutputPort());
  vtkNew<vtkActor> ball;
  ball->SetMapper(ballMapper);
  ball->SetPosition(-1.0, 0, -4.0); // its front 4 units behind the slice
  renderer->AddActor(ball);
  vtkNew<vtkDeferredPipeline> blurred;
  blurred->GlobalWarningDisplayOff();
  blurred->MotionBlurOn();
  renderer->SetPass(blurred);
  window->Render();
  ball->SetPosition(2.0, 0, -4.0);
  window->Render();
  const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
  const std::vector<unsigned char> still =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  int changed = 0;
  vtkMotionBlurTest::MaxDifference(moving, still, &changed);
  // Inside the slice (its edge pixels, next to the streak, blend as the
  // blur's depth comparison softens them).
  auto inside = [&](vtkIdType k)
  {
    const int x = static_cast<int>(k % 300), y = static_cast<int>(k / 300);
    for (int dy = -2; dy <= 2; ++dy)
    {
      for (int dx = -2; dx <= 2; ++dx)
      {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= 300 || yy >= 220 || !onSlice[yy * 300 + xx])
        {
          return false;
        }
      }
    }
    return true;
  };
  int overSlice = 0;
  for (size_t k = 0; k < onSlice.size(); ++k)
  {
    if (inside(static_cast<vtkIdType>(k)))
    {
      for (int c = 0; c < 3; ++c)
      {
        overSlice = std::max(overSlice, std::abs(int(moving[3 * k + c]) - int(still[3 * k + c])));
      }
    }
  }
  std::printf("motion blur changes %d values, the slice's by at most %d/255\n", changed, overSlice);
  check(changed > 500, "the ball is blurred");
  check(overSlice <= 1, "its streak does not paint over the inside of the slice in front");
  plain->ReleaseGraphicsResources(window);
  occluded->ReleaseGraphicsResources(window);
  blurred->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
