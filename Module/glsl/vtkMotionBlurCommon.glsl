// vtkMotionBlurCommon.glsl: shared by the motion blur shaders. Needs the
// uniforms `shutter` and `maximumRadius`.

// The blur vector of a velocity (pixels per frame): half the shutter-scaled
// displacement, since a streak reaches that far on either side of where a
// point is drawn; clamped to the maximum radius; NaN and infinity give 0.
vec2 gbBlurVector(vec2 velocity)
{
  vec2 v = 0.5 * shutter * velocity;
  float length2 = dot(v, v);
  if (!(length2 >= 0.0) || !(length2 < 1e30))
  {
    return vec2(0.0); // NaN or infinite velocity
  }
  float speed = sqrt(length2);
  return speed > maximumRadius ? v * (maximumRadius / speed) : v;
}
