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

  python3 TestRenderCommand.py BINARY DATA_DIR WORK_DIR [--without-mni]
"""
import os
import re
import shutil
import subprocess
import sys
import zlib
import struct

from png_pixels import pixels

binary, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
with_mni = "--without-mni" not in sys.argv[4:]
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


# Every data file renders.
files = sorted(f for f in os.listdir(data) if os.path.isfile(os.path.join(data, f)))
for name in files:
    out = os.path.join(work, name + ".png")
    code, _, stderr = run(os.path.join(data, name), "-o", out, "--size", "200x150")
    check(code == 0 and png_size(out) == (200, 150), "%s renders (exit %d %s)" %
          (name, code, our_lines(stderr)))
check(len(files) >= 11, "the data holds every kind of file (%d files)" % len(files))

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
          "COLOR_SCALARS rgb 3\n0 1 0 0 1 0 0 1 0 0 1 0\n")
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
    bad([mni, "-o", os.path.join(work, "x.png")], "MNI object file",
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
unknown = os.path.join(work, "data.xyz")
with open(unknown, "w") as f:
    f.write("1 2 3\n")
bad([unknown, "-o", os.path.join(work, "x.png")], ".xyz", "an unknown extension")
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
