# Benchmarks measure speed; they are programs, not tests (no timing in ctest).
# What every report names as its machine: VTK, the window system, the GL.
add_executable(BenchmarkWindowInfo BenchmarkWindowInfo.cxx)
target_link_libraries(BenchmarkWindowInfo PRIVATE
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkWindowInfo MODULES VTK::RenderingOpenGL2)

add_executable(BenchmarkGBuffer BenchmarkGBuffer.cxx)
target_include_directories(BenchmarkGBuffer PRIVATE "${CMAKE_SOURCE_DIR}/Examples")
target_link_libraries(BenchmarkGBuffer PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources VTK::FiltersGeneral
  VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkGBuffer
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)

add_executable(BenchmarkLighting BenchmarkLighting.cxx)
target_compile_definitions(BenchmarkLighting PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(BenchmarkLighting PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersGeometry VTK::FiltersSources VTK::IOImage VTK::RenderingAnnotation
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS BenchmarkLighting
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)

add_executable(ReportSSAO ReportSSAO.cxx)
target_link_libraries(ReportSSAO PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS ReportSSAO
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)

add_executable(ReportEyeDomeLighting ReportEyeDomeLighting.cxx)
target_compile_definitions(ReportEyeDomeLighting PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(ReportEyeDomeLighting PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::ChartsCore VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ViewsContext2D
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersExtraction VTK::FiltersFlowPaths
  VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersSources VTK::ImagingCore VTK::IOExodus
  VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS ReportEyeDomeLighting
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)

add_executable(ReportMotionBlur ReportMotionBlur.cxx)
target_include_directories(ReportMotionBlur PRIVATE "${CMAKE_SOURCE_DIR}/Examples")
target_link_libraries(ReportMotionBlur PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling
  VTK::FiltersSources VTK::FiltersTexture VTK::ImagingCore VTK::IOImage VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS ReportMotionBlur
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)

add_executable(BenchmarkPipeline BenchmarkPipeline.cxx)
target_include_directories(BenchmarkPipeline PRIVATE "${CMAKE_SOURCE_DIR}/Examples"
  "${CMAKE_SOURCE_DIR}/Testing/Reference" "${CMAKE_SOURCE_DIR}/Module/Private")
target_compile_definitions(BenchmarkPipeline PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(BenchmarkPipeline PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources VTK::FiltersGeneral
  VTK::ImagingCore VTK::IOPLY VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkPipeline
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)

add_executable(BenchmarkRealScenes BenchmarkRealScenes.cxx)
target_compile_definitions(BenchmarkRealScenes PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(BenchmarkRealScenes PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry
  VTK::FiltersModeling VTK::FiltersSources VTK::IOExodus VTK::IOGeometry VTK::IOImage VTK::IOLegacy
  VTK::IOPLY VTK::IOXML VTK::RenderingAnnotation VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::ViewsContext2D VTK::InteractionStyle
  VTK::IOChemistry VTK::DomainsChemistry VTK::DomainsChemistryOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkRealScenes
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
          VTK::DomainsChemistryOpenGL2)

add_executable(ReportAntiAliasing ReportAntiAliasing.cxx)
target_include_directories(ReportAntiAliasing PRIVATE "${CMAKE_SOURCE_DIR}/Examples")
target_compile_definitions(ReportAntiAliasing PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(ReportAntiAliasing PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::ChartsCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources
  VTK::FiltersGeneral VTK::ImagingCore VTK::IOGeometry VTK::IOImage VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS ReportAntiAliasing
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingContextOpenGL2 VTK::RenderingFreeType
          VTK::RenderingOpenGL2)

# vtkdeferred-bench: runs the reports and writes one report.md (a script,
# next to the programs it runs).
get_filename_component(bench_bin "${CMAKE_BINARY_DIR}/bin" ABSOLUTE)
if (CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(bench_bin "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endif ()
configure_file(vtkdeferred-bench.py "${bench_bin}/vtkdeferred-bench" COPYONLY)
configure_file(MotionBlurSpeedup.py "${bench_bin}/MotionBlurSpeedup.py" COPYONLY)
file(CHMOD "${bench_bin}/vtkdeferred-bench" PERMISSIONS
  OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(PROGRAMS vtkdeferred-bench.py DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME vtkdeferred-bench)
install(FILES MotionBlurSpeedup.py DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Two windows alternating against one window alone (shuffled rounds).
add_executable(BenchmarkPicking BenchmarkPicking.cxx)
target_compile_definitions(BenchmarkPicking PRIVATE
  VTKDEFERRED_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
target_link_libraries(BenchmarkPicking PRIVATE
  vtkDeferred::RenderingDeferred vtkDeferredReference
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry
  VTK::FiltersModeling VTK::FiltersSources VTK::IOExodus VTK::IOGeometry VTK::IOImage VTK::IOLegacy
  VTK::IOPLY VTK::IOXML VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::IOChemistry VTK::DomainsChemistry
  VTK::DomainsChemistryOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkPicking
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingFreeType VTK::RenderingOpenGL2
          VTK::RenderingVolumeOpenGL2 VTK::DomainsChemistryOpenGL2)

add_executable(BenchmarkWindows BenchmarkWindows.cxx)
target_link_libraries(BenchmarkWindows PRIVATE
  vtkDeferred::RenderingDeferred
  VTK::FiltersSources VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkWindows
  MODULES vtkDeferred::RenderingDeferred VTK::RenderingOpenGL2)
