//VTK::System::Dec
// vtkDeferredLightingFS.glsl: lights every covered G-buffer pixel once with
// the formulas of VTK 9.1's forward shaders (vtkOpenGLPolyDataMapper, light
// complexity 1 to 3), so the picture matches VTK's own. Writes the G-buffer
// depth, so props drawn afterwards are depth tested against the geometry.

//VTK::Output::Dec

// Set by vtkDeferredLightingPass: VTK's light complexity (0 none, 1 headlight,
// 2 directional, 3 positional), whether ranged lights are tiled and whether
// the G-buffer has an ambient target. The
// shader is specialised on them because software rasterizers run both sides
// of a branch.
//VTK::LightingConfig::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbDiffuseTexture;
uniform sampler2D gbAmbientTexture;
uniform sampler2D gbNormalTexture;
uniform sampler2D gbViewDepthTexture;
uniform sampler2D gbMaterialTexture;
uniform vec2 gbSize;
uniform vec4 gbProjRow0;
uniform vec4 gbProjRow1;
uniform vec4 gbProjRow3;

// Lights, in view coordinates, four texels each (see vtkDeferredLightingPass):
// (colour * intensity, positional), (direction, cone angle),
// (position, exponent), (attenuation, range).
uniform sampler2D lightTexture;
uniform int numberOfGlobalLights; // lights 0 .. n-1 reach every pixel
// Tiled culling of ranged lights: per tile (first index, count) into the
// index texture, which holds light numbers row by row.
uniform sampler2D tileTexture;
uniform sampler2D tileIndexTexture;
uniform int tileSize;
uniform int tileIndexWidth;

//VTK::GBufferCommon::Dec

//VTK::AmbientOcclusion::Dec

void gbAddLight(int light, vec3 position, vec3 normal, vec3 toEye, float power,
  inout vec3 diffuse, inout vec3 specular)
{
  vec4 colorPositional = texelFetch(lightTexture, ivec2(0, light), 0);
  vec4 directionCone = texelFetch(lightTexture, ivec2(1, light), 0);
  vec3 lightDirection = directionCone.xyz;
  float attenuation = 1.0;
  if (colorPositional.w != 0.0)
  {
    vec4 positionExponent = texelFetch(lightTexture, ivec2(2, light), 0);
    vec3 attenuationValues = texelFetch(lightTexture, ivec2(3, light), 0).xyz;
    lightDirection = position - positionExponent.xyz;
    float distance = length(lightDirection);
    // A light exactly on the surface has no direction: VTK would make NaN.
    lightDirection = distance > 0.0 ? lightDirection / distance : -normal;
    float denominator = attenuationValues.x + attenuationValues.y * distance +
      attenuationValues.z * distance * distance;
    attenuation = denominator > 0.0 ? 1.0 / denominator : 0.0;
    if (directionCone.w < 90.0)
    {
      float coneDot = dot(lightDirection, directionCone.xyz);
      attenuation = coneDot >= cos(radians(directionCone.w))
        ? attenuation * pow(max(coneDot, 0.0), positionExponent.w)
        : 0.0;
    }
  }
  float df = max(0.0, attenuation * dot(normal, -lightDirection));
  float sf = sign(df) * attenuation *
    pow(max(0.0, dot(reflect(lightDirection, normal), toEye)), power);
  diffuse += df * colorPositional.rgb;
  specular += sf * colorPositional.rgb;
}

void main()
{
  ivec2 pixel = ivec2(texCoord * gbSize);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  if (depth >= 1.0)
  {
    discard; // background: keep what the renderer cleared
  }
  vec4 material = texelFetch(gbMaterialTexture, pixel, 0);
  if (material.a < -2.5)
  {
    // A prop VTK draws forward is nearest here (vtkGBufferForwardDepth): it
    // draws its own colour and depth. Writing its depth here first would
    // make its own fragments fail the depth test where the window's depth
    // rounds or is sampled differently (a multisampled window's samples:
    // cube axes' labels half drawn), and its edge samples would show black.
    discard;
  }
  vec4 diffuseColor = texelFetch(gbDiffuseTexture, pixel, 0);
#if GB_AMBIENT
  vec3 ambientColor = texelFetch(gbAmbientTexture, pixel, 0).rgb;
#else
  vec3 ambientColor = vec3(0.0); // no prop has an ambient term: the target is left out
#endif
  float ambientFactor = 1.0;
  float diffuseFactor = 1.0;
  float colorFactor = 1.0;
  //VTK::AmbientOcclusion::Impl
  vec3 color = ambientFactor * ambientColor + diffuseFactor * diffuseColor.rgb; // unlit
#if GB_LIGHTING_COMPLEXITY > 0
  if (material.a >= 0.0)
  {
    vec3 normal = gbDecodeNormal(texelFetch(gbNormalTexture, pixel, 0).rg);
    float power = material.a;
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
#if GB_LIGHTING_COMPLEXITY == 1
    // VTK's headlight shortcut: light and eye along +z.
    vec3 lightColor = texelFetch(lightTexture, ivec2(0, 0), 0).rgb;
    float df = max(0.0, normal.z);
    diffuse = df * lightColor;
    specular = pow(df, power) * lightColor;
#else
    {
      float viewDepth = texelFetch(gbViewDepthTexture, pixel, 0).r;
      vec2 ndc = (vec2(pixel) + 0.5) / gbSize * 2.0 - 1.0;
      vec3 position = gbReconstructPositionVC(ndc, viewDepth, gbProjRow0, gbProjRow1, gbProjRow3);
      float eyeDistance = length(position);
      vec3 toEye = eyeDistance > 0.0 ? -position / eyeDistance : vec3(0.0, 0.0, 1.0);
      for (int i = 0; i < numberOfGlobalLights; ++i)
      {
        gbAddLight(i, position, normal, toEye, power, diffuse, specular);
      }
#if GB_TILED
      {
        vec2 range = texelFetch(tileTexture, pixel / tileSize, 0).rg;
        int first = int(range.x);
        int last = first + int(range.y);
        for (int k = first; k < last; ++k)
        {
          int light = int(texelFetch(tileIndexTexture,
            ivec2(k % tileIndexWidth, k / tileIndexWidth), 0).r);
          gbAddLight(light, position, normal, toEye, power, diffuse, specular);
        }
      }
#endif
    }
#endif
    color = ambientFactor * ambientColor + diffuseFactor * diffuse * diffuseColor.rgb +
      specular * material.rgb;
  }
#endif
  gl_FragData[0] = vec4(colorFactor * color, diffuseColor.a);
  gl_FragDepth = depth;
}
