// The window's own ReleaseGraphicsResources() (not the pipeline's) between
// frames, then a blurred frame, a resize, a 1x1 window and more frames, with
// two renderers: VTK 9.1 leaves the window with no texture units after that
// call (its own forward drawing is wrong afterwards too, and leaves GL
// errors). The pipeline must not crash: it warns once a renderer and draws nothing, and
// in a new window it draws the same scene normally, with no GL error.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkDeferredTestOutput.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureUnitManager.h"
#include "vtkUnsignedCharArray.h"

int TestReleaseWindow(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);

  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto window = vtkGBufferTest::MakeWindow(left, 200, 120);
  window->AddRenderer(right);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  pipeline->MotionBlurOn();
  pipeline->AntiAliasingOn();
  vtkSmartPointer<vtkActor> squares[2];
  vtkRenderer* renderers[2] = { left, right };
  for (int r = 0; r < 2; ++r)
  {
    vtkGBufferTest::SetCamera(renderers[r], 0, 0, 10, 30, 1, 100);
    renderers[r]->SetBackground(0.2, 0.3, 0.4);
    squares[r] = vtkGBufferTest::MakeSquare(0, 0, 0, 2, renderers[r]);
    renderers[r]->SetPass(pipeline);
  }
  const auto frame = [&]()
  {
    for (auto& square : squares)
    {
      square->AddPosition(0.1, 0, 0);
    }
    window->Render();
  };
  for (int i = 0; i < 3; ++i)
  {
    frame();
  }
  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error before");
  output->Clear();

  window->ReleaseGraphicsResources(window);
  const int units =
    vtkOpenGLRenderWindow::SafeDownCast(window)->GetTextureUnitManager()->GetNumberOfTextureUnits();
  std::printf("texture units after the window's release: %d\n", units);
  frame(); // a blurred frame
  window->SetSize(150, 100);
  frame();
  frame();
  window->SetSize(1, 1);
  frame();
  window->SetSize(201, 121);
  frame();
  const int ours = output->Count("draws nothing in it");
  std::printf("messages: %d warnings (%d the pipeline's), %d errors\n", output->Warnings, ours,
    output->Errors);
  check(
    ours == 2 || units >= 8, "a window without texture units is said to be so, once a renderer");
  check(output->Errors == 0, "no error printed");
  // (GL errors are left there by VTK's own use of texture unit -1.)
  std::printf("GL errors in the released window (VTK's own): %d\n", vtkDeferredTest::GLErrors(window));
  pipeline->ReleaseGraphicsResources(window);

  // The same pipeline in a new window draws normally.
  output->Clear();
  vtkNew<vtkRenderWindow> fresh;
  fresh->SetMultiSamples(0);
  fresh->OffScreenRenderingOn();
  fresh->SetSize(200, 120);
  vtkDeferredTest::WatchGLErrors(fresh);
  window->RemoveRenderer(left);
  window->RemoveRenderer(right);
  fresh->AddRenderer(left);
  fresh->AddRenderer(right);
  for (int i = 0; i < 3; ++i)
  {
    for (auto& square : squares)
    {
      square->AddPosition(0.1, 0, 0);
    }
    fresh->Render();
  }
  std::vector<unsigned char> pixels;
  {
    vtkNew<vtkUnsignedCharArray> data;
    fresh->GetPixelData(0, 0, 199, 119, 0, data);
    pixels.assign(data->GetPointer(0), data->GetPointer(0) + data->GetNumberOfValues());
  }
  int covered = 0;
  for (size_t i = 0; i + 2 < pixels.size(); i += 3)
  {
    covered += (pixels[i] > 100 && pixels[i + 1] > 100 && pixels[i + 2] > 100) ? 1 : 0;
  }
  std::printf("the new window: %d bright pixels, %d warnings, %d errors\n", covered,
    output->Warnings, output->Errors);
  check(covered > 500, "the new window shows the squares");
  check(vtkMotionBlurTest::BlackPixels(pixels) == 0, "no black pixels in the new window");
  check(output->Warnings == 0 && output->Errors == 0, "the new window draws quietly");
  check(vtkDeferredTest::GLErrors(fresh) == 0, "no GL error in the new window");
  pipeline->ReleaseGraphicsResources(fresh);
  return check.ExitCode();
}
