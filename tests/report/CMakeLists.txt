# The generated reports: deterministic bytes, and LaTeX that a person can print (latex_check.sh: compiles with latexmk,
# no box wider than the page by more than 5 pt, no undefined reference, every caption "Figure n: <caption>"; skipped,
# with the reason, without TeX: script/bootstrap installs it).
add_test(NAME report.theory_deterministic
  COMMAND ${CMAKE_COMMAND} -DGRAINPROOF=$<TARGET_FILE:grainproof> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/deterministic
          -P ${CMAKE_CURRENT_SOURCE_DIR}/theory_deterministic.cmake)
add_test(NAME report.theory_latex_compiles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/latex_compiles.sh $<TARGET_FILE:grainproof> ${CMAKE_CURRENT_BINARY_DIR}/latex)
set_tests_properties(report.theory_deterministic PROPERTIES LABELS quick TIMEOUT 300)
set_tests_properties(report.theory_latex_compiles PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
# The validation pages (grainproof report) from a fixed results document: deterministic bytes (pages, data,
# figures) and LaTeX that compiles. The page contents are unit-tested in results_report_test.cpp.
add_test(NAME report.results_deterministic
  COMMAND ${CMAKE_COMMAND} -DGRAINPROOF=$<TARGET_FILE:grainproof> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/results_deterministic
          -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture_verify.json -DPLOT=${PROJECT_SOURCE_DIR}/reports/plot.py
          -P ${CMAKE_CURRENT_SOURCE_DIR}/results_deterministic.cmake)
add_test(NAME report.results_latex_compiles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/results_latex_compiles.sh $<TARGET_FILE:grainproof> ${CMAKE_CURRENT_SOURCE_DIR}/fixture_verify.json
          ${PROJECT_SOURCE_DIR}/reports/plot.py ${CMAKE_CURRENT_BINARY_DIR}/results_latex)
set_tests_properties(report.results_deterministic PROPERTIES LABELS quick TIMEOUT 300)
set_tests_properties(report.results_latex_compiles PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
# The committed pages (reports/*.tex, as a reader gets them) compiled in a copy under the build tree.
add_test(NAME report.committed_latex_compiles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/committed_latex.sh ${PROJECT_SOURCE_DIR}/reports ${CMAKE_CURRENT_BINARY_DIR}/committed_latex)
set_tests_properties(report.committed_latex_compiles PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
# The scale study (studies/scale_walls/scale_walls.py check): scenes per axis, the network of grainproof's packing
# against the wall contacts and walls of `grainproof theory --packing` (eqs. 138-141) and the kept runs' boxes, the
# static solve at N = 900 against the kept DEM slopes. The page's own analysis is tested in study_pages_test.cpp.
add_test(NAME report.scale_walls_check COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
         ${GRAINPROOF_PYTHON} ${PROJECT_SOURCE_DIR}/studies/scale_walls/scale_walls.py check --grainproof $<TARGET_FILE:grainproof>)
set_tests_properties(report.scale_walls_check PROPERTIES LABELS quick TIMEOUT 120 SKIP_RETURN_CODE 77)
# The study pages from the kept data (reports/data/<study>/) are the committed pages, byte for byte.
add_test(NAME report.study_pages_regenerate
  COMMAND ${CMAKE_COMMAND} -DGRAINPROOF=$<TARGET_FILE:grainproof> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_pages
          -DREPORTS=${PROJECT_SOURCE_DIR}/reports -P ${CMAKE_CURRENT_SOURCE_DIR}/study_pages_regenerate.cmake)
set_tests_properties(report.study_pages_regenerate PROPERTIES LABELS quick TIMEOUT 300)
# script/run --quick writes under build/quick-reports/ (GRAINPROOF_OUT) and leaves the committed reports/ alone.
add_test(NAME report.quick_run_leaves_reports
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quick_run_paths.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/quick_run_paths)
set_tests_properties(report.quick_run_leaves_reports PROPERTIES LABELS quick TIMEOUT 300)
# script/run reruns each case that observes peak_rss_bytes in its own process and splices its record in.
add_test(NAME report.replace_case_record
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replace_case_record.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replace_case_record)
set_tests_properties(report.replace_case_record PROPERTIES LABELS quick TIMEOUT 60)
# reports/plot.py draws every figure of the committed data files, and they are the committed PNGs (issue 15 item 2);
# 26 figures; ~10 min wall at nice 19 on the shared, loaded 2-core machine (300 s timed out there).
add_test(NAME report.plot_committed_data
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_committed.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_committed)
set_tests_properties(report.plot_committed_data PROPERTIES LABELS quick TIMEOUT 900 SKIP_RETURN_CODE 77)
