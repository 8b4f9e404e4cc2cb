# cmake -DBUILD_TREE=... -DPROJECT_SOURCE=... -DWORK=... -DEXAMPLES_DIR=... [-DVTK_DIR=...]
#   -P RunDownstream.cmake
# The downstream project is configured with only the installed vtkDeferred on
# CMAKE_PREFIX_PATH: its package finds the VTK it was built against by itself
# (VTK_DIR, when given, is only checked against what it found).
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/install")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (result)
    message(FATAL_ERROR "Failed (${result}): ${ARGN}")
  endif ()
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_TREE}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${PROJECT_SOURCE}" -B "${WORK}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
  "-DVTKDEFERRED_EXAMPLES_DIR=${EXAMPLES_DIR}")
run("${CMAKE_COMMAND}" --build "${WORK}/build")
if (VTK_DIR)
  file(READ "${WORK}/build/vtk-dir.txt" found)
  get_filename_component(found "${found}" REALPATH)
  get_filename_component(expected "${VTK_DIR}" REALPATH)
  if (NOT found STREQUAL expected)
    message(FATAL_ERROR "The downstream project found VTK in ${found}, not ${expected}")
  endif ()
  message(STATUS "downstream project: VTK from ${found}")
endif ()
run("${WORK}/build/downstream")
message(STATUS "downstream project built and ran against ${prefix}")
