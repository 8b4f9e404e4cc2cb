// The checks every real-data scene gets: parity of deferred lighting with
// VTK's forward picture, SSAO darkening creases and contacts, and a turning
// prop's inside changing under motion blur; then the regression image of
// the pipeline with SSAO.
#ifndef vtkRealDataTestUtilities_h
#define vtkRealDataTestUtilities_h

#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkTransform.h"

#include <algorithm>
#include <string>

namespace vtkRealDataTest
{
/// Run the checks on the renderer's scene; `turning` is rotated by
/// `degrees` about `axis` through its centre for the motion blur check. Returns the
/// regression test's result.
inline int CheckScene(int argc, char* argv[], vtkGBufferTest::Checker& check,
  vtkRenderWindow* window, vtkRenderer* renderer, vtkProp3D* turning, double degrees,
  const double axis[3], const char* label, int minimumDarkened)
{
  // Parity with VTK's forward picture.
  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, label);
  check(d.Mean <= 0.5 && d.Max <= 3.0, "deferred lighting matches VTK's forward picture");
  int forward3D = 0; // (2D props are overlays, drawn after the effects; volumes are checked apart)
  vtkCollectionSimpleIterator it;
  lighting->GetForwardProps()->InitTraversal(it);
  while (vtkProp* prop = lighting->GetForwardProps()->GetNextProp(it))
  {
    forward3D += vtkProp3D::SafeDownCast(prop) && !prop->IsA("vtkVolume") ? 1 : 0;
  }
  check(forward3D == 0, "every opaque 3D prop is held");
  lighting->ReleaseGraphicsResources(window);

  // SSAO darkens.
  vtkNew<vtkDeferredPipeline> plain;
  plain->SetMaximumForwardLights(0);
  const std::vector<unsigned char> sharp =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  vtkNew<vtkDeferredPipeline> occluded;
  occluded->SSAOOn();
  const std::vector<unsigned char> withSSAO =
    vtkDeferredLightingTest::RenderWith(window, renderer, occluded);
  const int darkened = vtkDeferredLightingTest::CountDarker(withSSAO, sharp);
  std::printf("%s: SSAO darkens %d values by more than 4/255\n", label, darkened);
  check(darkened >= minimumDarkened, "SSAO darkens creases and contacts");
  // Unlit pixels (lines without normals, lighting off) keep their colour.
  vtkNew<vtkImageData> material;
  check(occluded->GetGBufferPass()->ReadChannel(vtkGBufferPass::MATERIAL, material),
    "the material channel reads back");
  vtkNew<vtkImageData> depth;
  check(occluded->GetGBufferPass()->ReadChannel(vtkGBufferPass::DEPTH, depth),
    "the depth channel reads back");
  vtkDataArray* marks = material->GetPointData()->GetArray("Lighting");
  vtkDataArray* windowDepth = depth->GetPointData()->GetArray("WindowDepth");
  int unlit = 0, unlitWorst = 0;
  for (vtkIdType k = 0; marks && windowDepth && k < marks->GetNumberOfTuples(); ++k)
  {
    if (marks->GetComponent(k, 0) == 0.0 && windowDepth->GetComponent(k, 0) < 1.0)
    {
      ++unlit;
      for (int c = 0; c < 3; ++c)
      {
        unlitWorst =
          std::max(unlitWorst, std::abs(int(withSSAO[3 * k + c]) - int(sharp[3 * k + c])));
      }
    }
  }
  std::printf(
    "%s: %d unlit pixels, SSAO changes them by at most %d/255\n", label, unlit, unlitWorst);
  check(unlitWorst <= 1, "SSAO changes no unlit pixel by more than 1/255");

  // Motion blur: the turning prop's inside changes.
  vtkNew<vtkDeferredPipeline> blurred;
  blurred->SetMaximumForwardLights(0);
  blurred->MotionBlurOn();
  renderer->SetPass(blurred);
  window->Render();
  double centre[3];
  std::copy(turning->GetCenter(), turning->GetCenter() + 3, centre);
  auto turn = [&]()
  {
    vtkNew<vtkTransform> t;
    t->PostMultiply();
    t->SetMatrix(
      turning->GetUserMatrix() ? turning->GetUserMatrix() : vtkNew<vtkMatrix4x4>().Get());
    t->Translate(-centre[0], -centre[1], -centre[2]);
    t->RotateWXYZ(degrees, axis[0], axis[1], axis[2]);
    t->Translate(centre[0], centre[1], centre[2]);
    vtkNew<vtkMatrix4x4> m;
    m->DeepCopy(t->GetMatrix());
    turning->SetUserMatrix(m);
  };
  turn();
  window->Render();
  vtkDeferredFrameReport* report = blurred->GetFrameReport();
  check(report->GetStageRan(report->FindStage("Motion blur")), "the turning prop is blurred");
  const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
  const std::vector<unsigned char> still =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  int changed = 0;
  vtkMotionBlurTest::MaxDifference(moving, still, &changed);
  std::printf("%s: motion blur changes %d values\n", label, changed);
  check(changed > 500, "motion blur changes the turning prop");

  renderer->SetPass(occluded);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  plain->ReleaseGraphicsResources(window);
  occluded->ReleaseGraphicsResources(window);
  blurred->ReleaseGraphicsResources(window);
  return result;
}
}

#endif
