"""vtkdeferred-render, the command line for real data.

Every file in Testing/Data renders (exit 0, a PNG of the asked size); the
options do what they say (--turntable N writes N frames, --report prints
the frame report, --volume, --contour, --color-by, --ssao, --motion-blur,
--anti-aliasing, --lights); and every bad input gets one line on stderr
that names the problem, and exit code 2, never a crash:
a missing file, a directory, a corrupt file of each kind, an empty file, an
unknown extension, an unknown array (the line lists the arrays there are),
bad options and values.

What users' files hold: single-component unsigned char scalars go through
the lookup table (not shown as grey levels), 3-component colours stay
colours with --direct-colors, an MNI .obj is read (or, where VTK has no MNI
reader, named as one), flat data is seen at three quarters of its face, the
scalar bar's title has one size whatever its length, and --ssao on points
and lines alone says so in one line (exit 0).

The README's sample frame report is what the command it names prints.

Every format opens: one small file of each (Testing/Data, written by
scripts/make-format-data.py) renders, and with no effects its picture is
VTK's own frame of the same reader output (--no-pipeline), to 0/255; a
format whose VTK module the build lacks (--missing) is refused with a line
naming the module. Time series play (--time, --animate, --frames), blurred
where the data deforms and not where only scalars change; a vector colours
by its magnitude or a component, the report giving the data's range; a
4-component unsigned char image is a volume in RGBA; options that do not
apply say why (exit 2).

  python3 TestRenderCommand.py BINARY DATA_DIR WORK_DIR [--missing MODULE,...]
"""
import gzip
import math
import os
import re
import shutil
import subprocess
import sys
import zlib
import struct

from png_pixels import pixels

binary, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
missing_modules = set()
if "--missing" in sys.argv[4:]:
    missing_modules = set(m for m in sys.argv[sys.argv.index("--missing") + 1].split(",") if m)
with_mni = "IOMINC" not in missing_modules
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    result = subprocess.run([binary, *args], capture_output=True, text=True, timeout=300)
    return result.returncode, result.stdout, result.stderr


def png_size(path):
    """(width, height) of a PNG, None if it is not one."""
    try:
        with open(path, "rb") as f:
            head = f.read(24)
        if head[:8] != b"\x89PNG\r\n\x1a\n":
            return None
        return struct.unpack(">II", head[16:24])
    except OSError:
        return None


def our_lines(stderr):
    # VTK may print warnings of its own (Xvfb, the interaction style); the
    # command's own report of bad input is the lines it starts with its name.
    return [line for line in stderr.splitlines() if line.startswith("vtkdeferred-render:")]


def bad(args, expected, what):
    code, _, stderr = run(*args)
    lines = our_lines(stderr)
    ok = (code == 2 and len(lines) == 1 and expected in lines[0] and
          "Traceback" not in stderr and "Segmentation" not in stderr)
    check(ok, "%s: exit 2 and one line naming it (got %d: %s)" % (what, code, lines))


# Every data file renders: the files of Testing/Data, and those that come
# with companions in folders of their own.
in_folders = ["materials/boxes.obj", "ensight/bricks.case", "series/wave.pvd",
              "series/heat.pvd"]
# The readers' modules a VTK may lack (Examples/CMakeLists.txt).
needs = {".3ds": "IOImport", ".wrl": "IOImport", ".case": "IOEnSight", ".exo": "IOExodus",
         ".vtkhdf": "IOHDF"}
files = sorted(f for f in os.listdir(data) if os.path.isfile(os.path.join(data, f)))
for name in files + in_folders:
    out = os.path.join(work, name.replace("/", "_") + ".png")
    code, _, stderr = run(os.path.join(data, name), "-o", out, "--size", "200x150")
    module = needs.get(os.path.splitext(name)[1])
    if module in missing_modules:
        lines = our_lines(stderr)
        check(code == 2 and len(lines) == 1 and module in lines[0] and name in lines[0],
              "%s: this VTK lacks %s: exit 2 and one line naming it (got %d: %s)" %
              (name, module, code, lines))
        continue
    check(code == 0 and png_size(out) == (200, 150), "%s renders (exit %d %s)" %
          (name, code, our_lines(stderr)))
    # Without VTK's importers, a scene's geometry is read, and the line says
    # its materials are not shown.
    if "IOImport" in missing_modules and name in ("materials/boxes.obj", "pyramid.gltf"):
        lines = our_lines(stderr)
        check(len(lines) == 1 and "materials are not shown" in lines[0] and "IOImport" in lines[0],
              "%s without IOImport: one line says its materials are not shown (%s)" %
              (name, lines))
