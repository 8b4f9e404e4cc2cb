cmake_minimum_required(VERSION 3.16)
project(vtkDeferredDownstream CXX)

find_package(vtkDeferred REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore RenderingOpenGL2)
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")
# For the test that runs this project: which VTK vtkDeferred's package found.
file(WRITE "${CMAKE_BINARY_DIR}/vtk-dir.txt" "${VTK_DIR}")

# The stage it adds is the example's (Examples/vtkDepthFogStage.h), written
# with the module's public headers only.
set(VTKDEFERRED_EXAMPLES_DIR "" CACHE PATH "vtkDeferred's Examples folder")
add_executable(downstream downstream.cxx)
target_include_directories(downstream PRIVATE "${VTKDEFERRED_EXAMPLES_DIR}")
target_link_libraries(downstream PRIVATE vtkDeferred::RenderingDeferred
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS downstream
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)
