"""Python use of vtkGBufferPass: import, constants, an offscreen render,
ReadChannel, and numbers that must come out right (a static first frame has
zero velocity, normals are unit length, a pan gives the analytic velocity)."""
import math

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.util.numpy_support import vtk_to_numpy

from vtkdeferred import vtkGBufferPass

from deferred_test_utilities import check, finish, make_window

check([vtkGBufferPass.ALBEDO, vtkGBufferPass.NORMAL, vtkGBufferPass.DEPTH,
       vtkGBufferPass.MATERIAL, vtkGBufferPass.VELOCITY] == [0, 1, 2, 3, 4],
      "channel constants reachable from Python")

window, renderer = make_window(160, 120)

plane = vtkPlaneSource()
plane.SetOrigin(-20, -20, 0)
plane.SetPoint1(20, -20, 0)
plane.SetPoint2(-20, 20, 0)
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(plane.GetOutputPort())
ground = vtkActor()
ground.SetMapper(mapper)
ground.GetProperty().SetColor(0.2, 0.4, 0.8)
renderer.AddActor(ground)

sphere = vtkSphereSource()
sphere.SetCenter(0, 0, 1)
sphereMapper = vtkPolyDataMapper()
sphereMapper.SetInputConnection(sphere.GetOutputPort())
ball = vtkActor()
ball.SetMapper(sphereMapper)
renderer.AddActor(ball)

camera = renderer.GetActiveCamera()
camera.SetPosition(0, 0, 10)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewAngle(30)
camera.SetClippingRange(1, 100)

gbuffer = vtkGBufferPass()
for channel in (vtkGBufferPass.NORMAL, vtkGBufferPass.DEPTH,
                vtkGBufferPass.VELOCITY, vtkGBufferPass.MATERIAL):
    gbuffer.RequestChannel(channel)
renderer.SetPass(gbuffer)
window.Render()


def read(channel, name=None):
    image = vtkImageData()
    check(gbuffer.ReadChannel(channel, image), "ReadChannel(%d)" % channel)
    data = image.GetPointData()
    array = data.GetScalars() if name is None else data.GetArray(name)
    values = vtk_to_numpy(array)
    return values.reshape(image.GetDimensions()[1], image.GetDimensions()[0], -1)


albedo = read(vtkGBufferPass.ALBEDO)
check(albedo.shape == (120, 160, 3), "albedo is 160x120 RGB")
check(abs(albedo[5, 5, 2] - 0.8) < 1e-3, "ground albedo is its diffuse colour")
normals = read(vtkGBufferPass.NORMAL)
lengths = (normals ** 2).sum(axis=2) ** 0.5
check(abs(lengths - 1).max() < 1e-5, "normals are unit length")
check(abs(normals[5, 5] - [0, 0, 1]).max() < 1e-4, "ground normal faces the camera")
depth = read(vtkGBufferPass.DEPTH)
check(abs(depth[5, 5, 0] - 10.0) < 1e-4, "ground at view depth 10")
velocity = read(vtkGBufferPass.VELOCITY)
check(abs(velocity).max() == 0.0, "first frame has zero velocity")

# Pan by 0.2: the ground moves by -0.2 * pixels per unit at depth 10.
camera.SetPosition(0.2, 0, 10)
camera.SetFocalPoint(0.2, 0, 0)
window.Render()
velocity = read(vtkGBufferPass.VELOCITY)
expected = -0.2 * 60.0 / (10.0 * math.tan(math.radians(15.0)))
print("pan velocity %.5f px, expected %.5f px" % (velocity[5, 5, 0], expected))
check(abs(velocity[5, 5, 0] - expected) < 0.05, "pan velocity matches")
check(gbuffer.GetMotionDetected(), "motion detected")
check(gbuffer.GetMotionTracker().GetNumberOfTrackedProps() == 2, "two tracked props")

gbuffer.ReleaseGraphicsResources(window)
finish()
