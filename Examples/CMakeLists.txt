# Switched on from the top level, each when the VTK found has its components
# (vtkdeferred_build_examples, vtkdeferred_build_cli).
if (vtkdeferred_build_examples)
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

  # Programs users copy from (each run by a test: Testing/Tools/TestExamples.py).
  set(example_modules
    vtkDeferred::RenderingDeferred VTK::CommonCore VTK::CommonDataModel VTK::CommonMath
    VTK::DomainsChemistry VTK::DomainsChemistryOpenGL2 VTK::FiltersCore VTK::FiltersFlowPaths
    VTK::FiltersGeneral VTK::FiltersSources VTK::IOChemistry VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::RenderingCore
    VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::TestingRendering VTK::InteractionStyle)
  foreach (example IN ITEMS QuickStart Turntable ManyLights DepthCues PointsAndLines
      CustomStage SceneRegressionTest)
    add_executable(vtkDeferred${example} ${example}.cxx)
    target_link_libraries(vtkDeferred${example} PRIVATE ${example_modules})
    vtk_module_autoinit(TARGETS vtkDeferred${example}
      MODULES vtkDeferred::RenderingDeferred VTK::DomainsChemistryOpenGL2 VTK::RenderingFreeType
              VTK::RenderingOpenGL2 VTK::InteractionStyle)
  endforeach ()
endif ()

if (vtkdeferred_build_cli)
  # The command line for real data: vtkdeferred-render INPUT... -o OUT.png.
  add_executable(vtkdeferred-render vtkdeferred-render.cxx vtkdeferred-render-input.cxx)
  target_link_libraries(vtkdeferred-render PRIVATE
    vtkDeferred::RenderingDeferred
    VTK::CommonDataModel VTK::DomainsChemistry VTK::DomainsChemistryOpenGL2 VTK::FiltersCore
    VTK::FiltersGeneral VTK::FiltersGeometry VTK::IOChemistry VTK::IOGeometry VTK::IOImage
    VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOXMLParser VTK::RenderingAnnotation
    VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle)
  # The readers of modules a VTK may lack (vtkdeferred_cli_reader_components):
  # linked where VTK has them; the program names the module where not.
  foreach (component IN LISTS vtkdeferred_cli_reader_components)
    if (TARGET VTK::${component})
      string(TOUPPER "${component}" upper)
      target_link_libraries(vtkdeferred-render PRIVATE VTK::${component})
      target_compile_definitions(vtkdeferred-render PRIVATE VTKDEFERRED_RENDER_HAVE_${upper}=1)
    endif ()
  endforeach ()
  vtk_module_autoinit(TARGETS vtkdeferred-render
    MODULES vtkDeferred::RenderingDeferred VTK::DomainsChemistryOpenGL2 VTK::RenderingFreeType
            VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
  install(TARGETS vtkdeferred-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif ()
