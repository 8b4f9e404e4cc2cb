"""vtkdeferred: deferred rendering passes for VTK.

    from vtkdeferred import vtkGBufferPass
    gbuffer = vtkGBufferPass()
    gbuffer.RequestChannel(vtkGBufferPass.NORMAL)
    renderer.SetPass(gbuffer)
"""
# The base classes (vtkOpenGLRenderPass, ...) must be known to Python first.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkRenderingDeferred import *  # noqa: F401,F403
