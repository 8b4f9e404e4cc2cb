# The command line for real data, run on every file of Testing/Data and on
# every kind of bad input.
set(tools_python "${Python3_EXECUTABLE}")
# The reader modules this VTK lacks: their formats must be refused, naming them.
set(vtkdeferred_cli_missing_readers)
foreach (component IN LISTS vtkdeferred_cli_reader_components)
  if (NOT TARGET VTK::${component})
    string(APPEND vtkdeferred_cli_missing_readers "${component},")
  endif ()
endforeach ()
if (NOT tools_python)
  set(tools_python python3)
endif ()
add_test(NAME vtkDeferredTools-TestRenderCommand
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRenderCommand.py"
          "$<TARGET_FILE:vtkdeferred-render>" "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/RenderCommand"
          --missing "${vtkdeferred_cli_missing_readers}")
set_tests_properties(vtkDeferredTools-TestRenderCommand PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback")

# Every file of Testing/Data cut and damaged: exit 0 or 2 with one line,
# never a signal or a hang (about 25 s).
add_test(NAME vtkDeferredTools-TestRenderFuzz
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRenderFuzz.py"
          "$<TARGET_FILE:vtkdeferred-render>" "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/RenderFuzz")
set_tests_properties(vtkDeferredTools-TestRenderFuzz PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback" TIMEOUT 900)

# The example programs run and write their pictures; the regression-test
# example compares its picture with its baseline, as an application would.
add_test(NAME vtkDeferredTools-TestExamples
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExamples.py"
          "$<TARGET_FILE_DIR:vtkDeferredQuickStart>" "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_SOURCE_DIR}/Examples" "${CMAKE_BINARY_DIR}/Testing/Temporary/Examples"
          $<$<NOT:$<BOOL:${vtkdeferred_build_python}>>:--without-python>)
set_tests_properties(vtkDeferredTools-TestExamples PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${VTKDEFERRED_PYTHON_DESTINATION};LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
add_test(NAME vtkDeferredTools-SceneRegressionTest
  COMMAND "$<TARGET_FILE:vtkDeferredSceneRegressionTest>" "${CMAKE_SOURCE_DIR}/Testing/Data"
          -V "${CMAKE_SOURCE_DIR}/Examples/Baseline/SceneRegressionTest.png"
          -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(vtkDeferredTools-SceneRegressionTest PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# One report: vtkdeferred-bench all --quick (about a minute), and collect.
add_test(NAME vtkDeferredTools-TestScripts
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestScripts.py" "${CMAKE_SOURCE_DIR}"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/Scripts")
set_tests_properties(vtkDeferredTools-TestScripts PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")

# The README's counts for this VTK (its suite table's row, the CLI's formats),
# against what ctest and the CLI list.
add_test(NAME vtkDeferredTools-TestReadmeFigures
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestReadmeFigures.py"
          "${CMAKE_SOURCE_DIR}/README.md" "${CMAKE_BINARY_DIR}" "${VTK_VERSION}"
          "$<TARGET_FILE:vtkdeferred-render>")
set_tests_properties(vtkDeferredTools-TestReadmeFigures PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback")

add_test(NAME vtkDeferredTools-TestBench
  COMMAND "${tools_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBench.py"
          "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkdeferred-bench"
          "${CMAKE_SOURCE_DIR}/Testing/Benchmarks/Results"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/Bench")
set_tests_properties(vtkDeferredTools-TestBench PROPERTIES
  ENVIRONMENT "LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback" TIMEOUT 900)

# Every GL error fails them (vtkdeferred_fail_on_gl_errors, Testing/CMakeLists.txt).
foreach (test_name IN ITEMS TestRenderCommand TestRenderFuzz TestExamples SceneRegressionTest
    TestBench)
  vtkdeferred_fail_on_gl_errors("vtkDeferredTools-${test_name}")
endforeach ()
