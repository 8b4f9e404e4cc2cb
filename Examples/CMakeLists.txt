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

# The command line for real data: vtkdeferred-render INPUT... -o OUT.png.
add_executable(vtkdeferred-render vtkdeferred-render.cxx)
target_link_libraries(vtkdeferred-render PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::CommonDataModel VTK::DomainsChemistry VTK::DomainsChemistryOpenGL2 VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersGeometry VTK::IOChemistry VTK::IOGeometry VTK::IOImage
  VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::RenderingAnnotation VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS vtkdeferred-render
  MODULES vtkDeferred::RenderingDeferred VTK::DomainsChemistryOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS vtkdeferred-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
