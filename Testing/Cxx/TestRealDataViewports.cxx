// Two viewports, each with its own pipeline (SSAO on the left, motion blur
// on the right), and a translucent prop over opaque ones: each viewport
// matches what its pipeline draws alone in a window of its size, the
// translucent prop is drawn over the effects in both, and neither
// pipeline's stages see the other's renderer.
#include "vtkRealDataTestUtilities.h"

#include "vtkPLYReader.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"

namespace
{
void AddScene(vtkRenderer* renderer, vtkAlgorithmOutput* bunny)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(bunny);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.75, 0.6);
  renderer->AddActor(actor);
  vtkNew<vtkSphereSource> glass;
  glass->SetCenter(0.02, 0.1, 0.05);
  glass->SetRadius(0.06);
  glass->SetThetaResolution(32);
  glass->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> glassMapper;
  glassMapper->SetInputConnection(glass->GetOutputPort());
  vtkNew<vtkActor> bubble;
  bubble->SetMapper(glassMapper);
  bubble->GetProperty()->SetColor(0.3, 0.6, 1.0);
  bubble->GetProperty()->SetOpacity(0.4);
  renderer->AddActor(bubble);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->ResetCamera();
}

vtkSmartPointer<vtkDeferredPipeline> NewPipeline(bool ssao)
{
  auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
  pipeline->SetSSAO(ssao);
  pipeline->SetMotionBlur(!ssao);
  return pipeline;
}
}

int TestRealDataViewports(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());

  // Each viewport alone, in a window of its size.
  std::vector<std::vector<unsigned char>> alone;
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 200);
    AddScene(renderer, normals->GetOutputPort());
    auto pipeline = NewPipeline(side == 0);
    renderer->SetPass(pipeline);
    window->Render();
    window->Render();
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Translucent")), "the translucent prop is drawn");
    alone.push_back(vtkDeferredLightingTest::Capture(window));
    pipeline->ReleaseGraphicsResources(window);
  }

  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto window = vtkGBufferTest::MakeWindow(left, 400, 200);
  window->AddRenderer(right);
  AddScene(left, normals->GetOutputPort());
  AddScene(right, normals->GetOutputPort());
  auto leftPipeline = NewPipeline(true);
  auto rightPipeline = NewPipeline(false);
  left->SetPass(leftPipeline);
  right->SetPass(rightPipeline);
  window->Render();
  window->Render();
  const std::vector<unsigned char> both = vtkDeferredLightingTest::Capture(window);
  int worst = 0;
  for (int side = 0; side < 2; ++side)
  {
    for (int j = 0; j < 200; ++j)
    {
      for (int i = 0; i < 200; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          const int a = alone[side][3 * (j * 200 + i) + c];
          const int b = both[3 * (j * 400 + i + 200 * side) + c];
          worst = std::max(worst, std::abs(a - b));
        }
      }
    }
  }
  std::printf("two viewports against each alone: max %d/255\n", worst);
  check(worst <= 1, "each viewport draws what its pipeline draws alone");
  vtkDeferredFrameReport* report = rightPipeline->GetFrameReport();
  check(!report->GetStageRan(report->FindStage("Motion blur")), "no motion seen across viewports");
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  leftPipeline->ReleaseGraphicsResources(window);
  rightPipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
