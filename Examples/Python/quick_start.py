"""The pipeline in three lines, from Python, on real data.

  eval "$(bash scripts/env.sh)"
  /usr/bin/python3 Examples/Python/quick_start.py Testing/Data/bunny.ply out.png
"""
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL back end)
from vtkdeferred import vtkDeferredPipeline

reader = vtkPLYReader()
reader.SetFileName(sys.argv[1])
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(reader.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(0.9, 0.85, 0.75)
renderer = vtkRenderer()
renderer.SetBackground(0.2, 0.22, 0.28)
renderer.AddActor(actor)
window = vtkRenderWindow()
window.SetOffScreenRendering(True)
window.SetSize(400, 300)
window.AddRenderer(renderer)
renderer.ResetCamera()
renderer.GetActiveCamera().Elevation(20)

# The three lines.
pipeline = vtkDeferredPipeline()
pipeline.SetSSAO(True)
pipeline.SetAntiAliasing(True)
renderer.SetPass(pipeline)

for frame in range(16):  # anti-aliasing converges over still frames
    window.Render()
print(pipeline.GetFrameReport())

capture = vtkWindowToImageFilter()
capture.SetInput(window)
capture.ShouldRerenderOff()
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputConnection(capture.GetOutputPort())
writer.Write()
pipeline.ReleaseGraphicsResources(window)
