// What the tests draw of vtkRTAnalyticSource's wavelet (21^3 values from
// about 37 to 277): a volume through VTK's GPU ray caster, transparent below
// 100 and reaching `opacity` at 250, blue to yellow; and (where the VTK has
// RenderingImage) its z = 0 slice through vtkImageResliceMapper, a prop the
// G-buffer does not hold.
#ifndef vtkDeferredTestWavelet_h
#define vtkDeferredTestWavelet_h

#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#if VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkPlane.h"
#endif

namespace vtkDeferredTest
{
/// `smart`: through vtkSmartVolumeMapper, else vtkGPUVolumeRayCastMapper.
inline vtkSmartPointer<vtkVolume> WaveletVolume(double opacity, bool smart = true)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (smart)
  {
    mapper = vtkSmartPointer<vtkSmartVolumeMapper>::New();
  }
  else
  {
    mapper = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  }
  mapper->SetInputConnection(wavelet->GetOutputPort());
  vtkNew<vtkPiecewiseFunction> opacities;
  opacities->AddPoint(100, 0.0);
  opacities->AddPoint(250, opacity);
  vtkNew<vtkColorTransferFunction> colours;
  colours->AddRGBPoint(100, 0.2, 0.3, 0.8);
  colours->AddRGBPoint(250, 0.9, 0.8, 0.3);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->GetProperty()->SetScalarOpacity(opacities);
  volume->GetProperty()->SetColor(colours);
  return volume;
}

#if VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE
inline vtkSmartPointer<vtkImageSlice> WaveletResliceSlice()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  vtkNew<vtkImageResliceMapper> mapper;
  mapper->SetInputConnection(wavelet->GetOutputPort());
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(0, 0, 1);
  mapper->SetSlicePlane(plane);
  auto slice = vtkSmartPointer<vtkImageSlice>::New();
  slice->SetMapper(mapper);
  slice->GetProperty()->SetColorWindow(200);
  slice->GetProperty()->SetColorLevel(150);
  return slice;
}
#endif
}

#endif
