# vtkDeferred as a ParaView plugin: a second build of the module's own
# sources (../Module, vtkDeferred::RenderingDeferred) against ParaView's VTK,
# plus a render view, DeferredRenderView, that draws with vtkDeferredPipeline.
#
#   bash scripts/paraview-build.sh       (prefix, configure, build into build/paraview)
#
# or by hand, with ParaView_DIR from scripts/paraview-prefix.sh:
#   cmake -S ParaView -B build/paraview -DParaView_DIR=... && cmake --build build/paraview
#
# The plugin lands in <build>/lib/paraview-<ver>/plugins/vtkDeferred/ (vtkDeferred.so
# and the libraries of its modules); that folder's parent goes on PV_PLUGIN_PATH.
cmake_minimum_required(VERSION 3.12)
project(vtkDeferredParaView C CXX)

include(GNUInstallDirs)
find_package(ParaView REQUIRED)

set(BUILD_SHARED_LIBS ON)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(VTKDEFERRED_PARAVIEW_TESTING
  "Build the module's injection-point test against ParaView's VTK and add the plugin's ctest cases" OFF)

set(vtkdeferred_source_dir "${CMAKE_CURRENT_SOURCE_DIR}/..")
set(vtkdeferred_plugin_subdir "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS              ${plugins}
  LIBRARY_SUBDIRECTORY "${vtkdeferred_plugin_subdir}"
  TARGET               vtkDeferredParaViewPlugins)
# No PLUGINS_FILE_NAME: pvbatch reads every .xml in a PV_PLUGIN_PATH folder as an
# XML plugin, and the plugins file would register a second, empty "vtkDeferred".

if (VTKDEFERRED_PARAVIEW_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
