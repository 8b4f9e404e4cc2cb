"""The README's Python quick start: the pipeline in three lines, its report
readable from Python, effects that run only when needed."""

from vtkmodules.vtkFiltersSources import vtkSphereSource, vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from vtkdeferred import vtkDeferredPipeline, vtkGBufferPass

from deferred_test_utilities import check, finish, make_window

window, renderer = make_window(160, 120)
plane = vtkPlaneSource()
plane.SetOrigin(-3, -3, -1)
plane.SetPoint1(3, -3, -1)
plane.SetPoint2(-3, 3, -1)
ball = vtkActor()
for source in (plane, vtkSphereSource()):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    ball = actor
renderer.ResetCamera()

# The quick start.
pipeline = vtkDeferredPipeline()
pipeline.SetSSAO(True)
pipeline.SetMotionBlur(True)
renderer.SetPass(pipeline)
window.Render()

report = pipeline.GetFrameReport()
print(report)
stages = {report.GetStageName(i): (report.GetStageRan(i), report.GetStageReason(i),
                                   report.GetStageMilliseconds(i))
          for i in range(report.GetNumberOfStages())}
check(stages["SSAO"][0], "SSAO ran")
check(not stages["Motion blur"][0], "a first frame is not blurred")
check(stages["Motion blur"][1] == "first frame: nothing to compare with", "and says why")
check(not report.HasChannel(vtkGBufferPass.VELOCITY), "no velocity on a still frame")
check(report.GetAllocatedBytes() > 0, "memory is reported")

ball.AddPosition(0.3, 0.0, 0.0)
window.Render()
report = pipeline.GetFrameReport()
check(report.GetStageRan(report.FindStage("Motion blur")), "a moving ball is blurred")
check(report.HasChannel(vtkGBufferPass.VELOCITY), "velocity while moving")

pipeline.SetSSAO(False)
pipeline.SetMotionBlur(False)
window.Render()
report = pipeline.GetFrameReport()
check(report.GetAllocatedBytes() == 0, "lighting only, one light: nothing held")
check("forward shading is cheaper" in report.GetStageReason(report.FindStage("Deferred lighting")),
      "lit forward, and says why")

# Temporal anti-aliasing: a still scene converges in 16 frames.
pipeline.SetAntiAliasing(True)
pipeline.GetTemporalAntiAliasing().SetMaximumHistoryFrames(16)
for frame in range(16):
    window.Render()
report = pipeline.GetFrameReport()
check(report.GetStageRan(report.FindStage("Anti-aliasing")), "anti-aliasing ran")
check(pipeline.GetTemporalAntiAliasing().GetConverged(), "16 still frames: converged")
pipeline.SetAntiAliasing(False)

# Eye-dome lighting: a stage of its own, from Python too.
pipeline.SetEyeDomeLighting(True)
pipeline.GetEyeDomeLightingPass().SetRadius(3.0)
pipeline.GetEyeDomeLightingPass().SetStrength(10.0)
window.Render()
report = pipeline.GetFrameReport()
check(report.GetStageRan(report.FindStage("Eye-dome lighting")), "eye-dome lighting ran")
check(pipeline.GetEyeDomeLightingPass().GetRadius() == 3.0, "its radius is set")
pipeline.SetEyeDomeLighting(False)
window.Render()
check(report.GetStageReason(report.FindStage("Eye-dome lighting")) == "disabled",
      "off again: left out, and why")
pipeline.SetOutlines(True)
pipeline.GetOutlinesPass().SetWidth(2)
pipeline.GetOutlinesPass().SetColor(0.1, 0.1, 0.1)
window.Render()
check(report.GetStageRan(report.FindStage("Outlines")), "outlines ran")
pipeline.SetOutlines(False)

# The stage API from Python: a built-in stage class added as one's own stage
# (here a second eye-dome lighting, at a later point), its declarations
# read back, listed in the report, removed.
import vtkdeferred
extra = vtkdeferred.vtkDeferredEyeDomeLighting()
extra.SetStageName("Second eye-dome lighting")
check(extra.GetReadChannels() == vtkGBufferPass.GetChannelBit(vtkGBufferPass.DEPTH),
      "a stage's declared channels are readable")
check(pipeline.AddStage(extra, vtkdeferred.vtkDeferredStage.BEFORE_OVERLAYS), "a stage is added")
check(pipeline.GetNumberOfStages() == 3 and pipeline.GetStage(2) is extra, "and listed")
window.Render()
check(report.GetStageRan(report.FindStage("Second eye-dome lighting")), "it runs")
check(pipeline.RemoveStage(extra), "and is removed")
window.Render()
check(report.FindStage("Second eye-dome lighting") < 0, "removed: not in the report")

# Settings of the stages are reachable.
pipeline.GetMotionBlurPass().SetMethod(pipeline.GetMotionBlurPass().COVERAGE)
pipeline.GetSSAOPass().SetRadius(0.1)
pipeline.ReleaseGraphicsResources(window)
finish()