check(len(files) >= 27, "the data holds every kind of file (%d files)" % len(files))

# One file of each format, against VTK's own frame of the same reader
# output: with no effects the pipeline draws what VTK draws, to 0/255.
formats = {".vtp": "Human.vtp", ".vtu": "can.vtu", ".vts": "shell.vts", ".vtr": "flow.vtr",
           ".vti": "rgba.vti", ".vtm": "blocks.vtm", ".pvd": "series/wave.pvd",
           ".vtk": "hexa.vtk", ".vtkhdf": "density.vtkhdf", ".stl": "gears.stl",
           ".ply": "bunny.ply", ".obj": "tigerfighter_decimated.obj",
           ".obj with materials": "materials/boxes.obj", ".g (BYU)": "sphere.g",
           ".3ds": "boxes.3ds", ".gltf": "pyramid.gltf", ".exo": "beam.exo",
           ".case": "ensight/bricks.case", ".mha": "blob.mha", ".nrrd": "blob.nrrd",
           ".wrl": "shapes.wrl", ".tif": "pattern.tif", ".slc": "embryo.slc",
           ".dem": "SainteHelens.dem", ".pdb": "caffeine.pdb",
           ".xyz (molecule)": "methane.xyz", ".xyz (points)": "helix.xyz", ".pts": "cloud.pts"}
for kind, name in sorted(formats.items()):
    if needs.get(os.path.splitext(name)[1]) in missing_modules:
        continue  # (refused above, naming the module)
    shots = []
    for extra in ([], ["--no-pipeline"]):
        out = os.path.join(work, "format_%s%s.png" %
                           (name.replace("/", "_"), "_vtk" if extra else ""))
        if os.path.exists(out):
            os.remove(out)
        code, _, stderr = run(os.path.join(data, name), "-o", out, "--size", "160x120", *extra)
        shots.append(pixels(out) if code == 0 else [])
    first, vtk_frame = shots
    same = len(first) == 160 * 120 and len(vtk_frame) == len(first)
    worst = max((max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(first, vtk_frame)),
                default=-1) if same else -1
    drawn = sum(1 for p in first if max(p) - min(p) > 40 or max(p) > 150) if same else 0
    check(same and worst == 0 and drawn > 30,
          "%s (%s): the picture is VTK's own frame (max %d/255, %d pixels drawn)" %
          (kind, name, worst, drawn))

# Options.
out = os.path.join(work, "turn.png")
code, stdout, _ = run(os.path.join(data, "bunny.ply"), "-o", out, "--size", "120x90",
                      "--turntable", "3", "--motion-blur", "--report")
frames = [os.path.join(work, "turn_%04d.png" % k) for k in range(3)]
check(code == 0 and all(png_size(f) == (120, 90) for f in frames), "--turntable 3 writes 3 frames")
check("Motion blur" in stdout and "Stages:" in stdout, "--report prints the stages")
check(" ran" in stdout.split("Motion blur")[1].splitlines()[0], "the turntable's frames are blurred")
for args in (["carotid.vtk", "--volume", "--ssao"], ["carotid.vtk", "--contour", "150"],
             ["Human.vtp", "--color-by", "Color", "--anti-aliasing"],
             ["bunny.ply", "gears.stl", "--lights", "16", "--azimuth", "30", "--elevation", "20"]):
    out = os.path.join(work, "options.png")
    if os.path.exists(out):
        os.remove(out)
    inputs = [os.path.join(data, a) if "." in a and not a[0].isdigit() else a for a in args]
    code, _, stderr = run(*inputs, "-o", out, "--size", "160x120")
    check(code == 0 and png_size(out) == (160, 120), " ".join(args) + " (%s)" % our_lines(stderr))

# The README's sample report: the output of the command written above it.
readme = open(os.path.join(data, "..", "..", "README.md")).read()
marker = "vtkdeferred-render Testing/Data/bunny.ply --ssao --motion-blur --anti-aliasing " \
    "--size 400x300 --report -o bunny.png"
