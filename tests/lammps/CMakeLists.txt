# The LAMMPS bridge against LAMMPS itself (tests/lammps/check_lammps.py). Both skip (exit 77) with the reason when
# lmp or mpirun is absent: install them with GRAINPROOF_WITH_LAMMPS=1 script/bootstrap.
#   lammps.pair_force   one pair and one wall contact in LAMMPS against k delta + gamma0 d(delta)/dt, from the
#                       exporter's own pair_style and fix wall/gran lines (about a second)
#   lammps.round_trip   P_1000_x exported, run with mpirun -np 2 lmp, imported, against our run and the theory
#                       (1.3e5 steps of 1000 spheres in each engine: about a minute on a quiet machine, label full)
#   lammps.round_trip_quick  the same on a clock 10x faster (period 0.01 s, same strain; 1.3e4 steps: seconds on a
#                       quiet machine, label quick; 6 min on 2 cores at load 15)
#   lammps.walls_quick  a wall compression: W_900_x at the size of verify/cases/table23_W_quick_x (48 spheres, the
#                       same overrides, output and E_kin checks every 2e-4 s: the relaxation ends on a dump step), exported, run with mpirun -np 2 lmp (fix wall/gran and
#                       the moving fix wall/gran/region), imported with its wall file, against our run: wall file
#                       steps and times, walls at every snapshot, wall forces, final stress, imposed strain, Bagi,
#                       best-fit, Satake; analyze on the raw dump (walls from the wall file beside it) = analyze on
#                       the import, exactly (1.1e4 steps of 48 spheres per engine: about 5 s, label quick)
#   lammps.walls        the same on the thesis' W_900_x (900 spheres, period 0.1 s, 1.4e5 steps) with background damping
#                       0.4 so that it ends at rest, as the quick one (grainproof 14 s, LAMMPS -np 2 4.5 min on 2 cores
#                       at load 6; label full)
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
add_test(NAME lammps.walls_quick
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py walls --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/scenes/table23/W_900_x.toml --np 2
          --set packing.n=4 --set packing.p=2 --set packing.q=2 --set material.background_damping=0.4
          --set relax.kinetic_energy_below=1e-16 --set relax.check_every=2e-4 --set load.period=0.004 --set run.duration=0.004
          --set output.every=2e-4 --work ${CMAKE_CURRENT_BINARY_DIR}/walls_quick_work --report ${CMAKE_CURRENT_BINARY_DIR}/walls_quick.json)
set_tests_properties(lammps.walls_quick PROPERTIES LABELS quick TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME lammps.walls
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py walls --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/scenes/table23/W_900_x.toml --np 2 --set material.background_damping=0.4
          --work ${CMAKE_CURRENT_BINARY_DIR}/walls_work --report ${CMAKE_CURRENT_BINARY_DIR}/walls.json)
set_tests_properties(lammps.walls PROPERTIES LABELS full TIMEOUT 1800 SKIP_RETURN_CODE 77)
