"""Writes the small files of Testing/Data that show each format the command
line reads (kept in the repository; rerun only to change them):

  /usr/bin/python3 scripts/make-format-data.py Testing/Data

VTK's writers (Debian's VTK 9.1 Python) where VTK has one; by hand, from the
formats' specifications, where it has none (NRRD, 3D Studio, glTF, EnSight
Gold, PTS, XYZ, Wavefront with materials, ParaView collections, VTK HDF
through the HDF5 C library: scripts/make-vtkhdf.c).
"""
import base64
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonCore import (vtkDoubleArray, vtkFloatArray, vtkIntArray, vtkPoints,
                                      vtkUnsignedCharArray)
from vtkmodules.vtkCommonDataModel import (vtkImageData, vtkMultiBlockDataSet, vtkPolyData,
                                           vtkRectilinearGrid, vtkStructuredGrid,
                                           vtkUnstructuredGrid, VTK_HEXAHEDRON)
from vtkmodules.vtkFiltersSources import vtkSphereSource, vtkPlaneSource
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOXML import (vtkXMLMultiBlockDataWriter, vtkXMLPolyDataWriter,
                                 vtkXMLRectilinearGridWriter, vtkXMLStructuredGridWriter,
                                 vtkXMLImageDataWriter)
from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.vtkIOGeometry import vtkBYUWriter
from vtkmodules.vtkIOExodus import vtkExodusIIWriter
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

out = sys.argv[1]


def path(*names):
    p = os.path.join(out, *names)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    return p


def write_xml(writer, data, name):
    writer.SetInputData(data)
    writer.SetFileName(path(name))
    writer.SetDataModeToBinary()
    writer.Write()


def field(x, y, z):
    return math.sin(2.0 * x) * math.cos(1.5 * y) + 0.5 * z


# .vtr: a rectilinear grid with a scalar and a vector (its gradient-like flow).
grid = vtkRectilinearGrid()
coords = []
for n, lo, hi in ((12, -1.5, 1.5), (9, -1.0, 1.0), (7, -0.6, 0.6)):
    a = vtkDoubleArray()
    for i in range(n):
        t = i / (n - 1.0)
        a.InsertNextValue(lo + (hi - lo) * t * t * (3 - 2 * t))  # uneven spacing
    coords.append(a)
grid.SetDimensions(12, 9, 7)
grid.SetXCoordinates(coords[0])
grid.SetYCoordinates(coords[1])
grid.SetZCoordinates(coords[2])
scalars = vtkFloatArray()
scalars.SetName("Pressure")
flow = vtkFloatArray()
flow.SetName("Flow")
flow.SetNumberOfComponents(3)
for k in range(7):
    for j in range(9):
        for i in range(12):
            x, y, z = coords[0].GetValue(i), coords[1].GetValue(j), coords[2].GetValue(k)
            scalars.InsertNextValue(field(x, y, z))
            flow.InsertNextTuple3(2.0 * math.cos(2 * x), -1.5 * math.sin(1.5 * y), 0.5 + 0.3 * x)
grid.GetPointData().SetScalars(scalars)
grid.GetPointData().AddArray(flow)
write_xml(vtkXMLRectilinearGridWriter(), grid, "flow.vtr")

# .vts: a curved structured grid (a shell sector).
sgrid = vtkStructuredGrid()
sgrid.SetDimensions(16, 10, 3)
points = vtkPoints()
radius = vtkFloatArray()
radius.SetName("Radius")
for k in range(3):
    for j in range(10):
        for i in range(16):
            r = 1.0 + 0.15 * k
            a = -1.2 + 2.4 * i / 15.0
            h = -0.8 + 1.6 * j / 9.0
            points.InsertNextPoint(r * math.cos(a), r * math.sin(a), h)
            radius.InsertNextValue(r + 0.1 * math.sin(3 * a))
