// Regression image and numbers for many lights: 64 coloured point lights
// with inverse-square fall-off, just above the demo scene's ground, go
// through the per-tile culling; the
// tiled picture matches the untiled one (every light at every pixel) within
// the 1/512 range cut, and VTK's forward picture (same lights) likewise,
// through vtkDeferredLightingPass and through vtkDeferredPipeline.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkDeferredPipeline.h"

int TestDeferredLightingManyLights(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  vtkDeferredDemo::AddScene(renderer);
  vtkDeferredDemo::AddColouredLights(renderer, 64);

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference forward =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "64 lights, tiled");
  std::printf("lights %d, global %d, tiled %d, tile entries %d\n", lighting->GetNumberOfLights(),
    lighting->GetNumberOfGlobalLights(), lighting->GetNumberOfTiledLights(),
    lighting->GetNumberOfTileEntries());
  check(lighting->GetNumberOfLights() == 65, "all lights seen");
  check(lighting->GetNumberOfTiledLights() == 64, "the point lights are binned");
  const int tile = lighting->GetTileSize();
  const int tiles = ((400 + tile - 1) / tile) * ((300 + tile - 1) / tile);
  check(lighting->GetNumberOfTileEntries() < 64 * tiles / 4,
    "culling keeps most lights out of most tiles (a quarter of them at most)");
  std::printf("lights a covered pixel: mean %.2f, max %d\n", lighting->GetMeanLightsPerPixel(),
    lighting->GetMaximumLightsPerPixel());
  check(lighting->GetMeanLightsPerPixel() >= 1.0 && lighting->GetMeanLightsPerPixel() < 1 + 64 / 2,
    "lights a pixel: the headlight and fewer than half of the 64");
  check(forward.Mean <= 0.5 && forward.Max <= 3.0, "tiled lighting matches VTK's forward");

  const std::vector<unsigned char> tiled = vtkDeferredLightingTest::Capture(window);
  lighting->SetTileSize(0);
  window->Render();
  const std::vector<unsigned char> untiled = vtkDeferredLightingTest::Capture(window);
  check(lighting->GetNumberOfGlobalLights() == 65, "without tiles every light is global");
  double worst = 0.0;
  for (size_t i = 0; i < tiled.size(); ++i)
  {
    worst = std::max(worst, std::abs(double(tiled[i]) - double(untiled[i])));
  }
  std::printf("tiled against untiled: max %g/255\n", worst);
  check(worst <= 3.0, "tiled and untiled pictures agree within the parity bound");

  lighting->SetTileSize(tile);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "regression image");
  lighting->ReleaseGraphicsResources(window);

  // The same bounds on vtkDeferredPipeline's deferred path (the pipeline
  // lights deferred past one light).
  vtkNew<vtkDeferredPipeline> pipeline;
  const vtkDeferredLightingTest::Difference viaPipeline =
    vtkDeferredLightingTest::CompareWithForward(
      window, renderer, pipeline, pipeline->GetGBufferPass(), "64 lights, pipeline");
  check(pipeline->GetLightingPass()->GetNumberOfTiledLights() == 64,
    "the pipeline's lighting bins the point lights");
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const int stage = report->FindStage("Deferred lighting");
  const char* stageNote = stage >= 0 ? report->GetStageNote(stage) : nullptr;
  const std::string note = stageNote ? stageNote : "";
  std::printf("report: %s\n", note.c_str());
  check(note.find("lights a covered pixel: mean") != std::string::npos,
    "the frame report's lighting stage gives the lights a pixel");
  check(viaPipeline.Covered == forward.Covered && viaPipeline.Mean <= 0.5 && viaPipeline.Max <= 3.0,
    "the pipeline's deferred lighting matches VTK's forward");
  renderer->SetPass(nullptr);
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
