// 1,000 frames through the pipeline with every effect: two renderers on one
// pipeline, window resizes (1x1 and odd sizes among them), ten new props a
// frame and ten removed (10,000 props through the velocity tracker), still
// stretches between moving ones, effects switched off and on, and the
// pipeline's ReleaseGraphicsResources() between frames. Asserts: no GL error
// (asked from GL after every frame), no error or warning printed, the
// trackers hold no more props than the renderers do, and the process's
// resident memory grows by less than a stated bound after warm-up.
// (vtkDebugLeaks is compiled out of Debian's VTK; scripts/sanitize.sh runs
// this test under LeakSanitizer, which reports any leak at exit.)
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredMotionTracker.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredTestOutput.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"

#include <cstdlib>
#include <deque>
#include <fstream>
#include <unistd.h>

namespace
{
// Resident set size in bytes (Linux).
double ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  double size = 0;
  double resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}
}

int TestSoak(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scopedOutput(output);

  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto window = vtkGBufferTest::MakeWindow(left, 160, 120);
  window->AddRenderer(right);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  pipeline->MotionBlurOn();
  pipeline->AntiAliasingOn();
  vtkRenderer* renderers[2] = { left, right };
  for (vtkRenderer* renderer : renderers)
  {
    vtkGBufferTest::SetCamera(renderer, 0, 0, 12, 30, 1, 100);
    renderer->SetBackground(0.2, 0.3, 0.4);
    renderer->SetPass(pipeline);
  }
  // A fixed scene, and a stream of small spheres sharing one mapper.
  auto floor = vtkGBufferTest::MakeSquare(0, 0, -2, 12, left);
  right->AddActor(floor);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.4);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  std::deque<vtkSmartPointer<vtkActor>> stream[2];

  // VTKDEFERRED_SOAK_FRAMES=N runs a longer soak by hand (at least 1,000).
  const char* frameCount = std::getenv("VTKDEFERRED_SOAK_FRAMES");
  const int frames = std::max(1000, frameCount ? std::atoi(frameCount) : 0);
  const int perFrame = 10;
  const int alive = 60; // per renderer
  const int sizes[][2] = { { 160, 120 }, { 1, 1 }, { 97, 61 }, { 33, 200 }, { 160, 120 }, { 2, 3 },
    { 161, 119 } };
  int glErrors = 0;
  int onePixelWindows = 0;
  int worstTracked = 0;
  int passedThrough = 0;
  double warmMemory = 0.0;
  for (int f = 0; f < frames; ++f)
  {
    // Ten props a frame enter (five a renderer), the oldest leave.
    for (int r = 0; r < 2; ++r)
    {
      for (int k = 0; k < perFrame / 2; ++k)
      {
        vtkNew<vtkActor> actor;
        actor->SetMapper(sphereMapper);
        const int n = f * perFrame + 2 * k + r;
        actor->SetPosition(-4.0 + (n % 17) * 0.5, -3.0 + (n % 13) * 0.5, (n % 5) * 0.3);
        actor->GetProperty()->SetColor(0.3 + 0.05 * (n % 10), 0.6, 0.8 - 0.05 * (n % 7));
        renderers[r]->AddActor(actor);
        stream[r].emplace_back(actor);
        ++passedThrough;
      }
      while (static_cast<int>(stream[r].size()) > alive)
      {
        renderers[r]->RemoveActor(stream[r].front());
        stream[r].pop_front();
      }
    }
    // Moving stretches and still ones (the still ones add no props).
    const bool still = (f / 25) % 4 == 3;
    if (!still)
    {
      floor->RotateZ(0.5);
      left->GetActiveCamera()->Azimuth(0.3);
    }
    if (f % 50 == 0)
    {
      const int* size = sizes[(f / 50) % 7];
      window->SetSize(size[0], size[1]);
      onePixelWindows += size[0] == 1 ? 1 : 0;
    }
    switch (f % 97)
    {
      case 11:
        pipeline->SetSSAO(!pipeline->GetSSAO());
        break;
      case 31:
        pipeline->SetMotionBlur(!pipeline->GetMotionBlur());
        break;
      case 53:
        pipeline->SetAntiAliasing(!pipeline->GetAntiAliasing());
        break;
      case 71:
        pipeline->SetLighting(!pipeline->GetLighting());
        break;
      default:
        break;
    }
    if (f == 300 || f == 700)
    {
      pipeline->ReleaseGraphicsResources(window);
    }
    window->Render();
    glErrors += vtkDeferredTest::GLErrors(window);
    worstTracked = std::max(
      worstTracked, pipeline->GetGBufferPass()->GetMotionTracker()->GetNumberOfTrackedProps());
    if (f == 199)
    {
      warmMemory = ResidentBytes();
    }
    if ((f + 1) % 250 == 0)
    {
      std::printf(
        "frame %d: resident memory %.1f MiB\n", f + 1, ResidentBytes() / (1024.0 * 1024.0));
    }
  }
  const double growth = (ResidentBytes() - warmMemory) / (1024.0 * 1024.0);
  std::printf("%d frames, %d props passed through, GL errors %d, messages %d, most props tracked "
              "%d, resident memory %.1f MiB at frame 200, growth after it %.2f MiB\n",
    frames, passedThrough, glErrors, output->Warnings + output->Errors, worstTracked,
    warmMemory / (1024.0 * 1024.0), growth);
  check(glErrors == 0, "no GL error");
  // The only message: the left renderer's empty viewport in a 1x1 window,
  // once each time the window becomes 1x1.
  const int empty = output->Count("Nothing to draw into");
  check(empty >= 1 && empty <= onePixelWindows && output->Errors == 0 && output->Warnings == empty,
    "no error; a warning only for an empty viewport, once each time");
  // The right renderer's tracker: its live props (spheres and the floor).
  check(worstTracked <= alive + 1, "the tracker holds no more props than the renderer");
  // VTK's own forward rendering of this loop grows by about 1 KiB a frame
  // here (5 MiB from frame 1,000 to 6,000, as with the pipeline; 2.3 to
  // 3.7 MiB measured for this test's frames 200 to 1,000). A G-buffer leaked
  // at each of its 16 resizes would add about 1 MiB each.
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed memory in quarantine (256 MiB by default),
  // so resident memory says nothing about leaks here; LeakSanitizer reports
  // them at exit instead.
  std::printf("memory bound not asserted under AddressSanitizer (its quarantine keeps freed "
              "memory); LeakSanitizer checks for leaks at exit\n");
#else
  check(growth < 8.0, "resident memory grows by less than 8 MiB after warm-up");
#endif
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
