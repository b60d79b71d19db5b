# The generated reports: deterministic bytes, and LaTeX that compiles (skipped, with the reason, without pdflatex).
add_test(NAME report.theory_deterministic
  COMMAND ${CMAKE_COMMAND} -DGRAINPROOF=$<TARGET_FILE:grainproof> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/deterministic
          -P ${CMAKE_CURRENT_SOURCE_DIR}/theory_deterministic.cmake)
add_test(NAME report.theory_latex_compiles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/latex_compiles.sh $<TARGET_FILE:grainproof> ${CMAKE_CURRENT_BINARY_DIR}/latex)
set_tests_properties(report.theory_deterministic PROPERTIES LABELS quick TIMEOUT 300)
set_tests_properties(report.theory_latex_compiles PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
