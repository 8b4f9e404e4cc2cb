"""What a frame of DeferredRenderView costs in pvbatch, split into per-rank
rendering, IceT compositing and the effects after compositing.

    xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
      mpirun --allow-run-as-root --oversubscribe -np N \
      scripts/vtkdeferred-pvbatch ParaView/Testing/BenchmarkParaView.py OUT.csv \
      [--size 1280x720] [--frames 10] [--warmup 3] [--scenes contour volume]
      [--configs plain lighting ...] [--pictures DIR]
    /usr/bin/python3 ParaView/Testing/BenchmarkParaView.py --summary NP1.csv NP2.csv

Scenes: "contour", the Wavelet over [-E,E]^3 (E = --contour-extent, 128)
contoured at 100, 120, ..., 220 (5.5 million triangles at E = 128; the count
is printed), solid colour; "volume", the Wavelet over [-V,V]^3
(V = --volume-extent, 64) drawn as a volume, coloured by RTData.
Configurations: ParaView's RenderView ("plain"), DeferredRenderView with
deferred lighting only, + SSAO, + motion blur, + both. Every configuration
turns the camera 1 degree a frame (azimuth), so motion blur runs on every
frame and the others draw the same frames; --warmup frames first, then the
median over --frames frames (one view at a time; the per-frame wall times
are printed, and wall_min kept, since other load on the machine shows).

Columns (milliseconds, medians over the frames):
- wall: Render() on the root, as the script sees it (wall_min: the fastest).
- still_render: ParaView's "Still Render" on the root (its timer log).
- rank_render / rank_render_max: IceT's ICET_RENDER_TIME, the per-rank pass
  (the pipeline: G-buffer and deferred lighting), on the root / the slowest
  rank; with 1 rank ParaView does not composite and logs no IceT times (empty).
- composite: ICET_COMPOSITE_TIME on the root (compressing, blending and
  collecting the ranks' colour and depth).
- after_composite: still_render - rank_render - composite: reading back and
  pushing the composited image, the image-processing pass (SSAO, motion blur),
  FXAA and the annotation layers.
- effects: the post-composite effects, from differences: after_composite of
  the configuration minus that of "lighting" (several ranks), or wall minus
  "lighting"'s wall (1 rank: the per-rank pass is the same in both, since
  SSAO and motion blur run after it).
A DeferredRenderView row is kept only if the view's frame report says its
effects ran on the timed frames (SSAO, motion blur: "ran", on the ranks or
after compositing); a row whose effect was left out (the report's reason
is printed) would time a frame without it, and is dropped.
--summary prints the tables again from CSV files and adds, per scene, the
plain view's compositing by difference (wall at N ranks minus at 1 rank, and
wall minus the slowest rank's render) beside IceT's own composite time.
About 3.5 minutes at 1 rank and 2.5 at 2 ranks on 2 cores (llvmpipe).
"""
import argparse
import csv
import math
import os
import re
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtesting  # noqa: E402

CONFIGS = [
    # (name, view type, properties)
    ("plain", "RenderView", {}),
    ("lighting", "DeferredRenderView", {}),
    ("ssao", "DeferredRenderView", {"SSAO": 1}),
    ("motionblur", "DeferredRenderView", {"MotionBlur": 1}),
    ("ssao+motionblur", "DeferredRenderView", {"SSAO": 1, "MotionBlur": 1}),
]
COLUMNS = ["ranks", "scene", "config", "width", "height", "cells", "frames", "wall",
           "wall_min", "still_render", "rank_render", "rank_render_max", "composite",
           "after_composite", "effects"]


def fmt(value):
    try:
        value = float(value)
    except (TypeError, ValueError):
        return "-"
    return "-" if math.isnan(value) else "%.1f" % value


