# Python package `vtkdeferred`: the wrapped module plus an __init__.py that
# re-exports its classes, so that `from vtkdeferred import vtkGBufferPass` works.
vtk_module_python_default_destination(vtkdeferred_python_destination)
set(VTKDEFERRED_PYTHON_DESTINATION "${vtkdeferred_python_destination}"
  CACHE INTERNAL "Python package destination, relative to the prefix")

vtk_module_wrap_python(
  MODULES             ${vtkdeferred_modules}
  TARGET              vtkDeferred::vtkDeferredPythonModules
  PYTHON_PACKAGE      vtkdeferred
  MODULE_DESTINATION  "${vtkdeferred_python_destination}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtkDeferred"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT      vtkDeferredPython
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

set(package_dir "${CMAKE_BINARY_DIR}/${vtkdeferred_python_destination}/vtkdeferred")
configure_file(vtkdeferred/__init__.py "${package_dir}/__init__.py" COPYONLY)
install(FILES vtkdeferred/__init__.py
  DESTINATION "${vtkdeferred_python_destination}/vtkdeferred"
  COMPONENT python)
