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
    float t = mix(-1.0, 1.0, (float(i) + 0.5 + jitter) / float(samples));
    float sideways = fract(jitter * 13.7 + float(i) * 0.618034) - 0.5;
    ivec2 q = clamp(pixel + ivec2(round(t * neighbourMax + sideways * perpendicular)),
      ivec2(0), limit);
    if (q == pixel)
    {
      continue; // the pixel's own share is what is left below
    }
    vec3 motionQ = gbMotion(q);
    vec2 vQ = motionQ.xy;
    float speed = length(vQ);
    if (speed < 0.5)
    {
      continue; // no direction to test against (and normalize(0) is undefined)
    }
    vec2 direction = vQ / speed;
    vec2 d = vec2(pixel - q);
    float along = dot(d, direction);
    float across = abs(d.x * direction.y - d.y * direction.x);
    // The neighbour's streak covers p: along its own velocity, within the
    // velocity's length either way; and it is not behind p. A neighbour on
    // the surface p is on, moving with it, is not hidden by p however its
    // depth runs (a curved surface turns away), so it counts too.
    vec2 relative = vQ - motionP.xy;
    bool withP = dot(relative, relative) <= 0.0625 * speed * speed;
    if (abs(along) <= speed && across <= 0.75 && (motionQ.z <= motionP.z + softDepth || withP))
    {
      float share = spacing / (2.0 * speed);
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
    ? (vec2(pixel) + 0.5) - (previous.xy / previous.w * 0.5 + 0.5) * size
    : vec2(0.0);
  vec2 v = gbBlurVector(velocity);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < samples; ++i)
  {
    float t = (float(i) + 0.5 + jitter) / float(samples) * 2.0 - 1.0;
    sum += texelFetch(colorTexture, clamp(pixel + ivec2(round(t * v)), ivec2(0), limit), 0);
  }
  gl_FragData[0] = sum / float(samples);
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
