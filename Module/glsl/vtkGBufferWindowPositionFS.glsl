// vtkGBufferWindowPositionFS.glsl: the view-space position of a fragment
// whose mapper hands none to the fragment shader (VTK's point-Gaussian
// splats build theirs in a geometry shader without VTK's position tag):
// from the window position and depth, through the inverse projection.
uniform mat4 gbClipToVC;

vec3 gbWindowPositionVC(vec2 viewportSize)
{
  vec4 clip = vec4(gl_FragCoord.xy / viewportSize * 2.0 - 1.0, gl_FragCoord.z * 2.0 - 1.0, 1.0);
  vec4 position = gbClipToVC * clip;
  return position.xyz / position.w;
}
