// An image slice (vtkImageActor: VTK draws it as a textured polygon through
// poly-data actors of its own) goes into the G-buffer: the picture of a
// slice through a volume with an isosurface standing on it matches VTK's
// forward one, and SSAO darkens the slice around the isosurface's foot.
#include "vtkDeferredLightingTestUtilities.h"

#include "vtkContourFilter.h"
#include "vtkDeferredPipeline.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapToColors.h"
#include "vtkImageProperty.h"
#include "vtkImageSliceMapper.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"

int TestGBufferImageSlice(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-20, 20, -20, 20, -20, 20);
  wavelet->Update();
  vtkNew<vtkImageActor> slice;
  slice->GetMapper()->SetInputConnection(wavelet->GetOutputPort());
  slice->SetDisplayExtent(-20, 20, -20, 20, 0, 0); // the z = 0 slice
  slice->GetProperty()->SetColorWindow(200);
  slice->GetProperty()->SetColorLevel(150);
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(wavelet->GetOutputPort());
  contour->SetValue(0, 230);
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(contour->GetOutputPort());
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  surface->GetProperty()->SetColor(0.9, 0.7, 0.4);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 220);
  renderer->AddViewProp(slice);
  renderer->AddActor(surface);
  renderer->GetActiveCamera()->Elevation(-50);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  check(vtkGBufferPass::CanHold(slice), "image slices can be held");

  vtkNew<vtkDeferredLightingPass> lighting;
  const vtkDeferredLightingTest::Difference d =
    vtkDeferredLightingTest::CompareWithForward(window, renderer, lighting, "image slice");
  check(lighting->GetForwardProps()->GetNumberOfItems() == 0, "the slice is in the G-buffer");
  check(d.Covered > 10000, "the slice covers the frame");
  check(d.Mean <= 0.5 && d.Max <= 3.0, "the slice looks as VTK draws it");
  lighting->ReleaseGraphicsResources(window);

  vtkNew<vtkDeferredPipeline> plain;
  plain->SetMaximumForwardLights(0);
  const std::vector<unsigned char> sharp =
    vtkDeferredLightingTest::RenderWith(window, renderer, plain);
  vtkNew<vtkDeferredPipeline> occluded;
  occluded->SSAOOn();
  const std::vector<unsigned char> withSSAO =
    vtkDeferredLightingTest::RenderWith(window, renderer, occluded);
  const int darkened = vtkDeferredLightingTest::CountDarker(withSSAO, sharp);
  std::printf("SSAO darkens %d values by more than 4/255\n", darkened);
  check(darkened > 1000, "SSAO darkens the slice around the isosurface");
  plain->ReleaseGraphicsResources(window);
  occluded->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
