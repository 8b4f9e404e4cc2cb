# Benchmarks measure speed; they are programs, not tests (no timing in ctest).
add_executable(BenchmarkGBuffer BenchmarkGBuffer.cxx)
target_include_directories(BenchmarkGBuffer PRIVATE "${CMAKE_SOURCE_DIR}/Examples")
target_link_libraries(BenchmarkGBuffer PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources VTK::FiltersGeneral
  VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkGBuffer
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)
