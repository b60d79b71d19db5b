# Physics validation cases (simulation versus exact theory) are registered here, one readable case file each.
# The DEM engine (issue "DEM engine") brings the first cases; see verify/README.md for the case format.

# The thesis' printed values: the data file is well formed and its checker rejects broken entries.
add_test(NAME verify.thesis_printed_wellformed COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_thesis_printed.py)
add_test(NAME verify.thesis_printed_checker_selftest COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_thesis_printed.py --self-test)
set_tests_properties(verify.thesis_printed_wellformed verify.thesis_printed_checker_selftest PROPERTIES LABELS quick)
