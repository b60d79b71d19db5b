# End-to-end checks of `grainproof analyze --explain` (check_explain_cli.py): every explanation of this build in 2D
# and 3D, Markdown and LaTeX with the same numbers, deterministic bytes, exit 2 naming the option; and the LaTeX
# documents compiled with pdflatex (skipped, with the reason, when pdflatex is not installed: exit 77).
add_test(NAME explain.cli
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explain_cli.py --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/tests/cli/periodic_x_compression.toml --work ${CMAKE_CURRENT_BINARY_DIR}/cli_work --mode cli)
set_tests_properties(explain.cli PROPERTIES LABELS quick TIMEOUT 300)
add_test(NAME explain.latex_compiles
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explain_cli.py --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/tests/cli/periodic_x_compression.toml --work ${CMAKE_CURRENT_BINARY_DIR}/latex_work --mode latex)
set_tests_properties(explain.latex_compiles PROPERTIES LABELS quick TIMEOUT 300 SKIP_RETURN_CODE 77)
# The 2D polygon definitions' explanations (kruyt_rothenburg, kuhn, cambou_dedecker) and the SVG cell layers
# (polygon, voidcell, triangle) on hex2d / square2d lattices, checked against cells.<name> and strain.<name> of the
# same run and against vectors computed from the positions (check_explain_polygons.py).
add_test(NAME explain.polygons
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_explain_polygons.py --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/tests/cli/periodic_x_compression.toml --work ${CMAKE_CURRENT_BINARY_DIR}/polygons_work)
set_tests_properties(explain.polygons PROPERTIES LABELS quick TIMEOUT 300)