sgrid.SetPoints(points)
sgrid.GetPointData().SetScalars(radius)
write_xml(vtkXMLStructuredGridWriter(), sgrid, "shell.vts")

# .vtm: two blocks, a sphere (poly data) and a box of hexahedra.
sphere = vtkSphereSource()
sphere.SetThetaResolution(24)
sphere.SetPhiResolution(16)
sphere.SetCenter(-1.2, 0, 0)
sphere.Update()
box = vtkUnstructuredGrid()
bp = vtkPoints()
for z in (0, 1):
    for y in (0, 1):
        for x in (0, 1):
            bp.InsertNextPoint(0.5 + 1.2 * x, -0.6 + 1.2 * y, -0.6 + 1.2 * z)
box.SetPoints(bp)
box.Allocate(1)
box.InsertNextCell(VTK_HEXAHEDRON, 8, [0, 1, 3, 2, 4, 5, 7, 6])
blocks = vtkMultiBlockDataSet()
blocks.SetBlock(0, sphere.GetOutput())
blocks.SetBlock(1, box)
writer = vtkXMLMultiBlockDataWriter()
writer.SetInputData(blocks)
writer.SetFileName(path("blocks.vtm"))
writer.SetDataModeToBinary()
writer.Write()


# .pvd: 12 steps of a plane that waves (points move) and 12 of one whose
# scalars change alone (the same points every step).
def wave(step, deform):
    plane = vtkPlaneSource()
    plane.SetResolution(24, 16)
    plane.SetOrigin(-1.5, -1, 0)
    plane.SetPoint1(1.5, -1, 0)
    plane.SetPoint2(-1.5, 1, 0)
    plane.Update()
    poly = vtkPolyData()
    poly.DeepCopy(plane.GetOutput())
    pts = poly.GetPoints()
    heat = vtkFloatArray()
    heat.SetName("Heat")
    phase = 2 * math.pi * step / 12.0
    for i in range(pts.GetNumberOfPoints()):
        x, y, z = pts.GetPoint(i)
        if deform:
            pts.SetPoint(i, x, y, 0.3 * math.sin(2.5 * x + phase))
        heat.InsertNextValue(math.sin(2.0 * x - phase) * math.cos(1.5 * y))
    poly.GetPointData().SetScalars(heat)
    return poly


