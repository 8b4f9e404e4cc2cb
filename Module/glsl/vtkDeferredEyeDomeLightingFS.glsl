//VTK::System::Dec
// vtkDeferredEyeDomeLightingFS.glsl: eye-dome lighting from the G-buffer's
// linear view depth (after Boucheny 2009). A pixel is darkened by how much
// nearer than it its neighbours at `radius` pixels are, in log depth: the
// shade depends on depth ratios only, not on the clipping range or on the
// scene's units. Its colour multiplies the frame's (blending ZERO,
// SRC_COLOR; alpha ONE, ONE_MINUS_SRC_ALPHA), only where the target shows the G-buffer's surface or its
// background (a depth test against the target's depth with the G-buffer's
// depth moved a hair toward the camera).

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbViewDepthTexture;
uniform vec2 gbSize;
uniform float radius;      // pixels
uniform float strength;    // darkening per unit of mean log-depth step
uniform float depthOffset; // toward the camera, to pass a depth test against itself

// Each neighbour's step counts up to a depth ratio of 2 (ln 2): a pixel of
// the background, infinitely far, next to the G-buffer's surfaces gets the
// dark rim of a silhouette, bounded, whatever the depth behind it.
#define EDL_MAXIMUM_STEP 0.693147

// log of a usable view depth; a background, NaN or infinite one counts as
// infinitely far (it never darkens a neighbour).
float edlLogDepth(ivec2 pixel)
{
  float z = texelFetch(gbViewDepthTexture, pixel, 0).r;
  return (z > 0.0 && z < 3.0e38) ? log(z) : 1.0e30;
}

void main()
{
  ivec2 pixel = ivec2(texCoord * gbSize);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  float here = edlLogDepth(pixel);
  bool background = !(depth < 1.0) || here > 1.0e29;
  ivec2 limit = ivec2(gbSize) - 1;
  float response = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    float angle = float(k) * 0.785398163;
    ivec2 offset = ivec2(round(radius * vec2(cos(angle), sin(angle))));
    float there = edlLogDepth(clamp(pixel + offset, ivec2(0), limit));
    response += there > 1.0e29 ? 0.0
                               : (background ? EDL_MAXIMUM_STEP
                                             : clamp(here - there, 0.0, EDL_MAXIMUM_STEP));
  }
  if (background && response == 0.0)
  {
    discard; // the background away from every silhouette keeps its colour
  }
  float shade = exp(-strength * response / 8.0);
  // (Alpha: the darkening as black of coverage 1 - shade, so a transparent
  // background, as ParaView composites it, shows the rim over what is
  // drawn behind.)
  gl_FragData[0] = vec4(vec3(shade), 1.0 - shade);
  gl_FragDepth = (background ? 1.0 : depth) - depthOffset;
}
