// vtkSSAOSampleFS.glsl: reading the ambient occlusion from a full-screen
// pass: the "ao" product's GLSL, vtkDeferredAmbientOcclusion::GetShaderCode(), in the
// lighting and display shaders. Needs gbViewDepthTexture, gbNormalTexture and
// gbDecodeNormal() (vtkGBufferCommon.glsl).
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
    // Joint bilateral upsampling: bilinear weights of the four nearest
    // low-resolution texels, cut down by their relative depth difference
    // and by the angle between this pixel's normal and that of the pixel
    // each texel was computed at (cosine to the 32nd: creases of similar
    // depth keep their sides apart). The weights are continuous in the
    // depths, so scaling the scene does not change which surface a pixel
    // takes its occlusion from.
    float viewDepth = texelFetch(gbViewDepthTexture, pixel, 0).r;
    vec3 normal = gbDecodeNormal(texelFetch(gbNormalTexture, pixel, 0).rg);
    vec2 position = (vec2(pixel) + 0.5) * aoScale - 0.5;
    vec2 base = floor(position);
    vec2 f = position - base;
    ivec2 limit = ivec2(textureSize(aoTexture, 0)) - 1;
    ivec2 fullLimit = ivec2(textureSize(gbNormalTexture, 0)) - 1;
    float sum = 0.0;
    float weights = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      ivec2 corner = ivec2(k & 1, k >> 1);
      ivec2 texel = clamp(ivec2(base) + corner, ivec2(0), limit);
      vec2 value = texelFetch(aoTexture, texel, 0).rg;
      float bilinear = (corner.x == 1 ? f.x : 1.0 - f.x) * (corner.y == 1 ? f.y : 1.0 - f.y);
      float relative = abs(value.g - viewDepth) / max(viewDepth, 1e-30);
      ivec2 source = min(ivec2((vec2(texel) + 0.5) / aoScale), fullLimit);
      float facing = max(dot(normal, gbDecodeNormal(texelFetch(gbNormalTexture, source, 0).rg)), 0.0);
      facing *= facing;
      facing *= facing;
      facing *= facing;
      facing *= facing;
      facing *= facing;
      float weight =
        bilinear * (max(0.0, 1.0 - 20.0 * relative) + 1e-4) * (facing + 1e-4);
      sum += weight * value.r;
      weights += weight;
    }
    visibility = weights > 0.0 ? sum / weights : 1.0;
  }
  return pow(clamp(visibility, 0.0, 1.0), aoIntensity);
}
