"""What the Python tests share: counted checks and a small offscreen window."""
import sys

from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

failures = []


def check(ok, what):
    """Count and print a failed check."""
    if not ok:
        failures.append(what)
        print("FAILED:", what)


def make_window(width=160, height=120):
    """An offscreen window without multisampling and its renderer."""
    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    return window, renderer


def finish():
    """Print the outcome and exit with it."""
    print("all checks passed" if not failures else "%d checks failed" % len(failures))
    sys.exit(1 if failures else 0)