for name, deform in (("wave", True), ("heat", False)):
    entries = []
    for step in range(12):
        file = "%s_%02d.vtp" % (name, step)
        w = vtkXMLPolyDataWriter()
        w.SetInputData(wave(step, deform))
        w.SetFileName(path("series", file))
        w.SetDataModeToAppended()
        w.Write()
        entries.append('    <DataSet timestep="%g" part="0" file="%s"/>' % (0.5 * step, file))
    with open(path("series", name + ".pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                '  <Collection>\n%s\n  </Collection>\n</VTKFile>\n' % "\n".join(entries))


# Image volumes: .mha (MetaImage, one file), .nrrd (by hand), .vti RGBA.
def blob(i, j, k, n):
    x, y, z = (2.0 * i / (n - 1) - 1, 2.0 * j / (n - 1) - 1, 2.0 * k / (n - 1) - 1)
    return max(0.0, 1.0 - math.sqrt(x * x + 1.5 * y * y + 2 * z * z))


n = 20
image = vtkImageData()
image.SetDimensions(n, n, n)
image.SetSpacing(0.1, 0.1, 0.12)
values = vtkFloatArray()
values.SetName("Density")
raw = bytearray()
for k in range(n):
    for j in range(n):
        for i in range(n):
            v = blob(i, j, k, n)
            values.InsertNextValue(100.0 * v)
            raw.append(int(round(255 * v)))
image.GetPointData().SetScalars(values)
mha = vtkMetaImageWriter()
mha.SetInputData(image)
mha.SetFileName(path("blob.mha"))
mha.SetCompression(False)
mha.Write()
with open(path("blob.nrrd"), "wb") as f:
    f.write(b"NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: %d %d %d\n"
            b"spacings: 0.1 0.1 0.12\nencoding: raw\n\n" % (n, n, n))
    f.write(bytes(raw))
rgba_image = vtkImageData()
rgba_image.SetDimensions(n, n, n)
rgba_image.SetSpacing(0.1, 0.1, 0.1)
rgba = vtkUnsignedCharArray()
rgba.SetName("RGBA")
rgba.SetNumberOfComponents(4)
for k in range(n):
    for j in range(n):
        for i in range(n):
            v = blob(i, j, k, n)
            rgba.InsertNextTuple4(255 * i // (n - 1), 255 * j // (n - 1), 255 - 255 * k // (n - 1),
                                  int(255 * min(1.0, 2 * v)))
rgba_image.GetPointData().SetScalars(rgba)
write_xml(vtkXMLImageDataWriter(), rgba_image, "rgba.vti")


# Exodus II: two element blocks of hexahedra, 12 time steps of a bending
# beam (its points move) with a nodal temperature.
class Beam(VTKPythonAlgorithmBase):
    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType="vtkUnstructuredGrid")
        self.times = [0.1 * k for k in range(12)]

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        key = vtkStreamingDemandDrivenPipeline.TIME_STEPS()
        info.Remove(key)
        for t in self.times:
            info.Append(key, t)
        info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) \
            if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()) else 0.0
        out = vtkUnstructuredGrid.GetData(outInfo)
        nx = 9
        pts = vtkPoints()
        temp = vtkFloatArray()
        temp.SetName("Temperature")
        # Exodus keeps a mesh's coordinates once: motion is its nodal
        # displacement (DISPL), which VTK's reader adds to them.
        displacement = vtkFloatArray()
        displacement.SetName("DISPL")
        displacement.SetNumberOfComponents(3)
        for i in range(nx):
            for z in (0, 1):
                for y in (0, 1):
                    x = 3.0 * i / (nx - 1)
                    bend = 0.15 * math.sin(2 * math.pi * t) * x * x
                    pts.InsertNextPoint(x, 0.5 * y, 0.5 * z)
                    displacement.InsertNextTuple3(0.0, 0.0, bend)
                    temp.InsertNextValue(20 + 10 * x + 5 * math.sin(2 * math.pi * t))
        out.GetPointData().AddArray(displacement)
        out.SetPoints(pts)
        out.Allocate(nx)
        block_ids = vtkIntArray()
        block_ids.SetName("ElementBlockIds")
        for i in range(nx - 1):
            a, b = 4 * i, 4 * (i + 1)
            out.InsertNextCell(VTK_HEXAHEDRON, 8, [a, b, b + 1, a + 1, a + 2, b + 2, b + 3, a + 3])
            block_ids.InsertNextValue(1 if i < (nx - 1) // 2 else 2)
        out.GetCellData().AddArray(block_ids)
        out.GetPointData().AddArray(temp)
        return 1


beam = Beam()
exo = vtkExodusIIWriter()
exo.SetInputConnection(beam.GetOutputPort())
exo.SetFileName(path("beam.exo"))
exo.WriteAllTimeStepsOn()
exo.Write()

# BYU: a sphere's triangles (vtkBYUWriter writes the .g geometry file).
byu = vtkBYUWriter()
byu.SetInputConnection(sphere.GetOutputPort())
byu.SetGeometryFileName(path("sphere.g"))
byu.Write()


# 3D Studio, by hand: two boxes, each with its material (red, blue).
def chunk(cid, payload):
    return struct.pack("<HI", cid, 6 + len(payload)) + payload


def box_mesh(x0):
    v = [(x0 + dx, dy, dz) for dz in (0, 1) for dy in (0, 1) for dx in (0, 1)]
    f = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
         (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    return v, f


def material(name, rgb):
    color = chunk(0x0011, bytes(rgb))
    return chunk(0xAFFF, chunk(0xA000, name + b"\0") + chunk(0xA010, color) +
                 chunk(0xA020, color) + chunk(0xA030, chunk(0x0011, bytes((60, 60, 60)))))


def mesh_object(name, mat, x0):
    v, f = box_mesh(x0)
    verts = chunk(0x4110, struct.pack("<H", len(v)) + b"".join(struct.pack("<3f", *p) for p in v))
    faces_mat = chunk(0x4130, mat + b"\0" + struct.pack("<H", len(f)) +
                      b"".join(struct.pack("<H", i) for i in range(len(f))))
    faces = chunk(0x4120, struct.pack("<H", len(f)) +
                  b"".join(struct.pack("<4H", a, b, c, 7) for a, b, c in f) + faces_mat)
    return chunk(0x4000, name + b"\0" + chunk(0x4100, verts + faces))


edit = chunk(0x3D3D, material(b"Red", (220, 40, 30)) + material(b"Blue", (30, 60, 220)) +
             mesh_object(b"left", b"Red", -1.2) + mesh_object(b"right", b"Blue", 0.4))
with open(path("boxes.3ds"), "wb") as f:
    f.write(chunk(0x4D4D, chunk(0x0002, struct.pack("<I", 3)) + edit))

# glTF 2.0, by hand: a pyramid with a base-colour material, its buffer inline.
pv = [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1), (0, 1.4, 0)]
pi = [0, 1, 2, 0, 2, 3, 0, 4, 1, 1, 4, 2, 2, 4, 3, 3, 4, 0]
vb = b"".join(struct.pack("<3f", *p) for p in pv)
ib = b"".join(struct.pack("<H", i) for i in pi)
ib += b"\0" * ((4 - len(ib) % 4) % 4)
buf = vb + ib
gltf = {
    "asset": {"version": "2.0", "generator": "vtkDeferred make-format-data.py"},
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.6, 0.1, 1.0],
                                            "metallicFactor": 0.0, "roughnessFactor": 0.8}}],
    "buffers": [{"byteLength": len(buf),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(vb), "target": 34962},
                    {"buffer": 0, "byteOffset": len(vb), "byteLength": len(pi) * 2,
                     "target": 34963}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(pv), "type": "VEC3",
                   "min": [-1, 0, -1], "max": [1, 1.4, 1]},
                  {"bufferView": 1, "componentType": 5123, "count": len(pi), "type": "SCALAR"}],
}
with open(path("pyramid.gltf"), "w") as f:
    json.dump(gltf, f, indent=1)

