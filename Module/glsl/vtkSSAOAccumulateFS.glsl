//VTK::System::Dec
// vtkSSAOAccumulateFS.glsl: temporal accumulation of the ambient occlusion
// (visibility, view depth) on still frames: per pixel the running mean of
// the visibility of frames whose sampling rotations differ, over the frames
// since that pixel's surface last changed (its view depth by more than 2 %:
// a prop added or removed, the jitter of anti-aliasing across an edge), up
// to maximumFrames. Writes (mean, view depth, frames in it).

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D aoTexture;      // this frame
uniform sampler2D historyTexture; // the means so far
uniform vec2 aoSize;
uniform int restart;              // 1: the history is not read (it may be uninitialised)
uniform float maximumFrames;

void main()
{
  ivec2 pixel = ivec2(texCoord * aoSize);
  vec2 now = texelFetch(aoTexture, pixel, 0).rg;
  vec3 before = restart != 0 ? vec3(0.0) : texelFetch(historyTexture, pixel, 0).rgb;
  bool keep = restart == 0 && abs(before.g - now.g) <= 0.02 * now.g && !isnan(before.r) &&
    before.b >= 1.0;
  float frames = keep ? min(before.b + 1.0, maximumFrames) : 1.0;
  gl_FragData[0] = vec4(keep ? mix(before.r, now.r, 1.0 / frames) : now.r, now.g, frames, 1.0);
}
