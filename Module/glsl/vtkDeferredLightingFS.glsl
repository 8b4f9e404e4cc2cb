//VTK::System::Dec
// vtkDeferredLightingFS.glsl: lights every covered G-buffer pixel once with
// the formulas of VTK 9.1's forward shaders (vtkOpenGLPolyDataMapper, light
// complexity 1 to 3), so the picture matches VTK's own. Writes the G-buffer
// depth, so props drawn afterwards are depth tested against the geometry.

//VTK::Output::Dec

// Set by vtkDeferredLightingPass: VTK's light complexity (0 none, 1 headlight,
// 2 directional, 3 positional), which kinds of lights there are (global
// directional ones, other global ones, tiled spot lights), whether ranged
// lights are tiled (1: a list a tile, 2: a list a cluster, 4 depth slices
// of a tile) and whether the G-buffer has an ambient target. The shader is
// specialised on them because software rasterizers run both sides of a
// branch, and a loop's body at least once.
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
uniform int numberOfGlobalLights; // lights 0 .. n-1 reach every pixel,
uniform int numberOfDirectionalLights; // the first of them directional
// Tiled culling of ranged lights: per tile, or per slice of a tile in
// columns 4 tx .. 4 tx + 3, (first index, count, point lights) into the
// index texture, which holds light numbers row by row, 4096 a row; a list
// holds its point lights (gbAddPointLight()) before the others. Clusters read
// the tile's covered depth range from the depth reduction to find a
// pixel's slice.
uniform sampler2D tileTexture;
uniform sampler2D tileDepthTexture;
uniform sampler2D tileIndexTexture;
// The lists' point lights' own two texels (see gbAddPointLight()), two a
// list entry, 2048 entries a row: read without the index.
uniform sampler2D tilePointTexture;
uniform int tileSize;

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

// gbAddLight for a directional light (two of its four texels). The
// reflection's cosine is VTK's dot(reflect(l, n), toEye), expanded with
// normalDotEye = dot(n, toEye) computed once a pixel.
void gbAddDirectionalLight(int light, vec3 normal, vec3 toEye, float normalDotEye,
  float power, inout vec3 diffuse, inout vec3 specular)
{
  vec3 color = texelFetch(lightTexture, ivec2(0, light), 0).rgb;
  vec3 lightDirection = texelFetch(lightTexture, ivec2(1, light), 0).xyz;
  float normalDotLight = dot(normal, lightDirection);
  float df = max(0.0, -normalDotLight);
  float reflected = dot(lightDirection, toEye) - 2.0 * normalDotLight * normalDotEye;
  float sf = df > 0.0 ? pow(max(0.0, reflected), power) : 0.0;
  diffuse += df * color;
  specular += sf * color;
}

// gbAddLight for the binned positional light without a cone, with
// quadratic fall-off a2 > 0, of list entry k, the same way. Its two texels
// are (colour / a2, a0 / a2) and (position, a1 / a2): the attenuation's
// denominator is divided by a2.
void gbAddPointLight(int k, vec3 position, vec3 normal, vec3 toEye, float normalDotEye,
  float power, inout vec3 diffuse, inout vec3 specular)
{
  ivec2 entry = ivec2(2 * (k & 2047), k >> 11);
  vec4 colorA0 = texelFetch(tilePointTexture, entry, 0);
  vec4 positionA1 = texelFetch(tilePointTexture, entry + ivec2(1, 0), 0);
  vec3 color = colorA0.rgb;
  vec3 attenuationValues = vec3(colorA0.w, positionA1.w, 1.0);
  vec3 toPosition = position - positionA1.xyz;
  float squaredDistance = dot(toPosition, toPosition);
  float inverseDistance = inversesqrt(squaredDistance);
  bool apart = squaredDistance > 0.0;
  float distance = apart ? squaredDistance * inverseDistance : 0.0;
  // A light exactly on the surface has no direction: VTK would make NaN.
  vec3 lightDirection = apart ? toPosition * inverseDistance : -normal;
  float denominator =
    attenuationValues.x + (attenuationValues.y + attenuationValues.z * distance) * distance;
  float attenuation = denominator > 0.0 ? 1.0 / denominator : 0.0;
  float normalDotLight = dot(normal, lightDirection);
  float df = max(0.0, -attenuation * normalDotLight);
  float reflected = dot(lightDirection, toEye) - 2.0 * normalDotLight * normalDotEye;
  float sf = df > 0.0 ? attenuation * pow(max(0.0, reflected), power) : 0.0;
  diffuse += df * color;
  specular += sf * color;
}

int gbTileLight(int k)
{
  return int(texelFetch(tileIndexTexture, ivec2(k & 4095, k >> 12), 0).r);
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
      float normalDotEye = dot(normal, toEye);
#if GB_GLOBAL_DIRECTIONAL
      for (int i = 0; i < numberOfDirectionalLights; ++i)
      {
        gbAddDirectionalLight(i, normal, toEye, normalDotEye, power, diffuse, specular);
      }
#endif
#if GB_GLOBAL_OTHER
      for (int i = numberOfDirectionalLights; i < numberOfGlobalLights; ++i)
      {
        gbAddLight(i, position, normal, toEye, power, diffuse, specular);
      }
#endif
#if GB_TILED
      {
        ivec2 tile = pixel / tileSize;
#if GB_TILED == 2
        vec2 depthRange = texelFetch(tileDepthTexture, tile, 0).rg;
        tile.x = 4 * tile.x + gbLightCell(viewDepth, depthRange.x, depthRange.y) / 8;
#endif
        vec3 range = texelFetch(tileTexture, tile, 0).rgb;
        int first = int(range.x);
        int points = first + int(range.z);
        int last = first + int(range.y);
        for (int k = first; k < points; ++k)
        {
          gbAddPointLight(k, position, normal, toEye, normalDotEye, power, diffuse, specular);
        }
#if GB_TILED_GENERAL
        for (int k = points; k < last; ++k)
        {
          gbAddLight(gbTileLight(k), position, normal, toEye, power, diffuse, specular);
        }
#endif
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
