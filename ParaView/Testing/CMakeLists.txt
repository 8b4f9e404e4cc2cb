# The module's injection-point test (../../Testing/Cxx/TestGBufferShaderInjection.cxx,
# not copied), built against ParaView's VTK and the plugin's build of the module,
# and the plugin's pvbatch tests.
set(test_dir "${vtkdeferred_source_dir}/Testing/Cxx")
add_executable(vtkDeferredParaViewCxxTests
  TestGBufferShaderInjectionMain.cxx
  "${test_dir}/TestGBufferShaderInjection.cxx")
target_include_directories(vtkDeferredParaViewCxxTests PRIVATE
  "${test_dir}" "${vtkdeferred_source_dir}/Examples")
target_link_libraries(vtkDeferredParaViewCxxTests PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersModeling VTK::FiltersSources VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::TestingCore VTK::TestingRendering)
vtk_module_autoinit(TARGETS vtkDeferredParaViewCxxTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
set_target_properties(vtkDeferredParaViewCxxTests PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

set(xvfb xvfb-run -a -s "-screen 0 1920x1080x24 -noreset")
add_test(NAME vtkDeferredParaView.TestGBufferShaderInjection
  COMMAND ${xvfb} $<TARGET_FILE:vtkDeferredParaViewCxxTests>)

set(pvbatch "${vtkdeferred_source_dir}/scripts/vtkdeferred-pvbatch")
foreach (ranks IN ITEMS 1 2)
  add_test(NAME vtkDeferredParaView.TestDeferredViewProperties-np${ranks}
    COMMAND ${xvfb} mpirun --allow-run-as-root --oversubscribe -np ${ranks}
      "${pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDeferredViewProperties.py")
  set_tests_properties(vtkDeferredParaView.TestDeferredViewProperties-np${ranks} PROPERTIES
    ENVIRONMENT "VTKDEFERRED_PARAVIEW_BUILD=${CMAKE_BINARY_DIR};VTKDEFERRED_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
    TIMEOUT 300)
endforeach ()

add_test(NAME vtkDeferredParaView.TestDeferredViewProperties-pvpython
  COMMAND ${xvfb} "${vtkdeferred_source_dir}/scripts/vtkdeferred-pvpython"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDeferredViewProperties.py")
set_tests_properties(vtkDeferredParaView.TestDeferredViewProperties-pvpython PROPERTIES
  ENVIRONMENT "VTKDEFERRED_PARAVIEW_BUILD=${CMAKE_BINARY_DIR};VTKDEFERRED_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/pvpython"
  TIMEOUT 300)