# Wavefront with materials: two boxes, each its own material (mtllib).
with open(path("materials", "boxes.mtl"), "w") as f:
    f.write("newmtl green\nKa 0 0 0\nKd 0.1 0.7 0.2\nKs 0.2 0.2 0.2\nNs 20\n\n"
            "newmtl orange\nKa 0 0 0\nKd 0.9 0.5 0.1\nKs 0.2 0.2 0.2\nNs 20\n")
with open(path("materials", "boxes.obj"), "w") as f:
    f.write("mtllib boxes.mtl\n")
    base = 0
    for name, mat, x0 in (("left", "green", -1.2), ("right", "orange", 0.4)):
        v, faces = box_mesh(x0)
        f.write("o %s\n" % name)
        for p in v:
            f.write("v %g %g %g\n" % p)
        f.write("usemtl %s\n" % mat)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (base + a + 1, base + b + 1, base + c + 1))
        base += len(v)

# EnSight Gold, ASCII, by hand: one part of two hexahedra.
with open(path("ensight", "bricks.case"), "w") as f:
    f.write("FORMAT\ntype: ensight gold\n\nGEOMETRY\nmodel: bricks.geo\n")
xs = [0, 1, 2]
nodes = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in xs]
with open(path("ensight", "bricks.geo"), "w") as f:
    f.write("EnSight Gold geometry\nmade by make-format-data.py\nnode id off\nelement id off\n")
    f.write("part\n%10d\nbricks\ncoordinates\n%10d\n" % (1, len(nodes)))
    for c in range(3):
        for p in nodes:
            f.write("%12.5e\n" % p[c])
    f.write("hexa8\n%10d\n" % 2)
    for i in range(2):
        a = [i, i + 1, i + 4, i + 3]
        b = [k + 6 for k in a]
        f.write("".join("%10d" % (k + 1) for k in a + b) + "\n")

