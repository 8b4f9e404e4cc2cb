"""The example programs run and write their pictures.

Each C++ example (QuickStart, Turntable, ManyLights, DepthCues) and the
Python quick start runs on the repository's data and writes a PNG of the
expected size that is not blank (more than 100 distinct colours);
SceneRegressionTest is its own ctest (it compares with a baseline).

  python3 TestExamples.py BIN_DIR DATA_DIR EXAMPLES_DIR WORK_DIR
"""
import os
import struct
import subprocess
import sys
import zlib

bin_dir, data, examples, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def png(path):
    """(width, height, distinct RGB colours) of an 8-bit RGB(A) PNG, or None."""
    try:
        raw = open(path, "rb").read()
    except OSError:
        return None
    if raw[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    pos, chunks, idat = 8, {}, b""
    while pos < len(raw):
        length, kind = struct.unpack(">I4s", raw[pos:pos + 8])
        body = raw[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            chunks["IHDR"] = body
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = struct.unpack(">IIBB", chunks["IHDR"][:10])
    channels = {2: 3, 6: 4}.get(colour)
    if depth != 8 or channels is None:
        return width, height, 0
    data_ = zlib.decompress(idat)
    stride = width * channels
    colours, previous, pos = set(), bytearray(stride), 0
    for _ in range(height):
        kind, line = data_[pos], bytearray(data_[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(0, stride, channels * 7):  # a sample of the pixels
            colours.add(bytes(line[x:x + 3]))
        previous = line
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
run("quick_start.py", [sys.executable, os.path.join(examples, "Python", "quick_start.py"),
                       os.path.join(data, "bunny.ply"), os.path.join(work, "quick_start_py.png")],
    [os.path.join(work, "quick_start_py.png")], (400, 300))
run("Turntable", [exe("vtkDeferredTurntable"), os.path.join(data, "gears.stl"),
                  os.path.join(work, "turntable"), "3"],
    [os.path.join(work, "turntable_%04d.png" % k) for k in range(3)], (400, 300))
run("ManyLights", [exe("vtkDeferredManyLights"), os.path.join(data, "bunny.ply"),
                   os.path.join(work, "many_lights.png"), "256"],
    [os.path.join(work, "many_lights.png")], (400, 300))
run("DepthCues", [exe("vtkDeferredDepthCues"), data, os.path.join(work, "depth_cues.png")],
    [os.path.join(work, "depth_cues.png")], (800, 600))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
