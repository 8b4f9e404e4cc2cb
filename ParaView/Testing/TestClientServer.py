"""DeferredRenderView through pvserver (run by TestClientServer.sh).

    vtkdeferred-pvpython TestClientServer.py PORT missing|both

"missing": the client loads the plugin on its own side only (the server has
not got it): CreateView('DeferredRenderView') must fail with ParaView's
error naming the view (no crash, no hang). "both": the client loads it on
both sides (LoadPlugin with remote=False and True): the view renders on the
server, whose frame report says deferred lighting ran and SSAO ran after
compositing.
"""
import sys

from paraview.simple import *

port, mode = int(sys.argv[1]), sys.argv[2]
Connect("localhost", port)
failures = []
if mode == "missing":
    LoadDistributedPlugin("vtkDeferred", remote=False, ns=globals())
    try:
        CreateView("DeferredRenderView")
        failures.append("a view the server does not know was created")
    except RuntimeError as error:
        # ParaView's own error, naming the view: ('Failed to create
        # requested view', 'DeferredRenderView'); any other is a failure.
        text = str(error)
        if "Failed to create" in text and "DeferredRenderView" in text:
            print("ok: without the server side, CreateView fails: %s" % (error,))
        else:
            failures.append("CreateView failed with another error: %s" % (error,))
else:
    # By path on each side (the server was started without PV_PLUGIN_PATH,
    # so LoadDistributedPlugin would not find it there).
    import os
    plugin = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build",
                          "paraview", "lib", "paraview-5.11", "plugins", "vtkDeferred",
                          "vtkDeferred.so")
    LoadPlugin(plugin, remote=False, ns=globals())
    LoadPlugin(plugin, remote=True, ns=globals())
    view = CreateView("DeferredRenderView")
    view.ViewSize = [200, 150]
    Show(Contour(Input=Wavelet(), ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0]), view)
    ResetCamera(view)
    view.SSAO = 1
    Render(view)
    view.UpdatePropertyInformation()
    report = view.GetProperty("FrameReport").GetElement(0) or ""
    print(report)
    if "Deferred lighting: ran" not in report or "Composited SSAO: ran" not in report:
        failures.append("the server's frame report lacks deferred lighting or SSAO")
    # (A pvpython client that leaves by sys.exit() with a view alive gets an
    # X error, GLXBadContext, after its work is done; ParaView's own
    # RenderView does the same. Deleting the view and disconnecting first
    # avoids it.)
    Delete(view)
    del view
Disconnect()
for failure in failures:
    print("FAILED: " + failure)
print("TestClientServer %s: %s" % (mode, "FAILED" if failures else "OK"))
sys.exit(1 if failures else 0)
