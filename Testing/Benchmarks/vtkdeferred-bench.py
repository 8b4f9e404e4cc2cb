#!/usr/bin/python3
"""vtkdeferred-bench: one report of error against run time for every effect.

  vtkdeferred-bench all --out DIR [--quick]   run the reports, then write DIR/report.md
  vtkdeferred-bench collect --out DIR         write DIR/report.md from results already in DIR
  vtkdeferred-bench windows --out DIR [--quick] [--rounds R] [--systems GLX,OSMesa,EGL]
                                              the real scenes through each window system

`all` runs, each into its part of DIR (the layout of Testing/Benchmarks/Results):
BenchmarkLighting (DIR/), ReportSSAO (DIR/ssao), ReportMotionBlur
(DIR/motion_blur), ReportAntiAliasing (DIR/anti_aliasing),
ReportEyeDomeLighting (DIR/eye_dome_lighting) and
BenchmarkRealScenes (DIR/real_scenes), under xvfb-run when there is no
display. `--quick` runs small versions (small sizes, few frames, few
scenes) for trying a change: minutes, not the hour of the full report.
report.md gives, for each effect, its error against run time next to VTK's
own passes (the tables of the CSVs, the plots), and the machine it ran on
(CPU, VTK, window, GL renderer). Exit 2 on bad arguments, 1 when a report fails.

`windows` runs BenchmarkRealScenes once per window system VTK can draw in
here: GLX (under xvfb-run when there is no display), OSMesa and EGL
(VTK_DEFAULT_OPENGL_WINDOW, VTK 9.4 and later), one process each, the
systems in a shuffled order each round (R rounds, 3 by default); a system
VTK does not give when asked (VTK 9.1 knows only GLX) is left out with a
line. DIR/window_systems.csv holds every round's medians, and
DIR/window_systems.md the median frame time of each scene and configuration
per system, with its spread over the rounds and the ratio to GLX.

With VTK_DEFAULT_OPENGL_WINDOW naming an offscreen window (OSMesa, EGL) the
reports run without Xvfb.
"""
import csv
import datetime
import os
import platform
import random
import shutil
import statistics
import subprocess
import sys
import time

BIN = os.path.dirname(os.path.realpath(__file__))


def fail(message):
    sys.stderr.write("vtkdeferred-bench: %s\n" % message)
    sys.exit(2)


HEADLESS_WINDOWS = ("vtkOSOpenGLRenderWindow", "vtkEGLRenderWindow")


def display_prefix(env=None):
    env = os.environ if env is None else env
    if (env.get("DISPLAY") or env.get("VTK_DEFAULT_OPENGL_WINDOW") in HEADLESS_WINDOWS or
            not shutil.which("xvfb-run")):
        return []
    return ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24 -noreset"]


def window_info(env=None):
    """BenchmarkWindowInfo's line: VTK, window class, OpenGL, renderer (or None)."""
    program = os.path.join(BIN, "BenchmarkWindowInfo")
    try:
        result = subprocess.run(display_prefix(env) + [program], capture_output=True, text=True,
                                timeout=120, env=env)
    except (OSError, subprocess.SubprocessError):
        return None
    lines = [l for l in result.stdout.splitlines() if l.startswith("VTK ")]
    return lines[-1] if result.returncode == 0 and lines else None


def reports(out, quick):
    """(name, command, part of DIR) of each report."""
    size = ["--size", "320", "180"] if quick else []
    return [
        ("lighting", ["BenchmarkLighting", "--out", out] + size +
         (["--frames", "2", "--rounds", "1", "--forward-lights", "1,8", "--deferred-lights",
           "1,64,512", "--objects", "10,100"] if quick else ["--frames", "10", "--rounds", "2"])),
        ("ssao", ["ReportSSAO", "--out", os.path.join(out, "ssao")] + size +
         (["--frames", "2", "--rounds", "1", "--rays", "64", "--scenes", "spheres"] if quick
          else ["--frames", "10", "--rounds", "3", "--rays", "512"])),
        ("motion blur", ["ReportMotionBlur", "--out", os.path.join(out, "motion_blur")] + size +
         (["--frames", "2", "--rounds", "1", "--subframes", "32", "--quick", "--scenes",
           "fast_object,turning_model"] if quick else [])),
        ("anti-aliasing", ["ReportAntiAliasing", "--out", os.path.join(out, "anti_aliasing")] +
         size + (["--frames", "2", "--rounds", "1", "--scenes", "still_gears,moving_object"]
                 if quick else [])),
        ("eye-dome lighting", ["ReportEyeDomeLighting", "--out",
                               os.path.join(out, "eye_dome_lighting")] + size +
         (["--frames", "2", "--rounds", "1", "--scenes", "bunny_points,can_edges"] if quick
          else [])),
        ("real scenes", ["BenchmarkRealScenes", "--out", os.path.join(out, "real_scenes")] + size +
         (["--frames", "2", "--rounds", "1"] if quick else [])),
    ]


