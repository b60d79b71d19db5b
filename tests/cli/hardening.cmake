# Hardening tests (README.md "Hardening"), included from tests/cli/CMakeLists.txt.
# Kill-resume: a checkpointed `grainproof run` killed with SIGKILL at three moments and resumed, every output file
# bit for bit equal to an uninterrupted run, nothing looking complete at the kill (tests/sim/kill_resume.py).
add_test(NAME sim.kill_resume
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${PROJECT_SOURCE_DIR}/tests/sim/kill_resume.py --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/tests/sim/kill_resume.toml --work ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_work)
set_tests_properties(sim.kill_resume PROPERTIES LABELS quick TIMEOUT 900)
# Determinism: run at every precision, verify --json and analyze --json twice, identical bytes but wall time.
add_test(NAME cli.determinism
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/determinism.py --grainproof $<TARGET_FILE:grainproof>
          --scene ${CMAKE_CURRENT_SOURCE_DIR}/determinism.toml --cases ${PROJECT_SOURCE_DIR}/verify/cases
          --case fig32_energy_density_n48 --work ${CMAKE_CURRENT_BINARY_DIR}/determinism_work)
set_tests_properties(cli.determinism PROPERTIES LABELS quick TIMEOUT 900)
