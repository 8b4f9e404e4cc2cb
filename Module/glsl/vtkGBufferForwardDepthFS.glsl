//VTK::System::Dec
// vtkGBufferForwardDepthFS.glsl: where a prop the G-buffer cannot hold won
// the depth test (its depth is after, the held props' before), the G-buffer
// gets that prop's view depth, a normal facing the camera, no velocity and
// the forward marker, so that SSAO and motion blur see a solid, still thing
// there instead of the background or what is behind it.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D depthBefore; // the G-buffer's depth before the forward props
uniform sampler2D depthAfter;  // and after
uniform vec4 gbProjRow2;
uniform vec4 gbProjRow3;

//VTK::GBufferCommon::Dec

void main()
{
  ivec2 pixel = ivec2(texCoord * vec2(textureSize(depthAfter, 0)));
  float after = texelFetch(depthAfter, pixel, 0).r;
  if (!(after < texelFetch(depthBefore, pixel, 0).r))
  {
    discard;
  }
  // The view z whose projection has this window depth.
  float viewZ = gbViewZFromWindowDepth(after, gbProjRow2, gbProjRow3);
  float viewDepth = -viewZ;
  //VTK::GBufferForward::Impl
}
