# The plugin holds two modules: vtkDeferred::RenderingDeferred, built from the
# module's own sources in ../../Module (nothing copied), and the view module.
# LIBRARY_NAME_SUFFIX keeps this build's library (libvtkRenderingDeferred-pv5.11.so,
# against ParaView's VTK) apart from the main build's (against the system's VTK),
# so that an LD_LIBRARY_PATH naming build/lib cannot hand ParaView the wrong one.
paraview_add_plugin(vtkDeferred
  REQUIRED_ON_SERVER
  VERSION             "0.1"
  XML_DOCUMENTATION   OFF
  MODULES             vtkDeferred::DeferredView
  MODULE_FILES        "${vtkdeferred_source_dir}/Module/vtk.module"
                      "${CMAKE_CURRENT_SOURCE_DIR}/View/vtk.module"
  MODULE_ARGS         LIBRARY_NAME_SUFFIX "pv${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
