"""vtkdeferred-render on damaged files: every file of Testing/Data cut at 20
offsets (ten in the first 512 bytes, where the headers are, and ten spread
over the file) and with random bytes flipped (five files a source, a fixed
seed), each given to vtkdeferred-render. Every case must end in exit 0
(a picture) or exit 2 with one line on stderr naming the file, within 120 s:
never a signal, never a hang. A cut file must be refused (exit 2) unless its
format declares no size (PDB, OBJ, XYZ, PTS, VRML: text that may end at any
line):
the CLI turns a reader's error or warning into exit 2, and checks the sizes
that binary STL, PLY, DEM, netCDF (Exodus), MetaImage, NRRD and BYU headers
declare. A reader that loops for ever on a damaged file is given up by the
CLI after 20 s (--time-limit 20), exit 2 naming the file: the summary
counts these. The files that come with
companions (a .vtm's blocks, a .pvd's steps, an EnSight geometry, an OBJ's
materials) are damaged beside a copy of them.

  python3 TestRenderFuzz.py VTKDEFERRED_RENDER DATA_DIR WORK_DIR
"""
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys

render, data, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
extensions = (".vtp", ".vtu", ".vts", ".vtr", ".vti", ".vtm", ".vtk", ".vtkhdf", ".stl", ".ply",
              ".obj", ".g", ".3ds", ".wrl", ".tif", ".gltf", ".exo", ".mha", ".nrrd", ".pdb", ".xyz", ".pts",
              ".slc", ".dem")
sources = sorted(f for f in os.listdir(data) if f.lower().endswith(extensions))
sources += ["materials/boxes.obj", "ensight/bricks.case", "series/wave.pvd"]
# Formats that declare no size (text that may end at any line): a cut file
# may still give a picture.
no_size = ("pdb", "obj", "xyz", "pts", "wrl")
for folder in ("blocks", "materials", "ensight", "series"):
    shutil.rmtree(os.path.join(work, folder), ignore_errors=True)
    shutil.copytree(os.path.join(data, folder), os.path.join(work, folder))


def cases():
    rng = random.Random(20261218)
    for name in sources:
        raw = open(os.path.join(data, name), "rb").read()
        stem, extension = os.path.splitext(name)  # (beside its companions' copy)
        n = len(raw)
        offsets = sorted(set(k for k in [1, 4, 16, 40, 80, 128, 200, 300, 400, 511] +
                             [max(1, n * k // 11) for k in range(1, 11)] if k < n))
        for offset in offsets:
            yield ("%s cut at %d of %d" % (name, offset, n),
                   "%s_cut%d%s" % (stem, offset, extension), raw[:offset])
        for k in range(5):
            damaged = bytearray(raw)
            flips = rng.randint(1, 64)
            for _ in range(flips):
                position = rng.randrange(n)
                damaged[position] = rng.randrange(256)
            yield ("%s with %d bytes changed (variant %d)" % (name, flips, k),
                   "%s_flip%d%s" % (stem, k, extension), bytes(damaged))


def run(case):
    what, file_name, content = case
    path = os.path.join(work, file_name)
    with open(path, "wb") as f:
        f.write(content)
    try:
        result = subprocess.run([render, path, "-o", os.path.join(work, file_name + ".png"),
                                 "--size", "64x48", "--time-limit", "20"], capture_output=True, text=True, errors="replace", timeout=120)
    except subprocess.TimeoutExpired:
        return what, "a hang (no exit within 120 s)"
    lines = [l for l in result.stderr.splitlines() if l.strip()]
    if result.returncode < 0:
        return what, "died by signal %d" % -result.returncode
    if result.returncode == 2:
        if len(lines) == 1 and "took longer than" in lines[0] and path in lines[0]:
            os.remove(path)
            return what, 3
        if len(lines) != 1 or not lines[0].startswith("vtkdeferred-render: ") or path not in lines[0]:
            return what, "exit 2 without one line naming the file: %s" % lines[:3]
        os.remove(path)
        return what, 2
    if result.returncode == 0:
        os.remove(path)
        return what, 0
    return what, "exit %d: %s" % (result.returncode, lines[-3:])


failures = []
rendered = []
given_up = []
all_cases = list(cases())
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for what, outcome in pool.map(run, all_cases):
        if isinstance(outcome, str):
            failures.append(what)
            print("FAILED: %s: %s" % (what, outcome))
        elif outcome == 3:
            given_up.append(what)
        elif outcome == 0:
            rendered.append(what)
            extension = what.split()[0].rsplit(".", 1)[-1].lower()
            if " cut at " in what and extension not in no_size:
                failures.append(what)
                print("FAILED: %s: rendered (exit 0), though its format tells it is cut" % what)
# What still gave a picture: files whose reader read to the cut without a
# complaint (nothing tells this program the rest is missing).
for what in rendered:
    print("rendered (exit 0): %s" % what)
for what in given_up:
    print("given up after 20 s (exit 2): %s" % what)
    # The README names the formats whose readers loop on damaged files.
    if what.split()[0].rsplit(".", 1)[-1].lower() not in ("3ds", "vtkhdf"):
        failures.append(what)
        print("FAILED: %s: given up, though the README names only .3ds and .vtkhdf" % what)
print("%d damaged files: %d refused with one line (exit 2), %d of them given up after 20 s, "
      "%d rendered (exit 0), %d failures" %
      (len(all_cases), len(all_cases) - len(rendered) - len(failures), len(given_up),
       len(rendered), len(failures)))
# The README's count of cases is this one (asserted, not copied).
readme = open(os.path.join(data, "..", "..", "README.md")).read()
stated = re.search(r"(\d+) cases, no signal", readme)
if not stated or int(stated.group(1)) != len(all_cases):
    failures.append("README")
    print("FAILED: the README says %s cases, the fuzz makes %d" %
          (stated.group(1) if stated else "no number of", len(all_cases)))
sys.exit(1 if failures else 0)
