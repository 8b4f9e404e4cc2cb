// Ray-traced ambient occlusion, the ground truth for vtkDeferredSSAOPass.
//
// At exactly the surface points and normals of a G-buffer's last frame, cast
// cosine-distributed rays (stratified, per-pixel rotated) into the
// renderer's opaque triangles with Embree 3, each limited to the occlusion
// radius: the visibility is the fraction of rays that reach the radius
// unblocked, the cosine-weighted visible fraction of the hemisphere that
// vtkDeferredSSAOPass estimates. Triangles are taken in world coordinates
// (actor matrices applied in double) and shifted to the camera position
// before they become float, so scenes offset by 1e7 keep their precision.
#ifndef vtkReferenceAmbientOcclusion_h
#define vtkReferenceAmbientOcclusion_h

#include <vector>

class vtkGBufferPass;
class vtkRenderer;

namespace vtkReferenceAmbientOcclusion
{
/// Visibility per G-buffer pixel (row-major from the bottom left), 1 on the
/// background; `covered` flags the pixels the G-buffer holds. The G-buffer
/// must have rendered NORMAL and DEPTH. Returns false on failure.
bool Compute(vtkRenderer* renderer, vtkGBufferPass* gbuffer, double radius, int raysPerPixel,
  std::vector<float>& visibility, std::vector<unsigned char>& covered, int threads = 2);

/// Root mean square and mean absolute difference over covered pixels.
void Compare(const std::vector<float>& a, const std::vector<float>& b,
  const std::vector<unsigned char>& covered, double& rmse, double& mae);
}

#endif
