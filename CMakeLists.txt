cmake_minimum_required(VERSION 3.16)
project(vtkDeferred VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)
include(CTest)
include(ExternalData)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(VTKDEFERRED_WRAP_PYTHON "Build the Python package vtkdeferred" ON)
option(VTKDEFERRED_BUILD_EXAMPLES "Build the example programs" ON)

# Everything the module, its tests, examples and benchmarks use from VTK.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonMath CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingVolumeOpenGL2
  RenderingAnnotation RenderingLabel
  InteractionStyle InteractionWidgets
  FiltersCore FiltersSources FiltersGeneral FiltersModeling FiltersGeometry FiltersTexture
  RenderingImage
  ImagingCore ImagingSources IOImage IOPLY IOXML IOExodus IOLegacy IOChemistry IOGeometry
  DomainsChemistry DomainsChemistryOpenGL2
  TestingCore TestingRendering
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  OPTIONAL_COMPONENTS WrappingPythonCore)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   vtkDeferred::RenderingDeferred
  PROVIDES_MODULES  vtkdeferred_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

# The module's tests live in Testing/ at the top level (../Testing from Module/),
# so that baselines sit at Testing/Data/Baseline as vtk_add_test_cxx expects.
vtk_module_build(
  MODULES             ${vtkdeferred_modules}
  INSTALL_EXPORT      vtkDeferred
  PACKAGE             vtkDeferred
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/vtkDeferred"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkDeferred"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  TEST_DIRECTORY_NAME "../Testing"
  TEST_DATA_TARGET    vtkDeferredData
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/ExternalData/Testing"
  TEST_OUTPUT_DIRECTORY      "${CMAKE_CURRENT_BINARY_DIR}/Testing/Temporary")

if (BUILD_TESTING)
  # Baselines are committed as real PNGs, so nothing is ever fetched; the
  # template only satisfies ExternalData, which insists on having one.
  set(ExternalData_URL_TEMPLATES "file://${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Objects/%(algo)/%(hash)")
  ExternalData_Add_Target(vtkDeferredData)
endif ()

if (VTKDEFERRED_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  add_subdirectory(Wrapping/Python)
  if (BUILD_TESTING)
    add_subdirectory(Testing/Python)
  endif ()
endif ()

if (VTKDEFERRED_BUILD_EXAMPLES)
  add_subdirectory(Examples)
  if (BUILD_TESTING)
    add_subdirectory(Testing/Tools)
  endif ()
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing/Benchmarks)
endif ()

# CMake package for downstream projects: find_package(vtkDeferred) gives
# vtkDeferred::RenderingDeferred (the module export written by vtk_module_build).
include(CMakePackageConfigHelpers)
# Written next to the build tree's exported targets too, so that the build
# tree itself can be found (CMAKE_PREFIX_PATH=build, see scripts/env.sh).
set(config_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/vtkDeferred")
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/vtkDeferredConfig.cmake.in"
  "${config_dir}/vtkDeferredConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkDeferred")
write_basic_package_version_file(
  "${config_dir}/vtkDeferredConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${config_dir}/vtkDeferredConfig.cmake"
  "${config_dir}/vtkDeferredConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkDeferred")
