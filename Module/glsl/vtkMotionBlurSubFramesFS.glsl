//VTK::System::Dec
// vtkMotionBlurSubFramesFS.glsl: vtkMotionBlurSubFrames' one operation, a
// picture times a factor: added into the sum (blending on), the sum times
// 1/K into the output, the output copied into the target. Also
// vtkDeferredTemporalAntiAliasing's copy of its resolve into the target.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D source;
uniform float scale;

void main()
{
  ivec2 pixel = ivec2(texCoord * vec2(textureSize(source, 0)));
  gl_FragData[0] = texelFetch(source, pixel, 0) * scale;
}
