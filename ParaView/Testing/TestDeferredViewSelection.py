"""Selection in the vtkDeferred plugin's view with every effect on returns
what ParaView's own render view returns (pvbatch, 1 or more MPI ranks):

    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
      mpirun --allow-run-as-root --oversubscribe -np 2 \
      scripts/vtkdeferred-pvbatch ParaView/Testing/TestDeferredViewSelection.py

A contour of the Wavelet is shown in a RenderView and in a DeferredRenderView
of the same size and camera, with DeferredLighting, SSAO, EyeDomeLighting,
Outlines, MotionBlur and AntiAliasing on in the latter. Then, in each view:
SelectSurfaceCells and SelectSurfacePoints over the whole view and over its
left half, and the hover query (ParaView's Hover Points: a point selection of
one pixel) at 12 pixels. The (process, id) sets must be equal and not empty.
The plugin's frame report must not name a stage "Composited Composited".
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtesting  # noqa: E402

from paraview.simple import *

check = pvtesting.check
failures = pvtesting.failures
ranks = pvtesting.ranks()
print("ranks: %d" % ranks)
pvtesting.ensure_plugin(globals())  # loaded at start by the wrapper (PV_PLUGIN_PATH)

W, H = 400, 300
wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])


def make(xml_name):
    view = CreateView(xml_name)
    view.ViewSize = [W, H]
    view.OrientationAxesVisibility = 0
    display = Show(contour, view)
    ColorBy(display, None)
    view.CameraPosition = [40.0, 30.0, 50.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    return view


paraview_view = make("RenderView")
deferred_view = make("DeferredRenderView")
for name in ("DeferredLighting", "SSAO", "EyeDomeLighting", "Outlines", "MotionBlur", "AntiAliasing"):
    deferred_view.SetPropertyWithName(name, 1)
# Both views the same camera, then a few frames each (the effects' histories fill).
deferred_view.CameraPosition = paraview_view.CameraPosition
deferred_view.CameraFocalPoint = paraview_view.CameraFocalPoint
deferred_view.CameraViewUp = paraview_view.CameraViewUp
deferred_view.CameraParallelScale = paraview_view.CameraParallelScale
deferred_view.CameraViewAngle = paraview_view.CameraViewAngle
for _ in range(3):
    Render(paraview_view)
    Render(deferred_view)


def selected(kind, view, rect):
    """The (process, id) pairs a surface selection of `kind` gives in `view`."""
    ClearSelection(contour)
    SetActiveSource(contour)
    SetActiveView(view)
    if kind == "cells":
        SelectSurfaceCells(Rectangle=rect, View=view)
    else:
        SelectSurfacePoints(Rectangle=rect, View=view)
    source = contour.GetSelectionInput(0)
    # ParaView 5.11 appends the selection sources (AppendSelections).
    sources = list(source.Input) if source is not None and source.GetXMLName() == "AppendSelections" \
        else ([source] if source is not None else [])
    pairs = set()
    for one in sources:
        ids = list(one.IDs)
        pairs |= set(zip(ids[0::2], ids[1::2]))
    return pairs


queries = [("cells", "the whole view", [0, 0, W - 1, H - 1]),
           ("points", "the whole view", [0, 0, W - 1, H - 1]),
           ("cells", "the left half", [0, 0, W // 2, H - 1]),
           ("points", "the left half", [0, 0, W // 2, H - 1])]
for kind, where, rect in queries:
    ours = selected(kind, deferred_view, rect)
    theirs = selected(kind, paraview_view, rect)
    print("%s over %s: ParaView's view %d, the deferred view %d" % (kind, where, len(theirs), len(ours)))
    check(ours == theirs and len(theirs) > 50,
          "Select surface %s over %s: the same (process, id) set" % (kind, where))

hovered = 0
differ = 0
for j in range(3):
    for i in range(4):
        x, y = (2 * i + 1) * W // 8, (2 * j + 1) * H // 6
        ours = selected("points", deferred_view, [x, y, x, y])
        theirs = selected("points", paraview_view, [x, y, x, y])
        hovered += 1 if theirs else 0
        differ += 0 if ours == theirs else 1
print("hover query: %d of 12 pixels differ (%d hover a point in ParaView's view)" % (differ, hovered))
check(differ == 0 and hovered >= 3, "the hover query: the same point at 12 pixels")
ClearSelection(contour)

Render(deferred_view)
deferred_view.UpdatePropertyInformation()
text = deferred_view.GetProperty("FrameReport").GetElement(0) or ""
print("frame report after the selections:\n  " + "\n  ".join(text.splitlines()))
check("Composited Composited" not in text, "no stage is named \"Composited Composited ...\"")
check("SSAO: ran" in text, "the frame after the selections runs SSAO again")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
