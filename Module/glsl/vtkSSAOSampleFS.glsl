// vtkSSAOSampleFS.glsl: reading the ambient occlusion from a full-screen
// pass. Inserted by vtkDeferredSSAOPass::GetSampleShaderCode() into the
// lighting and display shaders. Needs gbViewDepthTexture.
uniform sampler2D aoTexture;   // (visibility, view depth)
uniform vec2 aoScale;          // AO pixels per G-buffer pixel
uniform float aoIntensity;     // exponent applied to the visibility

float gbAmbientOcclusion(ivec2 pixel)
{
  float visibility;
  if (aoScale.x >= 1.0)
  {
    visibility = texelFetch(aoTexture, pixel, 0).r;
  }
  else
  {
    // Depth-aware upsampling: of the four nearest low-resolution texels,
    // take the one whose depth is closest to this pixel's.
    float viewDepth = texelFetch(gbViewDepthTexture, pixel, 0).r;
    vec2 position = (vec2(pixel) + 0.5) * aoScale - 0.5;
    ivec2 base = ivec2(floor(position));
    ivec2 limit = ivec2(textureSize(aoTexture, 0)) - 1;
    float best = 1e30;
    visibility = 1.0;
    for (int k = 0; k < 4; ++k)
    {
      ivec2 texel = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), limit);
      vec2 value = texelFetch(aoTexture, texel, 0).rg;
      float difference = abs(value.g - viewDepth);
      if (difference < best)
      {
        best = difference;
        visibility = value.r;
      }
    }
  }
  return pow(clamp(visibility, 0.0, 1.0), aoIntensity);
}
