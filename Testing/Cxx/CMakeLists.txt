include_directories("${CMAKE_SOURCE_DIR}/Examples")

# Regression images (baselines in ../Data/Baseline, each looked at before it
# was committed) and numeric tests (NO_VALID) that assert tolerances.
vtk_add_test_cxx(vtkDeferredCxxTests tests
  TestGBufferAlbedo.cxx
  TestGBufferNormal.cxx
  TestGBufferDepth.cxx
  TestGBufferMaterial.cxx
  TestGBufferVelocity.cxx
  TestGBufferParallel.cxx
  TestGBufferComposite.cxx
  TestDeferredLightingMixedScene.cxx
  TestDeferredLightingManyLights.cxx
  TestSSAOImages.cxx
  TestMotionBlurSlideCases.cxx
  TestDeferredPipelineImages.cxx
  TestRealDataCan.cxx
  TestRealDataBunny.cxx
  TestRealDataStHelens.cxx
  TestRealDataCarotid.cxx
  TestRealDataMultiblock.cxx
  TestRealDataViewports.cxx
  TestRealDataCaffeine.cxx
  TestTemporalAntiAliasingImage.cxx
  TestEyeDomeLightingImage.cxx
  TestOutlinesImage.cxx
  TestGBufferVelocityActor.cxx,NO_VALID
  TestGBufferVelocityCamera.cxx,NO_VALID
  TestGBufferTracker.cxx,NO_VALID
  TestGBufferTargetFailure.cxx,NO_VALID
  TestDeferredPipelineBadInput.cxx,NO_VALID
  TestDeferredPipelineAssembly.cxx,NO_VALID
  TestDeferredPipelineReport.cxx,NO_VALID
  TestDeferredStage.cxx,NO_VALID
  TestPipelineSharing.cxx,NO_VALID
  TestGBufferShaderInjection.cxx,NO_VALID
  TestGBufferGlyphs.cxx,NO_VALID
  TestGBufferPointGaussian.cxx,NO_VALID
  TestGBufferImageSlice.cxx,NO_VALID
  TestGBufferForwardDepth.cxx,NO_VALID
  TestGBufferCompositeBlocks.cxx,NO_VALID
  TestDeferredMotionTracker.cxx,NO_VALID
  TestGBufferNormalAccuracy.cxx,NO_VALID
  TestGBufferPositionReconstruction.cxx,NO_VALID
  TestGBufferLargeCoordinates.cxx,NO_VALID
  TestGBufferBadInput.cxx,NO_VALID
  TestGBufferChannels.cxx,NO_VALID
  TestDeferredLightingParity.cxx,NO_VALID
  TestDeferredLightingStability.cxx,NO_VALID
  TestDeferredLightingCulling.cxx,NO_VALID
  TestSSAOReference.cxx,NO_VALID
  TestSSAOStability.cxx,NO_VALID
  TestSSAOUnlit.cxx,NO_VALID
  TestSSAOTemporal.cxx,NO_VALID
  TestSSAOConvex.cxx,NO_VALID
  TestMotionBlurStatic.cxx,NO_VALID
  TestMotionBlurHold.cxx,NO_VALID
  TestMotionBlurDeforming.cxx,NO_VALID
  TestMotionBlurSubFrames.cxx,NO_VALID
  TestMotionBlurStability.cxx,NO_VALID
  TestMotionBlurReference.cxx,NO_VALID
  TestMotionBlurTargets.cxx,NO_VALID
  TestTemporalAntiAliasing.cxx,NO_VALID
  TestSetterGuards.cxx,NO_VALID
  TestReleaseOnDestruction.cxx,NO_VALID
  TestReleaseWindow.cxx,NO_VALID
  TestSoak.cxx,NO_VALID
  TestCompositedEffects.cxx,NO_VALID
  TestGLFreeUnits.cxx,NO_VALID
  TestRenderWindowSystem.cxx,NO_VALID
  TestMultisampledWindow.cxx,NO_VALID
  TestFirstFrame.cxx,NO_VALID
  TestMotionBlurEveryProp.cxx,NO_VALID
  TestMotionBlurStillProps.cxx,NO_VALID
  TestPipelineLifecycle.cxx,NO_VALID
  TestEffectOptions.cxx,NO_VALID
  TestEyeDomeLighting.cxx,NO_VALID
  TestOutlines.cxx,NO_VALID
  TestGLErrorWatch.cxx,NO_VALID
  TestPipelineSelection.cxx,NO_VALID
  TestPipelineCompositions.cxx,NO_VALID
  TestPipelineInteraction.cxx,NO_VALID
  )
vtk_test_cxx_executable(vtkDeferredCxxTests tests RENDERING_FACTORY)

# Every GL error fails these tests (vtkdeferred_fail_on_gl_errors, ../CMakeLists.txt),
# but TestGLErrorWatch, which makes them on purpose, and TestReleaseWindow,
# where VTK 9.1's own drawing errs after the window's
# ReleaseGraphicsResources() (it checks the new window's errors itself).
foreach (test_source IN LISTS tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  if (NOT test_name MATCHES "^(TestGLErrorWatch|TestReleaseWindow)$")
    vtkdeferred_fail_on_gl_errors("vtkDeferred::RenderingDeferredCxx-${test_name}")
  endif ()
endforeach ()
target_link_libraries(vtkDeferredCxxTests PRIVATE vtkDeferredReference)
# Both are TEST_DEPENDS here (the ParaView plugin's build of
# TestGBufferShaderInjection goes without them).
target_compile_definitions(vtkDeferredCxxTests PRIVATE
  VTKDEFERRED_TEST_HAVE_RENDERING_LOD=1 VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE=1)
# Real datasets, copied from ../shared/data into Testing/Data.
target_compile_definitions(vtkDeferredCxxTests PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")

# The parity, SSAO, blur and anti-aliasing tests once more in VTK's default
# window, which is multisampled (vtkGBufferTest::MakeWindow leaves the
# window's samples alone when VTKDEFERRED_TEST_WINDOW=default).
foreach (test_name IN ITEMS TestDeferredLightingParity TestSSAOReference TestMotionBlurReference
    TestTemporalAntiAliasing)
  add_test(NAME "vtkDeferred::RenderingDeferredCxx-${test_name}-DefaultWindow"
    COMMAND vtkDeferredCxxTests ${test_name})
  set_tests_properties("vtkDeferred::RenderingDeferredCxx-${test_name}-DefaultWindow" PROPERTIES
    ENVIRONMENT "VTKDEFERRED_TEST_WINDOW=default"
    FAIL_REGULAR_EXPRESSION "FAILED"
    LABELS "vtkDeferred::RenderingDeferred")
  vtkdeferred_fail_on_gl_errors("vtkDeferred::RenderingDeferredCxx-${test_name}-DefaultWindow")
endforeach ()

