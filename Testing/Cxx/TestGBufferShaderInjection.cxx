// The G-buffer's outputs hang on VTK's own shader tags. If a VTK version
// drops or renames one, this test fails loudly instead of the G-buffer
// silently staying empty: every mapper variant the scenes use (lit and
// unlit surfaces, wide lines through a geometry shader, points, textures,
// scalar colours) is drawn with every channel, and the pass must have found
// all its tags in each of VTK's shaders and drawn each prop.
#include "vtkGBufferTestUtilities.h"

#include "vtkGBufferShaderInjection.h"
#include "vtkProperty.h"

#include <string>

int TestGBufferShaderInjection(int, char*[])
{
  vtkGBufferTest::Checker check;

  // The check itself: a shader without the tags is named as such.
  const std::string missing =
    vtkGBufferShaderInjection::GetMissingTags("void main() {}", "void main() {}");
  std::printf("tags missing from a bare shader: %s\n", missing.c_str());
  check(missing.find("//VTK::Light::Impl") != std::string::npos &&
      missing.find("//VTK::Coincident::Impl") != std::string::npos,
    "a shader without VTK's tags is reported");
  check(vtkGBufferShaderInjection::GetMissingTags("void main() {}",
          "//VTK::Light::Impl\n//VTK::Coincident::Impl\nvoid main() {}")
          .empty(),
    "a shader with the tags passes");

  // VTK's real shaders, every variant the demo scene and a point cloud use.
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
  vtkDeferredDemo::AddScene(renderer); // lit, two-sided, textured, wide unlit lines
  auto points = vtkGBufferTest::MakeSquare(3, 0, 0, 1.0, renderer);
  points->GetProperty()->SetRepresentationToPoints();
  points->GetProperty()->SetPointSize(3);
  auto flat = vtkGBufferTest::MakeSquare(-3, 0, 0, 1.0, renderer);
  flat->GetProperty()->SetInterpolationToFlat();
  flat->GetProperty()->LightingOff();
  renderer->ResetCamera();
  vtkNew<vtkGBufferPass> gbuffer;
  gbuffer->SetChannels((1 << vtkGBufferPass::NUMBER_OF_CHANNELS) - 1);
  renderer->SetPass(gbuffer);
  window->Render();
  window->Render(); // and with velocity of a second frame
  std::printf("draws into the G-buffer: %d, shaders missing tags: %d\n",
    gbuffer->GetNumberOfGBufferDraws(), gbuffer->GetNumberOfInjectionFailures());
  check(gbuffer->GetNumberOfInjectionFailures() == 0,
    "every VTK shader has the tags the G-buffer needs");
  check(gbuffer->GetNumberOfGBufferDraws() >= 6, "every prop is drawn into the G-buffer");
  int covered = vtkGBufferTest::ForEachCovered(gbuffer, [](int, int, vtkIdType) {});
  check(covered > 1000, "the G-buffer holds the geometry");
  gbuffer->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
