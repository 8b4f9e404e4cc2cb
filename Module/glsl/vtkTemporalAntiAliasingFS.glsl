//VTK::System::Dec
// vtkTemporalAntiAliasingFS.glsl: vtkDeferredTemporalAntiAliasing's resolve.
// This frame was drawn with a sub-pixel jitter; the history (last resolve)
// is fetched where this pixel's surface was last frame (the G-buffer's
// velocity, which has no jitter, of the nearest surface around the pixel),
// kept only if it belongs to the same surfaces (last frame's velocity
// there agrees, its view depth lies within the depths around the pixel),
// clamped to the colours around the pixel, and blended with this frame by
// 1 / (frames accumulated). Writes the new history (colour) and
// what the next frame compares with (velocity, view depth, frames).
// Three variants, chosen at build time (TAA_VARIANT, defined below by the
// pass): a software rasterizer runs both sides of a branch, so what a
// frame does not need is not in its shader. 0: another subframe of the
// same instant (a plain average); 1: a still frame (the history at this
// pixel); 2: a moving frame (reprojected by velocity, Catmull-Rom filtered).

//VTK::Output::Dec
//VTK::Variant::Dec

in vec2 texCoord;

uniform sampler2D currentColor;  // this frame, jittered (nearest)
uniform sampler2D historyColor;  // last resolve (linear)
uniform sampler2D historyMotion; // last frame's velocity, view depth, frames (nearest)
uniform sampler2D velocityTexture;
uniform sampler2D depthTexture;
uniform vec2 size;
uniform int haveHistory;
uniform float maximumFrames;       // frames a still pixel accumulates
uniform float maximumMovingFrames; // and a moving one (its history is resampled)
uniform float velocityTolerance;   // pixels, plus 10 % of the speed
uniform float depthTolerance;      // relative
uniform int clampHistory;
uniform float freshSpeed; // pixels a frame: faster ones take this frame alone

#if TAA_VARIANT == 2
// The history at `position` (pixels), Catmull-Rom filtered: sharper than
// bilinear, which blurs a moving picture a little more at every frame. The
// 4x4 texel weights are folded into bilinear fetches (the middle two taps
// of each axis share one fetch), and the four corners, whose weights are
// the smallest, are left out (5 fetches, the weights renormalized).
vec4 catmullRom(sampler2D image, vec2 position)
{
  vec2 centre = floor(position - 0.5) + 0.5;
  vec2 f = position - centre;
  vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
  vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
  vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
  vec2 w3 = f * f * (-0.5 + 0.5 * f);
  vec2 w12 = w1 + w2;
  vec2 at0 = (centre - 1.0) / size;
  vec2 at12 = (centre + w2 / w12) / size;
  vec2 at3 = (centre + 2.0) / size;
  vec4 sum = texture(image, at12) * (w12.x * w12.y);
  sum += texture(image, vec2(at0.x, at12.y)) * (w0.x * w12.y);
  sum += texture(image, vec2(at3.x, at12.y)) * (w3.x * w12.y);
  sum += texture(image, vec2(at12.x, at0.y)) * (w12.x * w0.y);
  sum += texture(image, vec2(at12.x, at3.y)) * (w12.x * w3.y);
  float weight = w12.x * w12.y + w0.x * w12.y + w3.x * w12.y + w12.x * w0.y + w12.x * w3.y;
  return max(sum / weight, vec4(0.0));
}

bool finite2(vec2 v)
{
  // NaN fails every comparison; infinity fails the bound.
  return abs(v.x) < 1e30 && abs(v.y) < 1e30;
}
#endif

