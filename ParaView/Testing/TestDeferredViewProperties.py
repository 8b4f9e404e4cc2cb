"""The vtkDeferred plugin's view, DeferredRenderView, with every property
switched on and off (pvbatch or pvpython, 1 or more MPI ranks).

    scripts/vtkdeferred-pvbatch ParaView/Testing/TestDeferredViewProperties.py
    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
      mpirun --allow-run-as-root --oversubscribe -np 2 \
      scripts/vtkdeferred-pvbatch ParaView/Testing/TestDeferredViewProperties.py

Finds the plugin loaded at start (the wrapper puts its folder on
PV_PLUGIN_PATH; pvtesting.ensure_plugin loads it otherwise), draws a contour of the Wavelet in a DeferredRenderView,
switches DeferredLighting, SSAO, MotionBlur and AntiAliasing on and off with a
render after each, checks in the root rank's frame report that the stage ran
or was left out as asked (SSAO, anti-aliasing and motion blur run after compositing:
their stages are "Composited ..."), sets each setting and reads it back, checks that
NaN is refused (the value stays, a warning is printed), and saves
screenshots (VTKDEFERRED_TEST_OUTPUT, default build/paraview/Testing/Temporary)
that must not be blank. Bad input: every effect on a view with no data, and
on a 1x1 view (then a full-size frame again).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtesting  # noqa: E402

from paraview.simple import *

check = pvtesting.check
failures = pvtesting.failures
ranks = pvtesting.ranks()
print("ranks: %d" % ranks)

here = os.path.dirname(os.path.abspath(__file__))
out_dir = os.environ.get("VTKDEFERRED_TEST_OUTPUT") or os.path.join(
    here, "..", "..", "build", "paraview", "Testing", "Temporary")
out_dir = os.path.abspath(out_dir)
os.makedirs(out_dir, exist_ok=True)

# --- the plugin ---------------------------------------------------------------
pvtesting.ensure_plugin(globals())  # loaded at start by the wrapper (PV_PLUGIN_PATH)

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
view = CreateView("DeferredRenderView")
check(view is not None and view.GetXMLName() == "DeferredRenderView", "CreateView('DeferredRenderView')")
view.ViewSize = [400, 300]
view.OrientationAxesVisibility = 0
display = Show(contour, view)
ColorBy(display, None)  # solid white: the light and the occlusion show best
ResetCamera(view)
view.CameraPosition = [40.0, 30.0, 50.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
ResetCamera(view)


def report():
    """The root rank's frame report after the last render, as {stage: line}."""
    view.UpdatePropertyInformation()
    text = view.GetProperty("FrameReport").GetElement(0) or ""
    lines = {}
    for line in text.splitlines():
        name, _, rest = line.partition(": ")
        lines[name] = rest
    return lines


def info(name):
    view.UpdatePropertyInformation()
    return view.GetProperty(name + "Info").GetElement(0)


def render(turn=0.0):
    if turn:
        view.GetActiveCamera().Azimuth(turn)
    Render(view)
    return report()


def blank(path):
    """True when the image has (almost) a single colour."""
    pixels = pvtesting.load_png(path)
    h, w, _ = pixels.shape
    background = pixels[0, 0]
    differing = (abs(pixels - background).max(axis=2) > 8).sum()
    print("%s: %dx%d, %d pixels (%.1f %%) differ from the background" %
          (os.path.basename(path), w, h, differing, 100.0 * differing / (w * h)))
    return differing < 0.01 * w * h


def screenshot(name):
    path = os.path.join(out_dir, "%s-np%d.png" % (name, ranks))
    SaveScreenshot(path, view, ImageResolution=[400, 300])
    check(os.path.exists(path) and not blank(path), "%s is not blank" % path)
    return path


# --- defaults -----------------------------------------------------------------
stages = render()
print("first frame:\n  " + "\n  ".join("%s: %s" % kv for kv in stages.items()))
check(view.DeferredLighting == 1 and view.SSAO == 0 and view.MotionBlur == 0 and view.AntiAliasing == 0,
      "defaults: DeferredLighting 1, SSAO 0, MotionBlur 0, AntiAliasing 0")
check(stages.get("G-buffer") == "ran" and stages.get("Deferred lighting") == "ran",
      "default frame: G-buffer and deferred lighting ran (%s)" % stages.get("Deferred lighting"))
screenshot("DeferredRenderView-lighting")