# Point clouds: .pts (count, then x y z intensity r g b) and .xyz (x y z);
# and an XYZ molecule (methane: its atom count first).
with open(path("cloud.pts"), "w") as f:
    count = 400
    f.write("%d\n" % count)
    for i in range(count):
        a, b = 2.399963 * i, 1.0 - 2.0 * (i + 0.5) / count
        r = math.sqrt(1 - b * b)
        x, y, z = r * math.cos(a), r * math.sin(a), b
        f.write("%.5f %.5f %.5f %d %d %d %d\n" % (x, y, z, int(100 * (1 + z)),
                int(127 * (1 + x)), int(127 * (1 + y)), 200))
with open(path("helix.xyz"), "w") as f:
    for i in range(300):
        t = 0.08 * i
        f.write("%.5f %.5f %.5f\n" % (math.cos(t), math.sin(t), 0.05 * t))
with open(path("methane.xyz"), "w") as f:
    f.write("5\nmethane\nC 0.0 0.0 0.0\nH 0.629 0.629 0.629\nH -0.629 -0.629 0.629\n"
            "H -0.629 0.629 -0.629\nH 0.629 -0.629 -0.629\n")

# VRML 2.0, by hand: a face set and a sphere, each with its material.
with open(path("shapes.wrl"), "w") as f:
    f.write("#VRML V2.0 utf8\n"
            "Shape {\n  appearance Appearance { material Material { diffuseColor 0.2 0.5 0.9 } }\n"
            "  geometry IndexedFaceSet {\n"
            "    coord Coordinate { point [ -1 0 -1, 1 0 -1, 1 0 1, -1 0 1, 0 1.2 0 ] }\n"
            "    coordIndex [ 0 1 4 -1, 1 2 4 -1, 2 3 4 -1, 3 0 4 -1, 0 3 2 1 -1 ]\n  }\n}\n"
            "Transform {\n  translation 1.8 0.5 0\n  children [ Shape {\n"
            "    appearance Appearance { material Material { diffuseColor 0.9 0.3 0.2 } }\n"
            "    geometry Sphere { radius 0.5 }\n  } ]\n}\n")

# TIFF: a 2D image (grey levels of a pattern).
from vtkmodules.vtkIOImage import vtkTIFFWriter
plate = vtkImageData()
plate.SetDimensions(48, 32, 1)
grey = vtkUnsignedCharArray()
grey.SetName("Tiff")
for j in range(32):
    for i in range(48):
        grey.InsertNextValue(int(127.5 * (1 + math.sin(0.25 * i) * math.cos(0.3 * j))))
plate.GetPointData().SetScalars(grey)
tiff = vtkTIFFWriter()
tiff.SetInputData(plate)
tiff.SetFileName(path("pattern.tif"))
tiff.Write()

# VTK HDF: VTK 9.1 has no writer, so the HDF5 C library writes it (h5cc, of
# Debian's libhdf5-dev): scripts/make-vtkhdf.c.
with tempfile.TemporaryDirectory() as tmp:
    exe = os.path.join(tmp, "make-vtkhdf")
    subprocess.run(["h5cc", "-o", exe, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   "make-vtkhdf.c"), "-lm"], check=True, cwd=tmp)
    subprocess.run([exe, path("density.vtkhdf")], check=True)
print("written to", out)
