// vtkGBufferVelocityFS.glsl: the VELOCITY channel, added to VTK's mapper
// fragment shaders by vtkGBufferShaderInjection. Pixels per frame: where a
// point is drawn now minus where it was drawn last frame. Needs the
// uniform vec2 gbViewportSize (declared by the injection).
uniform mat4 gbPrevVCToClip; // this frame's view coordinates to last frame's clip
uniform int gbMoving;        // 0: the prop did not move relative to the camera

vec2 gbVelocity(vec3 positionVC)
{
  // Props that did not move skip the work and get exactly zero. A point on
  // last frame's camera plane (w = 0) had no screen position: no velocity
  // rather than infinity.
  vec2 velocity = vec2(0.0);
  if (gbMoving != 0)
  {
    vec4 prevClip = gbPrevVCToClip * vec4(positionVC, 1.0);
    if (abs(prevClip.w) > 1e-30)
    {
      vec2 prevPixel = (prevClip.xy / prevClip.w * 0.5 + 0.5) * gbViewportSize;
      velocity = gl_FragCoord.xy - prevPixel;
    }
  }
  return velocity;
}
