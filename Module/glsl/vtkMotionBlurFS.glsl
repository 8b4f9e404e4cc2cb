//VTK::System::Dec
// vtkMotionBlurFS.glsl: motion blur of a rendered frame from the G-buffer's
// velocity and view depth. MOTION_BLUR_METHOD picks the method:
//   0 RADIUS: the radius gather of the design notes, corrected (see
//     vtkRadiusMotionBlurPass.h): a pixel averages the neighbours whose
//     motion streak passes through it, never from a deeper neighbour, each
//     weighted by the share of the shutter its streak spends on the pixel.
//   1 CAMERA_ONLY: GPU Gems 3, chapter 27: the camera's motion from the
//     depth buffer and last frame's view-projection, averaged along it.
//   2 RECONSTRUCTION: McGuire et al. 2012, "A Reconstruction Filter for
//     Plausible Motion Blur": neighbourhood maximum, soft depth comparison,
//     cone and cylinder weights, jittered samples.
//   3 COVERAGE: shares of the shutter in three depth layers (in front, on
//     the pixel's surface, behind), composited front to back.
// Drawn only over tiles whose neighbourhood moves (vtkMotionBlurTilesVS),
// on top of the delegate's frame, whose depth stays as it is.

//VTK::Output::Dec

//VTK::MotionBlurConfig::Dec

in vec2 texCoord;
flat in vec2 tileMotion;             // largest blur vector around this tile

uniform sampler2D colorTexture;      // the delegate's frame
uniform sampler2D velocityTexture;   // G-buffer velocity (pixels per frame)
uniform sampler2D viewDepthTexture;  // G-buffer view depth (0 on the background)
uniform vec2 size;
uniform int samples;
uniform float shutter;
uniform float maximumRadius;
uniform float softDepth;             // world units over which depth order fades
uniform mat4 cameraPrevVCToClip;     // CAMERA_ONLY
uniform vec2 jitter;                 // CAMERA_ONLY: the G-buffer's jitter (pixels), not motion
uniform vec4 gbProjRow0;
uniform vec4 gbProjRow1;
uniform vec4 gbProjRow3;

//VTK::GBufferCommon::Dec

//VTK::MotionBlurCommon::Dec

// Blur vector (xy) and view depth (z, the background farthest) of a pixel.
vec3 gbMotion(ivec2 pixel)
{
  vec2 v = texelFetch(velocityTexture, pixel, 0).rg;
  float z = texelFetch(viewDepthTexture, pixel, 0).r;
  return vec3(gbBlurVector(v), z > 0.0 ? z : 1e30);
}

