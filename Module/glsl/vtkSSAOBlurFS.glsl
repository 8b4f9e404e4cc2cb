//VTK::System::Dec
// vtkSSAOBlurFS.glsl: one direction of a separable depth-aware blur of the
// ambient occlusion (visibility, view depth) target: neighbours on another
// surface (relative depth difference) do not bleed across edges.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D aoTexture;
uniform vec2 aoSize;
uniform ivec2 blurDirection;
uniform int blurRadius;
uniform float depthSharpness;

void main()
{
  ivec2 pixel = ivec2(texCoord * aoSize);
  vec2 centre = texelFetch(aoTexture, pixel, 0).rg;
  if (!(centre.g > 0.0))
  {
    gl_FragData[0] = vec4(centre, 0.0, 1.0); // background
    return;
  }
  float sum = centre.r;
  float weights = 1.0;
  float sigma = 0.5 * float(blurRadius) + 0.5;
  for (int k = -blurRadius; k <= blurRadius; ++k)
  {
    if (k == 0)
    {
      continue;
    }
    ivec2 neighbour = clamp(pixel + k * blurDirection, ivec2(0), ivec2(aoSize) - 1);
    vec2 value = texelFetch(aoTexture, neighbour, 0).rg;
    if (!(value.g > 0.0))
    {
      continue;
    }
    float relative = abs(value.g - centre.g) / centre.g;
    float weight = exp(-float(k * k) / (2.0 * sigma * sigma)) *
      max(0.0, 1.0 - depthSharpness * relative);
    sum += weight * value.r;
    weights += weight;
  }
  gl_FragData[0] = vec4(sum / weights, centre.g, 0.0, 1.0);
}
