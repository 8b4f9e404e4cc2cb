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

# The library needs only what Module/vtk.module depends on (VTK::opengl is
# an optional dependency: VTK up to 9.3 links OpenGL through it, glad needs
# none). Every other part of the project switches itself on when the VTK
# found has its components, and says in one line why it was left out.
set(vtkdeferred_library_components
  CommonCore CommonDataModel CommonMath CommonTransforms RenderingCore RenderingOpenGL2)
set(vtkdeferred_test_components # Module/vtk.module's TEST_DEPENDS (checked below)
  TestingCore TestingRendering InteractionStyle RenderingUI RenderingFreeType
  FiltersCore FiltersSources FiltersGeneral FiltersModeling FiltersGeometry
  ImagingCore ImagingSources IOImage IOXML IOGeometry IOChemistry IOLegacy IOPLY IOExodus
  DomainsChemistry DomainsChemistryOpenGL2
  RenderingAnnotation RenderingImage RenderingLOD RenderingVolumeOpenGL2)
set(vtkdeferred_examples_components
  CommonCore CommonDataModel CommonMath DomainsChemistry DomainsChemistryOpenGL2
  FiltersCore FiltersFlowPaths FiltersGeneral FiltersModeling FiltersSources ImagingCore IOChemistry
  IOGeometry IOImage IOLegacy IOPLY RenderingCore RenderingFreeType RenderingOpenGL2
  TestingRendering InteractionStyle)
set(vtkdeferred_cli_components
  CommonDataModel DomainsChemistry DomainsChemistryOpenGL2 FiltersCore FiltersGeneral
  FiltersGeometry IOChemistry IOGeometry IOImage IOLegacy IOPLY IOXML IOXMLParser
  RenderingAnnotation
  RenderingCore RenderingFreeType RenderingOpenGL2 RenderingVolumeOpenGL2 InteractionStyle)
# Readers the command line uses where the VTK has them (it names the module
# a file needs otherwise).
set(vtkdeferred_cli_reader_components IOEnSight IOExodus IOHDF IOImport IOMINC)
set(vtkdeferred_benchmark_components
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 FiltersTexture
  FiltersExtraction FiltersFlowPaths
  ${vtkdeferred_test_components})
set(vtkdeferred_optional_components
  ${vtkdeferred_test_components} ${vtkdeferred_examples_components}
  ${vtkdeferred_cli_components} ${vtkdeferred_benchmark_components})
list(REMOVE_DUPLICATES vtkdeferred_optional_components)
list(REMOVE_ITEM vtkdeferred_optional_components ${vtkdeferred_library_components})
find_package(VTK 9.1 REQUIRED
  COMPONENTS ${vtkdeferred_library_components}
  OPTIONAL_COMPONENTS opengl WrappingPythonCore ${vtkdeferred_cli_reader_components}
    ${vtkdeferred_optional_components})
message(STATUS "vtkDeferred: VTK ${VTK_VERSION} from ${VTK_DIR}")

# vtkdeferred_part(<variable> <what> [OPTION <option>] [COMPONENTS <c>...] [REQUIRES <var> <why>]...)
# sets <variable> to ON when the option is on and VTK has every component,
# and prints one line naming what is missing otherwise.
function (vtkdeferred_part variable what)
  cmake_parse_arguments(PARSE_ARGV 2 part "" "OPTION" "COMPONENTS;REQUIRES")
  set(why)
  if (part_OPTION AND NOT ${part_OPTION})
    set(why "${part_OPTION} is OFF")
  endif ()
  set(missing)
  foreach (component IN LISTS part_COMPONENTS)
    if (NOT TARGET "VTK::${component}")
      list(APPEND missing "${component}")
    endif ()
  endforeach ()
  if (NOT why AND missing)
    list(REMOVE_DUPLICATES missing)
    string(REPLACE ";" ", " missing "${missing}")
    set(why "VTK ${VTK_VERSION} lacks the component(s) ${missing}")
  endif ()
  while (NOT why AND part_REQUIRES)
    list(POP_FRONT part_REQUIRES required required_why)
    if (NOT ${required})
      set(why "${required_why}")
    endif ()
  endwhile ()
  if (why)
    message(STATUS "vtkDeferred: ${what} left out: ${why}")
    set("${variable}" OFF PARENT_SCOPE)
  else ()
    set("${variable}" ON PARENT_SCOPE)
  endif ()
endfunction ()

# The C++ tests' components are the module's TEST_DEPENDS: read them from
# vtk.module so that the two lists cannot drift apart.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module" vtkdeferred_module_file)
string(REGEX MATCH "TEST_DEPENDS[ \t\r\n]+([^A-Z]*VTK::[A-Za-z0-9_]+)+" vtkdeferred_test_depends
  "${vtkdeferred_module_file}")
