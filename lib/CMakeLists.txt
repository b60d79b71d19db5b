# grainproof -- the DEM and analysis library (packing, dem, analysis, tessellation, io) and the CLI.
file(GLOB LIB_SOURCES CONFIGURE_DEPENDS
  packing/*.cpp dem/*.cpp analysis/*.cpp explain/*.cpp tessellation/*.cpp io/*.cpp report/*.cpp validation/*.cpp sim/*.cpp)
# CGAL is confined to *_cgal.cpp, compiled apart: CGAL adds -frounding-math, which must not slow the DEM kernels.
file(GLOB LIB_CGAL_SOURCES CONFIGURE_DEPENDS tessellation/*_cgal.cpp)
list(REMOVE_ITEM LIB_SOURCES ${LIB_CGAL_SOURCES})
add_library(grainproof_cgal_objects OBJECT ${LIB_CGAL_SOURCES})
target_include_directories(grainproof_cgal_objects PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(grainproof_cgal_objects PRIVATE CGAL::CGAL Eigen3::Eigen Boost::boost PkgConfig::GP_GMPXX PkgConfig::GP_MPFR)
set_target_properties(grainproof_cgal_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(grainproof_lib ${LIB_SOURCES} $<TARGET_OBJECTS:grainproof_cgal_objects> math/vec.hpp)
add_library(grainproof::grainproof ALIAS grainproof_lib)
set_target_properties(grainproof_lib PROPERTIES OUTPUT_NAME grainproof EXPORT_NAME grainproof)
set_target_properties(grainproof_theory PROPERTIES EXPORT_NAME theory)
target_include_directories(grainproof_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/grainproof>)
target_link_libraries(grainproof_lib PUBLIC grainproof_theory Eigen3::Eigen Boost::boost nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt quadmath)

add_subdirectory(cli)

include(GNUInstallDirs)
install(TARGETS grainproof_lib grainproof_theory EXPORT grainproofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/ DESTINATION include/grainproof/lib FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/theory/ DESTINATION include/grainproof/theory FILES_MATCHING PATTERN "*.hpp")
install(EXPORT grainproofTargets NAMESPACE grainproof:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
include(CMakePackageConfigHelpers)
configure_package_config_file(grainproofConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/grainproofConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
