"""Depth cues from Python on real data: the gears (gears.stl) with outlines
and SSAO on the left, the bunny's scanned points (bunny.ply) with eye-dome
lighting on the right.

  eval "$(bash scripts/env.sh)"
  /usr/bin/python3 Examples/Python/depth_cues.py Testing/Data out.png
"""
import os
import sys

from vtkmodules.vtkFiltersGeneral import vtkVertexGlyphFilter
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL back end)
from vtkdeferred import vtkDeferredPipeline

data = sys.argv[1]
window = vtkRenderWindow()
window.SetOffScreenRendering(True)
window.SetSize(800, 300)
pipelines = []
for side, source in enumerate((vtkSTLReader(), vtkPLYReader())):
    source.SetFileName(os.path.join(data, "gears.stl" if side == 0 else "bunny.ply"))
    mapper = vtkPolyDataMapper()
    if side == 0:
        mapper.SetInputConnection(source.GetOutputPort())
    else:
        points = vtkVertexGlyphFilter()  # the scan's points alone
        points.SetInputConnection(source.GetOutputPort())
        mapper.SetInputConnection(points.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.9, 0.85, 0.75)
    actor.GetProperty().SetPointSize(2)
    renderer = vtkRenderer()
    renderer.SetViewport(0.5 * side, 0.0, 0.5 * side + 0.5, 1.0)
    renderer.SetBackground(0.2, 0.22, 0.28)
    renderer.AddActor(actor)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(20)

    pipeline = vtkDeferredPipeline()
    if side == 0:
        pipeline.SetOutlines(True)  # silhouettes and creases of lit surfaces
        pipeline.GetOutlinesPass().SetWidth(2)
        pipeline.SetSSAO(True)
    else:
        pipeline.SetEyeDomeLighting(True)  # points and lines: no normals needed
    renderer.SetPass(pipeline)
    pipelines.append(pipeline)

window.Render()
for pipeline in pipelines:
    print(pipeline.GetFrameReport())

capture = vtkWindowToImageFilter()
capture.SetInput(window)
capture.ShouldRerenderOff()
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputConnection(capture.GetOutputPort())
writer.Write()
for pipeline in pipelines:
    pipeline.ReleaseGraphicsResources(window)
