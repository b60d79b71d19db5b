# Unit tests: one GoogleTest executable per *_test.cpp, next to the module it tests (tests/<module>/).
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  grainproof_add_gtest(${name} SOURCES ${src} LIBS grainproof_lib grainproof_theory)
  target_compile_definitions(${name} PRIVATE GRAINPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_subdirectory(oracle)
add_subdirectory(report)
add_subdirectory(install)
add_subdirectory(cli)
add_subdirectory(lammps)
# vtk_test parses the VTK files back with expat (an XML parser independent of the writer).
pkg_check_modules(GP_EXPAT REQUIRED IMPORTED_TARGET expat)
target_link_libraries(vtk_test PRIVATE PkgConfig::GP_EXPAT)
# progress_test tests the CLI's progress bar, which lives in the executable, not the library.
target_sources(progress_test PRIVATE ${PROJECT_SOURCE_DIR}/lib/cli/progress.cpp)
target_link_libraries(progress_test PRIVATE fmt::fmt)
add_subdirectory(fuzz)
