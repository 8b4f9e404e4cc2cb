//VTK::System::Dec
// vtkDeferredOutlinesFS.glsl: silhouette and crease lines from the
// G-buffer. A pixel of a lit surface (not an unlit point or line: the
// material's mark) is an edge when it is the nearer side of a depth step
// (the second difference of the inverse view depth across it, relative to
// its own, above depthThreshold: zero on any plane, since the inverse depth
// is affine on screen in perspective, and the depth itself in parallel
// projection) or of a crease (a neighbour's normal turned by more than the
// crease angle, the pixel the nearer). A pixel is drawn in the line colour
// when an edge lies in the width x width square around it, over the frame
// where the frame shows the G-buffer's surface or background.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbViewDepthTexture;
uniform sampler2D gbNormalTexture;
uniform sampler2D gbMaterialTexture;
uniform vec2 gbSize;
uniform int width;             // of a line, in pixels
uniform float depthThreshold;  // relative second difference
uniform float creaseCosine;    // cosine of the crease angle (-1: none)
uniform int parallelProjection;
uniform vec3 lineColor;
uniform float depthOffset;     // toward the camera, to pass a depth test against itself

//VTK::GBufferCommon::Dec

// What is affine on screen over a plane: the inverse view depth
// (perspective) or the view depth (parallel); 0 for the background, NaN
// and infinite depths (infinitely far).
float olAffineDepth(ivec2 pixel)
{
  float z = texelFetch(gbViewDepthTexture, clamp(pixel, ivec2(0), ivec2(gbSize) - 1), 0).r;
  bool usable = z > 0.0 && z < 3.0e38;
  return usable ? (parallelProjection != 0 ? -z : 1.0 / z) : (parallelProjection != 0 ? -3.0e38 : 0.0);
}

bool olEdge(ivec2 pixel)
{
  float here = olAffineDepth(pixel);
  if (parallelProjection != 0 ? here < -1.0e38 : !(here > 0.0))
  {
    return false; // the background draws no line
  }
  float lighting = texelFetch(gbMaterialTexture, pixel, 0).a;
  if (lighting < -0.5 && lighting > -1.5)
  {
    return false; // unlit points and lines: eye-dome lighting is their cue
  }
  float scale = parallelProjection != 0 ? max(-here, 1e-30) : here;
  const ivec2 axes[2] = ivec2[2](ivec2(1, 0), ivec2(0, 1));
  for (int a = 0; a < 2; ++a)
  {
    float before = olAffineDepth(pixel - axes[a]);
    float after = olAffineDepth(pixel + axes[a]);
    // Nearer than the mean of its neighbours (a larger inverse depth).
    if ((2.0 * here - before - after) / scale > depthThreshold)
    {
      return true;
    }
  }
  if (creaseCosine > -1.0)
  {
    vec3 normal = gbDecodeNormal(texelFetch(gbNormalTexture, pixel, 0).rg);
    for (int k = 0; k < 4; ++k)
    {
      ivec2 q = clamp(pixel + (k < 2 ? axes[k] : -axes[k - 2]), ivec2(0), ivec2(gbSize) - 1);
      float there = olAffineDepth(q);
      bool covered = parallelProjection != 0 ? there > -1.0e38 : there > 0.0;
      if (covered && there <= here &&
        dot(normal, gbDecodeNormal(texelFetch(gbNormalTexture, q, 0).rg)) < creaseCosine)
      {
        return true;
      }
    }
  }
  return false;
}

void main()
{
  ivec2 pixel = ivec2(texCoord * gbSize);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  bool line = false;
  int low = -(width - 1) / 2;
  int high = width / 2;
  for (int dy = low; dy <= high && !line; ++dy)
  {
    for (int dx = low; dx <= high && !line; ++dx)
    {
      ivec2 q = pixel + ivec2(dx, dy);
      line = all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, ivec2(gbSize))) && olEdge(q);
    }
  }
  if (!line)
  {
    discard;
  }
  // (A line spreads over the background too, so a silhouette's line is as
  // wide as any other.)
  gl_FragData[0] = vec4(lineColor, 1.0);
  gl_FragDepth = (depth < 1.0 ? depth : 1.0) - depthOffset;
}