def table(rows):
    """Markdown table of rows (dicts with COLUMNS), one per scene and config."""
    lines = ["| ranks | scene | configuration | wall ms | Still Render ms | per-rank render ms "
             "(root / max) | IceT composite ms | after composite ms | effects ms |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        rank = fmt(r["rank_render"])
        if rank != "-":
            rank += " / " + fmt(r["rank_render_max"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["ranks"], r["scene"], r["config"], fmt(r["wall"]), fmt(r["still_render"]), rank,
            fmt(r["composite"]), fmt(r["after_composite"]), fmt(r["effects"])))
    return "\n".join(lines)


def summary(paths):
    rows = []
    for path in paths:
        with open(path) as f:
            rows.extend(csv.DictReader(f))
    print(table(rows))
    plain = {(r["scene"], int(r["ranks"])): r for r in rows if r["config"] == "plain"}
    for (scene, ranks), r in sorted(plain.items()):
        if ranks > 1 and (scene, 1) in plain:
            print("%s, plain: np%d - np1 wall %+.1f ms (the per-rank share shrinks too); np%d wall - "
                  "slowest rank's render %.1f ms (compositing and the rest); IceT's own "
                  "composite time %.1f ms" % (
                      scene, ranks, float(r["wall"]) - float(plain[(scene, 1)]["wall"]), ranks,
                      float(r["wall"]) - float(r["rank_render_max"]), float(r["composite"])))
    return 0


if __name__ == "__main__" and "--summary" in sys.argv:
    sys.exit(summary([a for a in sys.argv[1:] if a != "--summary"]))

from paraview.simple import *  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.benchmark import logbase  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("out_csv")
parser.add_argument("--size", default="1280x720")
parser.add_argument("--frames", type=int, default=10)
parser.add_argument("--warmup", type=int, default=3)
parser.add_argument("--scenes", nargs="*", default=["contour", "volume"])
parser.add_argument("--configs", nargs="*", default=[c[0] for c in CONFIGS],
                    help="which configurations, in this order")
parser.add_argument("--contour-extent", type=int, default=128)
parser.add_argument("--volume-extent", type=int, default=64)
parser.add_argument("--pictures", metavar="DIR",
                    help="save each view's last frame as DIR/<scene>-<config>-np<N>.png")
args = parser.parse_args()
width, height = (int(v) for v in args.size.split("x"))
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

pvtesting.ensure_plugin(globals())  # loaded at start by the wrapper (PV_PLUGIN_PATH)
logbase.maximize_logs()
timer_log = servermanager.ProxyManager().NewProxy("misc", "TimerLog")


def ranks_logs():
    """Per rank: the Still Render blocks since the last reset, each a dict of
    seconds (Still Render and the IceT times logged inside it)."""
    logbase.get_logs()
    per_rank = {}
    for log in logbase.logs:
        blocks = []
        for line in log.lines:
            match = re.match(r"^(\s*)([^,]+),\s+([-+0-9.eE]+) seconds", line)
            if not match:
                continue
            indent, name, seconds = match.group(1), match.group(2).strip(), float(match.group(3))
            if not indent:
                blocks.append({"Still Render": seconds} if name == "Still Render" else None)
            elif blocks and blocks[-1] is not None and name.startswith("ICET_"):
                blocks[-1][name] = blocks[-1].get(name, 0.0) + seconds
        per_rank[log.rank] = [b for b in blocks if b is not None]
    return per_rank


def median_ms(values):
    values = [v for v in values if v is not None]
    return 1000.0 * statistics.median(values) if values else float("nan")


def make_source(scene):
    if scene == "contour":
        e = args.contour_extent
        wavelet = Wavelet(WholeExtent=[-e, e, -e, e, -e, e])
        source = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"],
                         Isosurfaces=[100.0, 120.0, 140.0, 160.0, 180.0, 200.0, 220.0])
    elif scene == "volume":
        e = args.volume_extent
        source = Wavelet(WholeExtent=[-e, e, -e, e, -e, e])
    else:
        raise SystemExit("BenchmarkParaView: unknown scene " + scene)
    t0 = time.perf_counter()
    source.UpdatePipeline()
    info = source.GetDataInformation()
    cells = info.GetNumberOfCells() if scene == "contour" else info.GetNumberOfPoints()
    print("%s: %d %s, made in %.1f s (%d ranks)" % (
        scene, cells, "triangles" if scene == "contour" else "voxels",
        time.perf_counter() - t0, ranks), flush=True)
    return source, cells


