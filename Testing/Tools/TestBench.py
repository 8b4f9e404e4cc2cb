"""vtkdeferred-bench: `all --quick` runs every report and writes report.md
with a section and a table for each effect, the machine and the run times;
`collect` rewrites it from results already there; `windows --quick` writes
the window systems' table for the system this run draws with; bad arguments
exit 2.

  python3 TestBench.py BENCH RESULTS_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

bench, results, work = sys.argv[1:4]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def report_ok(path, what):
    try:
        text = open(path).read()
    except OSError:
        check(False, what + ": report.md written")
        return
    for section in ("Deferred lighting", "Ambient occlusion", "Motion blur", "Anti-aliasing",
                    "Eye-dome lighting", "Real scenes"):
        part = text.split("## " + section)[1].split("\n## ")[0] if "## " + section in text else ""
        check(part.count("\n|") > 3 and "No " not in part.split("\n")[2],
              "%s: a table for %s" % (what, section))
    check("OpenGL:" in text and "cores" in text, what + ": the machine")


shutil.rmtree(work, ignore_errors=True)
quick = os.path.join(work, "quick")
result = subprocess.run([bench, "all", "--out", quick, "--quick"], capture_output=True, text=True)
check(result.returncode == 0, "all --quick runs (exit %d: %s)" % (result.returncode,
                                                                  result.stderr.strip()[-300:]))
report_ok(os.path.join(quick, "report.md"), "all --quick")
text = open(os.path.join(quick, "report.md")).read()
check("Run times:" in text, "all --quick: the run times")
# Each pipeline stage that ran, with its GPU ms, passes and bytes a pixel.
stage_rows = [l.split("|")[1:-1] for l in text.splitlines()
              if l.startswith("| ") and l.count("|") == 8 and "pipeline" in l]
lit = [[c.strip() for c in r] for r in stage_rows if r[2].strip() == "Deferred lighting"]
check(len(lit) >= 6 and all(r[3] != "-" and r[4] == "1" and float(r[5]) > 0 and float(r[6]) > 0
                            for r in lit),
      "all --quick: the stage table gives each scene's deferred lighting its ms, 1 pass and "
      "bytes (%d rows)" % len(lit))

copy = os.path.join(work, "results")
shutil.copytree(results, copy)
os.remove(os.path.join(copy, "report.md")) if os.path.exists(os.path.join(copy, "report.md")) else None
result = subprocess.run([bench, "collect", "--out", copy], capture_output=True, text=True)
check(result.returncode == 0, "collect on the committed results")
report_ok(os.path.join(copy, "report.md"), "collect")

# The window systems' table, for the one system this run draws with (GLX
# unless VTK_DEFAULT_OPENGL_WINDOW names OSMesa or EGL).
system = {"vtkOSOpenGLRenderWindow": "OSMesa", "vtkEGLRenderWindow": "EGL"}.get(
    os.environ.get("VTK_DEFAULT_OPENGL_WINDOW", ""), "GLX")
windows = os.path.join(work, "windows")
result = subprocess.run([bench, "windows", "--out", windows, "--quick", "--rounds", "1",
                         "--systems", system], capture_output=True, text=True)
check(result.returncode == 0, "windows --quick through %s runs (exit %d: %s)" %
      (system, result.returncode, result.stderr.strip()[-300:]))
try:
    table = open(os.path.join(windows, "window_systems.md")).read()
except OSError:
    table = ""
check(table.count("\n| ") >= 31 and ("- %s: VTK " % system) in table,
      "windows: a row for each real scene and configuration, and the window named")

for args in (["frobnicate", "--out", work], ["all"], ["collect", "--out", os.path.join(work, "none")],
             ["all", "--out", work, "--fast"], ["windows", "--out", work, "--rounds", "0"],
             ["windows", "--out", work, "--systems", "Wayland"]):
    result = subprocess.run([bench] + args, capture_output=True, text=True)
    check(result.returncode == 2 and result.stderr.startswith("vtkdeferred-bench:") and
          len(result.stderr.strip().splitlines()) == 1, "bad arguments %s: one line, exit 2" % args)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
