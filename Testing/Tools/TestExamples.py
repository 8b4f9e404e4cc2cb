"""The example programs run and write their pictures.

Each C++ example (QuickStart, Turntable, ManyLights, DepthCues, PointsAndLines,
CustomStage) and
each Python one (quick_start.py, depth_cues.py) runs on the repository's data and
writes a PNG of the expected size that is not blank (more than 100 distinct colours);
SceneRegressionTest is its own ctest (it compares with a baseline).

  python3 TestExamples.py BIN_DIR DATA_DIR EXAMPLES_DIR WORK_DIR [--without-python]

--without-python (a VTK without Python wrapping, such as the 9.7 prefix):
the Python examples are left out, and the output says so.
"""
import os
import subprocess
import sys

from png_pixels import read_png

bin_dir, data, examples, work = sys.argv[1:5]
with_python = "--without-python" not in sys.argv[5:]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def png(path):
    """(width, height, distinct RGB colours in a sample) of an 8-bit RGB(A) PNG, or None."""
    image = read_png(path)
    if not image:
        return None
    width, height, channels, rows = image
    colours = set()
    for line in rows:
        for x in range(0, width * channels, channels * 7):  # a sample of the pixels
            colours.add(bytes(line[x:x + 3]))
    return width, height, len(colours)


def run(what, command, outputs, size):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    check(result.returncode == 0, "%s runs (exit %d)" % (what, result.returncode))
    for out in outputs:
        info = png(out)
        check(info is not None and info[:2] == size and info[2] > 100,
              "%s writes %s, %s, not blank (%s)" % (what, os.path.basename(out), size, info))


exe = lambda name: os.path.join(bin_dir, name)
run("QuickStart", [exe("vtkDeferredQuickStart"), os.path.join(data, "bunny.ply"),
                   os.path.join(work, "quick_start.png")], [os.path.join(work, "quick_start.png")],
    (400, 300))
if with_python:
    run("quick_start.py", [sys.executable, os.path.join(examples, "Python", "quick_start.py"),
                           os.path.join(data, "bunny.ply"), os.path.join(work, "quick_start_py.png")],
        [os.path.join(work, "quick_start_py.png")], (400, 300))
    run("depth_cues.py", [sys.executable, os.path.join(examples, "Python", "depth_cues.py"),
                          data, os.path.join(work, "depth_cues_py.png")],
        [os.path.join(work, "depth_cues_py.png")], (800, 300))
else:
    print("left out: quick_start.py and depth_cues.py (this VTK has no Python wrapping)")
run("Turntable", [exe("vtkDeferredTurntable"), os.path.join(data, "gears.stl"),
                  os.path.join(work, "turntable"), "3"],
    [os.path.join(work, "turntable_%04d.png" % k) for k in range(3)], (400, 300))
run("ManyLights", [exe("vtkDeferredManyLights"), os.path.join(data, "bunny.ply"),
                   os.path.join(work, "many_lights.png"), "256"],
    [os.path.join(work, "many_lights.png")], (400, 300))
run("DepthCues", [exe("vtkDeferredDepthCues"), data, os.path.join(work, "depth_cues.png")],
    [os.path.join(work, "depth_cues.png")], (800, 600))
run("PointsAndLines", [exe("vtkDeferredPointsAndLines"), data,
                       os.path.join(work, "points_and_lines.png")],
    [os.path.join(work, "points_and_lines.png")], (800, 600))
run("CustomStage", [exe("vtkDeferredCustomStage"), os.path.join(data, "gears.stl"),
                    os.path.join(work, "custom_stage.png")],
    [os.path.join(work, "custom_stage.png")], (400, 300))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