string(REGEX MATCHALL "VTK::[A-Za-z0-9_]+" vtkdeferred_test_depends "${vtkdeferred_test_depends}")
string(REPLACE "VTK::" "" vtkdeferred_test_depends "${vtkdeferred_test_depends}")
foreach (component IN LISTS vtkdeferred_test_depends)
  if (NOT component IN_LIST vtkdeferred_test_components)
    message(FATAL_ERROR "vtkDeferred: Module/vtk.module's TEST_DEPENDS names ${component}, "
      "which CMakeLists.txt's vtkdeferred_test_components lacks.")
  endif ()
endforeach ()

find_package(embree 3 QUIET)
vtkdeferred_part(vtkdeferred_build_tests "the C++ tests (Testing/)" OPTION BUILD_TESTING
  COMPONENTS ${vtkdeferred_test_components}
  REQUIRES embree_FOUND "Embree 3 (the reference ambient occlusion) was not found")
vtkdeferred_part(vtkdeferred_build_python "the Python package vtkdeferred"
  OPTION VTKDEFERRED_WRAP_PYTHON COMPONENTS WrappingPythonCore)
vtkdeferred_part(vtkdeferred_build_examples "the examples (Examples/)"
  OPTION VTKDEFERRED_BUILD_EXAMPLES COMPONENTS ${vtkdeferred_examples_components})
vtkdeferred_part(vtkdeferred_build_cli "the command line vtkdeferred-render"
  OPTION VTKDEFERRED_BUILD_EXAMPLES COMPONENTS ${vtkdeferred_cli_components})
vtkdeferred_part(vtkdeferred_build_benchmarks "the benchmarks and reports (Testing/Benchmarks)"
  OPTION BUILD_TESTING COMPONENTS ${vtkdeferred_benchmark_components}
  REQUIRES vtkdeferred_build_tests "the C++ tests are left out (the reports share their scenes)")
vtkdeferred_part(vtkdeferred_build_python_tests "the Python tests"
  OPTION BUILD_TESTING REQUIRES vtkdeferred_build_python "the Python package is left out"
  vtkdeferred_build_tests "the C++ tests are left out")
vtkdeferred_part(vtkdeferred_build_tool_tests "the tests of the examples and the command line"
  OPTION BUILD_TESTING REQUIRES vtkdeferred_build_examples "the examples are left out"
  vtkdeferred_build_cli "the command line is left out"
  vtkdeferred_build_benchmarks "the benchmarks are left out")

# A VTK outside the system's library folders (an install prefix such as the
# 9.7 one): what is installed finds its libraries without LD_LIBRARY_PATH.
get_target_property(vtkdeferred_vtk_configurations VTK::CommonCore IMPORTED_CONFIGURATIONS)
if (vtkdeferred_vtk_configurations)
  list(GET vtkdeferred_vtk_configurations 0 vtkdeferred_vtk_configuration)
  get_target_property(vtkdeferred_vtk_library VTK::CommonCore
    "IMPORTED_LOCATION_${vtkdeferred_vtk_configuration}")
  get_filename_component(vtkdeferred_vtk_library_dir "${vtkdeferred_vtk_library}" DIRECTORY)
  if (vtkdeferred_vtk_library_dir AND
      NOT vtkdeferred_vtk_library_dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
    list(APPEND CMAKE_INSTALL_RPATH "${vtkdeferred_vtk_library_dir}")
  endif ()
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   vtkDeferred::RenderingDeferred
  PROVIDES_MODULES  vtkdeferred_modules
  ENABLE_TESTS      "${vtkdeferred_build_tests}")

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

if (vtkdeferred_build_tests)
  # Baselines are committed as real PNGs, so nothing is ever fetched; the
  # template only satisfies ExternalData, which insists on having one.
  set(ExternalData_URL_TEMPLATES "file://${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data/Objects/%(algo)/%(hash)")
  ExternalData_Add_Target(vtkDeferredData)
endif ()

if (vtkdeferred_build_python)
  add_subdirectory(Wrapping/Python)
endif ()
if (vtkdeferred_build_python_tests)
  add_subdirectory(Testing/Python)
endif ()
if (vtkdeferred_build_examples OR vtkdeferred_build_cli)
  add_subdirectory(Examples)
endif ()
if (vtkdeferred_build_benchmarks)
  add_subdirectory(Testing/Benchmarks)
endif ()
if (vtkdeferred_build_tool_tests)
  add_subdirectory(Testing/Tools)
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
