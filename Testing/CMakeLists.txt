# Added by vtk_module_build (TEST_DIRECTORY_NAME ../Testing). The Python
# tests are added from the top level, once the wrapping exists.
add_subdirectory(Reference)
add_subdirectory(Cxx)
add_subdirectory(Downstream)
