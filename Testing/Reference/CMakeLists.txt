# The ground truths the effects are measured against.
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(vtkDeferredReference STATIC vtkReferenceAmbientOcclusion.cxx)
target_include_directories(vtkDeferredReference PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  # vtkDeferredCompatibility.h: the VTK version differences, also for the tests.
  "${CMAKE_SOURCE_DIR}/Module/Private")
target_link_libraries(vtkDeferredReference
  PUBLIC vtkDeferred::RenderingDeferred
  PRIVATE embree VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::FiltersCore
          VTK::RenderingCore Threads::Threads)
