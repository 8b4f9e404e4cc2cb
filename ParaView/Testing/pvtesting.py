"""Helpers shared by the plugin's test and benchmark scripts: a PNG as an
array, and the root window's picture as the last render left it. Uses only
vtkmodules and numpy, so it loads under pvbatch (ParaView's VTK 9.2) and
under Debian's /usr/bin/python3 (VTK 9.1) alike."""
import os

from vtkmodules.util.numpy_support import vtk_to_numpy


def load_png(path):
    """The RGB pixels of a PNG as an int array of shape (height, width, 3)."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)


def capture_window(view, path):
    """Write the view's window as it is after the last render (no re-render:
    a re-render of an unchanged camera is a still frame, without motion
    blur)."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ShouldRerenderOff()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(w2i.GetOutputPort())
    writer.Write()


def ensure_plugin(ns):
    """Load the vtkDeferred plugin unless it is loaded already. The wrappers
    (scripts/vtkdeferred-pvbatch, -pvpython) put it on PV_PLUGIN_PATH, where
    ParaView loads it at start; loading it again through LoadDistributedPlugin
    makes ParaView 5.11's pvbatch log "Plugin load failed: No plugin loaded
    yet." although the plugin is loaded."""
    from paraview import servermanager
    from paraview.simple import LoadDistributedPlugin
    info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
    for cc in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(cc) == "vtkDeferred" and info.GetPluginLoaded(cc):
            return
    LoadDistributedPlugin("vtkDeferred", remote=False, ns=ns)


failures = []


def check(ok, what):
    """Print the check as ok or FAILED (which fails the ctest run) and keep
    the failed ones in `failures`."""
    print(("ok:     " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)
    return ok


def ranks():
    """The number of MPI ranks the script runs on."""
    from paraview import servermanager
    return servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