float gbNoise(vec2 pixel)
{
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

// Sample i of `samples` along the neighbourhood's motion `line`: jittered
// along it, and by up to half a pixel across it (`across`, unit length).
ivec2 gbSampleOnLine(ivec2 pixel, int i, vec2 line, vec2 across, float jitter)
{
  float t = mix(-1.0, 1.0, (float(i) + 0.5 + jitter) / float(samples));
  float sideways = fract(jitter * 13.7 + float(i) * 0.618034) - 0.5;
  return clamp(pixel + ivec2(round(t * line + sideways * across)), ivec2(0), ivec2(size) - 1);
}

// The share of the shutter that the streak of a neighbour (blur vector v,
// offset d from it to the pixel) spends on the pixel: one pixel of a streak
// 2|v| long, times the length of line a sample stands for (spacing). 0 when
// the streak passes farther than 0.75 pixel from the pixel or ends short of
// it, or when the neighbour moves less than half a pixel (no direction to
// test against, and normalize(0) is undefined).
float gbStreakShare(vec2 d, vec2 v, float spacing)
{
  float speed = length(v);
  if (speed < 0.5)
  {
    return 0.0;
  }
  vec2 direction = v / speed;
  float along = dot(d, direction);
  float across = abs(d.x * direction.y - d.y * direction.x);
  return (abs(along) <= speed && across <= 0.75) ? spacing / (2.0 * speed) : 0.0;
}

// Whether two blur vectors belong to one moving surface: within 25 % of the
// faster (a curved surface turns away in depth, but moves along).
bool gbMovesWith(vec2 a, vec2 b)
{
  vec2 relative = a - b;
  return dot(relative, relative) <= 0.0625 * max(max(dot(a, a), dot(b, b)), 0.25);
}

void main()
{
  ivec2 pixel = ivec2(texCoord * size);
  vec4 centre = texelFetch(colorTexture, pixel, 0);
  vec2 neighbourMax = tileMotion;
  ivec2 limit = ivec2(size) - 1;
  float jitter = gbNoise(vec2(pixel)) - 0.5;
#if MOTION_BLUR_METHOD == 0
  // Neighbours within the radius |neighbourMax| whose streak covers this
  // pixel. Only neighbours near the line of the neighbourhood's dominant
  // motion can pass the test below, so the bounded samples are spread along
  // it (with a perpendicular jitter of up to a pixel) rather than over the
  // whole N x N disk of the design notes.
  //
  // The notes' plain average counts every neighbour whose streak passes
  // once, so next to a moving object nearly all the colour is the object's
  // and the object looks grown by the radius, opaque. Here a neighbour
  // counts for the share of the shutter its streak spends on this pixel:
  // one pixel of a streak 2|v| long, times the length of line a sample
  // stands for. The pixel itself fills what the neighbours leave; where
  // they cover more than all of it (streaks crossing), they are averaged.
  vec3 motionP = gbMotion(pixel);
  vec2 dominant = normalize(neighbourMax);
  vec2 perpendicular = vec2(-dominant.y, dominant.x);
  float spacing = 2.0 * length(neighbourMax) / float(samples); // line per sample
  vec4 sum = vec4(0.0);
  float covered = 0.0;
  for (int i = 0; i < samples; ++i)
  {
    ivec2 q = gbSampleOnLine(pixel, i, neighbourMax, perpendicular, jitter);
    if (q == pixel)
    {
      continue; // the pixel's own share is what is left below
    }
    vec3 motionQ = gbMotion(q);
    // The neighbour's streak covers p: along its own velocity, within the
    // velocity's length either way; and it is not behind p. A neighbour on
    // the surface p is on, moving with it, is not hidden by p however its
    // depth runs (a curved surface turns away), so it counts too.
    float share = gbStreakShare(vec2(pixel - q), motionQ.xy, spacing);
    if (share > 0.0 && (motionQ.z <= motionP.z + softDepth || gbMovesWith(motionQ.xy, motionP.xy)))
    {
      sum += share * texelFetch(colorTexture, q, 0);
      covered += share;
    }
  }
  // Covered for the whole shutter: the neighbours alone, averaged (covered
  // is then at least 1, never a division by zero).
  gl_FragData[0] = covered < 1.0 ? sum + (1.0 - covered) * centre : sum / covered;
#elif MOTION_BLUR_METHOD == 1
  float viewDepth = texelFetch(viewDepthTexture, pixel, 0).r;
  if (!(viewDepth > 0.0))
  {
    gl_FragData[0] = centre;
    return;
  }
  vec2 ndc = (vec2(pixel) + 0.5) / size * 2.0 - 1.0;
  vec3 position = gbReconstructPositionVC(ndc, viewDepth, gbProjRow0, gbProjRow1, gbProjRow3);
  vec4 previous = cameraPrevVCToClip * vec4(position, 1.0);
  vec2 velocity = abs(previous.w) > 1e-30
    ? (vec2(pixel) + 0.5 - jitter) - (previous.xy / previous.w * 0.5 + 0.5) * size
    : vec2(0.0);
  vec2 v = gbBlurVector(velocity);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < samples; ++i)
  {
    float t = (float(i) + 0.5 + jitter) / float(samples) * 2.0 - 1.0;
    sum += texelFetch(colorTexture, clamp(pixel + ivec2(round(t * v)), ivec2(0), limit), 0);
  }
  gl_FragData[0] = sum / float(samples);
#elif MOTION_BLUR_METHOD == 3
  // Coverage in depth layers. The samples along the neighbourhood's motion
  // fall in three layers against p: in front of p, on p's surface (near its
  // depth, or moving with it), behind p. The front layer covers p with the
  // share of the shutter each of its streaks spends on p (as in RADIUS).
  // p's surface shows, under it, the colours its own streak sweeps over p,
  // but only for the share of that streak that lies on the surface: beyond
  // the surface's edge the streak uncovers the layer behind, whose colour
  // the deeper samples within the streak give. So a moving object's own
  // edges turn see-through, as under a real shutter, which a gather that
  // never takes colour from deeper pixels cannot show.
  vec3 motionP = gbMotion(pixel);
  float reach = length(motionP.xy); // p's half streak
  vec2 dominant = normalize(neighbourMax);
  vec2 perpendicular = vec2(-dominant.y, dominant.x);
  float spacing = 2.0 * length(neighbourMax) / float(samples); // line per sample
  vec4 front = vec4(0.0);
  float frontCover = 0.0;
  vec4 surface = centre;
  float surfaceCount = 1.0;
  vec4 behind = vec4(0.0);
  float behindCount = 0.0;
  for (int i = 0; i < samples; ++i)
  {
    ivec2 q = gbSampleOnLine(pixel, i, neighbourMax, perpendicular, jitter);
    if (q == pixel)
    {
      continue;
    }
    vec3 motionQ = gbMotion(q);
    vec4 colorQ = texelFetch(colorTexture, q, 0);
    vec2 d = vec2(pixel - q);
    float within = step(length(d), reach); // inside p's own streak
    if (abs(motionQ.z - motionP.z) <= softDepth || gbMovesWith(motionQ.xy, motionP.xy))
    {
      surface += within * colorQ;
      surfaceCount += within;
    }
    else if (motionQ.z > motionP.z)
    {
      behind += within * colorQ;
      behindCount += within;
    }
    else
    {
      float share = gbStreakShare(d, motionQ.xy, spacing);
      front += share * colorQ;
      frontCover += share;
    }
  }
  vec4 frontColor = frontCover > 0.0 ? front / frontCover : centre;
  vec4 surfaceColor = surface / surfaceCount; // counts p itself: never 0
  float onSurface = surfaceCount / (surfaceCount + behindCount);
  vec4 behindColor = behindCount > 0.0 ? behind / behindCount : surfaceColor;
  float a = min(frontCover, 1.0);
  gl_FragData[0] =
    a * frontColor + (1.0 - a) * mix(behindColor, surfaceColor, onSurface);
#else
  vec3 motionP = gbMotion(pixel);
  float speedP = max(length(motionP.xy), 0.5);
  float zP = motionP.z;
  float weights = 1.0 / speedP;
  vec4 sum = centre * weights;
  for (int i = 0; i < samples; ++i)
  {
    if (2 * i + 1 == samples)
    {
      continue; // t = 0 is the centre itself
    }
    float t = mix(-1.0, 1.0, (float(i) + jitter + 1.0) / float(samples + 1));
    ivec2 q = clamp(pixel + ivec2(round(t * neighbourMax)), ivec2(0), limit);
    float distance = length(vec2(q - pixel));
    vec3 motionQ = gbMotion(q);
    float zQ = motionQ.z;
    float speedQ = max(length(motionQ.xy), 0.5);
    float front = clamp(1.0 + (zP - zQ) / softDepth, 0.0, 1.0); // q in front of p
    float back = clamp(1.0 + (zQ - zP) / softDepth, 0.0, 1.0);  // q behind p
    float coneQ = clamp(1.0 - distance / speedQ, 0.0, 1.0);
    float coneP = clamp(1.0 - distance / speedP, 0.0, 1.0);
    float cylinder = (1.0 - smoothstep(0.95 * speedQ, 1.05 * speedQ, distance)) *
      (1.0 - smoothstep(0.95 * speedP, 1.05 * speedP, distance));
    float weight = front * coneQ + back * coneP + 2.0 * cylinder;
    sum += weight * texelFetch(colorTexture, q, 0);
    weights += weight;
  }
  gl_FragData[0] = sum / weights;
#endif
}
