// vtkGBufferVelocityFS.glsl: the VELOCITY channel, added to VTK's mapper
// fragment shaders by vtkGBufferShaderInjection. Pixels per frame: where a
// point is drawn now minus where it was drawn last frame. Needs the
// uniform vec2 gbViewportSize (declared by the injection). Without the
// sub-pixel jitter of temporal anti-aliasing: gbJitterPixels is how far
// this draw was shifted (0 for draws without it).
uniform mat4 gbPrevVCToClip; // this frame's view coordinates to last frame's clip
uniform int gbMoving;        // 0: the prop did not move relative to the camera
uniform vec2 gbJitterPixels;

// From last frame's clip position of the point drawn here. A point on last
// frame's camera plane (w = 0) had no screen position: no velocity rather
// than infinity.
vec2 gbVelocityOfClip(vec4 prevClip)
{
  vec2 velocity = vec2(0.0);
  if (abs(prevClip.w) > 1e-30)
  {
    vec2 prevPixel = (prevClip.xy / prevClip.w * 0.5 + 0.5) * gbViewportSize;
    velocity = gl_FragCoord.xy - gbJitterPixels - prevPixel;
  }
  return velocity;
}

// A rigidly moving point, from its view position. Props that did not move
// skip the work and get exactly zero.
vec2 gbVelocity(vec3 positionVC)
{
  return gbMoving != 0 ? gbVelocityOfClip(gbPrevVCToClip * vec4(positionVC, 1.0)) : vec2(0.0);
}
