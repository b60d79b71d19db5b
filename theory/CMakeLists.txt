# grainproof::theory -- exact number types and the exact HCP derivations.
# Sources are globbed per folder so that a new derivation is one new .cpp; CGAL is confined to *_cgal.cpp.
file(GLOB THEORY_SOURCES CONFIGURE_DEPENDS exact/*.cpp hcp/*.cpp output/*.cpp)
add_library(grainproof_theory ${THEORY_SOURCES})
add_library(grainproof::theory ALIAS grainproof_theory)
target_include_directories(grainproof_theory PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/grainproof>)
target_link_libraries(grainproof_theory PUBLIC PkgConfig::GP_GMPXX PkgConfig::GP_MPFR nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL)
