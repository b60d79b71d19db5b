# grainproof's library: one target per module, linked along the dependency graph (ARCHITECTURE.md, "Modules").
# grainproof_module() (cmake/GrainproofModules.cmake) fails the build when a file includes a header of a module it
# does not depend on; DEPS name only modules defined above, so the graph cannot have a cycle. PUBLIC_HEADERS is
# the installed header set (implementation headers and the CLI are not installed).
include(${PROJECT_SOURCE_DIR}/cmake/GrainproofModules.cmake)

# the numbers: vectors, 3x3 and Voigt matrices, the precision types, the least-squares line
grainproof_module(math HEADER_ONLY DIRS math
  LINK_PUBLIC Eigen3::Eigen Boost::boost PkgConfig::GP_MPFR PkgConfig::GP_GMPXX quadmath
  PUBLIC_HEADERS math/vec.hpp math/voigt.hpp math/scalar.hpp math/line_fit.hpp)
# formulas shared by the engine, the analysis, the validation and the theory document (sphere mass, eqs. 11, 117-118)
grainproof_module(physics HEADER_ONLY DIRS physics DEPS math
  PUBLIC_HEADERS physics/sphere.hpp physics/contact_time.hpp physics/stress.hpp)
# the exact derivations (theory/CMakeLists.txt): Q(sqrt2, sqrt3), the HCP, the theory document
add_subdirectory(${PROJECT_SOURCE_DIR}/theory ${CMAKE_BINARY_DIR}/theory)
# the data every analysis takes: positions, radii, box or walls; selections
grainproof_module(core DIRS core DEPS math PUBLIC_HEADERS core/point_set.hpp)
# lattice packings in the thesis' numbering
grainproof_module(packing DIRS packing DEPS math theory
  PUBLIC_HEADERS packing/packing.hpp packing/hcp.hpp packing/cubic.hpp packing/close_packed.hpp packing/lattice_frame.hpp
                 packing/lattice2d.hpp)
# the DEM engine
grainproof_module(dem DIRS dem DEPS packing physics math
  PUBLIC_HEADERS dem/engine.hpp dem/system.hpp dem/contact_law.hpp dem/contact.hpp dem/state.hpp dem/embedding.hpp
                 dem/neighbor_list.hpp dem/boundaries.hpp dem/spec_check.hpp dem/serialize.hpp)
