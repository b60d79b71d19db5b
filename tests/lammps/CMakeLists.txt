# The LAMMPS bridge against LAMMPS itself (tests/lammps/check_lammps.py). Both skip (exit 77) with the reason when
# lmp or mpirun is absent: install them with GRAINPROOF_WITH_LAMMPS=1 script/bootstrap.
#   lammps.pair_force   one pair and one wall contact in LAMMPS against k delta + gamma0 d(delta)/dt, from the
#                       exporter's own pair_style and fix wall/gran lines (about a second)
#   lammps.round_trip   P_1000_x exported, run with mpirun -np 2 lmp, imported, against our run and the theory
#                       (1.3e5 steps of 1000 spheres in each engine: about a minute on a quiet machine, label full)
#   lammps.round_trip_quick  the same on a clock 10x faster (period 0.01 s, same strain; 1.3e4 steps: seconds on a
#                       quiet machine, label quick; 6 min on 2 cores at load 15)
add_test(NAME lammps.pair_force
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py pair --grainproof $<TARGET_FILE:grainproof>
          --scenes ${PROJECT_SOURCE_DIR}/scenes --work ${CMAKE_CURRENT_BINARY_DIR}/pair_work)
set_tests_properties(lammps.pair_force PROPERTIES LABELS "quick;full" TIMEOUT 120 SKIP_RETURN_CODE 77)
add_test(NAME lammps.round_trip
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py round --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/scenes/table23/P_1000_x.toml --theory ${PROJECT_SOURCE_DIR}/reports/theory.json --np 2
          --work ${CMAKE_CURRENT_BINARY_DIR}/round_work --report ${CMAKE_CURRENT_BINARY_DIR}/round_trip.json)
set_tests_properties(lammps.round_trip PROPERTIES LABELS full TIMEOUT 1800 SKIP_RETURN_CODE 77)
add_test(NAME lammps.round_trip_quick
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py round --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/scenes/table23/P_1000_x.toml --theory ${PROJECT_SOURCE_DIR}/reports/theory.json --np 2
          --time-scale 0.1 --work ${CMAKE_CURRENT_BINARY_DIR}/round_quick_work --report ${CMAKE_CURRENT_BINARY_DIR}/round_trip_quick.json)
set_tests_properties(lammps.round_trip_quick PROPERTIES LABELS quick TIMEOUT 900 SKIP_RETURN_CODE 77)
