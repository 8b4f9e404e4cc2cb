//VTK::System::Dec
// vtkDeferredCopyFS.glsl: a frame's colour and depth, texel for texel, into
// the target bound (a full-screen quad of the textures' size; blending, if
// on, puts the colour over what is there).

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D colorTexture;
uniform sampler2D depthTexture;

void main()
{
  ivec2 pixel = ivec2(texCoord * vec2(textureSize(colorTexture, 0)));
  gl_FragData[0] = texelFetch(colorTexture, pixel, 0);
  gl_FragDepth = texelFetch(depthTexture, pixel, 0).r;
}