# Delaunay / power tessellations through periodic images. CGAL only in *_cgal.cpp, compiled apart: CGAL adds
# -frounding-math, which must not slow the other kernels.
file(GLOB TESSELLATION_CGAL_SOURCES CONFIGURE_DEPENDS tessellation/*_cgal.cpp)
add_library(grainproof_tessellation_cgal OBJECT ${TESSELLATION_CGAL_SOURCES})
target_include_directories(grainproof_tessellation_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(grainproof_tessellation_cgal PRIVATE CGAL::CGAL Eigen3::Eigen Boost::boost PkgConfig::GP_GMPXX PkgConfig::GP_MPFR)
set_target_properties(grainproof_tessellation_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
grainproof_module(tessellation DIRS tessellation DEPS core math EXCLUDE_SOURCES ${TESSELLATION_CGAL_SOURCES}
  PUBLIC_HEADERS tessellation/tessellation.hpp tessellation/frame.hpp tessellation/strain.hpp tessellation/resplit.hpp
                 tessellation/huge_page_allocator.hpp tessellation/cell_geometry.hpp tessellation/selection_mask.hpp
                 tessellation/tessellation2d.hpp tessellation/triangle_geometry.hpp tessellation/contact_faces2d.hpp
                 tessellation/power_cell.hpp)
target_sources(grainproof_tessellation PRIVATE $<TARGET_OBJECTS:grainproof_tessellation_cgal>)
# contacts, stress, EMT, volume fraction and the strain definitions on point sets; the analysis pipeline
grainproof_module(analysis DIRS analysis DEPS tessellation core physics math theory
  PUBLIC_HEADERS analysis/pipeline.hpp analysis/bagi.hpp analysis/satake.hpp analysis/strain_bestfit.hpp analysis/contacts.hpp
                 analysis/stress.hpp analysis/emt.hpp analysis/emt_slopes.hpp analysis/selection.hpp analysis/volume_fraction.hpp
                 analysis/sphere_box_volume.hpp analysis/rotation.hpp analysis/scalar_ops.hpp analysis/cell.hpp analysis/dense.hpp
                 analysis/overlap.hpp analysis/particle_strain.hpp analysis/contact_listing.hpp
                 analysis/planar.hpp analysis/strain2d_bestfit.hpp analysis/strain2d_cells.hpp analysis/disk_box_area.hpp analysis/strain2d_polygons.hpp)
# the analysis put into words: Markdown explanations, reports and JSON of the analysis results
grainproof_module(explain DIRS explain DEPS analysis tessellation theory
  LINK_PUBLIC nlohmann_json::nlohmann_json LINK_PRIVATE fmt::fmt
  PUBLIC_HEADERS explain/explain.hpp explain/explain_doc.hpp explain/analysis_report.hpp explain/analysis_json.hpp explain/contact_listing_markdown.hpp explain/svg.hpp)
# files: scenes (TOML), MercuryDPM, LAMMPS, VTK
grainproof_module(io DIRS io DEPS analysis dem packing core math
  LINK_PUBLIC nlohmann_json::nlohmann_json LINK_PRIVATE tomlplusplus::tomlplusplus fmt::fmt
  PUBLIC_HEADERS io/scene.hpp io/mercury.hpp io/lammps_dump.hpp io/lammps_data.hpp io/lammps_walls.hpp io/snapshot_reader.hpp
                 io/lammps_import.hpp io/vtk.hpp io/vtk_strain.hpp io/vtk_strain_names.hpp io/atomic_file.hpp)
# the user's workflows: the one simulation protocol with its observers, run a scene, analyse files, export to LAMMPS
grainproof_module(sim DIRS sim DEPS io explain dem analysis physics LINK_PRIVATE fmt::fmt
  PUBLIC_HEADERS sim/protocol.hpp sim/schedule.hpp sim/probe.hpp sim/run_scene.hpp sim/run_outputs.hpp sim/engine_points.hpp
                 sim/analyze_files.hpp sim/lammps_export.hpp sim/random_packing.hpp)
# the validation suite: cases, observables, the runner
grainproof_module(validation DIRS validation DEPS sim io analysis dem physics theory LINK_PRIVATE fmt::fmt
  PUBLIC_HEADERS validation/case.hpp validation/runner.hpp)
# pages: the document model, Markdown and LaTeX
grainproof_module(report DIRS report DEPS validation theory math LINK_PRIVATE fmt::fmt
  PUBLIC_HEADERS report/builder.hpp report/results_report.hpp report/theory_report.hpp report/study_pages.hpp
  report/thesis_status.hpp)
grainproof_finish_modules()

# The library as users link it: every module (grainproof::grainproof).
add_library(grainproof_lib INTERFACE)
add_library(grainproof::grainproof ALIAS grainproof_lib)
set_target_properties(grainproof_lib PROPERTIES EXPORT_NAME grainproof)
target_link_libraries(grainproof_lib INTERFACE grainproof_report grainproof_validation grainproof_sim grainproof_io
  grainproof_explain grainproof_analysis grainproof_tessellation grainproof_dem grainproof_packing grainproof_core
  grainproof_theory grainproof_physics grainproof_math)

add_subdirectory(cli)

include(GNUInstallDirs)
install(TARGETS grainproof_lib grainproof_math grainproof_physics grainproof_theory grainproof_core grainproof_packing
  grainproof_dem grainproof_tessellation grainproof_analysis grainproof_explain grainproof_io grainproof_sim
  grainproof_validation grainproof_report EXPORT grainproofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION include/grainproof)
install(EXPORT grainproofTargets NAMESPACE grainproof:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
include(CMakePackageConfigHelpers)
configure_package_config_file(grainproofConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/grainproofConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/grainproofConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grainproof)
