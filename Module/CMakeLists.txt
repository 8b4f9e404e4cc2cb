set(classes
  vtkDeferredCompositedEffects
  vtkDeferredEyeDomeLighting
  vtkDeferredFrameContext
  vtkDeferredFrameReport
  vtkDeferredLightingPass
  vtkDeferredMotionTracker
  vtkDeferredOutlines
  vtkDeferredPipeline
  vtkDeferredSSAOPass
  vtkDeferredStage
  vtkDeferredTemporalAntiAliasing
  vtkGBufferPass
  vtkGBufferVolumeFront
  vtkRadiusMotionBlurPass)

# The module's own helpers: not installed, not wrapped (Module/Private).
set(private_classes
  Private/vtkDeferredAmbientOcclusion
  Private/vtkDeferredEffectStages
  Private/vtkDeferredPipelineStages
  Private/vtkDeferredFrameGraph
  Private/vtkDeferredLightBinning
  Private/vtkDeferredPropCompositor
  Private/vtkDeferredSelectionRender
  Private/vtkDeferredStageList
  Private/vtkGBufferCodec
  Private/vtkGBufferDeformation
  Private/vtkGBufferDisplay
  Private/vtkGBufferForwardDepth
  Private/vtkGBufferFromDepth
  Private/vtkGBufferMotion
  Private/vtkGBufferShaderInjection
  Private/vtkGBufferTargets
  Private/vtkMotionBlurSubFrames)

# Shaders are kept as .glsl files and turned into C strings at build time.
set(shader_files
  glsl/vtkDeferredCopyFS.glsl
  glsl/vtkDeferredEyeDomeLightingFS.glsl
  glsl/vtkDeferredLightDepthFS.glsl
  glsl/vtkDeferredLightingFS.glsl
  glsl/vtkDeferredOutlinesFS.glsl
  glsl/vtkGBufferCommon.glsl
  glsl/vtkGBufferDisplayFS.glsl
  glsl/vtkGBufferForwardDepthFS.glsl
  glsl/vtkGBufferFromDepthFS.glsl
  glsl/vtkGBufferVelocityFS.glsl
  glsl/vtkGBufferVolumeFrontFS.glsl
  glsl/vtkGBufferWindowPositionFS.glsl
  glsl/vtkMotionBlurCommon.glsl
  glsl/vtkMotionBlurFS.glsl
  glsl/vtkMotionBlurSubFramesFS.glsl
  glsl/vtkMotionBlurTileMaxFS.glsl
  glsl/vtkMotionBlurTilesVS.glsl
  glsl/vtkSSAOAccumulateFS.glsl
  glsl/vtkSSAOBlurFS.glsl
  glsl/vtkSSAODisplayFS.glsl
  glsl/vtkSSAOFS.glsl
  glsl/vtkSSAOSampleFS.glsl
  glsl/vtkTemporalAntiAliasingFS.glsl)

set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_SYMBOL "VTKRENDERINGDEFERRED_NO_EXPORT"
    EXPORT_HEADER "vtkRenderingDeferredModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(vtkDeferred::RenderingDeferred
  CLASSES         ${classes}
  SOURCES         ${shader_sources}
  HEADERS         vtkGBufferChannels.h
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${shader_headers} Private/vtkDeferredPassUtilities.h
                  Private/vtkDeferredStageCost.h
                  Private/vtkDeferredCompatibility.h)
# The VTK version differences: one private header (the tests include it too).
vtk_module_include(vtkDeferred::RenderingDeferred
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Private")
