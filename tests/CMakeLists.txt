# Unit tests: one GoogleTest executable per *_test.cpp, next to the module it tests (tests/<module>/).
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  grainproof_add_gtest(${name} SOURCES ${src} LIBS grainproof_lib grainproof_theory)
  target_compile_definitions(${name} PRIVATE GRAINPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_subdirectory(oracle)
add_subdirectory(report)
