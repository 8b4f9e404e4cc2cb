cmake_minimum_required(VERSION 3.16)
project(vtkDeferredDownstream CXX)

find_package(vtkDeferred REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources RenderingCore RenderingOpenGL2)

add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE vtkDeferred::RenderingDeferred
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS downstream
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)
