include_directories("${CMAKE_SOURCE_DIR}/Examples")

vtk_add_test_cxx(vtkDeferredCxxTests tests
  TestGBufferAlbedo.cxx
  TestGBufferNormal.cxx
  TestGBufferDepth.cxx
  TestGBufferMaterial.cxx
  TestGBufferVelocity.cxx
  TestGBufferParallel.cxx
  )
vtk_test_cxx_executable(vtkDeferredCxxTests tests RENDERING_FACTORY)
