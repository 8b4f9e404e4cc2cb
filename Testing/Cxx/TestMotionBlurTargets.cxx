// The frame the pipeline's blur copies for its gather comes from whatever
// target it is drawn into: a multisampled window (the copy resolves it) and the float
// framebuffer of vtkToneMappingPass (copied as float, so colours above 1
// reach the tone mapping unclipped). In both, a moving bright square is
// blurred without GL errors or black pixels, and in the float case the
// inside of the square, where the blur averages equal colours, keeps the
// sharp frame's tone-mapped value.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkDeferredPipeline.h"
#include "vtkLight.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkToneMappingPass.h"

int TestMotionBlurTargets(int, char*[])
{
  vtkGBufferTest::Checker check;
  for (int toneMapped = 0; toneMapped < 2; ++toneMapped)
  {
    const int w = 200, h = 150;
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, w, h);
    if (!toneMapped)
    {
      window->SetMultiSamples(4);
    }
    vtkGBufferTest::SetCamera(renderer, 0, 0, 10.0, 30.0, 1.0, 100.0);
    renderer->SetBackground(0.2, 0.2, 0.3);
    auto square = vtkGBufferTest::MakeSquare(0, 0, 0, 3.0, renderer);
    vtkNew<vtkLight> light; // tone mapped: five times as bright as usual
    light->SetLightTypeToCameraLight();
    light->SetIntensity(toneMapped ? 5.0 : 0.6);
    renderer->AddLight(light);

    // The pipeline (deferred lighting and blur) as it is, and inside VTK's
    // tone mapping; a pipeline without blur gives the sharp frame.
    vtkNew<vtkDeferredPipeline> lighting;
    lighting->SetMaximumForwardLights(0);
    vtkNew<vtkDeferredPipeline> blur;
    blur->SetMaximumForwardLights(0);
    blur->MotionBlurOn();
    blur->GetMotionBlurPass()->SetMethod(vtkRadiusMotionBlurPass::RECONSTRUCTION);
    vtkNew<vtkToneMappingPass> toneMapping;
    toneMapping->SetToneMappingType(vtkToneMappingPass::Reinhard);
    toneMapping->SetDelegatePass(blur);
    vtkRenderPass* blurred = toneMapped ? static_cast<vtkRenderPass*>(toneMapping) : blur;
    renderer->SetPass(blurred);
    window->Render();
    window->Render();
    vtkOpenGLRenderWindow* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
    if (!toneMapped)
    {
      check(glWindow->GetRenderFramebuffer()->GetMultiSamples() > 1,
        "the window's render framebuffer is multisampled");
    }
    square->AddPosition(0.3, 0, 0); // about 8 pixels a frame
    glWindow->MakeCurrent();
    while (glGetError() != GL_NO_ERROR)
    {
    }
    window->Render();
    // (Release builds do not check GL errors inside VTK: ask GL itself.)
    glWindow->MakeCurrent();
    check(glGetError() == GL_NO_ERROR, "no GL errors");
    const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(window);
    vtkDeferredFrameReport* report = blur->GetFrameReport();
    check(report->GetStageRan(report->FindStage("Motion blur")), "the moving square is blurred");
    // The sharp frame of the same state, through the same target.
    toneMapping->SetDelegatePass(lighting);
    renderer->SetPass(toneMapped ? static_cast<vtkRenderPass*>(toneMapping) : lighting);
    window->Render();
    const std::vector<unsigned char> sharp = vtkDeferredLightingTest::Capture(window);
    int differing = 0;
    vtkMotionBlurTest::MaxDifference(sharp, picture, &differing);
    check(differing > 100, "the blur changes the frame");
    int black = 0;
    for (size_t k = 0; k + 2 < picture.size(); k += 3)
    {
      black += (picture[k] == 0 && picture[k + 1] == 0 && picture[k + 2] == 0) ? 1 : 0;
    }
    check(black == 0, "no black pixels");
    // The square spans about 84 pixels around x = 108, y = 75: its middle
    // 20 x 20 pixels lie more than a blur radius inside its edges.
    int inside = 0;
    for (int j = 65; j < 85; ++j)
    {
      for (int i = 98; i < 118; ++i)
      {
        const size_t k = 3 * (static_cast<size_t>(j) * w + i);
        for (int c = 0; c < 3; ++c)
        {
          inside = std::max(inside, std::abs(int(picture[k + c]) - int(sharp[k + c])));
        }
      }
    }
    const size_t middle = 3 * (static_cast<size_t>(75) * w + 108);
    std::printf("%s: %d values blurred, inside the square %d/255 from sharp (sharp %d %d %d)\n",
      toneMapped ? "tone-mapped float target" : "multisampled window", differing, inside,
      sharp[middle], sharp[middle + 1], sharp[middle + 2]);
    check(inside <= 2, "inside the square the blur keeps the sharp colour");
    lighting->ReleaseGraphicsResources(window);
    blur->ReleaseGraphicsResources(window);
    toneMapping->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
