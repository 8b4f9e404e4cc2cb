"""SSAO and eye-dome lighting in VTK's default (multisampled) window: the
pipeline against VTK's own passes, with the pipeline's automatic
anti-aliasing on (the default there) and off.

Three real-data files of Testing/Data, each in a window that asks for 8
samples, 1280x720 unless --size. For each file, every configuration draws 2
warm-up frames and N timed ones (the camera turning 0.2 degree a frame: the
steady state of an interactive view; a frame after the first is not a
first frame), in R rounds, in a new shuffled order each round; medians and
quartiles of every timed frame, as multiples of VTK's plain frame in that
window. Prints a table; with --csv, writes it.

  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" /usr/bin/python3 \\
    Testing/Benchmarks/DefaultWindowEffects.py --build build [--size W H] \\
    [--frames N] [--rounds R] [--csv out.csv]
"""
import argparse
import os
import random
import statistics
import sys
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build")
    parser.add_argument("--size", nargs=2, type=int, default=[1280, 720])
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--csv")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "lib", "python3", "dist-packages"))
    import vtk
    from vtkdeferred import vtkDeferredPipeline

    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")
    files = ["bunny.ply", "gears.stl", "Human.vtp"]
    w, h = args.size

    def reader_for(name):
        path = os.path.join(data, name)
        ext = name.rsplit(".", 1)[1]
        r = {"ply": vtk.vtkPLYReader, "stl": vtk.vtkSTLReader,
             "vtp": vtk.vtkXMLPolyDataReader}[ext]()
        r.SetFileName(path)
        normals = vtk.vtkPolyDataNormals()
        normals.SetInputConnection(r.GetOutputPort())
        return normals

    def make_view(name):
        window = vtk.vtkRenderWindow()
        window.SetMultiSamples(8)  # VTK's default window
        window.SetOffScreenRendering(1)
        window.SetSize(w, h)
        renderer = vtk.vtkRenderer()
        window.AddRenderer(renderer)
        mapper = vtk.vtkPolyDataMapper()
        normals = reader_for(name)
        normals.Update()
        mapper.SetInputData(normals.GetOutput())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        renderer.AddActor(actor)
        renderer.SetBackground(0.32, 0.34, 0.43)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Elevation(20)
        renderer.ResetCameraClippingRange()
        return window, renderer

    def vtk_ssao(renderer):
        ssao = vtk.vtkSSAOPass()
        ssao.SetDelegatePass(vtk.vtkRenderStepsPass())
        bounds = renderer.ComputeVisiblePropBounds()
        ssao.SetRadius(0.05 * max(bounds[1] - bounds[0], bounds[3] - bounds[2]))
        ssao.SetKernelSize(32)
        return ssao

    def vtk_edl(renderer):
        steps = vtk.vtkRenderStepsPass()
        edl = vtk.vtkEDLShading()
        edl.SetDelegatePass(steps)
        return edl

    def pipeline(effect, automatic):
        p = vtkDeferredPipeline()
        if effect == "ssao":
            p.SSAOOn()
        else:
            p.EyeDomeLightingOn()
        p.SetAutomaticAntiAliasing(automatic)
        return p

    configurations = [
        ("VTK plain", lambda r: None),
        ("vtkSSAOPass", vtk_ssao),
        ("pipeline + SSAO", lambda r: pipeline("ssao", True)),
        ("pipeline + SSAO, automatic AA off", lambda r: pipeline("ssao", False)),
        ("vtkEDLShading", vtk_edl),
        ("pipeline + EDL", lambda r: pipeline("edl", True)),
        ("pipeline + EDL, automatic AA off", lambda r: pipeline("edl", False)),
    ]
    rows = []
    print("%dx%d, window asks for 8 samples, %d rounds x %d frames, camera turning 0.2 deg a frame"
          % (w, h, args.rounds, args.frames))
    for name in files:
        views = []
        for label, make in configurations:
            window, renderer = make_view(name)
            views.append((label, window, renderer, make(renderer)))
        times = {label: [] for label, _ in configurations}
        for rnd in range(args.rounds):
            order = list(range(len(views)))
            random.Random(rnd).shuffle(order)
            for index in order:
                label, window, renderer, p = views[index]
                renderer.SetPass(p)
                pixels = vtk.vtkUnsignedCharArray()
                for frame in range(-2, args.frames):
                    renderer.GetActiveCamera().Azimuth(0.2)
                    start = time.perf_counter()
                    window.Render()
                    window.GetPixelData(0, 0, 0, 0, 0, pixels, 0)  # the frame is done
                    if frame >= 0:
                        times[label].append(1000.0 * (time.perf_counter() - start))
        base = statistics.median(times["VTK plain"])
        samples = views[0][1].GetMultiSamples()
        for label, _ in configurations:
            t = sorted(times[label])
            median = statistics.median(t)
            q1, q3 = t[len(t) // 4], t[(3 * len(t)) // 4]
            rows.append((name, label, samples, median, q1, q3, median / base))
        for label, window, renderer, p in views:
            renderer.SetPass(None)
            if p is not None:
                p.ReleaseGraphicsResources(window)
    print("%-10s %-36s %7s %9s %17s %7s" % ("file", "configuration", "samples", "median ms",
                                              "quartiles ms", "x VTK"))
    for row in rows:
        print("%-10s %-36s %7d %9.2f %8.2f-%-8.2f %6.2fx" % row)
    if args.csv:
        with open(args.csv, "w") as out:
            out.write("file,configuration,samples,median_ms,q1_ms,q3_ms,ratio\n")
            for row in rows:
                out.write("%s,%s,%d,%.3f,%.3f,%.3f,%.4f\n" % row)


if __name__ == "__main__":
    main()
