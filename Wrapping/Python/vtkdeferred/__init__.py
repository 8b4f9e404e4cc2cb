"""vtkdeferred: deferred rendering for VTK.

    from vtkdeferred import vtkDeferredPipeline
    pipeline = vtkDeferredPipeline()      # deferred lighting, effects off
    pipeline.SetSSAO(True)
    pipeline.SetMotionBlur(True)
    renderer.SetPass(pipeline)
    window.Render()
    print(pipeline.GetFrameReport())     # what ran, what was left out and why
"""
# The base classes (vtkOpenGLRenderPass, ...) must be known to Python first.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkRenderingDeferred import *  # noqa: F401,F403
