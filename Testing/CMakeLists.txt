# Added by vtk_module_build (TEST_DIRECTORY_NAME ../Testing). The Python
# tests are added from the top level, once the wrapping exists.
# Every GL error fails a test, however VTK drains it: Mesa prints each one
# with MESA_DEBUG=1, and the C++ tests' watch (Cxx/vtkDeferredTestOutput.h)
# prints "GL ERROR:" for each in the windows they make.
function (vtkdeferred_fail_on_gl_errors test_name)
  set_property(TEST "${test_name}" APPEND PROPERTY ENVIRONMENT "MESA_DEBUG=1")
  set_property(TEST "${test_name}" APPEND PROPERTY
    FAIL_REGULAR_EXPRESSION "Mesa: User error" "Mesa: [0-9]+ similar" "GL ERROR:")
endfunction ()
add_subdirectory(Reference)
add_subdirectory(Cxx)
add_subdirectory(Downstream)
