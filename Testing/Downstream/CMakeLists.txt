# Installs the build tree into a scratch prefix, then configures, builds and
# runs a small project that uses find_package(vtkDeferred).
add_test(NAME vtkDeferred-Downstream
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_TREE=${CMAKE_BINARY_DIR}"
    "-DPROJECT_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project"
    "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DEXAMPLES_DIR=${CMAKE_SOURCE_DIR}/Examples"
    "-DVTK_DIR=${VTK_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties(vtkDeferred-Downstream PROPERTIES TIMEOUT 600)
vtkdeferred_fail_on_gl_errors(vtkDeferred-Downstream)
