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

// Each neighbour's step counts up to a depth ratio of 2: a pixel of the
// background, infinitely far, next to the G-buffer's surfaces gets the dark
// rim of a silhouette, bounded, whatever the depth behind it.
// mean(clamp(ln z - ln z_k, 0, ln 2)) is ln of the product of the ratios
// clamp(z / z_k, 1, 2), over 8: one log for the pixel instead of nine, and
// exp(-strength * that) is the product to the power -strength / 8.

// A usable view depth, or 0 for a background, NaN or infinite one
// (infinitely far: it never darkens a neighbour).
float edlDepth(ivec2 pixel)
{
  float z = texelFetch(gbViewDepthTexture, pixel, 0).r;
  return (z > 0.0 && z < 3.0e38) ? z : 0.0;
}

void main()
{
  ivec2 pixel = ivec2(texCoord * gbSize);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  float here = edlDepth(pixel);
  bool background = !(depth < 1.0) || here == 0.0;
  ivec2 limit = ivec2(gbSize) - 1;
  float product = 1.0;
  for (int k = 0; k < 8; ++k)
  {
    float angle = float(k) * 0.785398163;
    ivec2 offset = ivec2(round(radius * vec2(cos(angle), sin(angle))));
    float there = edlDepth(clamp(pixel + offset, ivec2(0), limit));
    product *= there == 0.0 ? 1.0 : (background ? 2.0 : clamp(here / there, 1.0, 2.0));
  }
  if (background && product == 1.0)
  {
    discard; // the background away from every silhouette keeps its colour
  }
  float shade = pow(product, -strength / 8.0);
  // (Alpha: the darkening as black of coverage 1 - shade, so a transparent
  // background, as ParaView composites it, shows the rim over what is
  // drawn behind.)
  gl_FragData[0] = vec4(vec3(shade), 1.0 - shade);
  gl_FragDepth = (background ? 1.0 : depth) - depthOffset;
}
