// vtkCompositePolyDataMapper2 in the pipeline: a multiblock of three
// spheres with a block colour, a hidden block and a half-transparent block.
// The pipeline's picture matches VTK's forward one over the whole frame
// (the opaque blocks from the G-buffer, the translucent one drawn by VTK
// over them, the hidden one absent in both), and SSAO reaches the blocks.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkDeferredCompatibility.h" // VTK's OpenGL composite mapper
#include "vtkDeferredPipeline.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"

namespace
{
// The mapper the scene is drawn with, and whether it takes block colours,
// visibility and opacity.
struct Variant
{
  vtkSmartPointer<vtkMapper> Mapper;
  bool Attributes;
};

vtkSmartPointer<vtkMultiBlockDataSet> Blocks()
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (int b = 0; b < 3; ++b)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(2.2 * b - 2.2, 0, 0);
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    sphere->Update();
    blocks->SetBlock(b, sphere->GetOutput());
  }
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-4, -1.05, -2);
  floor->SetPoint1(4, -1.05, -2);
  floor->SetPoint2(-4, -1.05, 2);
  floor->Update();
  blocks->SetBlock(3, floor->GetOutput());
  return blocks;
}

Variant OpenGLComposite()
{
  auto mapper = vtkSmartPointer<vtkDeferredCompatibility::OpenGLCompositePolyDataMapper>::New();
  mapper->SetInputDataObject(Blocks());
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  mapper->SetCompositeDataDisplayAttributes(attributes);
  // Flat indices: 0 is the multiblock, blocks 1 to 4.
  const double red[3] = { 0.9, 0.25, 0.2 };
  mapper->SetBlockColor(1, red);
  mapper->SetBlockOpacity(2, 0.5);
  mapper->SetBlockVisibility(3, false);
  return { mapper, true };
}

void CheckComposite(vtkGBufferTest::Checker& check, const Variant& variant)
{
  std::printf("%s\n", variant.Mapper->GetClassName());
  vtkMapper* mapper = variant.Mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.4);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 200);
  renderer->AddActor(actor);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  check(vtkGBufferPass::CanHold(actor), "the composite actor can be held");

  renderer->SetPass(nullptr);
  window->Render();
  const std::vector<unsigned char> forward = vtkDeferredLightingTest::Capture(window);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  renderer->SetPass(pipeline);
  window->Render();
  const std::vector<unsigned char> deferred = vtkDeferredLightingTest::Capture(window);
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  check(report->GetStageRan(report->FindStage("Translucent")) == variant.Attributes,
    "the translucent block is drawn (where the mapper has block opacity)");
  check(pipeline->GetGBufferPass()->GetForwardProps()->GetNumberOfItems() == 0,
    "the composite actor is in the G-buffer");
  int differing = 0;
  const int worst = vtkMotionBlurTest::MaxDifference(forward, deferred, &differing);
  double sum = 0.0;
  for (size_t i = 0; i < forward.size(); ++i)
  {
    sum += std::abs(int(forward[i]) - int(deferred[i]));
  }
  std::printf("composite blocks: frame max %d/255, mean %.4f/255, %d values differ\n", worst,
    sum / forward.size(), differing);
  check(worst <= 3 && sum / forward.size() <= 0.5, "the pipeline draws the blocks as VTK does");
  pipeline->SSAOOn();
  window->Render();
  int darkened = 0;
  const std::vector<unsigned char> occluded = vtkDeferredLightingTest::Capture(window);
  for (size_t i = 0; i < occluded.size(); ++i)
  {
    darkened += occluded[i] + 4 < deferred[i] ? 1 : 0;
  }
  std::printf("SSAO darkens %d values by more than 4/255\n", darkened);
  check(darkened > 200, "SSAO reaches the blocks");
  pipeline->ReleaseGraphicsResources(window);
}
}

int TestGBufferCompositeBlocks(int, char*[])
{
  vtkGBufferTest::Checker check;
  CheckComposite(check, OpenGLComposite());
#if !VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE
  // The older composite mapper of 9.1 and 9.2: one poly-data mapper a block.
  auto older = vtkSmartPointer<vtkCompositePolyDataMapper>::New();
  older->SetInputDataObject(Blocks());
  CheckComposite(check, { older, false });
#endif
  return check.ExitCode();
}
