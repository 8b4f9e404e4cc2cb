// vtkPointGaussianMapper where it draws opaque splats (a splat shader that
// discards outside a disc and shades it as a sphere, as VTK's examples do)
// goes into the G-buffer: the picture matches VTK's forward one, its view
// depth (which comes back from the window depth: VTK's splat shaders have
// no position tag) is each splat's, and SSAO darkens the lit floor the ball
// sits on. The splats are unlit (no normals), so SSAO leaves them alone
// unless OccludeUnlitProps is on. Its emissive splats, which add up, are
// drawn forward as VTK draws them, and named in a warning.
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"

int TestGBufferPointGaussian(int, char*[])
{
  vtkGBufferTest::Checker check;
  // A ball of points, denser inside.
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 1500; ++i)
  {
    double p[3];
    for (double& x : p)
    {
      x = random->GetRangeValue(-1.0, 1.0);
      random->Next();
    }
    if (vtkMath::Norm(p) <= 1.0)
    {
      points->InsertNextPoint(p);
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkPointGaussianMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetScaleFactor(0.08);
  mapper->EmissiveOff();
  mapper->SetSplatShaderCode("//VTK::Color::Impl\n"
                             "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                             "if (dist > 1.0) { discard; }\n"
                             "float scale = 1.0 - dist;\n"
                             "ambientColor *= scale;\n"
                             "diffuseColor *= scale;\n");
  vtkNew<vtkActor> splats;
  splats->SetMapper(mapper);
  splats->GetProperty()->SetColor(0.9, 0.7, 0.4);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 220);
  renderer->AddActor(splats);
  auto floor = vtkGBufferTest::MakeSquare(0, 0, 0, 5.0, renderer); // a floor the ball sits on
  floor->RotateX(-90);
  floor->SetPosition(0, -1.0, 0);
  renderer->GetActiveCamera()->Elevation(30);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.8);
  check(vtkGBufferPass::CanHold(splats), "opaque splats can be held");

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "opaque splats");
  check(lighting->GetForwardProps()->GetNumberOfItems() == 0, "the splats are in the G-buffer");
  check(d.Covered > 5000, "the splats cover the frame");
  check(d.Mean <= 0.5 && d.Max <= 3.0, "the splats look as VTK draws them");

  const double worst = vtkDeferredLightingTest::ViewDepthMismatch(lighting->GetGBufferPass());
  std::printf("splats: largest window depth from view depth off by %.2e\n", worst);
  check(worst < 1e-4, "the view depth is each splat's");
  lighting->ReleaseGraphicsResources(window);

  vtkNew<vtkDeferredPipeline> plain;
  plain->SetMaximumForwardLights(0);
  const std::vector<unsigned char> sharp =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  vtkNew<vtkDeferredPipeline> occluded;
  occluded->SSAOOn();
  const std::vector<unsigned char> withSSAO =
    vtkDeferredLightingTest::RenderWith(window, renderer, occluded);
  occluded->GetSSAOPass()->OccludeUnlitPropsOn();
  window->Render();
  const std::vector<unsigned char> unlitToo = vtkDeferredLightingTest::Capture(window);
  const int darkened = vtkDeferredLightingTest::CountDarker(withSSAO, sharp);
  const int darkenedToo = vtkDeferredLightingTest::CountDarker(unlitToo, sharp);
  std::printf("SSAO darkens %d values by more than 4/255, %d with OccludeUnlitProps\n", darkened,
    darkenedToo);
  check(darkened > 1000, "the splats occlude the floor under them");
  check(darkenedToo > darkened + 1000, "with OccludeUnlitProps the splats are darkened too");

  // Emissive splats add up: drawn forward, as VTK draws them.
  mapper->SetSplatShaderCode(nullptr);
  mapper->EmissiveOn();
  floor->VisibilityOff();
  const std::vector<unsigned char> forward =
    vtkDeferredLightingTest::RenderWith(window, renderer, nullptr);
  const std::vector<unsigned char> blended =
    vtkDeferredLightingTest::RenderWith(window, renderer, occluded);
  const double emissiveWorst = vtkMotionBlurTest::MaxDifference(forward, blended);
  std::printf("emissive splats: max difference from VTK %.0f/255\n", emissiveWorst);
  check(emissiveWorst <= 1.0, "emissive splats drawn as VTK draws them");
  check(occluded->GetFrameReport()->GetNumberOfForwardProps() == 1,
    "the report lists them as drawn forward");
  plain->ReleaseGraphicsResources(window);
  occluded->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
