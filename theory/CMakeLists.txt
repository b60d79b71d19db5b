# grainproof::theory -- exact number types and the exact HCP derivations.
# Sources are globbed per folder so that a new derivation is one new .cpp; CGAL is confined to *_cgal.cpp.
file(GLOB THEORY_SOURCES CONFIGURE_DEPENDS exact/*.cpp hcp/*.cpp output/*.cpp)

# The thesis' printed values (the one data file) and our errata notes, embedded into the library.
set(GP_PRINTED_FILE ${PROJECT_SOURCE_DIR}/verify/thesis-printed.json)
set(GP_ERRATA_FILE ${PROJECT_SOURCE_DIR}/theory/thesis-errata.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GP_PRINTED_FILE} ${GP_ERRATA_FILE})
file(READ ${GP_PRINTED_FILE} GP_PRINTED_JSON)
file(READ ${GP_ERRATA_FILE} GP_ERRATA_JSON)
configure_file(output/thesis_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/thesis_data.cpp @ONLY)

add_library(grainproof_theory ${THEORY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/thesis_data.cpp)
add_library(grainproof::theory ALIAS grainproof_theory)
target_include_directories(grainproof_theory PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/grainproof>)
target_link_libraries(grainproof_theory PUBLIC PkgConfig::GP_GMPXX PkgConfig::GP_MPFR nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL)
