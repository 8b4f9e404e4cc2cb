# The module's injection-point test (../../Testing/Cxx/TestGBufferShaderInjection.cxx,
# not copied), built against ParaView's VTK and the plugin's build of the module,
# and the plugin's pvbatch tests.
set(test_dir "${vtkdeferred_source_dir}/Testing/Cxx")
add_executable(vtkDeferredParaViewCxxTests
  TestGBufferShaderInjectionMain.cxx
  "${test_dir}/TestGBufferShaderInjection.cxx")
target_include_directories(vtkDeferredParaViewCxxTests PRIVATE
  "${test_dir}" "${vtkdeferred_source_dir}/Examples" "${vtkdeferred_source_dir}/Module/Private")
target_link_libraries(vtkDeferredParaViewCxxTests PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::CommonCore VTK::CommonDataModel VTK::DomainsChemistry VTK::DomainsChemistryOpenGL2
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources VTK::ImagingCore
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2 VTK::TestingCore VTK::TestingRendering)
vtk_module_autoinit(TARGETS vtkDeferredParaViewCxxTests
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingVolumeOpenGL2
          VTK::DomainsChemistryOpenGL2)
if (TARGET VTK::opengl) # GL itself (glGetError): VTK up to 9.3 links it through VTK::opengl
  target_link_libraries(vtkDeferredParaViewCxxTests PRIVATE VTK::opengl)
endif ()
# The rows of modules ParaView's VTK may lack (5.11's has neither).
if (TARGET VTK::RenderingLOD)
  target_link_libraries(vtkDeferredParaViewCxxTests PRIVATE VTK::RenderingLOD)
  target_compile_definitions(vtkDeferredParaViewCxxTests PRIVATE VTKDEFERRED_TEST_HAVE_RENDERING_LOD=1)
endif ()
if (TARGET VTK::RenderingImage)
  target_link_libraries(vtkDeferredParaViewCxxTests PRIVATE VTK::RenderingImage)
  target_compile_definitions(vtkDeferredParaViewCxxTests PRIVATE VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE=1)
endif ()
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
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback|Plugin load failed"
    TIMEOUT 300)
endforeach ()

# Selection with every effect on, against ParaView's own view.
foreach (ranks IN ITEMS 1 2)
  add_test(NAME vtkDeferredParaView.TestDeferredViewSelection-np${ranks}
    COMMAND ${xvfb} mpirun --allow-run-as-root --oversubscribe -np ${ranks}
      "${pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDeferredViewSelection.py")
  set_tests_properties(vtkDeferredParaView.TestDeferredViewSelection-np${ranks} PROPERTIES
    ENVIRONMENT "VTKDEFERRED_PARAVIEW_BUILD=${CMAKE_BINARY_DIR};MESA_DEBUG=1"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback|Too many props|Mesa: User error|Plugin load failed"
    TIMEOUT 300)
endforeach ()

add_test(NAME vtkDeferredParaView.TestDeferredViewProperties-pvpython
  COMMAND ${xvfb} "${vtkdeferred_source_dir}/scripts/vtkdeferred-pvpython"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDeferredViewProperties.py")
set_tests_properties(vtkDeferredParaView.TestDeferredViewProperties-pvpython PROPERTIES
  ENVIRONMENT "VTKDEFERRED_PARAVIEW_BUILD=${CMAKE_BINARY_DIR};VTKDEFERRED_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/pvpython"
  TIMEOUT 300)

# Partition invariance: RenderPartitioned.py draws every effect at 1, 2 and 4
# ranks (4 oversubscribed), ComparePartitions.py then holds the 2- and 4-rank
# pictures against the 1-rank ones (Debian's Python and VTK 9.1: no
# PYTHONPATH), and the fresh 1-rank pictures of the contour against the
# committed baselines in Baseline/. Fixtures order them: the compare tests
# pull in and wait for the renders they read.
set(partitions_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/partitions")
set(compare_partitions env -u PYTHONPATH /usr/bin/python3
  "${CMAKE_CURRENT_SOURCE_DIR}/ComparePartitions.py")
foreach (ranks IN ITEMS 1 2 4)
  set(name vtkDeferredParaView.RenderPartitioned-np${ranks})
  add_test(NAME ${name}
    COMMAND ${xvfb} mpirun --allow-run-as-root --oversubscribe -np ${ranks}
      "${pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/RenderPartitioned.py" "${partitions_dir}")
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "VTKDEFERRED_PARAVIEW_BUILD=${CMAKE_BINARY_DIR}"
    FIXTURES_SETUP "vtkDeferredParaViewPartitions-np${ranks}"
    # 20-60 s here (4 ranks on 2 cores the longest).
    TIMEOUT 240)
endforeach ()

add_test(NAME vtkDeferredParaView.ComparePartitions
  COMMAND ${compare_partitions} "${partitions_dir}"
    --check lighting ssao edl outlines antialiasing motionblur all --markdown "${partitions_dir}/partitions.md")
set_tests_properties(vtkDeferredParaView.ComparePartitions PROPERTIES
  FIXTURES_REQUIRED "vtkDeferredParaViewPartitions-np1;vtkDeferredParaViewPartitions-np2;vtkDeferredParaViewPartitions-np4"
  TIMEOUT 60)

add_test(NAME vtkDeferredParaView.CompareBaselines
  COMMAND ${compare_partitions} "${partitions_dir}"
    --against "${CMAKE_CURRENT_SOURCE_DIR}/Baseline" --check lighting ssao edl outlines antialiasing motionblur)
set_tests_properties(vtkDeferredParaView.CompareBaselines PROPERTIES
  FIXTURES_REQUIRED "vtkDeferredParaViewPartitions-np1"
  TIMEOUT 60)

# Through pvserver: the plugin on the client only (CreateView fails cleanly)
# and on both sides (the view renders on the server, SSAO after compositing).
foreach (mode IN ITEMS missing both)
  add_test(NAME vtkDeferredParaView.TestClientServer-${mode}
    COMMAND ${xvfb} bash "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.sh" ${mode})
  set_tests_properties(vtkDeferredParaView.TestClientServer-${mode} PROPERTIES TIMEOUT 180)
endforeach ()

# The README's suite table's row for the plugin counts the tests listed here.
add_test(NAME vtkDeferredParaView.TestReadmeFigures
  COMMAND env -u PYTHONPATH /usr/bin/python3
          "${vtkdeferred_source_dir}/Testing/Tools/TestReadmeFigures.py"
          "${vtkdeferred_source_dir}/README.md" "${CMAKE_BINARY_DIR}" "9.2")
set_tests_properties(vtkDeferredParaView.TestReadmeFigures PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")
