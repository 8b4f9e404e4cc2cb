# Python tests run the system Python (where vtkmodules lives) on the build
# tree's vtkdeferred package.
set(python_path "${CMAKE_BINARY_DIR}/${VTKDEFERRED_PYTHON_DESTINATION}")
foreach (test_name IN ITEMS TestGBufferPython TestDeferredLightingPython TestDeferredPipelinePython)
  add_test(NAME "vtkDeferredPython-${test_name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${test_name}.py")
  set_tests_properties("vtkDeferredPython-${test_name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${python_path}:${CMAKE_CURRENT_SOURCE_DIR};LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
  vtkdeferred_fail_on_gl_errors("vtkDeferredPython-${test_name}")
endforeach ()
