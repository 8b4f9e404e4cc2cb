"""vtkdeferred-render, the command line for real data.

Every file in Testing/Data renders (exit 0, a PNG of the asked size); the
options do what they say (--turntable N writes N frames, --report prints
the frame report, --volume, --contour, --color-by, --ssao, --motion-blur,
--anti-aliasing, --lights); and every bad input gets one line on stderr
that names the problem, and exit code 2, never a crash:
a missing file, a directory, a corrupt file of each kind, an empty file, an
unknown extension, an unknown array (the line lists the arrays there are),
bad options and values.

  python3 TestRenderCommand.py BINARY DATA_DIR WORK_DIR
"""
import os
import subprocess
import sys
import zlib
import struct

binary, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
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

# Bad input.
bunny = os.path.join(data, "bunny.ply")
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
