// CPU parts tested without a window or GL: the light range that tiled
// culling uses (where a light's largest contribution falls to 1/512, VTK's
// attenuation 1 / (a0 + a1 d + a2 d^2)), with directional, unattenuated,
// negative and negligible lights; and the anti-aliasing's Halton jitter
// sequence against its closed form. (The motion tracker has its own
// GL-free test, TestDeferredMotionTracker.)
#include "vtkGBufferTestUtilities.h"

#include "vtkDeferredLightingPass.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkLight.h"

#include <cmath>
#include <limits>

int TestGLFreeUnits(int, char*[])
{
  vtkGBufferTest::Checker check;
  // Light ranges.
  const double negligible = 1.0 / 512.0;
  struct Case
  {
    double A0, A1, A2, Intensity;
  };
  for (const Case& c : { Case{ 0, 0, 8, 1.5 }, Case{ 1, 0.5, 0, 1 }, Case{ 0.2, 0.1, 0.05, 3 },
         Case{ 1, 0, 1e-6, 0.7 } })
  {
    vtkNew<vtkLight> light;
    light->SetPositional(true);
    light->SetAttenuationValues(c.A0, c.A1, c.A2);
    light->SetIntensity(c.Intensity);
    const double r = vtkDeferredLightingPass::GetLightRange(light);
    const double contribution = 2.0 * c.Intensity / (c.A0 + c.A1 * r + c.A2 * r * r);
    check(r > 0 && std::abs(contribution - negligible) < 1e-9 * negligible,
      "at the light range the contribution is 1/512 of full scale");
  }
  vtkNew<vtkLight> directional;
  directional->SetPositional(false);
  check(vtkDeferredLightingPass::GetLightRange(directional) < 0,
    "a directional light reaches everywhere");
  vtkNew<vtkLight> constant;
  constant->SetPositional(true);
  constant->SetAttenuationValues(1, 0, 0);
  check(vtkDeferredLightingPass::GetLightRange(constant) < 0, "no fall-off: everywhere");
  constant->SetAttenuationValues(1, -1, 0);
  check(vtkDeferredLightingPass::GetLightRange(constant) < 0, "a negative attenuation: everywhere");
  constant->SetAttenuationValues(1e6, 0, 1);
  constant->SetIntensity(1.0);
  check(vtkDeferredLightingPass::GetLightRange(constant) == 0.0, "a negligible light: nowhere");
  constant->SetIntensity(std::numeric_limits<double>::quiet_NaN());
  const double nanRange = vtkDeferredLightingPass::GetLightRange(constant);
  check(std::isfinite(nanRange), "a NaN intensity gives a finite range");
  check(vtkDeferredLightingPass::GetLightRange(nullptr) < 0, "no light: everywhere");

  // The Halton (2, 3) jitter: point k + 1 of the sequence, minus 0.5.
  const double expected[4][2] = { { 0.5, 1.0 / 3 }, { 0.25, 2.0 / 3 }, { 0.75, 1.0 / 9 },
    { 0.125, 4.0 / 9 } };
  bool halton = true;
  for (int k = 0; k < 4; ++k)
  {
    double j[2];
    vtkDeferredTemporalAntiAliasing::GetJitterOf(k, j);
    halton = halton && std::abs(j[0] - (expected[k][0] - 0.5)) < 1e-12 &&
      std::abs(j[1] - (expected[k][1] - 0.5)) < 1e-12;
  }
  check(halton, "the jitter is the Halton (2, 3) sequence");
  vtkNew<vtkDeferredTemporalAntiAliasing> taa;
  taa->SetJitterSequenceLength(1);
  double j[2];
  taa->GetJitter(j);
  check(j[0] == 0.0 && j[1] == 0.0, "a sequence of one does not jitter");
  return check.ExitCode();
}