# --- every switch on and off, a render after each -----------------------------
# (property, report stage, turn the camera so that the frame has motion)
switches = [
    ("SSAO", "Composited SSAO", 0.0),
    ("MotionBlur", "Composited Motion blur", 5.0),
    ("AntiAliasing", "Composited Anti-aliasing", 0.0),
    ("DeferredLighting", "Deferred lighting", 0.0),
]
for prop, stage, turn in switches:
    default = view.GetPropertyValue(prop)
    for value in (1 - default, default):
        view.SetPropertyWithName(prop, value)
        stages = render(turn)
        ran = stages.get(stage) == "ran"
        check(ran == bool(value), "%s=%d: %s %s (%s)" %
              (prop, value, stage, "ran" if ran else "left out", stages.get(stage)))

# SSAO over forward lighting, and every effect at once.
view.DeferredLighting = 0
view.SSAO = 1
stages = render()
check(stages.get("Composited SSAO") == "ran" and stages.get("Deferred lighting") != "ran",
      "SSAO over forward lighting: SSAO ran, deferred lighting left out")
view.DeferredLighting = 1
view.MotionBlur = 1
view.AntiAliasing = 1
for i in range(3):
    stages = render(3.0)
check(all(stages.get(s) == "ran" for s in ("Composited SSAO", "Deferred lighting", "Composited Motion blur", "Composited Anti-aliasing")),
      "every effect on: SSAO, deferred lighting, motion blur and anti-aliasing ran")
view.MotionBlur = 0
view.AntiAliasing = 0
stages = render()
screenshot("DeferredRenderView-ssao")
view.SSAO = 0

# --- settings: set, read back, NaN refused ------------------------------------
settings = [("SSAORadius", 0.1), ("SSAOIntensity", 2.0), ("MotionBlurShutter", 0.25)]
for prop, value in settings:
    view.SetPropertyWithName(prop, value)
    render()
    check(abs(info(prop) - value) < 1e-12, "%s=%g reaches the pipeline (%g)" % (prop, value, info(prop)))
    print("setting %s to NaN (a warning follows):" % prop)
    sys.stdout.flush()
    view.SetPropertyWithName(prop, float("nan"))
    render()
    kept = info(prop)
    check(not math.isnan(kept) and abs(kept - value) < 1e-12, "%s=NaN refused, stays %g" % (prop, kept))
    view.SetPropertyWithName(prop, value)  # the proxy's own value back to a number
view.MotionBlurSamples = 8
render()
check(info("MotionBlurSamples") == 8, "MotionBlurSamples=8 reaches the pipeline (%d)" % info("MotionBlurSamples"))

# Back to the defaults, one more frame.
for prop, value in [("SSAORadius", 0.05), ("SSAOIntensity", 1.0), ("MotionBlurShutter", 0.5),
                    ("MotionBlurSamples", 16)]:
    view.SetPropertyWithName(prop, value)
render()
screenshot("DeferredRenderView-final")

# --- bad input: every effect on a view with no data, and on a 1x1 view ---------
empty = CreateView("DeferredRenderView")
empty.ViewSize = [120, 90]
empty.SSAO = 1
empty.MotionBlur = 1
empty.AntiAliasing = 1
for turn in (0.0, 3.0):
    empty.GetActiveCamera().Azimuth(turn)
    Render(empty)
empty.UpdatePropertyInformation()
empty_report = empty.GetProperty("FrameReport").GetElement(0) or ""
check("Composited SSAO: " in empty_report,
      "every effect on a view with no data renders and reports (SSAO: %s)" %
      [l for l in empty_report.splitlines() if l.startswith("Composited SSAO")])
Delete(empty)
del empty
view.SSAO = 1
view.MotionBlur = 1
view.AntiAliasing = 1
view.ViewSize = [1, 1]
for turn in (0.0, 3.0):
    render(turn)
view.ViewSize = [400, 300]
stages = render()
check(stages.get("Composited SSAO") == "ran", "after a 1x1 view, a full-size frame has SSAO again (%s)" %
      stages.get("Composited SSAO"))
view.SSAO = 0
view.MotionBlur = 0
view.AntiAliasing = 0

if failures:
    print("TestDeferredViewProperties: %d FAILED (np %d)" % (len(failures), ranks))
    sys.exit(1)
print("TestDeferredViewProperties: OK (np %d)" % ranks)
