// Real data: the carotid (carotid.vtk, blood flow in a 76x49x45 volume): an
// isosurface of the speed coloured through a lookup table, the dataset's
// outline, vtkGlyph3DMapper arrows of the flow, and the volume itself.
// Parity, SSAO and motion blur on the geometry (isosurface, arrows); the
// volume's front (vtkGBufferVolumeFront): SSAO's occluders include it, and
// motion blur blurs the volume as it turns (which it does not without a
// front: an opacity threshold no ray reaches) and as the camera moves;
// regression image.
#include "vtkRealDataScenes.h"
#include "vtkRealDataTestUtilities.h"

#include "vtkVolumeCollection.h"

int TestRealDataCarotid(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  const vtkRealDataScenes::Scene scene =
    vtkRealDataScenes::AddCarotid(renderer, VTKDEFERRED_DATA_DIR);
  check(scene.Read, "the data were read");
  vtkVolumeCollection* volumes = renderer->GetVolumes();
  volumes->InitTraversal();
  vtkVolume* volume = volumes->GetNextVolume();
  if (!volume)
  {
    std::printf("FAILED: the scene has no volume\n");
    return EXIT_FAILURE;
  }

  // With SSAO on, the volume has a front and nothing is drawn forward.
  {
    vtkNew<vtkDeferredPipeline> probe;
    probe->SSAOOn();
    probe->GetVolumeFront()->SetOpacityThreshold(1.0); // no ray gets there: no front
    const std::vector<unsigned char> withoutFront =
      vtkDeferredLightingTest::RenderWith(window, renderer, probe);
    probe->GetVolumeFront()->SetOpacityThreshold(0.3); // the default
    window->Render();
    const std::vector<unsigned char> withFront = vtkDeferredLightingTest::Capture(window);
    vtkDeferredFrameReport* report = probe->GetFrameReport();
    check(report->GetNumberOfForwardProps() == 0, "no prop is drawn forward");
    check(report->GetStageRan(report->FindStage("Volume front")), "the volume front is cast");
    check(report->GetStageRan(report->FindStage("Volumes")), "the volume is drawn");
    const int darker = vtkDeferredLightingTest::CountDarker(withFront, withoutFront);
    std::printf("carotid: the volume's front darkens %d values by more than 4/255\n", darker);
    check(darker > 500, "SSAO sees the volume's front");
    probe->ReleaseGraphicsResources(window);
  }

  // Motion blur on the volume alone: turning, then seen by a moving camera.
  {
    vtkNew<vtkPropCollection> others;
    vtkCollectionSimpleIterator it;
    // One collection: GetActors() rebuilds it at each call (AddressSanitizer
    // found the iterator reading a freed item).
    vtkActorCollection* actors = renderer->GetActors();
    actors->InitTraversal(it);
    while (vtkActor* actor = actors->GetNextActor(it))
    {
      actor->VisibilityOff();
      others->AddItem(actor);
    }
    volume->SetOrigin(volume->GetCenter()); // turn about its centre
    vtkNew<vtkDeferredPipeline> plain;
    plain->LightingOff();
    vtkNew<vtkDeferredPipeline> blurred;
    blurred->MotionBlurOn();
    auto blurOnce = [&](double threshold, bool camera) -> int
    {
      blurred->GetVolumeFront()->SetOpacityThreshold(threshold);
      renderer->SetPass(blurred);
      window->Render();
      if (camera)
      {
        renderer->GetActiveCamera()->Azimuth(4);
      }
      else
      {
        volume->RotateZ(6);
      }
      window->Render();
      const std::vector<unsigned char> moving = vtkDeferredLightingTest::Capture(window);
      const std::vector<unsigned char> still =
        vtkDeferredLightingTest::RenderWith(window, renderer, plain);
      int changed = 0;
      vtkMotionBlurTest::MaxDifference(moving, still, &changed);
      return changed;
    };
    const int turning = blurOnce(0.3, false);
    const int turningWithout = blurOnce(1.0, false);
    const int camera = blurOnce(0.3, true);
    const int cameraWithout = blurOnce(1.0, true);
    std::printf("carotid volume: motion blur changes %d values as it turns (%d without a front), "
                "%d as the camera moves (%d without)\n",
      turning, turningWithout, camera, cameraWithout);
    check(turning > 1000 && turning > 4 * turningWithout, "a turning volume is blurred");
    // (Without a front the volume is smeared with the motion of what lies
    // behind it, the far plane over the background: blurred, but by the
    // wrong amount.)
    check(camera > 1000, "a volume seen by a moving camera is blurred");
    volume->SetOrientation(0, 0, 0);
    volume->SetOrigin(0, 0, 0);
    renderer->GetActiveCamera()->Azimuth(-8);
    others->InitTraversal(it);
    while (vtkProp* prop = others->GetNextProp(it))
    {
      prop->VisibilityOn();
    }
    plain->ReleaseGraphicsResources(window);
    blurred->ReleaseGraphicsResources(window);
  }

  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, scene.Turning, 6.0, scene.Axis, "carotid", 1000);
  return check.ExitCode();
}
