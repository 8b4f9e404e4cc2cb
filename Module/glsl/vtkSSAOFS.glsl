//VTK::System::Dec
// vtkSSAOFS.glsl: ground-truth-based ambient occlusion (after Jimenez et al.
// 2016, "Practical Real-Time Strategies for Accurate Indirect Occlusion")
// from the G-buffer's view depth and normals. For a few screen-space slice
// directions around the view vector it finds the highest horizon on both
// sides within the world-space radius, and integrates the cosine-weighted
// visible arc between them analytically: the cosine-weighted visibility a
// ray tracer measures with the same radius (a hit within the radius
// occludes). The depth buffer only holds the front of things, so occluders
// are allowed to reach a little beyond the radius (see FALLOFF_*).
// Writes (visibility, view depth) for the blur and depth-aware upsampling.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbViewDepthTexture;
uniform sampler2D gbNormalTexture;
// The nearest occluder: view depth (0: background) and transmittance (0
// for surfaces, what a volume's front lets through).
uniform sampler2D occluderDepthTexture;
uniform vec2 gbSize;       // G-buffer pixels
uniform vec2 aoSize;       // AO target pixels (gbSize or half of it)
uniform vec4 gbProjRow0;
uniform vec4 gbProjRow1;
uniform vec4 gbProjRow3;
uniform int parallelProjection;
uniform float radius;          // world units
uniform float pixelsPerUnit;   // screen pixels per world unit at view depth 1 (perspective) or anywhere (parallel)
uniform float maximumPixelRadius;
uniform int directions;
uniform float noiseOffset; // 0, or a new rotation every frame (temporal accumulation)
uniform int steps;

//VTK::GBufferCommon::Dec
// Occluder fall-off, in radii (see below). Chosen on the report's four
// scenes against ray-traced occlusion (Testing/Benchmarks/ReportSSAO).
#define FALLOFF_START 1.0
#define FALLOFF_END 2.0

