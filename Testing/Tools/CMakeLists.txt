# The command line for real data, run on every file of Testing/Data and on
# every kind of bad input.
set(tools_python "${Python3_EXECUTABLE}")
if (NOT tools_python)
  set(tools_python python3)
endif ()
add_test(NAME vtkDeferredTools-TestRenderCommand
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRenderCommand.py"
          "$<TARGET_FILE:vtkdeferred-render>" "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/RenderCommand")
set_tests_properties(vtkDeferredTools-TestRenderCommand PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
