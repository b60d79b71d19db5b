# grainproof::theory -- exact number types, the exact HCP derivations and the exact 2D lattices hex2d, square2d
# (lattice2d/) (a module of lib/CMakeLists.txt, below everything but math). Sources are globbed per folder so that
# a new derivation is one new .cpp; CGAL is confined to *_cgal.cpp.

# The thesis' printed values (the one data file) and our errata notes, embedded into the library.
set(GP_PRINTED_FILE ${PROJECT_SOURCE_DIR}/verify/thesis-printed.json)
set(GP_ERRATA_FILE ${PROJECT_SOURCE_DIR}/theory/thesis-errata.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GP_PRINTED_FILE} ${GP_ERRATA_FILE})
file(READ ${GP_PRINTED_FILE} GP_PRINTED_JSON)
file(READ ${GP_ERRATA_FILE} GP_ERRATA_JSON)
configure_file(output/thesis_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/thesis_data.cpp @ONLY)

grainproof_module(theory DIRS exact hcp lattice2d output DEPS math physics
  LINK_PUBLIC nlohmann_json::nlohmann_json LINK_PRIVATE CGAL::CGAL
  PUBLIC_HEADERS exact/q23.hpp exact/expr.hpp hcp/cell.hpp hcp/contacts.hpp hcp/counts.hpp hcp/dirichlet.hpp hcp/emt.hpp
                 hcp/energy.hpp hcp/lattice.hpp hcp/space_cells.hpp lattice2d/lattice2d.hpp lattice2d/emt2d.hpp
                 lattice2d/cells2d.hpp lattice2d/counts2d.hpp output/document.hpp output/json_number.hpp
                 output/lattice2d_document.hpp output/thesis_data.hpp output/thesis_checks.hpp)
target_sources(grainproof_theory PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/thesis_data.cpp)
