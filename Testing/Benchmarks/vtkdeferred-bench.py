#!/usr/bin/python3
"""vtkdeferred-bench: one report of error against run time for every effect.

  vtkdeferred-bench all --out DIR [--quick]   run the reports, then write DIR/report.md
  vtkdeferred-bench collect --out DIR         write DIR/report.md from results already in DIR

`all` runs, each into its part of DIR (the layout of Testing/Benchmarks/Results):
BenchmarkLighting (DIR/), ReportSSAO (DIR/ssao), ReportMotionBlur
(DIR/motion_blur), ReportAntiAliasing (DIR/anti_aliasing) and
BenchmarkRealScenes (DIR/real_scenes), under xvfb-run when there is no
display. `--quick` runs small versions (small sizes, few frames, few
scenes) for trying a change: minutes, not the hour of the full report.
report.md gives, for each effect, its error against run time next to VTK's
own passes (the tables of the CSVs, the plots), and the machine it ran on
(CPU, GL renderer). Exit 2 on bad arguments, 1 when a report fails.
"""
import csv
import datetime
import os
import platform
import shutil
import subprocess
import sys
import time

BIN = os.path.dirname(os.path.realpath(__file__))


def fail(message):
    sys.stderr.write("vtkdeferred-bench: %s\n" % message)
    sys.exit(2)


def display_prefix():
    if os.environ.get("DISPLAY") or not shutil.which("xvfb-run"):
        return []
    return ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24 -noreset"]


def reports(out, quick):
    """(name, command, part of DIR) of each report."""
    size = ["--size", "320", "180"] if quick else []
    return [
        ("lighting", ["BenchmarkLighting", "--out", out] + size +
         (["--frames", "2", "--rounds", "1", "--forward-lights", "1,8", "--deferred-lights",
           "1,64,512", "--objects", "10,100"] if quick else ["--frames", "10", "--rounds", "2"])),
        ("ssao", ["ReportSSAO", "--out", os.path.join(out, "ssao")] + size +
         (["--frames", "2", "--rays", "64", "--scenes", "spheres"] if quick
          else ["--frames", "10", "--rays", "512"])),
        ("motion blur", ["ReportMotionBlur", "--out", os.path.join(out, "motion_blur")] + size +
         (["--frames", "2", "--subframes", "32", "--quick", "--scenes", "fast_object,turning_model"]
          if quick else [])),
        ("anti-aliasing", ["ReportAntiAliasing", "--out", os.path.join(out, "anti_aliasing")] +
         size + (["--frames", "2", "--scenes", "still_gears,moving_object"] if quick else [])),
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
    renderer = "unknown"
    probe = ("import vtkmodules.vtkRenderingOpenGL2\n"
             "from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer\n"
             "w = vtkRenderWindow(); w.SetOffScreenRendering(1); w.AddRenderer(vtkRenderer())\n"
             "w.Render(); print(w.ReportCapabilities())\n")
    try:
        result = subprocess.run(display_prefix() + ["/usr/bin/python3", "-c", probe],
                                capture_output=True, text=True, timeout=120)
        for line in result.stdout.splitlines():
            if line.strip().startswith(("OpenGL renderer string", "OpenGL version string")):
                renderer = (renderer + "; " if renderer != "unknown" else "") + \
                    line.split(":", 1)[1].strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return "%s, %d cores; OpenGL: %s" % (cpu, os.cpu_count() or 0, renderer)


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
    body = [(r["scene"], r["method"], r["setting"], "%.1f" % float(r["median_ms"]),
             "%.4f" % float(r["rmse"])) for r in data]
    return ("Error against ray-traced ambient occlusion (Embree) and time, this pass, its "
            "temporal accumulation and VTK's vtkSSAOPass (`ReportSSAO`):\n\n" +
            table(["scene", "method", "setting", "ms", "RMSE"], body) +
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
            return "%.4f (%.0f ms)" % (float(r["rmse"]), float(r["median_ms"])) if r else "-"
        body.append((scene, cell(sharp), cell(default), cell(ours), cell(simple.get("2")),
                     cell(simple.get("4")), cell(simple.get("8"))))
    speedup = ""
    script = os.path.join(BIN, "MotionBlurSpeedup.py")
    if os.path.exists(script):
        result = subprocess.run(["/usr/bin/python3", script,
                                 os.path.join(out, "motion_blur", "report_motion_blur.csv")],
                                capture_output=True, text=True)
        speedup = "\n\n```\n" + result.stdout.strip() + "\n```\n"
    return ("RMSE against 256 accumulated subframes and time (`ReportMotionBlur`): the sharp "
            "frame, COVERAGE at its default and its best setting, and VTK's "
            "vtkSimpleMotionBlurPass with 2, 4 and 8 subframes:\n\n" +
            table(["scene", "sharp", "COVERAGE default", "COVERAGE best", "2 subframes",
                   "4", "8"], body) + speedup +
            "\n![motion blur](motion_blur/report_motion_blur.png)\n")


def section_anti_aliasing(out):
    data = rows(os.path.join(out, "anti_aliasing", "report_anti_aliasing.csv"))
    if not data:
        return "No anti-aliasing results in this directory.\n"
    body = [(r["scene"], r["method"], r["frames"], "%.1f" % float(r["median_ms"]),
             "%.4f" % float(r["rmse"]), r["ghost"] if r["ghost"] != "-1" else "-") for r in data]
    return ("RMSE against 64x supersampling and time (`ReportAntiAliasing`): VTK's forward "
            "frame, FXAA and multisampling next to the deferred frame and its temporal "
            "anti-aliasing:\n\n" + table(["scene", "method", "frames", "ms", "RMSE", "ghost"], body) +
            "\n\n![anti-aliasing](anti_aliasing/report_anti_aliasing.png)\n")


def section_real_scenes(out):
    data = rows(os.path.join(out, "real_scenes", "benchmark_real_scenes.csv"))
    if not data:
        return "No real-scene results in this directory.\n"
    body = [(r["scene"], r["configuration"], "%.1f" % float(r["median_ms"]),
             "%.2f" % float(r["ratio_to_forward"])) for r in data]
    return ("The tests' real-data scenes (`BenchmarkRealScenes`), time against VTK's forward "
            "frame:\n\n" + table(["scene", "configuration", "ms", "× forward"], body) +
            "\n\n![real scenes](real_scenes/benchmark_real_scenes.png)\n")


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
    if command not in ("all", "collect"):
        fail("unknown command %s (all or collect)" % command)
    out, quick = None, False
    i = 0
    while i < len(rest):
        if rest[i] == "--out" and i + 1 < len(rest):
            out = rest[i + 1]
            i += 2
        elif rest[i] == "--quick" and command == "all":
            quick = True
            i += 1
        else:
            fail("unknown argument %s" % rest[i])
    if not out:
        fail("--out DIR is needed")
    if command == "all":
        seconds = run_all(out, quick)
        collect(out, seconds, quick)
    else:
        collect(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
