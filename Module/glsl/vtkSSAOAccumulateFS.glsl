//VTK::System::Dec
// vtkSSAOAccumulateFS.glsl: temporal accumulation of the ambient occlusion
// (visibility, view depth) on still frames: the running mean of the
// visibility of frames whose sampling rotations differ, n frames so far
// (weight 1 / n for the newest); the view depth is this frame's.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D aoTexture;      // this frame
uniform sampler2D historyTexture; // the mean so far
uniform vec2 aoSize;
uniform float weight;

void main()
{
  ivec2 pixel = ivec2(texCoord * aoSize);
  vec2 now = texelFetch(aoTexture, pixel, 0).rg;
  float before = texelFetch(historyTexture, pixel, 0).r;
  gl_FragData[0] = vec4(mix(before, now.r, weight), now.g, 0.0, 1.0);
}
