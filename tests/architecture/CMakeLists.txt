# The architecture as tests: the module graph's include check rejects an upward include, every function of the
# equation table in ARCHITECTURE.md exists where the table says, and the sources are clang-formatted.
add_test(NAME architecture.layering_rejects_upward_include
  COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_selftest.cmake)
add_test(NAME architecture.equation_table
  COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_equation_table.py ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.equation_table_selftest
  COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_equation_table.py --self-test)
set_tests_properties(architecture.layering_rejects_upward_include architecture.equation_table
  architecture.equation_table_selftest PROPERTIES LABELS quick)
find_program(GRAINPROOF_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(GRAINPROOF_CLANG_FORMAT)
  add_test(NAME architecture.clang_format
    COMMAND ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_format.py ${GRAINPROOF_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
  set_tests_properties(architecture.clang_format PROPERTIES LABELS quick)
else()
  # script/bootstrap installs clang-format; without it the check cannot run, and says so instead of passing
  add_test(NAME architecture.clang_format COMMAND ${CMAKE_COMMAND} -E echo "clang-format not found: run script/bootstrap")
  set_tests_properties(architecture.clang_format PROPERTIES LABELS quick WILL_FAIL TRUE)
endif()