sample = []
if marker in readme:
    block = readme.split(marker, 1)[1].split("```", 2)[1]
    sample = [line.rstrip() for line in block.strip("\n").splitlines()]
out = os.path.join(work, "bunny.png")
code, stdout, _ = run(os.path.join(data, "bunny.ply"), "--ssao", "--motion-blur",
                      "--anti-aliasing", "--size", "400x300", "--report", "-o", out)
printed = [line.rstrip() for line in stdout.splitlines()]
printed = printed[printed.index("  Stages:"):] if "  Stages:" in printed else []
printed = [line for line in printed if line]
check(code == 0 and len(sample) > 10 and sample == printed,
      "the README's sample report is what its command prints%s" %
      ("" if sample == printed else ":\n" + "\n".join(printed)))

# What users' files hold, written here as small legacy and MNI files.
def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def render(path, *args, size="160x120"):
    out = path + ".png"
    if os.path.exists(out):
        os.remove(out)
    code, _, stderr = run(path, "-o", out, "--size", size, *args)
    return code, pixels(out), stderr


def saturated(rgb):
    return max(rgb) - min(rgb) > 80


n = 12
values = " ".join(str((i * 255) // (n * n * n - 1)) for i in range(n * n * n))
ct = write("ct_uchar.vtk", "# vtk DataFile Version 3.0\nct\nASCII\nDATASET STRUCTURED_POINTS\n"
           "DIMENSIONS %d %d %d\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA %d\n"
           "SCALARS density unsigned_char 1\nLOOKUP_TABLE default\n%s\n" % (n, n, n, n ** 3, values))
code, image, stderr = render(ct)
coloured = sum(1 for p in image if saturated(p))
check(code == 0 and coloured > 2000, "unsigned char scalars go through the lookup table "
      "(%d saturated pixels of %d, exit %d %s)" % (coloured, len(image), code, our_lines(stderr)))

square = ("# vtk DataFile Version 3.0\ncolours\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
          "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\n"
          "COLOR_SCALARS rgb 3\n0 1 0 0 1 0 0 1 0 1 1 1\n")
colours = write("colours.vtk", square)
code, image, _ = render(colours, "--direct-colors")
green = sum(1 for r, g, b in image if g > 120 and r < 60 and b < 60)
check(code == 0 and green > 2000, "--direct-colors shows 3-component colours as they are "
      "(%d green pixels)" % green)
code, image, _ = render(colours)
green_mapped = sum(1 for r, g, b in image if g > 120 and r < 60 and b < 60)
check(code == 0 and green_mapped < green / 4, "without it they go through the lookup table "
      "(%d green pixels)" % green_mapped)

mni = write("mni_square.obj", "P 0.3 0.3 0.4 10 1 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n\n"
            "0 0 1\n0 0 1\n0 0 1\n0 0 1\n\n2\n0 1 0.5 0.2 1\n\n3 6\n\n0 1 2 0 2 3\n")
if with_mni:
    code, image, stderr = render(mni)
    lit = sum(1 for p in image if max(p) > 100)
    check(code == 0 and lit > 2000, "an MNI .obj is read (exit %d, %d lit pixels %s)" %
          (code, lit, our_lines(stderr)))
else:
    bad([mni, "-o", os.path.join(work, "x.png")], "lacks the module IOMINC",
        "an MNI .obj where VTK has no MNI reader")

flat = write("flat_xz.vtk", "# vtk DataFile Version 3.0\nflat\nASCII\nDATASET POLYDATA\n"
             "POINTS 4 float\n0 0 0 4 0 0 4 0 3 0 0 3\nPOLYGONS 1 5\n4 0 1 2 3\n")
code, image, _ = render(flat)
covered = sum(1 for p in image if max(p) > 120)
check(code == 0 and covered > 3000, "flat data is seen at three quarters of its face "
      "(%d pixels of %d)" % (covered, len(image)))


def title_height(name):
    """Rows of bright pixels in the scalar bar's title, top right."""
    path = write("title_%d.vtk" % len(name), square.replace("COLOR_SCALARS rgb 3\n0 1 0 0 1 0 0 1 0 0 1 0",
                                                           "SCALARS %s float 1\nLOOKUP_TABLE default\n0 1 2 3" % name))
    code, image, _ = render(path, size="400x300")
    if code != 0 or len(image) != 400 * 300:
        return -1
    rows = [y for y in range(0, 40)
            if any(min(image[y * 400 + x]) > 200 for x in range(250, 400))]
    return (max(rows) - min(rows) + 1) if rows else 0


short, long_ = title_height("ab"), title_height("abababababababab")
check(short > 5 and short == long_, "the scalar bar's title has one size (%d and %d rows)" %
      (short, long_))

cloud = write("points.vtk", "# vtk DataFile Version 3.0\npoints\nASCII\nDATASET POLYDATA\n"
              "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nVERTICES 3 6\n1 0\n1 1\n1 2\n")
code, image, stderr = render(cloud, "--ssao")
lines = our_lines(stderr)
check(code == 0 and len(image) > 0 and len(lines) == 1 and "--ssao" in lines[0],
      "--ssao on points alone: one line, exit 0 (got %d: %s)" % (code, lines))

# Eye-dome lighting needs no surface: it runs on points, and darkens them
# where they lie in front of each other.
code, stdout, stderr = run(cloud, "-o", os.path.join(work, "edl.png"), "--size", "160x120",
                           "--eye-dome-lighting", "--report")
check(code == 0 and re.search(r"Eye-dome lighting +ran", stdout) is not None,
      "--eye-dome-lighting on points: exit 0, the stage ran (got %d: %s)" %
      (code, our_lines(stderr)))
bunny = os.path.join(data, "bunny.ply")
scan = os.path.join(work, "bunny_scan.ply")  # (render() writes beside its input)
shutil.copyfile(bunny, scan)
code, plain_image, _ = render(scan)
code_edl, edl_image, _ = render(scan, "--eye-dome-lighting")
darker = sum(1 for a, b in zip(plain_image, edl_image) if sum(b) < sum(a))
check(code == 0 and code_edl == 0 and darker > 100,
      "--eye-dome-lighting darkens the bunny's silhouettes and folds (%d pixels darker)" % darker)

# Valid files the header-size checks must not refuse: NRRD with uint8 and
# gzip, MetaImage with MET_LONG and text data, BYU in Fortran's E format
# (numbers run together).
cube = bytes((i * 4) % 256 for i in range(64))
header = "NRRD0004\ntype: %s\ndimension: 3\nsizes: 4 4 4\nencoding: %s\n\n"
for name, content in (
        ("uint8.nrrd", (header % ("uint8", "raw")).encode() + cube),
        ("gzip.nrrd", (header % ("unsigned char", "gzip")).encode() + gzip.compress(cube)),
        ("long.mha", b"ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_LONG\n"
                     b"ElementDataFile = LOCAL\n" + b"".join(struct.pack("<i", v) for v in cube)),
        ("text.mha", b"ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nBinaryData = False\n"
                     b"ElementType = MET_FLOAT\nElementDataFile = LOCAL\n" +
                     " ".join(str(v) for v in cube).encode() + b"\n"),
        ("fortran.g", b"       1       4       2       6\n       1       2\n"
                      b" 0.00000E+00 0.00000E+00 0.00000E+00 1.00000E+00-1.00000E+00 0.00000E+00\n"
                      b" 1.00000E+00 1.00000E+00 0.00000E+00-1.00000E+00 1.00000E+00 0.00000E+00\n"
                      b"       1       2      -3       1       3      -4\n")):
    path = os.path.join(work, name)
    with open(path, "wb") as f:
        f.write(content)
    code, image, stderr = render(path)
    check(code == 0 and len(image) == 160 * 120,
          "%s: a valid file the header checks let through (exit %d %s)" %
          (name, code, our_lines(stderr)))

# Time series: --animate writes a picture a step; blurred where the points
# move, not where only the scalars change; --time draws one step.
def animate(name, *args):
    folder = os.path.join(work, "animate_" + os.path.basename(name))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    code, stdout, stderr = run(os.path.join(data, name), "-o", os.path.join(folder, "f.png"),
                               "--size", "120x90", "--animate", "--report", *args)
    return code, stdout, sorted(os.listdir(folder)), our_lines(stderr)


for name in ("series/wave.pvd", "beam.exo"):
    if needs.get(os.path.splitext(name)[1]) in missing_modules:
        continue
    code, stdout, written, lines = animate(name, "--motion-blur")
    check(code == 0 and written == ["f_%04d.png" % k for k in range(12)],
          "%s --animate: one picture a time step, 12 (exit %d, %d written %s)" %
          (name, code, len(written), lines))
    check("motion blur on 11 of the 11 frames after the first" in stdout and
          re.search(r"Motion blur +ran", stdout) is not None,
          "%s deforms: every step after the first is blurred, and the report says so" % name)
code, stdout, written, _ = animate("series/heat.pvd", "--motion-blur")
check(code == 0 and len(written) == 12 and "motion blur on 0 of the 11" in stdout and
      re.search(r"Motion blur +left out: nothing moved", stdout) is not None,
      "series/heat.pvd (only its scalars change): no blur, the report says nothing moved")
code, stdout, written, _ = animate("series/wave.pvd", "--frames", "4")
check(code == 0 and len(written) == 4 and "4 frames, times 0 to 5.5 (12 time steps)" in stdout,
      "--animate --frames 4: 4 pictures over the time range (%d)" % len(written))
# --time 2.7 draws the step at 2.5 (the sixth): the picture of its file.
out = os.path.join(work, "time.png")
code, _, _ = run(os.path.join(data, "series/wave.pvd"), "--time", "2.7", "-o", out,
                 "--size", "120x90")
step_out = os.path.join(work, "step5.png")
code_s, _, _ = run(os.path.join(data, "series/wave_05.vtp"), "-o", step_out, "--size", "120x90")
other_out = os.path.join(work, "step4.png")
run(os.path.join(data, "series/wave_04.vtp"), "-o", other_out, "--size", "120x90")
check(code == 0 and code_s == 0 and pixels(out) == pixels(step_out) and
      pixels(out) != pixels(other_out),
      "--time 2.7 draws the step at 2.5: the picture of its file (wave_05.vtp), not wave_04's")
# A time a rounding below a step (a float-stored time, a sum) is that step.
near = os.path.join(work, "time_near.png")
code, _, _ = run(os.path.join(data, "series/wave.pvd"), "--time", "2.4999999", "-o", near,
                 "--size", "120x90")
check(code == 0 and pixels(near) == pixels(step_out),
      "--time 2.4999999 draws the step at 2.5 (within a millionth of the steps' span)")
bad([os.path.join(data, "series/wave.pvd"), "--time", "9", "-o", out], "0 to 5.5",
    "--time outside the steps (the line gives their range)")
bad([bunny, "--time", "1", "-o", out], "no time steps", "--time on data without time steps")
bad([bunny, "--animate", "-o", out], "no time steps", "--animate on data without time steps")
bad([bunny, "--frames", "3", "-o", out], "--frames", "--frames without --animate")
bad([bunny, "--animate", "--turntable", "3", "-o", out], "exclude", "--animate with --turntable")

# Colouring by a vector: its magnitude (or --component), the report and the
# scalar bar over the data's range.
grid_points, vectors, unit = [], [], []
for j in range(6):
    for i in range(8):
        grid_points.append((i, j, 0))
        vectors.append((0.5 * i - 1.0, 0.25 * j, 3.0))
        a = 0.3 * i + 0.2 * j
        unit.append((math.cos(a), math.sin(a), 0.0))
cells = [(j * 8 + i, j * 8 + i + 1, (j + 1) * 8 + i + 1, (j + 1) * 8 + i)
         for j in range(5) for i in range(7)]
vector_file = write("vectors.vtk", "# vtk DataFile Version 3.0\nvectors\nASCII\nDATASET POLYDATA\n"
                    "POINTS %d float\n%s\nPOLYGONS %d %d\n%s\nPOINT_DATA %d\n"
                    "VECTORS Velocity float\n%s\nVECTORS Direction float\n%s\n" % (
                        len(grid_points), "\n".join("%g %g %g" % p for p in grid_points),
                        len(cells), 5 * len(cells), "\n".join("4 %d %d %d %d" % c for c in cells),
                        len(grid_points), "\n".join("%g %g %g" % v for v in vectors),
                        "\n".join("%.9g %.9g %.9g" % v for v in unit)))
magnitudes = [math.sqrt(sum(c * c for c in v)) for v in vectors]


def colour_range(stdout, label):
    found = re.search(re.escape(label) + r" over \[([^,]+), ([^\]]+)\]", stdout)
    return (float(found.group(1)), float(found.group(2))) if found else None


def close(found, expected):
    return found is not None and all(abs(a - b) <= 1e-5 * max(1.0, abs(b))
                                     for a, b in zip(found, expected))


code, stdout, stderr = run(vector_file, "--color-by", "Velocity", "--report", "-o",
                           os.path.join(work, "velocity.png"), "--size", "160x120")
image = pixels(os.path.join(work, "velocity.png"))
hues = set()
for r, g, b in image:
    if max(r, g, b) - min(r, g, b) > 80:
        hues.add((r > 128, g > 128, b > 128))
found = colour_range(stdout, "Colour: Velocity (magnitude)")
check(code == 0 and close(found, (min(magnitudes), max(magnitudes))) and len(hues) >= 3,
      "--color-by a vector: its magnitude over the data's range %s (%s; %d hues)" %
      ((min(magnitudes), max(magnitudes)), found, len(hues)))
code, stdout, _ = run(vector_file, "--color-by", "Velocity", "--component", "X", "--report",
                      "-o", os.path.join(work, "velocity_x.png"), "--size", "160x120")
found = colour_range(stdout, "Colour: Velocity (component 0)")
check(code == 0 and close(found, (-1.0, 2.5)),
      "--component X: component 0 over its range [-1, 2.5] (%s)" % (found,))
code, stdout, stderr = run(vector_file, "--color-by", "Direction", "--report", "-o",
                           os.path.join(work, "direction.png"), "--size", "160x120")
image = pixels(os.path.join(work, "direction.png"))
# (left of the scalar bar, which shows the whole table)
colours = set(p for k, p in enumerate(image) if k % 160 < 130 and max(p) - min(p) > 60)
hue_sets = set(max(range(3), key=lambda c: p[c]) for p in colours)  # (its strongest channel)
lines = our_lines(stderr)
check(code == 0 and len(lines) == 1 and "magnitude is 1 everywhere" in lines[0] and
      close(colour_range(stdout, "Colour: Direction (magnitude)"), (1.0, 1.0)) and
      len(hue_sets) == 1,
      "a unit vector (constant magnitude): one colour, not noise, and one line saying so "
      "(%d strongest channels, %s)" % (len(hue_sets), lines))
bad([vector_file, "--color-by", "Velocity", "--component", "W", "-o", out], "--component",
    "--component W on a 3-component array")
scalar_file = os.path.join(data, "carotid.vtk")
bad([scalar_file, "--color-by", "scalars", "--component", "X", "-o", out], "one component",
    "--component on a 1-component array")
bad([bunny, "--component", "X", "-o", out], "--color-by", "--component without --color-by")

# Volumes: 4 unsigned char components as RGBA (VTK's dependent components);
# other components: the line says why.
code, stdout, stderr = run(os.path.join(data, "rgba.vti"), "--volume", "--report", "-o",
                           os.path.join(work, "rgba.png"), "--size", "160x120")
image = pixels(os.path.join(work, "rgba.png"))
reds = sum(1 for r, g, b in image if r > g + 30 and r > b + 30)
greens = sum(1 for r, g, b in image if g > r + 30 and g > b + 30)
check(code == 0 and "as RGBA" in stdout and reds > 30 and greens > 30,
      "--volume on 4 unsigned char components: RGBA (%d red, %d green pixels; exit %d %s)" %
      (reds, greens, code, our_lines(stderr)))
n = 6
float4 = write("float4.vtk", "# vtk DataFile Version 3.0\nf4\nASCII\nDATASET STRUCTURED_POINTS\n"
               "DIMENSIONS %d %d %d\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA %d\n"
               "SCALARS rgba float 4\nLOOKUP_TABLE default\n%s\n" %
               (n, n, n, n ** 3, " ".join("0.5" for _ in range(4 * n ** 3))))
bad([float4, "--volume", "-o", out], "4 components of type float",
    "--volume on 4 float components (the line says why)")
bad([os.path.join(data, "caffeine.pdb"), "--volume", "-o", out], "molecule",
    "--volume on a molecule")
if "IOImport" not in missing_modules:
    bad([os.path.join(data, "boxes.3ds"), "--color-by", "x", "-o", out], "scene",
        "--color-by on an imported scene")
bad([bunny, "--no-pipeline", "--ssao", "-o", out], "--no-pipeline", "--no-pipeline with --ssao")
code, stdout, _ = run("--formats")
check(code == 0 and "vtkExodusIIReader (IOExodus)" in stdout and
      all(("(%s): not in this build's VTK" % m) in stdout or m not in needs.values()
          for m in missing_modules),
      "--formats lists the readers, and those this build lacks")

# Bad input.
missing = os.path.join(work, "no_such_file.vtp")
bad([missing, "-o", os.path.join(work, "x.png")], "no_such_file.vtp", "a missing file")
bad([work, "-o", os.path.join(work, "x.png")], "directory", "a directory")
if os.geteuid() != 0:
    locked = os.path.join(work, "locked.stl")
    with open(locked, "wb") as f:
        f.write(b"solid x\nendsolid x\n")
    os.chmod(locked, 0)
    bad([locked, "-o", os.path.join(work, "x.png")], "locked.stl", "an unreadable file")
else:
    print("note: running as root, who reads any file: the unreadable case is the directory's")
for extension, content in ((".vtp", b"<VTKFile type='PolyData'><broken"),
                           (".vtu", b"\x00\x01garbage"), (".stl", b"\x00" * 10),
                           (".ply", b"ply\nformat nonsense\n"), (".vtk", b"# vtk DataFile\nnonsense"),
                           (".obj", b"this is not an obj file\n"), (".pdb", b"NOTHING HERE\n"),
                           (".slc", b"\x01\x02\x03\x04"), (".dem", b"short"),
                           (".vti", zlib.compress(b"noise")), (".vts", b"<VTKFile")):
    corrupt = os.path.join(work, "corrupt" + extension)
    with open(corrupt, "wb") as f:
        f.write(content)
    bad([corrupt, "-o", os.path.join(work, "x.png")], "corrupt" + extension,
        "a corrupt " + extension)
empty = os.path.join(work, "empty.stl")
open(empty, "wb").close()
bad([empty, "-o", os.path.join(work, "x.png")], "empty.stl", "an empty file")
unknown = os.path.join(work, "data.qqq")
with open(unknown, "w") as f:
    f.write("1 2 3\n")
bad([unknown, "-o", os.path.join(work, "x.png")], ".qqq", "an unknown extension")
bad([os.path.join(data, "Human.vtp"), "--color-by", "Nope", "-o", os.path.join(work, "x.png")],
    "Color", "an unknown array (the line lists the arrays)")
bad([bunny, "-o", os.path.join(work, "x.png"), "--size", "0x0"], "--size", "--size 0x0")
bad([bunny, "-o", os.path.join(work, "x.png"), "--size", "big"], "--size", "--size big")
bad([bunny, "-o", os.path.join(work, "x.png"), "--contour", "abc"], "--contour", "--contour abc")
bad([bunny, "-o", os.path.join(work, "x.png"), "--contour", "150"], "--contour",
    "--contour on data without point scalars")
bad([os.path.join(data, "carotid.vtk"), "-o", os.path.join(work, "x.png"), "--contour", "1e9"],
    "no surface", "--contour outside the scalars' range")
bad([bunny, "-o", os.path.join(work, "x.png"), "--volume"], "--volume", "--volume on a surface")
bad([bunny, "-o", os.path.join(work, "x.png"), "--lights", "-1"], "--lights", "--lights -1")
bad([bunny, "-o", os.path.join(work, "x.png"), "--turntable", "0"], "--turntable", "--turntable 0")
bad([bunny, "-o", os.path.join(work, "x.png"), "--azimuth", "nan"], "--azimuth", "--azimuth nan")
bad([bunny, "-o", os.path.join(work, "x.png"), "--frobnicate"], "--frobnicate", "an unknown option")
bad([bunny, "-o"], "-o", "-o without a value")
bad([bunny], "-o", "no output")
bad(["-o", os.path.join(work, "x.png")], "input", "no input")
bad([bunny, "-o", os.path.join(work, "no_dir", "x.png")], "no_dir", "an output that cannot be written")
code, stdout, _ = run("--help")
check(code == 0 and "usage" in stdout, "--help prints the usage")

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
