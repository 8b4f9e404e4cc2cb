// vtkGBufferVolumeFrontFS.glsl: added to VTK's GPU ray-cast volume shader by
// vtkGBufferVolumeFront. A ray marks the volume's front where its accumulated
// opacity first reaches gbFrontOpacity, and stops there; the fragment then
// writes that point's view depth (attachment 0) and screen velocity
// (attachment 1, gbVelocity() of vtkGBufferVelocityFS.glsl). A ray that
// never gets that opaque (or stops at opaque geometry first) writes nothing.
// The depth attachment's second component is what the front lets through
// (1 - gbFrontOpacity; 0 for the surfaces copied from the G-buffer), so
// that SSAO weighs a volume's occlusion by it.

//VTK::GBufferVolumeFront::Dec
uniform float gbFrontOpacity;
uniform vec2 gbViewportSize;
bool gbFrontFound;
vec3 gbFrontPosition; // volume 0's texture coordinates

//VTK::GBufferVolumeFront::Init
gbFrontFound = false;

//VTK::GBufferVolumeFront::Impl
if (!gbFrontFound && g_fragColor.a >= gbFrontOpacity)
{
  gbFrontFound = true;
  gbFrontPosition = g_dataPos;
  g_exit = true;
}

//VTK::GBufferVolumeFront::Exit
if (!gbFrontFound)
{
  discard;
}
vec4 gbFrontVC = in_modelViewMatrix * in_volumeMatrix[0] * in_textureDatasetMatrix[0] *
  vec4(gbFrontPosition, 1.0);
gbFrontVC.xyz /= gbFrontVC.w;
gl_FragData[0] = vec4(-gbFrontVC.z, 1.0 - gbFrontOpacity, 0.0, 1.0);
gl_FragData[1] = vec4(gbVelocity(gbFrontVC.xyz), 0.0, 1.0);
