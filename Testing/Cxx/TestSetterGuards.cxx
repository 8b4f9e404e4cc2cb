// Every floating-point setter of the module refuses NaN and infinities with
// a warning and keeps its value, and clamps out-of-range values with a
// warning (VTK's vtkSetClampMacro lets NaN through: SetIntensity(nan) drew
// every surface black, SetShutter(nan) turned the blur off silently).
#include "vtkGBufferTestUtilities.h"

#include "vtkDeferredSSAOPass.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkGBufferPass.h"
#include "vtkGBufferVolumeFront.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace
{
// Set NaN, +inf, -inf (refused: the value stays), then `outside` (clamped
// to `edge`), each with a warning.
void CheckSetter(vtkGBufferTest::Checker& check, vtkObject* object, const std::string& name,
  const std::function<void(double)>& set, const std::function<double()>& get, double outside,
  double edge)
{
  vtkNew<vtkTest::ErrorObserver> warnings;
  object->AddObserver(vtkCommand::WarningEvent, warnings);
  const double before = get();
  bool kept = true, warned = true;
  for (double bad : { std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() })
  {
    warnings->Clear();
    set(bad);
    kept = kept && get() == before;
    warned = warned && warnings->GetWarning();
  }
  check(kept && warned, (name + ": NaN and infinities refused with a warning").c_str());
  warnings->Clear();
  set(outside);
  check(get() == edge && warnings->GetWarning(),
    (name + ": an out-of-range value clamped with a warning").c_str());
  warnings->Clear();
  set(edge);
  check(!warnings->GetWarning(), (name + ": a value in range, no warning").c_str());
  object->RemoveObserver(warnings);
}
}

int TestSetterGuards(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredSSAOPass> ssao;
  CheckSetter(
    check, ssao, "SSAO Intensity", [&](double v) { ssao->SetIntensity(v); },
    [&]() { return ssao->GetIntensity(); }, 100.0, 16.0);
  CheckSetter(
    check, ssao, "SSAO MaximumPixelRadius", [&](double v) { ssao->SetMaximumPixelRadius(v); },
    [&]() { return ssao->GetMaximumPixelRadius(); }, 0.0, 1.0);
  {
    vtkNew<vtkTest::ErrorObserver> warnings;
    ssao->AddObserver(vtkCommand::WarningEvent, warnings);
    const double radius = ssao->GetRadius();
    ssao->SetRadius(std::numeric_limits<double>::infinity());
    check(ssao->GetRadius() == radius && warnings->GetWarning(), "SSAO Radius: inf refused");
    warnings->Clear();
    ssao->SetRadius(std::nan(""));
    check(ssao->GetRadius() == radius && warnings->GetWarning(), "SSAO Radius: NaN refused");
  }
  vtkNew<vtkRadiusMotionBlurPass> blur;
  CheckSetter(
    check, blur, "blur Shutter", [&](double v) { blur->SetShutter(v); },
    [&]() { return blur->GetShutter(); }, 2.0, 1.0);
  vtkNew<vtkDeferredTemporalAntiAliasing> taa;
  CheckSetter(
    check, taa, "AA VelocityTolerance", [&](double v) { taa->SetVelocityTolerance(v); },
    [&]() { return taa->GetVelocityTolerance(); }, -1.0, 0.0);
  CheckSetter(
    check, taa, "AA DepthTolerance", [&](double v) { taa->SetDepthTolerance(v); },
    [&]() { return taa->GetDepthTolerance(); }, -1.0, 0.0);
  CheckSetter(
    check, taa, "AA CameraCutAngle", [&](double v) { taa->SetCameraCutAngle(v); },
    [&]() { return taa->GetCameraCutAngle(); }, 270.0, 180.0);
  vtkNew<vtkGBufferPass> gbuffer;
  CheckSetter(
    check, gbuffer, "G-buffer VelocityDisplayScale",
    [&](double v) { gbuffer->SetVelocityDisplayScale(v); },
    [&]() { return gbuffer->GetVelocityDisplayScale(); }, 1e9, 1e6);
  CheckSetter(
    check, gbuffer, "G-buffer Jitter", [&](double v) { gbuffer->SetJitter(v, 0.0); },
    [&]() { return gbuffer->GetJitter()[0]; }, 5.0, 1.0);
  vtkNew<vtkGBufferVolumeFront> front;
  CheckSetter(
    check, front, "volume front OpacityThreshold", [&](double v) { front->SetOpacityThreshold(v); },
    [&]() { return front->GetOpacityThreshold(); }, 0.0, 0.001);
  return check.ExitCode();
}
