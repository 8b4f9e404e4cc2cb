//VTK::System::Dec
// vtkDeferredLightDepthFS.glsl: the depth reduction of tiled lighting. One
// fragment a tile: the nearest and farthest view depth of its covered
// pixels, their 2.5D mask (32 cells evenly over that range) and the covered
// pixels of each of its 4 slices (see vtkDeferredLightBinning). Covered:
// a finite view depth in front of the eye (the background's is 0). That is
// a superset of the pixels the lighting lights, and it reads one texture.
// Without GB_LIGHT_CELLS (culling by the depth bounds only) there is no
// second loop: the mask is full and slice 0 counts every covered pixel.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D viewDepthTexture;
uniform ivec2 sourceSize;
uniform ivec2 targetSize;
uniform int tileSize;

//VTK::LightDepthConfig::Dec

//VTK::GBufferCommon::Dec

void main()
{
  ivec2 tile = ivec2(texCoord * vec2(targetSize));
  ivec2 first = tile * tileSize;
  ivec2 last = min(first + ivec2(tileSize), sourceSize);
  float nearest = 3.0e38;
  float farthest = -3.0e38;
  float covered = 0.0;
  for (int j = first.y; j < last.y; ++j)
  {
    for (int i = first.x; i < last.x; ++i)
    {
      float d = texelFetch(viewDepthTexture, ivec2(i, j), 0).r;
      bool lit = d > 0.0 && d < 3.0e38;
      nearest = lit ? min(nearest, d) : nearest;
      farthest = lit ? max(farthest, d) : farthest;
      covered += lit ? 1.0 : 0.0;
    }
  }
#if !GB_LIGHT_CELLS
  int mask = covered > 0.0 ? -1 : 0;
  vec4 slices = vec4(covered, 0.0, 0.0, 0.0);
#else
  int mask = 0;
  vec4 slices = vec4(0.0);
  if (nearest <= farthest)
  {
    for (int j = first.y; j < last.y; ++j)
    {
      for (int i = first.x; i < last.x; ++i)
      {
        float d = texelFetch(viewDepthTexture, ivec2(i, j), 0).r;
        bool lit = d > 0.0 && d < 3.0e38;
        int cell = gbLightCell(d, nearest, farthest);
        mask |= lit ? (1 << cell) : 0;
        int slice = cell / 8;
        slices += lit ? vec4(equal(ivec4(slice), ivec4(0, 1, 2, 3))) : vec4(0.0);
      }
    }
  }
#endif
  gl_FragData[0] = vec4(nearest, farthest, float(mask & 0xFFFF), float((mask >> 16) & 0xFFFF));
  gl_FragData[1] = slices;
}
