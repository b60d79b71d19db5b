# The SymPy oracle re-derives the theory from the lattice alone and compares it exactly with
# `grainproof theory --json` (the oracle never reads the C++ output to derive anything).
add_test(NAME oracle.theory_vs_sympy
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_theory.py --grainproof $<TARGET_FILE:grainproof>)
set_tests_properties(oracle.theory_vs_sympy PROPERTIES LABELS quick TIMEOUT 600)

# The comparator on itself: it must accept the oracle's own JSON (and equivalent exact forms) and
# report every planted defect (wrong exact, value, decimal, missing key, wrong shape, ...).
add_test(NAME oracle.comparator_self_test
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_theory.py --self-test)
set_tests_properties(oracle.comparator_self_test PROPERTIES LABELS quick TIMEOUT 600)

# The 2D lattices (hex2d, square2d): lattice2d_oracle.py re-derives them from two primitive vectors and compares
# exactly with `grainproof theory --lattice ... --json` and `--packing LATTICE:n,p[:periodic] --json`; the
# self-test plants defects the comparison must report.
add_test(NAME oracle.lattice2d_vs_sympy
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_lattice2d.py --grainproof $<TARGET_FILE:grainproof>)
add_test(NAME oracle.lattice2d_self_test
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_lattice2d.py --self-test)
set_tests_properties(oracle.lattice2d_vs_sympy oracle.lattice2d_self_test PROPERTIES LABELS quick TIMEOUT 600)

# Kuhn's Q^m (eqs. 25-26): kuhn_qm_oracle.py derives Q^m for m = 3..8 from Kuhn's assumption (velocity linear along
# each edge of the void cell) with SymPy and compares exactly with the C++ numbers printed by kuhn_qm_dump.
add_executable(kuhn_qm_dump kuhn_qm_dump.cpp)
target_include_directories(kuhn_qm_dump PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(kuhn_qm_dump PRIVATE grainproof_analysis grainproof_theory)
add_test(NAME oracle.kuhn_qm
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/kuhn_qm_oracle.py --dump $<TARGET_FILE:kuhn_qm_dump>)
set_tests_properties(oracle.kuhn_qm PROPERTIES LABELS quick TIMEOUT 600)

# The centre selection of Table 23 (48 spheres of a periodic HCP): SymPy derives the exact face areas of its
# power cells (all sqrt2 l^2/4), the counting identity and the shift levers of eq. 56 and eq. 21 that the
# table23 cases use as predictions; --self-test plants the thesis' face areas and must see the identity change.
add_test(NAME oracle.centre_selection
         COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/centre_selection_oracle.py --check --self-test)
set_tests_properties(oracle.centre_selection PROPERTIES LABELS quick TIMEOUT 600)
