// Still props stay sharp under the motion blur.
// 1. Camera still, one prop moving on the right: a still held sphere, cube
//    axes (drawn forward by VTK) and a text overlay on the left keep every
//    pixel of the sharp frame.
// 2. Camera moving: the scene is blurred, and 3D annotation that VTK draws
//    itself (cube axes) is kept sharp, as chosen: forward props are drawn
//    after the blur of the opaque frame, depth tested against it, so their
//    labels stay readable. Over the pixels of axes that lie in front of the
//    scene, the blurred frame is the sharp frame. (Before, the axes were
//    drawn before the blur and smeared with the moving background.)
#include "vtkDeferredTestOutput.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkCubeAxesActor.h"
#include "vtkDeferredPipeline.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkActor> Still;
  vtkNew<vtkActor> Moving;
  vtkNew<vtkCubeAxesActor> Axes;
  vtkNew<vtkTextActor> Text;
  vtkNew<vtkSphereSource> Source;
  vtkNew<vtkPolyDataMapper> Mapper;

  explicit Scene(bool defaultWindow)
  {
    this->Window = vtkGBufferTest::MakeWindow(this->Renderer, 320, 200);
    this->Window->SetMultiSamples(
      defaultWindow ? vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples() : 0);
    vtkGBufferTest::MakeSquare(0, 0, -3, 40, this->Renderer)
      ->SetTexture(vtkDeferredDemo::MakeCheckerTexture(16));
    this->Source->SetThetaResolution(32);
    this->Source->SetPhiResolution(16);
    this->Mapper->SetInputConnection(this->Source->GetOutputPort());
    this->Still->SetMapper(this->Mapper);
    this->Still->SetPosition(-2.5, -0.5, -1);
    this->Moving->SetMapper(this->Mapper);
    this->Moving->SetPosition(2.5, 0, -1);
    this->Moving->GetProperty()->SetColor(0.9, 0.4, 0.2);
    this->Renderer->AddActor(this->Still);
    this->Renderer->AddActor(this->Moving);
    // Axes in front of everything else, on the left.
    this->Axes->SetBounds(-3.6, -1.2, -1.2, 1.2, 1.0, 1.5);
    this->Axes->SetCamera(this->Renderer->GetActiveCamera());
    this->Renderer->AddViewProp(this->Axes);
    this->Text->SetInput("overlay");
    this->Text->GetTextProperty()->SetFontSize(18);
    this->Text->SetPosition(8, 8);
    this->Renderer->AddViewProp(this->Text);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 12);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewAngle(40);
    camera->SetClippingRange(1, 40);
  }
};

// The sharp frame of the scene as it is now: the pipeline without blur.
std::vector<unsigned char> Sharp(Scene& scene)
{
  vtkNew<vtkDeferredPipeline> sharp;
  sharp->SetMaximumForwardLights(0);
  sharp->AutomaticAntiAliasingOff();
  scene.Renderer->SetPass(sharp);
  scene.Window->Render();
  const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(scene.Window);
  scene.Renderer->SetPass(nullptr);
  sharp->ReleaseGraphicsResources(scene.Window);
  return picture;
}

void Run(vtkGBufferTest::Checker& check, bool defaultWindow)
{
  std::printf("%s window\n", defaultWindow ? "VTK's default (multisampled)" : "single-sampled");
  {
    Scene scene(defaultWindow);
    const int w = 320;
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->AutomaticAntiAliasingOff();
    pipeline->MotionBlurOn();
    scene.Renderer->SetPass(pipeline);
    scene.Window->Render();
    scene.Moving->AddPosition(0, 0.8, 0);
    scene.Window->Render();
    check(pipeline->GetMotionBlurApplied(), "the moving sphere is blurred");
    const std::vector<unsigned char> blurred = vtkDeferredLightingTest::Capture(scene.Window);
    scene.Renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(scene.Window);
    const std::vector<unsigned char> sharp = Sharp(scene);
    int left = 0, right = 0;
    for (size_t k = 0; k < sharp.size(); ++k)
    {
      const int x = static_cast<int>((k / 3) % w);
      const bool differs = sharp[k] != blurred[k];
      (x < w / 2 ? left : right) += differs ? 1 : 0;
    }
    std::printf("camera still: values changed by the blur, left half (still sphere, axes, "
                "overlay) %d, right half (the moving sphere) %d\n",
      left, right);
    check(left == 0, "still props, forward props and overlays keep their pixels");
    check(right > 200, "the moving sphere is blurred on the right");
  }
  {
    Scene scene(defaultWindow);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->AutomaticAntiAliasingOff();
    pipeline->MotionBlurOn();
    scene.Renderer->SetPass(pipeline);
    scene.Window->Render();
    scene.Renderer->GetActiveCamera()->Azimuth(4);
    scene.Window->Render();
    check(pipeline->GetMotionBlurApplied(), "the camera's motion is blurred");
    const std::vector<unsigned char> blurred = vtkDeferredLightingTest::Capture(scene.Window);
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    std::printf("unblurred props reported: %d (%s)\n", report->GetNumberOfUnblurredProps(),
      report->GetUnblurredProp(0));
    check(report->GetNumberOfUnblurredProps() == 1, "the axes are listed as not blurred");
    scene.Renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(scene.Window);
    const std::vector<unsigned char> sharp = Sharp(scene);
    // The axes' own pixels: where a frame without them differs.
    scene.Axes->VisibilityOff();
    const std::vector<unsigned char> withoutAxes = Sharp(scene);
    scene.Axes->VisibilityOn();
    // Pixels the white axes and labels cover whole (in a multisampled
    // window their edge pixels mix with what lies behind, blurred or not).
    int axes = 0, axesChanged = 0, edges = 0, edgesChanged = 0, sceneChanged = 0;
    int worst = 0;
    for (size_t p = 0; p + 2 < sharp.size(); p += 3)
    {
      bool onAxes = false, changed = false, whole = true;
      for (int c = 0; c < 3; ++c)
      {
        onAxes = onAxes || sharp[p + c] != withoutAxes[p + c];
        changed = changed || sharp[p + c] != blurred[p + c];
        whole = whole && sharp[p + c] == 255;
      }
      if (onAxes && whole)
      {
        ++axes;
        axesChanged += changed ? 1 : 0;
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(int(sharp[p + c]) - int(blurred[p + c])));
        }
      }
      else if (onAxes)
      {
        ++edges;
        edgesChanged += changed ? 1 : 0;
      }
      else
      {
        sceneChanged += changed ? 1 : 0;
      }
    }
    std::printf("camera moving: %d pixels the axes cover whole, %d of them changed by the blur "
                "(worst %d/255); %d axes edge pixels, %d changed; %d other pixels blurred\n",
      axes, axesChanged, worst, edges, edgesChanged, sceneChanged);
    check(axes > 150, "the axes cover pixels");
    check(axesChanged == 0, "the cube axes stay sharp when the camera moves");
    // Their edges mix with the (blurred) background only where they cover
    // part of a pixel's samples: a few. (Drawn before the blur, 18 % of the
    // axes' pixels changed in a default window, by up to 125/255.)
    check(edgesChanged <= 0.02 * (axes + edges), "their edges stay too");
    check(sceneChanged > 2000, "the scene is blurred");
    check(vtkDeferredTest::GLErrors(scene.Window) == 0, "no GL error");
  }
}
}

int TestMotionBlurStillProps(int, char*[])
{
  vtkGBufferTest::Checker check;
  Run(check, false);
  Run(check, true);
  return check.ExitCode();
}
