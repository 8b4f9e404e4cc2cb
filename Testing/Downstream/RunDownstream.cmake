# cmake -DBUILD_TREE=... -DPROJECT_SOURCE=... -DWORK=... -P RunDownstream.cmake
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
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK}/build")
run("${WORK}/build/downstream")
message(STATUS "downstream project built and ran against ${prefix}")
