// vtkGBufferCommon.glsl
// Encodings shared by the G-buffer writer (vtkGBufferPass's mapper shader
// replacements) and every pass that reads the G-buffer. Keep the C++ twins in
// vtkGBufferCodec (EncodeNormal, DecodeNormal, ReconstructViewPosition) in step.

// The MATERIAL channel's alpha: the specular power of a fragment the
// deferred lighting lights (>= 0), -1 for one VTK draws unlit (lighting
// off, lines without normals: ambient + diffuse), -2 for one VTK's own
// shader has lit (PBR: the diffuse colour holds the lit colour), -3 for a
// prop VTK draws forward over it (vtkGBufferForwardDepth: depth only).
// Ambient occlusion darkens the lit and pre-lit ones.
bool gbIsOccludable(float materialAlpha)
{
  return materialAlpha >= 0.0 || (materialAlpha < -1.5 && materialAlpha > -2.5);
}

vec2 gbSignNotZero(vec2 v)
{
  return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

// Octahedral encoding of a view-space normal into [0,1]^2 (Cigolle et al.
// 2014). Stored in RG16 unorm this keeps the angle within 0.005 degree.
// A zero-length, NaN or infinite normal is stored as (0,0,1), facing the camera, so
// that readers never see NaN.
vec2 gbEncodeNormal(vec3 n)
{
  // Written with selects rather than branches: this runs for every fragment
  // of every opaque prop.
  float l1 = abs(n.x) + abs(n.y) + abs(n.z);
  bool usable = l1 > 1e-30 && l1 < 1e30; // false for zero length, NaN and infinite
  vec2 p = n.xy / (usable ? l1 : 1.0);
  vec2 folded = (1.0 - abs(p.yx)) * gbSignNotZero(p);
  p = n.z < 0.0 ? folded : p;
  return usable ? clamp(p * 0.5 + 0.5, 0.0, 1.0) : vec2(0.5, 0.5);
}

vec3 gbDecodeNormal(vec2 e)
{
  vec2 f = e * 2.0 - 1.0;
  vec3 n = vec3(f, 1.0 - abs(f.x) - abs(f.y));
  float t = max(-n.z, 0.0);
  n.xy -= t * gbSignNotZero(n.xy);
  return normalize(n);
}

// View-space position from the pixel's normalized device coordinates and
// its linear view depth (distance along -z). projRow0/1/3 are rows 0, 1 and
// 3 of VTK's (row-major) projection matrix. Solving the projection for x and
// y at a known z avoids inverting the non-linear window depth, so it keeps
// float precision at any near/far ratio, and covers perspective (row 3 =
// 0,0,-1,0), parallel (row 3 = 0,0,0,1) and off-axis projections alike.
vec3 gbReconstructPositionVC(vec2 ndc, float viewDepth, vec4 projRow0, vec4 projRow1,
  vec4 projRow3)
{
  float z = -viewDepth;
  float w = projRow3.z * z + projRow3.w;
  float y = (ndc.y * w - projRow1.z * z - projRow1.w) / projRow1.y;
  float x = (ndc.x * w - projRow0.y * y - projRow0.z * z - projRow0.w) / projRow0.x;
  return vec3(x, y, z);
}

// View-space z (negative in front) of a window depth in [0,1], from rows 2
// and 3 of VTK's projection: exact for perspective and parallel ones.
float gbViewZFromWindowDepth(float windowDepth, vec4 projRow2, vec4 projRow3)
{
  float ndc = windowDepth * 2.0 - 1.0;
  return (projRow2.w - ndc * projRow3.w) / (ndc * projRow3.z - projRow2.z);
}

// Tiled lighting's depth cell (0..31) of view depth d in a tile whose lit
// depths span [nearest, farthest] (vtkDeferredLightBinning's 2.5D mask; a
// slice is 8 cells). The depth reduction and the lighting use this one
// expression, so both put a pixel in the same cell.
int gbLightCell(float d, float nearest, float farthest)
{
  return clamp(int(floor((d - nearest) / max(farthest - nearest, 1e-30) * 32.0)), 0, 31);
}
