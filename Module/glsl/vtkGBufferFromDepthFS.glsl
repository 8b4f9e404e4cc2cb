//VTK::System::Dec
// vtkGBufferFromDepthFS.glsl: a G-buffer from a window depth image alone
// (a composited frame, where only colour and depth exist): view depth,
// the normal of the surface the depth describes (from the nearer-side
// neighbours, so that edges take the normal of their own surface), every
// covered pixel lit, and the camera's motion as velocity (without the
// sub-pixel jitter the depth may have been drawn with).

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D windowDepth;
uniform vec4 gbProjRow0;
uniform vec4 gbProjRow1;
uniform vec4 gbProjRow2;
uniform vec4 gbProjRow3;
uniform mat4 viewToClip;     // this frame's projection, without the jitter the depth has
uniform mat4 viewToLastClip; // this frame's view coordinates to last frame's clip coordinates

//VTK::GBufferCommon::Dec

ivec2 gbSize;

float WindowDepthAt(ivec2 pixel)
{
  return texelFetch(windowDepth, clamp(pixel, ivec2(0), gbSize - 1), 0).r;
}

// View-space position of a pixel's centre from its window depth.
vec3 PositionAt(ivec2 pixel, float depth)
{
  float viewZ = gbViewZFromWindowDepth(depth, gbProjRow2, gbProjRow3);
  vec2 ndcXY = (vec2(pixel) + 0.5) / vec2(gbSize) * 2.0 - 1.0;
  return gbReconstructPositionVC(ndcXY, -viewZ, gbProjRow0, gbProjRow1, gbProjRow3);
}

// The difference to the neighbour on the side whose depth is nearer this
// pixel's (a neighbour on the background or across an edge is not used).
vec3 Derivative(ivec2 pixel, vec3 centre, ivec2 step)
{
  float before = WindowDepthAt(pixel - step);
  float after = WindowDepthAt(pixel + step);
  vec3 b = before < 1.0 ? PositionAt(pixel - step, before) : centre;
  vec3 a = after < 1.0 ? PositionAt(pixel + step, after) : centre;
  bool useAfter = after < 1.0 && (before >= 1.0 || abs(a.z - centre.z) <= abs(centre.z - b.z));
  return useAfter ? a - centre : centre - b;
}

void main()
{
  gbSize = textureSize(windowDepth, 0);
  ivec2 pixel = ivec2(texCoord * vec2(gbSize));
  float depth = WindowDepthAt(pixel);
  if (!(depth < 1.0))
  {
    discard; // the background keeps the targets' cleared values
  }
  vec3 position = PositionAt(pixel, depth);
  vec3 normal = cross(Derivative(pixel, position, ivec2(1, 0)), Derivative(pixel, position, ivec2(0, 1)));
  // Facing the camera (a lone pixel has no derivative: gbEncodeNormal()
  // then stores the camera-facing normal).
  normal = dot(normal, position) > 0.0 ? -normal : normal;
  // Where the point is now and was last frame, both without the jitter.
  vec4 now = viewToClip * vec4(position, 1.0);
  vec4 last = viewToLastClip * vec4(position, 1.0);
  vec2 velocity = last.w > 0.0 && now.w > 0.0
    ? (now.xy / now.w - last.xy / last.w) * 0.5 * vec2(gbSize)
    : vec2(0.0);
  velocity = any(isnan(velocity)) || any(isinf(velocity)) ? vec2(0.0) : velocity;
  float viewDepth = -position.z;
  gl_FragDepth = depth;
  //VTK::GBufferFromDepth::Impl
}