def run_all(out, quick):
    os.makedirs(out, exist_ok=True)
    seconds = {}
    for name, command, in reports(out, quick):
        program = os.path.join(BIN, command[0])
        if not os.path.exists(program):
            fail("%s not found next to this script (%s)" % (command[0], BIN))
        os.makedirs(command[command.index("--out") + 1], exist_ok=True)
        started = time.time()
        log = os.path.join(out, command[0] + ".log")
        with open(log, "w") as f:
            result = subprocess.run(display_prefix() + [program] + command[1:], stdout=f,
                                    stderr=subprocess.STDOUT)
        seconds[name] = time.time() - started
        print("%s: %.0f s (%s)" % (name, seconds[name], " ".join(command)))
        if result.returncode != 0:
            sys.stderr.write("vtkdeferred-bench: %s failed (exit %d), see %s\n" %
                             (command[0], result.returncode, log))
            sys.exit(1)
    return seconds


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    renderer = window_info() or "unknown"
    return "%s, %d cores; OpenGL: %s" % (cpu, os.cpu_count() or 0, renderer)


WINDOW_SYSTEMS = (("GLX", "vtkXOpenGLRenderWindow"), ("OSMesa", "vtkOSOpenGLRenderWindow"),
                  ("EGL", "vtkEGLRenderWindow"))


