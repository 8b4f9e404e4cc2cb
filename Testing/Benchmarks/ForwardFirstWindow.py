"""VTK's forward frame of the bunny (1280x720) in a process's first window and
after other first windows: on llvmpipe its cost depends on what was opened
first. Run with /usr/bin/python3 (the build tree not needed):

    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" /usr/bin/python3 \
        Testing/Benchmarks/ForwardFirstWindow.py none|small0|big0|bigms|smallms

none: the bunny's window is the first; small0/big0: a 64x64 / 1280x720
window without multisampling first; smallms/bigms: the same with VTK's
default multisampling. Prints the last 6 of 8 frame times in ms."""
import os
import sys
import time

from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

mode = sys.argv[1] if len(sys.argv) > 1 else "none"
if mode != "none":
    first = vtkRenderWindow()
    first.SetOffScreenRendering(1)
    first.SetSize(*((64, 64) if mode.startswith("small") else (1280, 720)))
    if mode.endswith("0"):
        first.SetMultiSamples(0)
    first.AddRenderer(vtkRenderer())
    first.Render()
    del first
renderer = vtkRenderer()
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(1280, 720)
window.AddRenderer(renderer)
reader = vtkPLYReader()
reader.SetFileName(os.path.join(os.path.dirname(__file__), "..", "Data", "bunny.ply"))
normals = vtkPolyDataNormals()
normals.SetInputConnection(reader.GetOutputPort())
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(normals.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
renderer.AddActor(actor)
renderer.ResetCamera()
times = []
for frame in range(8):
    start = time.time()
    window.Render()
    window.WaitForCompletion()
    times.append((time.time() - start) * 1000.0)
print(mode, " ".join("%.0f" % t for t in times[2:]))