def make_view(source, scene, view_type, settings):
    view = CreateView(view_type)
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.Background = [0.32, 0.34, 0.43]
    display = Show(source, view)
    if scene == "volume":
        display.SetRepresentationType("Volume")
        ColorBy(display, ("POINTS", "RTData"))
    else:
        ColorBy(display, None)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraPosition = [40.0, 30.0, 50.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    for key, value in settings.items():
        view.SetPropertyWithName(key, value)
    return view, display


def timed_frame(view):
    """Turn the camera 1 degree, render; the wall time on the root and, per
    rank, the frame's Still Render block of the timer log."""
    view.GetActiveCamera().Azimuth(1.0)
    timer_log.InvokeCommand("ResetLog")
    t0 = time.perf_counter()
    Render(view)
    wall = time.perf_counter() - t0
    blocks = {rank: (found[-1] if found else {}) for rank, found in ranks_logs().items()}
    return wall, blocks


def load_average():
    try:
        with open("/proc/loadavg") as f:
            return f.read().split()[0]
    except OSError:
        return "?"


def effects_left_out(view, settings):
    """The frame report's lines of the configured effects that did not run
    in the last frame ([] when every one ran)."""
    view.UpdatePropertyInformation()
    report = view.GetProperty("FrameReport").GetElement(0) or ""
    left_out = []
    for key, label in (("SSAO", "SSAO"), ("MotionBlur", "Motion blur")):
        if not settings.get(key):
            continue
        lines = [line.strip() for line in report.splitlines()
                 if re.match(r"^\s*(Composited )?%s:" % re.escape(label), line)]
        if not any(line.endswith(": ran") or ": ran " in line for line in lines):
            left_out.extend(lines or ["%s: not in the frame report" % label])
    return left_out


def measure(scene, name, view, display, frames, cells, left_out=()):
    """The row of one configuration from its timed frames [(wall, {rank:
    Still Render block})], unless an effect it times was left out; deletes
    the view."""
    if args.pictures:
        pvtesting.capture_window(view, os.path.join(args.pictures, "%s-%s-np%d.png" % (scene, name, ranks)))
    walls = [wall for wall, _ in frames]
    root = [blocks.get(0, {}) for _, blocks in frames]
    ranks_seen = sorted({rank for _, blocks in frames for rank in blocks})

    def root_median(key):
        return median_ms([b.get(key) for b in root])

    still = root_median("Still Render")
    rank_render = root_median("ICET_RENDER_TIME")
    rank_render_max = max((median_ms([blocks.get(rank, {}).get("ICET_RENDER_TIME")
                                      for _, blocks in frames]) for rank in ranks_seen),
                          default=float("nan"))
    composite = root_median("ICET_COMPOSITE_TIME")
    after = median_ms([b["Still Render"] - b["ICET_RENDER_TIME"] - b["ICET_COMPOSITE_TIME"]
                       for b in root if "ICET_RENDER_TIME" in b and "ICET_COMPOSITE_TIME" in b
                       and "Still Render" in b])
    if left_out:
        print("%s %s: dropped, the frame report says %s" % (scene, name, "; ".join(left_out)),
              flush=True)
        Delete(display)
        Delete(view)
        return
    row = {"ranks": ranks, "scene": scene, "config": name, "width": width, "height": height,
           "cells": cells, "frames": len(walls), "wall": median_ms(walls),
           "wall_min": 1000.0 * min(walls), "still_render": still, "rank_render": rank_render,
           "rank_render_max": rank_render_max, "composite": composite,
           "after_composite": after, "effects": float("nan")}
    rows.append(row)
    print("%s %s: wall %.1f ms (min %.1f), Still Render %.1f ms, per-rank render %s ms, "
          "composite %s ms, after composite %s ms" % (
              scene, name, row["wall"], row["wall_min"], still, fmt(rank_render),
              fmt(composite), fmt(after)), flush=True)
    Delete(display)
    Delete(view)


rows = []
t_start = time.perf_counter()
print("BenchmarkParaView: %d ranks, %dx%d, load average %s" % (ranks, width, height, load_average()),
      flush=True)
for scene in args.scenes:
    source, cells = make_source(scene)
    # A view that is not measured first: the process's first view of a scene
    # ran 1.4x (once 9x) slower than the same view made afterwards.
    view, display = make_view(source, scene, "RenderView", {})
    for _ in range(1 + args.warmup):
        view.GetActiveCamera().Azimuth(1.0)
        Render(view)
    Delete(display)
    Delete(view)
    for name, view_type, settings in sorted(
            (c for c in CONFIGS if c[0] in args.configs), key=lambda c: args.configs.index(c[0])):
        # One view at a time: several big windows in one process slow
        # llvmpipe down (5 contour views open together: 4-5 s a frame
        # instead of 1.6 s).
        view, display = make_view(source, scene, view_type, settings)
        t0 = time.perf_counter()
        Render(view)  # the first frame: geometry delivery, shaders
        first = time.perf_counter() - t0
        for _ in range(args.warmup):
            view.GetActiveCamera().Azimuth(1.0)
            Render(view)
        frames = [timed_frame(view) for _ in range(args.frames)]
        print("%s %s: first frame %.2f s, frames (ms): %s" % (
            scene, name, first, " ".join("%.0f" % (1000 * w) for w, _ in frames)), flush=True)
        left_out = effects_left_out(view, settings) if view_type == "DeferredRenderView" else []
        measure(scene, name, view, display, frames, cells, left_out)
    Delete(source)

# The effects after compositing, from differences against "lighting".
for row in rows:
    base = [r for r in rows if r["scene"] == row["scene"] and r["config"] == "lighting"]
    if not base or row["config"] in ("plain", "lighting"):
        continue
    base = base[0]
    if ranks > 1 and not math.isnan(row["after_composite"]):
        row["effects"] = row["after_composite"] - base["after_composite"]
    else:
        row["effects"] = row["wall"] - base["wall"]

out_csv = os.path.abspath(args.out_csv)
os.makedirs(os.path.dirname(out_csv), exist_ok=True)
with open(out_csv, "w", newline="") as f:
    writer = csv.DictWriter(f, fieldnames=COLUMNS)
    writer.writeheader()
    for row in rows:
        writer.writerow({k: ("%.3f" % v if isinstance(v, float) else v) for k, v in row.items()})
print(table(rows))
print("BenchmarkParaView: %d ranks, %dx%d, %.0f s, load average %s, wrote %s" % (
    ranks, width, height, time.perf_counter() - t_start, load_average(), out_csv))
