// CPU parts tested without a window or GL: the light range that tiled
// culling uses and its tile binning (conservative and tight) (where a light's largest contribution
// falls to 1/512, VTK's attenuation 1 / (a0 + a1 d + a2 d^2)), with directional, unattenuated,
// negative and negligible lights; and the anti-aliasing's Halton jitter
// sequence against its closed form; the G-buffer's octahedral normal codec
// (through the RG16 storage) and its position reconstruction for
// perspective, parallel and off-axis projections, with the twins of
// vtkGBufferCommon.glsl in vtkGBufferCodec. (The motion tracker has its own
// GL-free test, TestDeferredMotionTracker.)
#include "vtkGBufferTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDeferredLightBinning.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredTemporalAntiAliasing.h"
#include "vtkGBufferCodec.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"

#include <array>
#include <climits>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>


namespace
{
// Depth culling of the light binning against a brute force over pixels:
// a synthetic view-depth image (a slanted floor, a step, background and
// non-finite pixels), reduced per tile as the lighting's depth reduction
// does (in single precision), then every light that reaches a covered
// pixel must be in the list that pixel reads, for each culling; the lights
// a pixel must be the brute-force mean and maximum; depth culling lists
// fewer lights than screen tiles. Returns the lists' misses.
int CheckDepthCulling(vtkGBufferTest::Checker& check, bool parallel, double offset)
{
  vtkNew<vtkCamera> cam;
  cam->SetParallelProjection(parallel);
  cam->SetParallelScale(8.0);
  cam->SetClippingRange(offset + 1.0, offset + 80.0);
  const int width = 150;
  const int height = 100;
  const int tile = 8;
  const int tilesX = (width + tile - 1) / tile;
  const int tilesY = (height + tile - 1) / tile;
  vtkMatrix4x4* m = cam->GetProjectionTransformMatrix(static_cast<double>(width) / height, -1, 1);
  const double* p = m->GetData();
  // The view depth image, as the G-buffer holds it (float; 0: background).
  std::vector<float> depth(static_cast<size_t>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const double x = (i + 0.5) / width * 2.0 - 1.0;
      const double y = (j + 0.5) / height * 2.0 - 1.0;
      double d = offset + 12.0 + 10.0 * (1.0 - y) + (x > 0.3 ? 15.0 : 0.0);
      if (x < -0.8)
      {
        d = 0.0; // background
      }
      float value = static_cast<float>(d);
      if (i == 5 && j == 50)
      {
        value = std::numeric_limits<float>::quiet_NaN();
      }
      if (i == 6 && j == 50)
      {
        value = std::numeric_limits<float>::infinity();
      }
      depth[static_cast<size_t>(j) * width + i] = value;
    }
  }
  auto covered = [](float d) { return d > 0.f && d < 3.0e38f; };
  // The cell of vtkGBufferCommon.glsl's gbLightCell().
  auto cellOf = [](float d, float nearest, float farthest)
  {
    const int c = static_cast<int>(
      std::floor((d - nearest) / std::max(farthest - nearest, 1e-30f) * 32.0f));
    return std::min(std::max(c, 0), 31);
  };
  std::vector<float> records(static_cast<size_t>(tilesX) * tilesY * 8, 0.f);
  for (int ty = 0; ty < tilesY; ++ty)
  {
    for (int tx = 0; tx < tilesX; ++tx)
    {
      float nearest = 3.0e38f;
      float farthest = -3.0e38f;
      for (int j = ty * tile; j < std::min((ty + 1) * tile, height); ++j)
      {
        for (int i = tx * tile; i < std::min((tx + 1) * tile, width); ++i)
        {
          const float d = depth[static_cast<size_t>(j) * width + i];
          nearest = covered(d) ? std::min(nearest, d) : nearest;
          farthest = covered(d) ? std::max(farthest, d) : farthest;
        }
      }
      unsigned int mask = 0;
      float* record = &records[(static_cast<size_t>(ty) * tilesX + tx) * 8];
      for (int j = ty * tile; j < std::min((ty + 1) * tile, height); ++j)
      {
        for (int i = tx * tile; i < std::min((tx + 1) * tile, width); ++i)
        {
          const float d = depth[static_cast<size_t>(j) * width + i];
          if (covered(d))
          {
            const int c = cellOf(d, nearest, farthest);
            mask |= 1u << c;
            record[4 + c / 8] += 1.f;
          }
        }
      }
      record[0] = nearest;
      record[1] = farthest;
      record[2] = static_cast<float>(mask & 0xFFFFu);
      record[3] = static_cast<float>(mask >> 16);
    }
  }
  // Lights: random spheres about the floor, and the stiff ones.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::array<double, 4>> lights;
  for (int k = 0; k < 400; ++k)
  {
    const double d = offset + 8.0 + 40.0 * uniform(random);
    const double half = parallel ? 8.0 : 0.45 * (d - offset + 10.0);
    lights.push_back({ (2.0 * uniform(random) - 1.0) * 1.6 * half,
      (2.0 * uniform(random) - 1.0) * half, -d, 0.3 + 5.0 * uniform(random) });
  }
  lights.push_back({ 0.0, 0.0, -offset, 1e4 });             // covers the scene and the eye
  lights.push_back({ 0.0, 0.0, -offset - 20.0, 0.0 });      // zero range
  lights.push_back({ 0.0, 0.0, -offset + 30.0, 5.0 });      // behind the camera
  lights.push_back({ 0.0, -2.0, -offset - 22.0, 0.5 });     // on the floor
  const int cullings[4] = { vtkDeferredLightBinning::SCREEN, vtkDeferredLightBinning::DEPTH_BOUNDS,
    vtkDeferredLightBinning::DEPTH_MASK, vtkDeferredLightBinning::CLUSTERS };
  const char* names[4] = { "screen", "bounds", "mask", "clusters" };
  int misses = 0;
  int entries[4] = { 0, 0, 0, 0 };
  double means[4] = { 0, 0, 0, 0 };
  double clipping[2];
  cam->GetClippingRange(clipping);
  for (int mode = 0; mode < 4; ++mode)
  {
    vtkNew<vtkDeferredLightBinning> binning;
    for (size_t k = 0; k < lights.size(); ++k)
    {
      binning->AddLight(lights[k].data(), lights[k][3], static_cast<int>(k));
    }
    binning->SetTileDepths(records.data(), tilesX, tilesY);
    binning->Bin(p, clipping, width, height, tile, cullings[mode]);
    check(binning->GetCulling() == cullings[mode], "the culling asked for, with depths");
    double loops = 0.0;
    double pixels = 0.0;
    int most = 0;
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const float d = depth[static_cast<size_t>(j) * width + i];
        if (!covered(d))
        {
          continue;
        }
        const int tx = i / tile;
        const int ty = j / tile;
        const float* record = &records[(static_cast<size_t>(ty) * tilesX + tx) * 8];
        const int slice = binning->GetNumberOfTileSlices() > 1
          ? cellOf(d, record[0], record[1]) / 8
          : 0;
        const int n = binning->GetNumberOfClusterLights(tx, ty, slice);
        loops += n;
        pixels += 1.0;
        most = std::max(most, n);
        // The lighting shader's position of the pixel.
        const double x = (i + 0.5) / width * 2.0 - 1.0;
        const double y = (j + 0.5) / height * 2.0 - 1.0;
        const double z = -static_cast<double>(d);
        const double w = p[14] * z + p[15];
        const double vy = (y * w - p[6] * z - p[7]) / p[5];
        const double vx = (x * w - p[1] * vy - p[2] * z - p[3]) / p[0];
        for (size_t k = 0; k < lights.size(); ++k)
        {
          const double dx = vx - lights[k][0];
          const double dy = vy - lights[k][1];
          const double dz = z - lights[k][2];
          if (lights[k][3] > 0.0 && dx * dx + dy * dy + dz * dz < lights[k][3] * lights[k][3] &&
            -lights[k][2] - lights[k][3] < clipping[1])
          {
            bool listed = false;
            for (int l = 0; l < n && !listed; ++l)
            {
              listed = binning->GetClusterLight(tx, ty, slice, l) == static_cast<int>(k);
            }
            misses += listed ? 0 : 1;
          }
        }
      }
    }
    entries[mode] = binning->GetNumberOfEntries();
    means[mode] = binning->GetMeanLightsPerPixel();
    std::cout << (parallel ? "parallel" : "perspective") << ", offset " << offset << ", "
              << names[mode] << ": entries " << entries[mode] << ", lights a pixel "
              << means[mode] << " (max " << binning->GetMaximumLightsPerPixel() << ")\n";
    check(std::abs(means[mode] - loops / pixels) < 1e-9 * std::max(1.0, loops / pixels) &&
        binning->GetMaximumLightsPerPixel() == most,
      "lights a pixel: the mean and maximum over covered pixels");
    // A background column lists nothing.
    check(binning->GetNumberOfTileLights(0, tilesY / 2) == 0, "a background tile lists no light");
  }
  check(means[1] < means[0] && means[2] <= means[1] && means[3] <= means[1],
    "depth culling: fewer lights a pixel than screen tiles (mask, clusters: no more than "
    "bounds)");
  return misses;
}
}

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

  // The normal codec, through 16-bit unsigned normalized storage (RG16):
  // directions spread over the sphere (a Fibonacci lattice), the axes, the
  // octahedron's folds, and lengths far from 1.
  double worstAngle = 0.0;
  const auto angleOf = [](const double a[3], const double b[3])
  {
    const double c = vtkMath::Dot(a, b) / (vtkMath::Norm(a) * vtkMath::Norm(b));
    return vtkMath::DegreesFromRadians(std::acos(std::min(std::max(c, -1.0), 1.0)));
  };
  const auto roundTrip = [&](const double n[3])
  {
    double e[2];
    vtkGBufferCodec::EncodeNormal(n, e);
    for (double& v : e)
    {
      v = std::round(v * 65535.0) / 65535.0;
    }
    double d[3];
    vtkGBufferCodec::DecodeNormal(e, d);
    worstAngle = std::max(worstAngle, angleOf(n, d));
    return std::abs(vtkMath::Norm(d) - 1.0) < 1e-12;
  };
  bool unit = true;
  const int count = 20000;
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = i * vtkMath::Pi() * (3.0 - std::sqrt(5.0));
    const double n[3] = { r * std::cos(phi), r * std::sin(phi), z };
    unit = roundTrip(n) && unit;
  }
  const double special[][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 }, { 1, 1, 0 }, { -1, 1, -1e-9 }, { 3e7, -4e7, 5e7 }, { 0.5, -0.5, -1e-12 } };
  for (const auto& n : special)
  {
    const double before = worstAngle;
    unit = roundTrip(n) && unit;
    if (worstAngle > before && worstAngle > 0.005)
    {
      std::cout << "  worst at (" << n[0] << ", " << n[1] << ", " << n[2] << ")\n";
    }
  }
  std::cout << "normal codec: worst angle after RG16 storage " << worstAngle << " degree\n";
  check(unit, "decoded normals have unit length");
  check(worstAngle < 0.005, "the normal survives RG16 storage within 0.005 degree");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double degenerate[][3] = { { 0, 0, 0 }, { 1e-31, 0, -1e-31 }, { nan, 0, 1 }, { 0, nan, 0 },
    { inf, 0, 0 }, { inf, -inf, 1 } };
  bool camera = true;
  for (const auto& n : degenerate)
  {
    double e[2];
    double d[3];
    vtkGBufferCodec::EncodeNormal(n, e);
    vtkGBufferCodec::DecodeNormal(e, d);
    camera = camera && e[0] == 0.5 && e[1] == 0.5 && d[2] == 1.0;
  }
  check(camera, "zero, NaN and infinite normals face the camera");
  const double outside[2] = { -3.0, nan };
  double clamped[3];
  vtkGBufferCodec::DecodeNormal(outside, clamped);
  check(std::isfinite(clamped[0]) && std::isfinite(clamped[1]) && std::isfinite(clamped[2]),
    "an encoding outside [0,1] or NaN decodes to a finite normal");

  // Position reconstruction: project known view-space points with VTK's
  // own projection, then rebuild them from their pixel and view depth.
  struct Projection
  {
    const char* Name;
    bool Parallel;
    double WindowCenter[2];
    double Near, Far;
  };
  const double nearFar[][2] = { { 0.1, 100 }, { 1e-3, 1e7 } };
  for (const Projection& c : { Projection{ "perspective", false, { 0, 0 }, 0, 0 },
         Projection{ "parallel", true, { 0, 0 }, 0, 0 },
         Projection{ "off-axis", false, { 0.3, -0.2 }, 0, 0 } })
  {
    for (const auto& range : nearFar)
    {
      vtkNew<vtkCamera> cam;
      cam->SetParallelProjection(c.Parallel);
      cam->SetParallelScale(3.0);
      cam->SetViewAngle(40);
      cam->SetWindowCenter(c.WindowCenter[0], c.WindowCenter[1]);
      cam->SetClippingRange(range[0], range[1]);
      const int width = 400;
      const int height = 300;
      vtkMatrix4x4* m =
        cam->GetProjectionTransformMatrix(static_cast<double>(width) / height, -1, 1);
      double worst = 0.0;
      for (const double depth : { 0.5, 2.0, 17.0, 90.0 })
      {
        for (const double fx : { -0.9, -0.3, 0.0, 0.45, 0.8 })
        {
          for (const double fy : { -0.7, 0.1, 0.6 })
          {
            // A view-space point at that depth whose ndc is (fx, fy).
            double p[3] = { 0, 0, -depth };
            const double* e = m->GetData();
            const double w = e[14] * p[2] + e[15];
            p[1] = (fy * w - e[6] * p[2] - e[7]) / e[5];
            p[0] = (fx * w - e[1] * p[1] - e[2] * p[2] - e[3]) / e[0];
            const double in[4] = { p[0], p[1], p[2], 1.0 };
            double clip[4];
            m->MultiplyPoint(in, clip);
            const double px = (clip[0] / clip[3] + 1.0) * 0.5 * width;
            const double py = (clip[1] / clip[3] + 1.0) * 0.5 * height;
            double q[3];
            vtkGBufferCodec::ReconstructViewPosition(e, width, height, px, py, depth, q);
            worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)) / depth);
          }
        }
      }
      std::cout << c.Name << " near " << range[0] << " far " << range[1]
                << ": worst relative position error " << worst << "\n";
      check(worst < 1e-12, (std::string(c.Name) + ": the position is the projected one").c_str());
    }
  }

  // Tile binning: every tile a light's sphere covers lists it (sampled on
  // the sphere's surface), and the listed box is the sampled one within a
  // tile on each side.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int missing = 0;
  int loose = 0;
  int binned = 0;
  for (const bool parallel : { false, true })
  {
    for (const double centerX : { 0.0, 0.35 })
    {
      vtkNew<vtkCamera> cam;
      cam->SetParallelProjection(parallel);
      cam->SetParallelScale(6.0);
      cam->SetWindowCenter(centerX, 0.0);
      cam->SetClippingRange(0.5, 60.0);
      const int width = 320;
      const int height = 200;
      const int tile = 16;
      vtkMatrix4x4* m =
        cam->GetProjectionTransformMatrix(static_cast<double>(width) / height, -1, 1);
      vtkNew<vtkDeferredLightBinning> binning;
      std::vector<std::array<double, 4>> spheres;
      for (int i = 0; i < 60; ++i)
      {
        const double z = -(3.0 + 20.0 * (uniform(random) + 1.0));
        const double c[3] = { 12.0 * uniform(random), 8.0 * uniform(random), z };
        const double r = 0.2 + 2.0 * (uniform(random) + 1.0);
        spheres.push_back({ c[0], c[1], c[2], r });
        binning->AddLight(c, r, i);
      }
      double clipping[2];
      cam->GetClippingRange(clipping);
      binning->Bin(m->GetData(), clipping, width, height, tile);
      binned += binning->GetNumberOfBinnedLights();
      for (int i = 0; i < static_cast<int>(spheres.size()); ++i)
      {
        const auto& sp = spheres[i];
        int sampled[4] = { INT_MAX, INT_MAX, INT_MIN, INT_MIN };
        for (int k = 0; k < 4000; ++k)
        {
          const double zs = 1.0 - (2.0 * k + 1.0) / 4000;
          const double rs = std::sqrt(1.0 - zs * zs);
          const double phi = k * vtkMath::Pi() * (3.0 - std::sqrt(5.0));
          const double in[4] = { sp[0] + sp[3] * rs * std::cos(phi),
            sp[1] + sp[3] * rs * std::sin(phi), sp[2] + sp[3] * zs, 1.0 };
          if (-in[2] < clipping[0] || -in[2] > clipping[1])
          {
            continue;
          }
          double clip[4];
          m->MultiplyPoint(in, clip);
          const int tx =
            static_cast<int>(std::floor((clip[0] / clip[3] * 0.5 + 0.5) * width / tile));
          const int ty =
            static_cast<int>(std::floor((clip[1] / clip[3] * 0.5 + 0.5) * height / tile));
          // The sampled box, unclipped (the listed box bounds the whole
          // sphere, clipped to the image afterwards).
          sampled[0] = std::min(sampled[0], tx);
          sampled[1] = std::min(sampled[1], ty);
          sampled[2] = std::max(sampled[2], tx);
          sampled[3] = std::max(sampled[3], ty);
          if (tx < 0 || ty < 0 || tx >= binning->GetNumberOfTilesX() ||
            ty >= binning->GetNumberOfTilesY())
          {
            continue;
          }
          bool listed = false;
          for (int l = 0; l < binning->GetNumberOfTileLights(tx, ty); ++l)
          {
            listed = listed || binning->GetTileLight(tx, ty, l) == i;
          }
          missing += listed ? 0 : 1;
        }
        // The listed box.
        int listedBox[4] = { binning->GetNumberOfTilesX(), binning->GetNumberOfTilesY(), -1, -1 };
        for (int ty = 0; ty < binning->GetNumberOfTilesY(); ++ty)
        {
          for (int tx = 0; tx < binning->GetNumberOfTilesX(); ++tx)
          {
            for (int l = 0; l < binning->GetNumberOfTileLights(tx, ty); ++l)
            {
              if (binning->GetTileLight(tx, ty, l) == i)
              {
                listedBox[0] = std::min(listedBox[0], tx);
                listedBox[1] = std::min(listedBox[1], ty);
                listedBox[2] = std::max(listedBox[2], tx);
                listedBox[3] = std::max(listedBox[3], ty);
              }
            }
          }
        }
        const int lastTile[2] = { binning->GetNumberOfTilesX() - 1,
          binning->GetNumberOfTilesY() - 1 };
        const bool inside = sampled[2] >= 0 && sampled[3] >= 0 && sampled[0] <= lastTile[0] &&
          sampled[1] <= lastTile[1];
        for (int k = 0; k < 2; ++k)
        {
          sampled[k] = std::max(sampled[k], 0);
          sampled[k + 2] = std::min(sampled[k + 2], lastTile[k]);
        }
        if (inside && sp[2] + sp[3] < -clipping[0])
        {
          for (int k = 0; k < 2; ++k)
          {
            const bool isLoose =
              sampled[k] - listedBox[k] > 1 || listedBox[k + 2] - sampled[k + 2] > 1;
            loose += isLoose ? 1 : 0;
            if (isLoose)
            {
              std::cout << "  loose: parallel " << parallel << " centre " << centerX << " axis "
                        << k << " sampled " << sampled[k] << ".." << sampled[k + 2] << " listed "
                        << listedBox[k] << ".." << listedBox[k + 2] << " sphere " << sp[0] << " "
                        << sp[1] << " " << sp[2] << " r " << sp[3] << "\n";
            }
          }
        }
      }
    }
  }
  std::cout << "tile binning: " << binned << " lights binned, " << missing
            << " covered tiles missing a light, " << loose << " loose bounds\n";
  check(binned > 100, "the test scene bins lights");
  check(missing == 0, "binning is conservative: every covered tile lists the light");
  check(loose == 0, "binning is tight: the listed box is the covered one within a tile");
  vtkNew<vtkDeferredLightBinning> odd;
  const double nanCenter[3] = { nan, 0, -5 };
  const double behind[3] = { 0, 0, 10 };
  odd->AddLight(nanCenter, 1.0, 0);
  odd->AddLight(behind, 1.0, 1);
  const double identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, -0.2, 0, 0, -1, 0 };
  const double range[2] = { 0.1, 100 };
  odd->Bin(identity, range, 1, 1, 0);
  check(odd->GetNumberOfTilesX() == 1 && odd->GetNumberOfBinnedLights() == 0,
    "a NaN light and one behind the eye are left out; a 1x1 image has one tile");

  // Depth culling: conservative for every culling, projection and offset.
  int depthMisses = 0;
  for (const bool parallel : { false, true })
  {
    for (const double offset : { 0.0, 1e7 })
    {
      depthMisses += CheckDepthCulling(check, parallel, offset);
    }
  }
  check(depthMisses == 0, "depth culling is conservative: a light that reaches a pixel is listed");
  // Depths of another grid are ignored (screen culling), and a 1x1 image
  // with its one record works.
  vtkNew<vtkDeferredLightBinning> one;
  const double lightCenter[3] = { 0, 0, -5 };
  one->AddLight(lightCenter, 1.0, 0);
  const float wrongGrid[16] = { 4.f, 6.f, 65535.f, 65535.f, 1.f, 0.f, 0.f, 0.f };
  one->SetTileDepths(wrongGrid, 2, 1);
  one->Bin(identity, range, 1, 1, 8, vtkDeferredLightBinning::DEPTH_BOUNDS);
  check(one->GetCulling() == vtkDeferredLightBinning::SCREEN,
    "depths of another tile grid: screen culling");
  one->SetTileDepths(wrongGrid, 1, 1);
  one->Bin(identity, range, 1, 1, 8, vtkDeferredLightBinning::DEPTH_BOUNDS);
  check(one->GetCulling() == vtkDeferredLightBinning::DEPTH_BOUNDS &&
      one->GetNumberOfTileLights(0, 0) == 1 && one->GetMeanLightsPerPixel() == 1.0,
    "a 1x1 image: its pixel at depth 4..6 lists the light at depth 5");
  return check.ExitCode();
}