def run_windows(out, quick, rounds, wanted):
    """BenchmarkRealScenes through each window system; see the module's doc."""
    program = os.path.join(BIN, "BenchmarkRealScenes")
    if not os.path.exists(program):
        fail("BenchmarkRealScenes not found next to this script (%s)" % BIN)
    os.makedirs(out, exist_ok=True)
    systems, notes = [], []
    for name, window in WINDOW_SYSTEMS:
        if name not in wanted:
            continue
        env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW=window)
        if window in HEADLESS_WINDOWS:
            env.pop("DISPLAY", None)
        info = window_info(env)
        if not info or window not in info:
            notes.append("%s left out: asked for %s, VTK gave %s" % (name, window, info or "nothing"))
            print(notes[-1])
            continue
        systems.append((name, env, info))
    if not systems:
        fail("no window system to run")
    size = ["--size", "320", "180", "--frames", "2"] if quick else ["--size", "640", "360",
                                                                    "--frames", "5"]
    rows = []
    order = random.Random(7)
    for r in range(rounds):
        turn = list(systems)
        order.shuffle(turn)
        for name, env, _ in turn:
            part = os.path.join(out, "runs", "%s-%d" % (name, r))
            os.makedirs(part, exist_ok=True)
            started = time.time()
            with open(os.path.join(part, "log.txt"), "w") as f:
                result = subprocess.run(display_prefix(env) + [program, "--rounds", "1", "--out", part]
                                        + size, stdout=f, stderr=subprocess.STDOUT, env=env)
            print("round %d, %s: %.0f s" % (r + 1, name, time.time() - started))
            if result.returncode != 0:
                fail("BenchmarkRealScenes through %s failed (exit %d), see %s" %
                     (name, result.returncode, part))
            for row in csv.DictReader(open(os.path.join(part, "benchmark_real_scenes.csv"))):
                rows.append((r, name, row["scene"], row["configuration"], float(row["median_ms"])))
    with open(os.path.join(out, "window_systems.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["round", "window_system", "scene", "configuration", "median_ms"])
        writer.writerows(rows)
    write_windows_table(out, rows, [s[0] for s in systems], [s[2] for s in systems], notes,
                        " ".join(size), rounds)


def write_windows_table(out, rows, names, infos, notes, size, rounds):
    keys = []
    for _, _, scene, configuration, _ in rows:
        if (scene, configuration) not in keys:
            keys.append((scene, configuration))
    times = {}
    for r, name, scene, configuration, ms in rows:
        times.setdefault((scene, configuration, name), {})[r] = ms
    header = ["scene", "configuration"]
    for name in names:
        header.append("%s ms (min–max)" % name)
        if name != names[0]:
            header.append("%s / %s (min–max)" % (name, names[0]))
    body = []
    for scene, configuration in keys:
        line = [scene, configuration]
        base = times.get((scene, configuration, names[0]), {})
        for name in names:
            t = times.get((scene, configuration, name), {})
            values = list(t.values())
            line.append("%.1f (%.1f–%.1f)" % (statistics.median(values), min(values), max(values))
                        if values else "-")
            if name != names[0]:
                ratios = [t[r] / base[r] for r in t if r in base and base[r] > 0]
                line.append("%.2f (%.2f–%.2f)" % (statistics.median(ratios), min(ratios),
                                                   max(ratios)) if ratios else "-")
        body.append(line)
    text = ["# Window systems: the real scenes through each\n",
            "Written %s by `vtkdeferred-bench windows` (BenchmarkRealScenes %s, %d rounds, the "
            "systems in a shuffled order each round, one process each; medians of each round's "
            "median frame, min–max over the rounds; ratios per round against %s)." %
            (datetime.date.today().isoformat(), size, rounds, names[0]), ""]
    text += ["- %s: %s" % (n, i) for n, i in zip(names, infos)]
    text += ["- %s" % n for n in notes]
    text += ["", table(header, body), ""]
    with open(os.path.join(out, "window_systems.md"), "w") as f:
        f.write("\n".join(text))
    print(os.path.join(out, "window_systems.md"))


def rows(path):
    try:
        with open(path) as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def table(header, body):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in body]
    return "\n".join(lines)


def best(rows_, key):
    """The row of least RMSE per key value."""
    chosen = {}
    for row in rows_:
        k = key(row)
        if k not in chosen or float(row["rmse"]) < float(chosen[k]["rmse"]):
            chosen[k] = row
    return chosen


def section_lighting(out):
    data = [r for r in rows(os.path.join(out, "benchmark_lighting.csv")) if r["study"] == "lights"]
    if not data:
        return "No lighting results in this directory.\n"
    body = [(r["method"], r["lights"], "%.1f" % float(r["median_ms"])) for r in data]
    return ("Deferred lighting against VTK's forward lighting by number of lights "
            "(`BenchmarkLighting`; the pictures agree within 1/255, `TestDeferredLightingParity`). "
            "Frame time, ms:\n\n" + table(["method", "lights", "median ms"], body) +
            "\n\n![lighting](benchmark_lighting.png)\n")


def section_ssao(out):
    data = rows(os.path.join(out, "ssao", "report_ssao.csv"))
    if not data:
        return "No SSAO results in this directory.\n"
    body = [(r["scene"], r["method"], r["setting"], "%.1f" % float(r["median_ms"]), spread(r),
             "%.4f" % float(r["rmse"])) for r in data]
    return ("Error against ray-traced ambient occlusion (Embree) and time, this pass, its "
            "temporal accumulation and VTK's vtkSSAOPass (`ReportSSAO`; " +
            timing(data, "median ms and interquartile range over the rounds' frames, the "
                   "configurations in a new order every round") + "):\n\n" +
            table(["scene", "method", "setting", "ms", "IQR ms", "RMSE"], body) +
            "\n\n![ssao](ssao/report_ssao.png)\n")


def section_motion_blur(out):
    data = rows(os.path.join(out, "motion_blur", "report_motion_blur.csv"))
    if not data:
        return "No motion blur results in this directory.\n"
    scenes = list(dict.fromkeys(r["scene"] for r in data))
    body = []
    for scene in scenes:
        mine = [r for r in data if r["scene"] == scene]
        sharp = next((r for r in mine if r["method"] == "sharp frame"), None)
        ours = best([r for r in mine if r["method"] == "COVERAGE"], lambda r: 0).get(0)
        default = next((r for r in mine if r["method"] == "COVERAGE" and
                        r["setting"] == "radius 32, 16 samples"), None)
        simple = {r["setting"].split()[0]: r for r in mine
                  if r["method"] == "vtkSimpleMotionBlurPass"}

        def cell(r):
            if not r:
                return "-"
            iqr = spread(r)
            return "%.4f (%.1f ms%s)" % (float(r["rmse"]), float(r["median_ms"]),
                                         ", IQR " + iqr if iqr != "-" else "")
        body.append((scene, cell(sharp), cell(default), cell(ours), cell(simple.get("2")),
                     cell(simple.get("4")), cell(simple.get("8"))))
    speedup = ""
    script = os.path.join(BIN, "MotionBlurSpeedup.py")
    if os.path.exists(script):
        result = subprocess.run(["/usr/bin/python3", script,
                                 os.path.join(out, "motion_blur", "report_motion_blur.csv")],
                                capture_output=True, text=True)
        speedup = "\n\n```\n" + result.stdout.strip() + "\n```\n"
    return ("RMSE against 256 accumulated subframes and time (`ReportMotionBlur`; " +
            timing(data, "median ms per output frame and interquartile range over the rounds, "
                   "the configurations in a new order every round") + "): the sharp frame, COVERAGE at its default and its best setting, and VTK's "
            "vtkSimpleMotionBlurPass with 2, 4 and 8 subframes:\n\n" +
            table(["scene", "sharp", "COVERAGE default", "COVERAGE best", "2 subframes",
                   "4", "8"], body) + speedup +
            "\n![motion blur](motion_blur/report_motion_blur.png)\n")


def section_anti_aliasing(out):
    data = rows(os.path.join(out, "anti_aliasing", "report_anti_aliasing.csv"))
    if not data:
        return "No anti-aliasing results in this directory.\n"
    body = [(r["scene"], r["method"], r["frames"], "%.1f" % float(r["median_ms"]), spread(r),
             "%.4f" % float(r["rmse"]), r["ghost"] if r["ghost"] != "-1" else "-") for r in data]
    return ("RMSE against 64x supersampling and time (`ReportAntiAliasing`; " +
            timing(data, "median ms and interquartile range over the rounds' frames, the "
                   "methods in a new order every round") + "): VTK's forward frame, FXAA and multisampling next to the deferred frame and "
            "its temporal anti-aliasing:\n\n" +
            table(["scene", "method", "frames", "ms", "IQR ms", "RMSE", "ghost"], body) +
            "\n\n![anti-aliasing](anti_aliasing/report_anti_aliasing.png)\n")


def section_eye_dome_lighting(out):
    data = rows(os.path.join(out, "eye_dome_lighting", "report_edl.csv"))
    if not data:
        return "No eye-dome lighting results in this directory.\n"
    body = [(r["scene"], r["config"], "%.1f" % float(r["median_ms"]), spread(r),
             "%.1f" % float(r["added_ms"]),
             "%.2f" % float(r["added_vs_vtkedlshading"]) if r["added_vs_vtkedlshading"] else "-",
             "%.0f" % float(r["far_plane_max_change"]), "%.4f" % float(r["far_plane_mean_change"]))
            for r in data]
    return ("Cost and stability against VTK's vtkEDLShading on point clouds and line sets "
            "(`ReportEyeDomeLighting`; " +
            timing(data, "median ms and interquartile range over the rounds' frames, the "
                   "configurations in a new order every round") +
            "); stability: the largest and mean change of a colour value when a speck far "
            "behind, off screen, moves the clipping range:\n\n" +
            table(["scene", "configuration", "ms", "IQR ms", "added ms", "× vtkEDLShading's",
                   "far plane: max /255", "mean /255"], body) +
            "\n\n![eye-dome lighting](eye_dome_lighting/report_edl.png)\n")


def timing(data, rounds):
    """How the rows' times were taken: `rounds` when they carry quartiles,
    else the single fixed-order run of results written before the rounds."""
    if data and all(r.get("q1_ms") and r.get("q3_ms") for r in data):
        return rounds
    return "median ms of one run, configurations in a fixed order (written before the rounds)"


def spread(r):
    """A row's interquartile range of milliseconds, "-" in results written before it."""
    if r.get("q1_ms") and r.get("q3_ms"):
        return "%.1f–%.1f" % (float(r["q1_ms"]), float(r["q3_ms"]))
    return "-"


def section_real_scenes(out):
    data = rows(os.path.join(out, "real_scenes", "benchmark_real_scenes.csv"))
    if not data:
        return "No real-scene results in this directory.\n"
    body = [(r["scene"], r["configuration"], "%.1f" % float(r["median_ms"]), spread(r),
             "%.2f" % float(r["ratio_to_forward"])) for r in data]
    return ("The tests' real-data scenes (`BenchmarkRealScenes`), time against VTK's forward "
            "frame (" + timing(data, "median ms and interquartile range over the rounds' "
                               "frames, the configurations in a new order every round") +
            "):\n\n" +
            table(["scene", "configuration", "ms", "IQR ms", "× forward"], body) +
            "\n\n![real scenes](real_scenes/benchmark_real_scenes.png)\n" +
            section_stages(out))


def section_stages(out):
    """Each pipeline configuration's stages on each scene: GPU ms, full-screen passes, bytes."""
    data = rows(os.path.join(out, "real_scenes", "benchmark_real_scenes_stages.csv"))
    if not data:
        return ""

    def count(value, form):
        return "-" if float(value) < 0 else form % float(value)
    body = [(r["scene"], r["configuration"], r["stage"], count(r["ms"], "%.2f"),
             count(r["full_screen_passes"], "%.0f"), count(r["bytes_read"], "%.1f"),
             count(r["bytes_written"], "%.1f")) for r in data]
    return ("\nWhere each pipeline frame goes, stage by stage (one frame with `StageTimingOn()`, "
            "a process each; full-screen passes and the bytes they read and write a pixel, as "
            "the frame report counts them: counts that carry over to any GPU; \"-\": VTK's own "
            "drawing, not counted):\n\n" +
            table(["scene", "configuration", "stage", "GPU ms", "passes", "B read/px",
                   "B written/px"], body) + "\n")


def collect(out, seconds=None, quick=False):
    if not os.path.isdir(out):
        fail("no directory %s" % out)
    parts = ["# vtkDeferred: error against run time\n",
             "Written %s by `vtkdeferred-bench%s` on: %s.\n" %
             (datetime.date.today().isoformat(),
              " all" + (" --quick" if quick else "") if seconds is not None else " collect",
              machine()),
             "Regenerate with `vtkdeferred-bench all --out DIR` (on PATH after "
             "`eval \"$(bash scripts/env.sh)\"`), or rewrite this page from results "
             "already there with `vtkdeferred-bench collect --out DIR`.\n"]
    if seconds:
        parts.append("Run times: " + ", ".join("%s %.0f s" % kv for kv in seconds.items()) + ".\n")
    for title, section in (("Deferred lighting", section_lighting),
                           ("Ambient occlusion", section_ssao),
                           ("Motion blur", section_motion_blur),
                           ("Anti-aliasing", section_anti_aliasing),
                           ("Eye-dome lighting", section_eye_dome_lighting),
                           ("Real scenes", section_real_scenes)):
        parts.append("## %s\n\n%s" % (title, section(out)))
    path = os.path.join(out, "report.md")
    with open(path, "w") as f:
        f.write("\n".join(parts))
    print(path)


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    command, rest = argv[1], argv[2:]
    if command not in ("all", "collect", "windows"):
        fail("unknown command %s (all, collect or windows)" % command)
    out, quick, rounds = None, False, 3
    systems = [name for name, _ in WINDOW_SYSTEMS]
    i = 0
    while i < len(rest):
        if rest[i] == "--out" and i + 1 < len(rest):
            out = rest[i + 1]
            i += 2
        elif rest[i] == "--quick" and command in ("all", "windows"):
            quick = True
            i += 1
        elif rest[i] == "--rounds" and command == "windows" and i + 1 < len(rest) and \
                rest[i + 1].isdigit() and int(rest[i + 1]) > 0:
            rounds = int(rest[i + 1])
            i += 2
        elif rest[i] == "--systems" and command == "windows" and i + 1 < len(rest) and \
                rest[i + 1] and all(n in systems for n in rest[i + 1].split(",")):
            systems = rest[i + 1].split(",")
            i += 2
        else:
            fail("unknown argument %s" % rest[i])
    if not out:
        fail("--out DIR is needed")
    if command == "all":
        seconds = run_all(out, quick)
        collect(out, seconds, quick)
    elif command == "windows":
        run_windows(out, quick, rounds, systems)
    else:
        collect(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
