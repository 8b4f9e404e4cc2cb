// vtkDeferredDemo: the demo scene lit by 64 coloured lights, drawn by VTK's
// forward rendering and by vtkDeferredLightingPass, with and without
// screen-space ambient occlusion, next to the G-buffer's channels.
//
//   vtkDeferredDemo [output.png] [width height]
//
// Eight viewports share one camera: VTK's own forward rendering, the
// deferred lighting (the same picture, lit once per pixel with tiled light
// culling), the deferred lighting with vtkDeferredSSAOPass, the occlusion
// alone, then the albedo and normal channels of vtkGBufferPass, the
// turntable blurred by vtkRadiusMotionBlurPass, and the velocity channel.
// The isosurface turns and the camera orbits between frames, so the
// velocity channel shows motion. Renders offscreen and writes a PNG
// (default out/demo.png).
#include "vtkCallbackCommand.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkGBufferPass.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkRenderWindow.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include "vtkDeferredDemoScene.h"

#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "out/demo.png";
  const int width = argc > 3 ? std::atoi(argv[2]) : 1600;
  const int height = argc > 3 ? std::atoi(argv[3]) : 600;

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);

  const int panels = 8;
  const char* titles[panels] = { "VTK forward, 64 lights", "deferred lighting, 64 lights",
    "deferred lighting + SSAO", "ambient occlusion", "albedo", "normal", "motion blur (turntable)",
    "velocity" };
  const int channels[panels] = { -1, -1, -1, -1, vtkGBufferPass::ALBEDO, vtkGBufferPass::NORMAL,
    vtkGBufferPass::DEPTH, vtkGBufferPass::VELOCITY };
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  std::vector<vtkSmartPointer<vtkRenderPass>> passes;
  std::vector<vtkDeferredDemo::Scene> scenes;
  for (int k = 0; k < panels; ++k)
  {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    const double x = (k % 4) / 4.0;
    const double y = (k < 4) ? 0.5 : 0.0;
    renderer->SetViewport(x, y, x + 0.25, y + 0.5);
    scenes.push_back(vtkDeferredDemo::AddScene(renderer));
    // Wide pools of coloured light over the ground.
    vtkDeferredDemo::AddColouredLights(renderer, 64, 0.35, 1.5, 0.8, 1.0);
    if (k > 0)
    {
      renderer->SetActiveCamera(renderers[0]->GetActiveCamera());
    }
    if (k == 1 || k == 2)
    {
      auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New(); // deferred lighting
      pipeline->SetSSAO(k == 2);
      pipeline->GetSSAOPass()->SetRadius(0.08);
      renderer->SetPass(pipeline);
      passes.push_back(pipeline);
    }
    else if (k == 3)
    {
      auto ssao = vtkSmartPointer<vtkDeferredSSAOPass>::New();
      ssao->SetRadius(0.08);
      renderer->SetPass(ssao);
      passes.push_back(ssao);
    }
    else if (k == 6)
    {
      // The turntable, blurred by the coverage filter.
      auto pipeline = vtkSmartPointer<vtkDeferredPipeline>::New();
      pipeline->SetMotionBlur(true);
      pipeline->GetMotionBlurPass()->SetMethod(vtkRadiusMotionBlurPass::COVERAGE);
      pipeline->GetMotionBlurPass()->SetShutter(1.0);
      // A screenshot's re-render of an unchanged scene would be a still
      // frame; held, it shows the last blur again.
      pipeline->GetMotionBlurPass()->HoldMotionOn();
      renderer->SetPass(pipeline);
      passes.push_back(pipeline);
    }
    else if (k > 3)
    {
      auto gbuffer = vtkSmartPointer<vtkGBufferPass>::New();
      gbuffer->SetDisplayChannel(channels[k]);
      gbuffer->SetVelocityDisplayScale(4.0);
      renderer->SetPass(gbuffer);
      passes.push_back(gbuffer);
    }
    vtkNew<vtkTextActor> label;
    label->SetInput(titles[k]);
    label->GetTextProperty()->SetFontSize(16);
    label->SetPosition(8, 8);
    renderer->AddViewProp(label);
    window->AddRenderer(renderer);
    renderers.push_back(renderer);
  }

  // A turntable: the isosurface turns and the camera orbits a little at
  // every frame, so velocity is the same whichever frame is captured.
  vtkNew<vtkCallbackCommand> turn;
  turn->SetClientData(&scenes);
  turn->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*)
    {
      for (auto& scene : *static_cast<std::vector<vtkDeferredDemo::Scene>*>(data))
      {
        scene.Isosurface->RotateZ(8.0);
      }
    });
  window->AddObserver(vtkCommand::StartEvent, turn);
  for (int frame = 0; frame < 3; ++frame)
  {
    renderers[0]->GetActiveCamera()->Azimuth(1.0);
    renderers[0]->ResetCameraClippingRange();
    window->Render();
  }

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff();
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(output.c_str());
  writer->Write();

  for (auto& pass : passes)
  {
    pass->ReleaseGraphicsResources(window);
  }
  std::printf("%s\n", output.c_str());
  return EXIT_SUCCESS;
}
