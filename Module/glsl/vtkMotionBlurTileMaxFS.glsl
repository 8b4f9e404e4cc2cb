//VTK::System::Dec
// vtkMotionBlurTileMaxFS.glsl: the largest blur vector of a tile of the
// velocity buffer (mode 0), or of a tile and its eight neighbours (mode 1).
// Blur vectors are half the shutter-scaled velocity (the streak reaches that
// far on either side), clamped to the maximum blur radius; NaN counts as 0.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D sourceTexture; // mode 0: G-buffer velocity; mode 1: tile maxima
uniform int mode;
uniform ivec2 sourceSize;
uniform ivec2 targetSize;
uniform int tileSize;
uniform float shutter;
uniform float maximumRadius;

//VTK::MotionBlurCommon::Dec

void main()
{
  ivec2 tile = ivec2(texCoord * vec2(targetSize));
  vec2 best = vec2(0.0);
  float bestLength = 0.0;
  if (mode == 0)
  {
    // The largest raw velocity first (scaling and clamping keep the order);
    // NaN fails the comparison and infinity the bound (gbBlurVector's, on
    // the scaled length), so neither wins.
    ivec2 first = tile * tileSize;
    for (int j = 0; j < tileSize; ++j)
    {
      for (int i = 0; i < tileSize; ++i)
      {
        vec2 v = texelFetch(sourceTexture, min(first + ivec2(i, j), sourceSize - 1), 0).rg;
        float l = dot(v, v);
        if (l > bestLength && 0.25 * shutter * shutter * l < 1e30)
        {
          best = v;
          bestLength = l;
        }
      }
    }
    best = gbBlurVector(best);
  }
  else
  {
    for (int j = -1; j <= 1; ++j)
    {
      for (int i = -1; i <= 1; ++i)
      {
        vec2 v = texelFetch(sourceTexture, clamp(tile + ivec2(i, j), ivec2(0), sourceSize - 1), 0).rg;
        float l = dot(v, v);
        if (l > bestLength)
        {
          best = v;
          bestLength = l;
        }
      }
    }
  }
  gl_FragData[0] = vec4(best, 0.0, 1.0);
}
