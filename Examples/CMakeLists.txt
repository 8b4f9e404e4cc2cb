# Small programs users copy from.
add_executable(vtkDeferredDemo DeferredDemo.cxx)
target_link_libraries(vtkDeferredDemo PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources VTK::FiltersGeneral
  VTK::ImagingCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingFreeType VTK::InteractionStyle)
vtk_module_autoinit(TARGETS vtkDeferredDemo
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2 VTK::RenderingFreeType
          VTK::InteractionStyle)
install(TARGETS vtkDeferredDemo RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
