"""Pictures of every effect of DeferredRenderView, and of ParaView's own
render view with and without its ambient occlusion, for one rank count:
run at 1, 2 and 4 ranks, then compare with ComparePartitions.py.

    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
      mpirun --allow-run-as-root --oversubscribe -np 2 \
      scripts/vtkdeferred-pvbatch ParaView/Testing/RenderPartitioned.py OUT_DIR [scene ...]

Scenes: "contour" (the Wavelet's contour at 157, split by extent over the
ranks) and "bunny" (Testing/Data/bunny.ply, read on rank 0 and redistributed
over the ranks by RedistributeDataSet). Each picture is 400x300, taken from
the root rank's window after the render (no re-render: a re-render of an
unchanged camera is a still frame, without motion blur). Files:
OUT_DIR/<scene>-<config>-np<N>.png.
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtesting  # noqa: E402

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
out_dir = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
os.makedirs(out_dir, exist_ok=True)
scenes = sys.argv[2:] or ["contour", "bunny"]
here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "..", "Testing", "Data")

pvtesting.ensure_plugin(globals())  # loaded at start by the wrapper (PV_PLUGIN_PATH)


def source_of(scene):
    if scene == "contour":
        wavelet = Wavelet()
        return Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
    if scene == "bunny":
        reader = PLYReader(FileNames=[os.path.join(data, "bunny.ply")])
        return RedistributeDataSet(Input=reader)
    raise SystemExit("unknown scene " + scene)


def place_camera(view, scene):
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    if scene == "contour":
        view.CameraPosition = [40.0, 30.0, 50.0]
    else:
        view.CameraPosition = [0.1, 0.25, 0.5]
    ResetCamera(view)


capture = pvtesting.capture_window


# (name, view type, settings, frames, degrees the camera turns each frame)
configs = [
    ("paraview", "RenderView", {}, 1, 0.0),
    ("paraview-ao", "RenderView", {"UseAmbientOcclusion": 1}, 1, 0.0),
    ("lighting", "DeferredRenderView", {}, 1, 0.0),
    ("ssao", "DeferredRenderView", {"SSAO": 1}, 1, 0.0),
    ("edl", "DeferredRenderView", {"EyeDomeLighting": 1}, 1, 0.0),
    ("outlines", "DeferredRenderView", {"Outlines": 1}, 1, 0.0),
    ("motionblur", "DeferredRenderView", {"MotionBlur": 1}, 2, 4.0),
    ("antialiasing", "DeferredRenderView", {"AntiAliasing": 1}, 16, 0.0),
    ("all", "DeferredRenderView", {"SSAO": 1, "MotionBlur": 1, "AntiAliasing": 1}, 3, 2.0),
]

for scene in scenes:
    source = source_of(scene)
    for name, view_type, settings, frames, turn in configs:
        view = CreateView(view_type)
        view.ViewSize = [400, 300]
        view.OrientationAxesVisibility = 0
        view.Background = [0.32, 0.34, 0.43]
        display = Show(source, view)
        display.ColorArrayName = ["POINTS", ""]  # solid colour
        place_camera(view, scene)
        for key, value in settings.items():
            view.SetPropertyWithName(key, value)
        for frame in range(frames):
            if turn and frame > 0:
                view.GetActiveCamera().Azimuth(turn)
            Render(view)
        path = os.path.join(out_dir, "%s-%s-np%d.png" % (scene, name, ranks))
        capture(view, path)
        print("wrote " + path)
        Delete(view)
        del view
    Delete(source)
print("RenderPartitioned: done (np %d)" % ranks)
