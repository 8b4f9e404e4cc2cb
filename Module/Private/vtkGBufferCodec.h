/**
 * @class   vtkGBufferCodec
 * @brief   C++ twins of the G-buffer's GLSL encodings, usable without GL.
 *
 * The G-buffer stores view-space normals octahedrally encoded in [0,1]^2
 * and linear view depth; the passes that read it decode the normal and
 * rebuild the view-space position from the pixel and the projection. This
 * class does the same on the CPU: vtkGBufferPass::ReadChannel() uses it, and
 * the GL-free unit tests check it. The GLSL originals are gbEncodeNormal(),
 * gbDecodeNormal() and gbReconstructPositionVC() in vtkGBufferCommon.glsl:
 * keep both in step.
 */

#ifndef vtkGBufferCodec_h
#define vtkGBufferCodec_h

#include "vtkObject.h"
#include "vtkRenderingDeferredModule.h" // for export macro

class VTKRENDERINGDEFERRED_EXPORT vtkGBufferCodec : public vtkObject
{
public:
  static vtkGBufferCodec* New();
  vtkTypeMacro(vtkGBufferCodec, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Octahedral encoding of a normal (any length) into [0,1]^2. A zero-length
   * or NaN normal gives (0.5, 0.5), which decodes to (0, 0, 1), facing the
   * camera.
   */
  static void EncodeNormal(const double normal[3], double encoded[2]);

  /**
   * The unit normal an encoding stands for (inputs outside [0,1] are
   * clamped).
   */
  static void DecodeNormal(const double encoded[2], double normal[3]);

  /**
   * View-space position of the point at pixel coordinates (x, y) of a
   * width x height image (pixel centres at half integers) and linear view
   * depth `depth` (distance along -z), for the row-major projection matrix
   * `projection` (VTK's, as vtkMatrix4x4::GetData() gives it). Exact for
   * perspective, parallel and off-axis projections; no inverse of the
   * window depth is taken.
   */
  static void ReconstructViewPosition(const double projection[16], int width, int height, double x,
    double y, double depth, double position[3]);

protected:
  vtkGBufferCodec() = default;
  ~vtkGBufferCodec() override = default;

private:
  vtkGBufferCodec(const vtkGBufferCodec&) = delete;
  void operator=(const vtkGBufferCodec&) = delete;
};

#endif
