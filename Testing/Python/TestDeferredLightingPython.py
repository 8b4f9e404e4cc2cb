"""Python use of vtkDeferredLightingPass: the deferred picture of a lit scene
matches VTK's forward one, a PBR actor is held pre-lit (VTK's own shader
lights it; the G-buffer marks its pixels), and the G-buffer is reachable."""

from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper)
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy

from vtkdeferred import (vtkDeferredLightingPass, vtkDeferredSSAOPass,
                         vtkGBufferPass, vtkRadiusMotionBlurPass)

from deferred_test_utilities import check, finish, make_window

window, renderer = make_window(160, 120)

plane = vtkPlaneSource()
plane.SetOrigin(-5, -5, 0)
plane.SetPoint1(5, -5, 0)
plane.SetPoint2(-5, 5, 0)
plane.SetResolution(8, 8)
for source, colour, pbr in ((plane, (0.7, 0.7, 0.7), False),
                            (vtkSphereSource(), (0.9, 0.5, 0.2), False),
                            (vtkSphereSource(), (0.3, 0.6, 0.9), True)):
    if isinstance(source, vtkSphereSource):
        source.SetCenter(-2.5 if pbr else 1.5, 0, 1)
        source.SetThetaResolution(32)
        source.SetPhiResolution(16)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetSpecular(0.4)
    actor.GetProperty().SetSpecularPower(20)
    if pbr:
        actor.GetProperty().SetInterpolationToPBR()
    renderer.AddActor(actor)

lamp = vtkLight()
lamp.SetLightTypeToSceneLight()
lamp.SetPositional(True)
lamp.SetConeAngle(180)
lamp.SetPosition(0, -2, 4)
lamp.SetAttenuationValues(0.2, 0.05, 0.02)
renderer.AddLight(lamp)
renderer.GetActiveCamera().SetPosition(0, -12, 9)
renderer.GetActiveCamera().SetFocalPoint(0, 0, 0)
renderer.ResetCameraClippingRange()


def capture():
    pixels = vtkUnsignedCharArray()
    window.GetPixelData(0, 0, 159, 119, 0, pixels, 0)
    return vtk_to_numpy(pixels).astype(int)


window.Render()
forward = capture()
lighting = vtkDeferredLightingPass()
check(isinstance(lighting.GetGBufferPass(), vtkGBufferPass), "owns a G-buffer")
renderer.SetPass(lighting)
window.Render()
deferred = capture()
difference = abs(forward - deferred)
print("max difference %d/255, mean %.4f/255" % (difference.max(), difference.mean()))
check(difference.max() <= 3, "deferred picture within 3/255 of VTK's")
check(difference.mean() <= 0.5, "mean difference within 0.5/255")
check(lighting.GetForwardProps().GetNumberOfItems() == 0, "no forward prop")
material = vtkImageData()
check(lighting.GetGBufferPass().ReadChannel(vtkGBufferPass.MATERIAL, material),
      "the material channel reads back")
marks = vtk_to_numpy(material.GetPointData().GetArray("Lighting"))
print("pre-lit pixels: %d, lit: %d" % ((marks == 2).sum(), (marks == 1).sum()))
check((marks == 2).sum() > 100, "the PBR sphere's pixels are marked pre-lit")
check((marks == 1).sum() > 2000, "the others are lit by the lighting pass")
check(lighting.GetNumberOfLights() == 1, "one light")
check(vtkDeferredLightingPass.GetLightRange(lamp) > 0, "the attenuated lamp has a range")

# The other passes of the module, through the same pipeline.
ssao = vtkDeferredSSAOPass()
lighting.SetAmbientOcclusionPass(ssao)
window.Render()
occluded = capture()
check(abs(occluded - deferred).max() > 0, "ambient occlusion changes the picture")
blur = vtkRadiusMotionBlurPass()
check([vtkRadiusMotionBlurPass.RADIUS, vtkRadiusMotionBlurPass.CAMERA_ONLY,
       vtkRadiusMotionBlurPass.RECONSTRUCTION, vtkRadiusMotionBlurPass.COVERAGE]
      == [0, 1, 2, 3], "blur methods reachable")
blur.SetMethod(vtkRadiusMotionBlurPass.COVERAGE)
check(blur.GetMethod() == vtkRadiusMotionBlurPass.COVERAGE, "COVERAGE set from Python")
blur.SetDelegatePass(lighting)
renderer.SetPass(blur)
window.Render()
window.Render()
check(not blur.GetBlurApplied(), "a static frame is not blurred")
renderer.GetActiveCamera().Azimuth(5)
renderer.ResetCameraClippingRange()
window.Render()
check(blur.GetBlurApplied(), "a moving camera is blurred")

blur.ReleaseGraphicsResources(window)
finish()
