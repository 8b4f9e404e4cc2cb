//VTK::System::Dec
// vtkSSAODisplayFS.glsl: the ambient occlusion factor as a grey image
// (1 = unoccluded), with the G-buffer depth written for what comes after.

//VTK::Output::Dec

//VTK::GBufferCommon::Dec

in vec2 texCoord;

uniform sampler2D gbDepthTexture;
uniform sampler2D gbMaterialTexture; // read when skipUnlit
uniform int skipUnlit;               // unlit fragments keep their colour
uniform vec2 gbSize;
uniform float depthOffset;           // toward the camera, to pass a depth test against itself

//VTK::AmbientOcclusion::Dec

void main()
{
  ivec2 pixel = ivec2(texCoord * gbSize);
  float depth = texelFetch(gbDepthTexture, pixel, 0).r;
  if (depth >= 1.0)
  {
    discard;
  }
  float ao = 1.0;
  if (skipUnlit == 0 || gbIsOccludable(texelFetch(gbMaterialTexture, pixel, 0).a))
  {
    ao = gbAmbientOcclusion(pixel);
  }
  gl_FragData[0] = vec4(vec3(ao), 1.0);
  gl_FragDepth = depth - depthOffset;
}
