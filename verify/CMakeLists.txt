# Physics validation cases (simulation versus exact theory): one readable case file each in verify/cases/
# (format in verify/cases/README.md), each registered as a ctest with the labels the case file names.

# The thesis' printed values: the data file is well formed and its checker rejects broken entries.
add_test(NAME verify.thesis_printed_wellformed COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_thesis_printed.py)
add_test(NAME verify.thesis_printed_checker_selftest COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_thesis_printed.py --self-test)
set_tests_properties(verify.thesis_printed_wellformed verify.thesis_printed_checker_selftest PROPERTIES LABELS quick)

# One ctest per case: grainproof verify --case NAME (exit 1 when simulation and theory disagree).
file(GLOB VERIFY_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.toml)
foreach(case_file ${VERIFY_CASES})
  get_filename_component(case_name ${case_file} NAME_WE)
  file(STRINGS ${case_file} label_line REGEX "^labels[ ]*=")
  string(REGEX MATCHALL "\"(quick|full)\"" case_labels "${label_line}")
  string(REPLACE "\"" "" case_labels "${case_labels}")
  add_test(NAME verify.${case_name}
           COMMAND grainproof verify --case ${case_name} --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(verify.${case_name} PROPERTIES LABELS "${case_labels}" TIMEOUT 1800)
endforeach()