void main()
{
  vec2 fragment = texCoord * size; // this pixel's centre, in pixels
  ivec2 pixel = ivec2(fragment);
  vec4 current = texelFetch(currentColor, pixel, 0);
#if TAA_VARIANT == 0
  // Nothing moved and nothing is stale: the history is the average of
  // this instant's subframes so far.
  vec4 lastMotion = texelFetch(historyMotion, pixel, 0);
  float n = haveHistory != 0 ? min(lastMotion.w + 1.0, maximumFrames) : 1.0;
  gl_FragData[0] = mix(texelFetch(historyColor, pixel, 0), current, 1.0 / n);
  gl_FragData[1] = vec4(0.0, 0.0, texelFetch(depthTexture, pixel, 0).r, n);
#else
  ivec2 last = ivec2(size) - 1;
  // The 3x3 neighbourhood: its colour range (for clamping), its view depth
  // range (the jitter moves edges across this pixel: either side's depth
  // belongs here), and the velocity of its nearest surface (edges
  // reproject with what is in front). (Its four-pixel cross costs 17 %
  // less on llvmpipe and has 20-30 % more error: ReportAntiAliasing.)
  // (Colour with its alpha: a composited frame has the background's
  // transparent black around the data, which its compositor blends over
  // the background afterwards; edges must blend alpha as they do colour.)
  vec4 lo = current;
  vec4 hi = current;
  vec4 moment1 = vec4(0.0);
  vec4 moment2 = vec4(0.0);
  float depth = texelFetch(depthTexture, pixel, 0).r;
  float nearest = depth > 0.0 ? depth : 1e38;
  float lowest = depth; // raw values: 0 (background) is the lowest
  float highest = depth;
  ivec2 nearestPixel = pixel;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      ivec2 p = clamp(pixel + ivec2(dx, dy), ivec2(0), last);
      vec4 c = texelFetch(currentColor, p, 0);
      lo = min(lo, c);
      hi = max(hi, c);
      moment1 += c;
      moment2 += c * c;
      float d = texelFetch(depthTexture, p, 0).r; // 0: background
      lowest = min(lowest, d);
      highest = max(highest, d);
      if (d > 0.0 && d < nearest)
      {
        nearest = d;
        nearestPixel = p;
      }
    }
  }
#if TAA_VARIANT == 2
  vec2 own = texelFetch(velocityTexture, pixel, 0).xy;
  vec2 velocity = texelFetch(velocityTexture, nearestPixel, 0).xy;
  bool usable = finite2(velocity) && finite2(own);
  velocity = usable ? velocity : vec2(0.0);
  own = usable ? own : vec2(0.0);
  vec2 previous = fragment - velocity; // this surface's pixel last frame
  bool inside = usable && all(greaterThanEqual(previous, vec2(0.0))) &&
    all(lessThan(previous, size)) && length(velocity) <= freshSpeed;
#else
  vec2 velocity = vec2(0.0);
  vec2 previous = fragment;
  bool inside = true;
#endif
  float frames = 0.0;
  vec4 history = current;
  if (haveHistory != 0 && inside)
  {
    vec4 motion = texelFetch(historyMotion, ivec2(previous), 0);
#if TAA_VARIANT == 2
    float tolerance = velocityTolerance + 0.1 * length(velocity);
    bool sameMotion =
      length(motion.xy - velocity) <= tolerance || length(motion.xy - own) <= tolerance;
#else
    // (A still frame has no velocity to compare: the first one after motion
    // keeps what the depth test lets through.)
    bool sameMotion = true;
#endif
    // (Background, 0, only where the neighbourhood has some.)
    bool sameDepth = motion.z >= (1.0 - depthTolerance) * lowest &&
      motion.z <= (1.0 + depthTolerance) * highest;
    if (sameMotion && sameDepth)
    {
#if TAA_VARIANT == 2
      history = catmullRom(historyColor, previous);
#else
      history = texelFetch(historyColor, pixel, 0); // no filtering to pay for
#endif
      frames = motion.w;
    }
  }
  if (clampHistory != 0)
  {
    // Into the neighbourhood's colour range, narrowed to its mean +/- 1.25
    // standard deviations (variance clipping: what lies outside most of the
    // neighbourhood, a trail of something that moved, goes).
    vec4 mean = moment1 / 9.0;
    vec4 deviation = sqrt(max(moment2 / 9.0 - mean * mean, vec4(0.0)));
    history = clamp(history, max(lo, mean - 1.25 * deviation), min(hi, mean + 1.25 * deviation));
  }
  bool moving = dot(velocity, velocity) > 1e-4;
  frames = min(frames + 1.0, moving ? maximumMovingFrames : maximumFrames);
  gl_FragData[0] = mix(history, current, 1.0 / frames);
  gl_FragData[1] = vec4(velocity, depth, frames);
#endif
}