vec3 gbViewPosition(ivec2 pixel, float viewDepth)
{
  vec2 ndc = (vec2(pixel) + 0.5) / gbSize * 2.0 - 1.0;
  return gbReconstructPositionVC(ndc, viewDepth, gbProjRow0, gbProjRow1, gbProjRow3);
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel rotation that the
// blur then averages away.
float gbNoise(vec2 pixel)
{
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

float gbFastAcos(float x)
{
  return acos(clamp(x, -1.0, 1.0));
}

void main()
{
  ivec2 aoPixel = ivec2(texCoord * aoSize);
  ivec2 pixel = ivec2((vec2(aoPixel) + 0.5) * gbSize / aoSize);
  pixel = clamp(pixel, ivec2(0), ivec2(gbSize) - 1);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  float viewDepth = texelFetch(gbViewDepthTexture, pixel, 0).r;
  if (depth >= 1.0 || !(radius > 0.0))
  {
    gl_FragData[0] = vec4(1.0, viewDepth, 0.0, 1.0);
    return;
  }
  vec3 position = gbViewPosition(pixel, viewDepth);
  vec3 normal = gbDecodeNormal(texelFetch(gbNormalTexture, pixel, 0).rg);
  vec3 toEye = parallelProjection != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-position);

  float pixelRadius = radius * pixelsPerUnit / (parallelProjection != 0 ? 1.0 : viewDepth);
  pixelRadius = min(pixelRadius, maximumPixelRadius);
  if (pixelRadius < 1.0)
  {
    // The radius covers less than a pixel: nothing in screen space can
    // occlude within it.
    gl_FragData[0] = vec4(1.0, viewDepth, 0.0, 1.0);
    return;
  }
  float noise = fract(gbNoise(vec2(pixel)) + noiseOffset);
  float jitter = fract(noise * 7.31);
  float visibility = 0.0;
  const float pi = 3.14159265358979;
  for (int slice = 0; slice < directions; ++slice)
  {
    float phi = (float(slice) + noise) * pi / float(directions);
    vec2 omega = vec2(cos(phi), sin(phi));
    vec3 direction = vec3(omega, 0.0);
    vec3 orthoDirection = direction - dot(direction, toEye) * toEye;
    vec3 axis = normalize(cross(orthoDirection, toEye));
    vec3 projectedNormal = normal - axis * dot(normal, axis);
    float projectedLength = length(projectedNormal);
    if (projectedLength < 1e-6)
    {
      visibility += 1.0;
      continue;
    }
    // Samples sit at texel centres, up to half a pixel off the slice; a
    // point of the tangent plane off the slice can look above the slice's
    // tangent. Each sample is moved within the tangent plane onto the
    // slice, which keeps its height above that plane.
    vec3 alongPlane = axis - normal * dot(axis, normal);
    float alongAxis = max(dot(alongPlane, axis), 0.05);
    float signNormal = sign(dot(orthoDirection, projectedNormal));
    float cosNormal = clamp(dot(projectedNormal, toEye) / projectedLength, -1.0, 1.0);
    float normalAngle = signNormal * acos(cosNormal);
    // Start at the tangent plane: no occlusion.
    float lowHorizon0 = cos(normalAngle + 0.5 * pi);
    float lowHorizon1 = cos(normalAngle - 0.5 * pi);
    float horizon0 = lowHorizon0;
    float horizon1 = lowHorizon1;
    for (int step = 0; step < steps; ++step)
    {
      float t = (float(step) + jitter) / float(steps);
      // Quadratic spacing: more samples close by, where occluders matter most.
      vec2 offset = omega * max(t * t * pixelRadius, float(step + 1));
      for (int side = 0; side < 2; ++side)
      {
        vec2 samplePixel = vec2(pixel) + 0.5 + (side == 0 ? offset : -offset);
        if (any(lessThan(samplePixel, vec2(0.0))) || any(greaterThanEqual(samplePixel, gbSize)))
        {
          continue; // off screen: unknown, assume open (no dark frames)
        }
        ivec2 sampleIndex = ivec2(samplePixel);
        vec2 occluder = texelFetch(occluderDepthTexture, sampleIndex, 0).rg;
        if (!(occluder.r > 0.0))
        {
          continue; // background
        }
        vec3 delta = gbViewPosition(sampleIndex, occluder.r) - position;
        float distance = length(delta);
        delta -= alongPlane * (dot(delta, axis) / alongAxis);
        float sliceDistance = length(delta);
        if (distance <= 0.0 || sliceDistance <= 0.0)
        {
          continue;
        }
        // The depth buffer holds the front of what is seen: an occluder
        // sampled at a distance d may well reach closer behind its front
        // (the underside of a sphere on a floor). Samples keep full weight
        // up to FALLOFF_START radii and fade out by FALLOFF_END radii.
        float weight = clamp((FALLOFF_END * radius - distance) / ((FALLOFF_END - FALLOFF_START) * radius), 0.0, 1.0) *
          (1.0 - occluder.g);
        float horizon = mix(side == 0 ? lowHorizon0 : lowHorizon1, dot(delta / sliceDistance, toEye), weight);
        if (side == 0)
        {
          horizon0 = max(horizon0, horizon);
        }
        else
        {
          horizon1 = max(horizon1, horizon);
        }
      }
    }
    float h0 = -gbFastAcos(horizon1);
    float h1 = gbFastAcos(horizon0);
    h0 = normalAngle + max(h0 - normalAngle, -0.5 * pi);
    h1 = normalAngle + min(h1 - normalAngle, 0.5 * pi);
    float sinNormal = sin(normalAngle);
    float arc0 = (cosNormal + 2.0 * h0 * sinNormal - cos(2.0 * h0 - normalAngle)) * 0.25;
    float arc1 = (cosNormal + 2.0 * h1 * sinNormal - cos(2.0 * h1 - normalAngle)) * 0.25;
    visibility += projectedLength * (arc0 + arc1);
  }
  // Not clamped to 1 here: with few slices an open surface scores above or
  // below 1 depending on the rotation, and only the blurred average is 1.
  visibility = max(visibility / float(directions), 0.0);
  gl_FragData[0] = vec4(visibility, viewDepth, 0.0, 1.0);
}
