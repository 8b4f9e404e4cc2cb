//VTK::System::Dec
// vtkGBufferDisplayFS.glsl: shows one G-buffer channel for debugging and
// writes the G-buffer depth, so that props drawn afterwards (translucent,
// volumes) are depth tested against the opaque geometry.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbChannelTexture;
uniform int gbDisplayMode;      // the channel, as vtkGBufferPass::Channel
uniform vec2 gbDepthRange;      // near and far view depth shown black and white
uniform float gbVelocityScale;  // pixels per frame shown fully saturated

//VTK::GBufferCommon::Dec

vec3 gbHueToRGB(float hue)
{
  vec3 k = abs(fract(vec3(hue) + vec3(0.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0;
  return clamp(k, 0.0, 1.0);
}

void main()
{
  float depth = texture(gbDepthTexture, texCoord).r;
  if (depth >= 1.0)
  {
    discard; // background: keep what the renderer cleared
  }
  vec4 value = texture(gbChannelTexture, texCoord);
  vec3 color;
  if (gbDisplayMode == 0)
  {
    color = value.rgb;
  }
  else if (gbDisplayMode == 1)
  {
    color = gbDecodeNormal(value.rg) * 0.5 + 0.5;
  }
  else if (gbDisplayMode == 2)
  {
    float range = max(gbDepthRange.y - gbDepthRange.x, 1e-30);
    color = vec3(clamp((value.r - gbDepthRange.x) / range, 0.0, 1.0));
  }
  else if (gbDisplayMode == 3)
  {
    bool lit = value.a >= 0.0;
    color = vec3(dot(value.rgb, vec3(1.0 / 3.0)), lit ? clamp(value.a / 128.0, 0.0, 1.0) : 0.0,
      lit ? 1.0 : 0.0);
  }
  else
  {
    float speed = length(value.rg);
    float hue = speed > 0.0 ? atan(value.g, value.r) / 6.28318530718 + 0.5 : 0.0;
    float saturation = clamp(speed / gbVelocityScale, 0.0, 1.0);
    color = mix(vec3(1.0), gbHueToRGB(hue), saturation);
  }
  gl_FragData[0] = vec4(color, 1.0);
  gl_FragDepth = depth;
}
