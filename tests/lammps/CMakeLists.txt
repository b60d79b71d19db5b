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
#   lammps.random_particles  a random polydisperse periodic packing (400 spheres, r in [0.8, 1.2] mm, phi 0.62), no
#                       damping, random initial velocities, 1000 steps of an explicit dt, run by grainproof and (the
#                       same scene exported) by mpirun -np 2 lmp: every position to 1e-9 r, E_kin and E_pot to 1e-9
#                       relative; a negative control (grainproof at dt (1 + 1e-6)) must part by more (seconds; quick)
#   lammps.random_particles_walls  the same packing generated between walls (boundary f f f, fix wall/gran)
add_test(NAME lammps.random_particles
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py particles --grainproof $<TARGET_FILE:grainproof>
          --np 2 --work ${CMAKE_CURRENT_BINARY_DIR}/particles_work --report ${CMAKE_CURRENT_BINARY_DIR}/random_particles.json)
set_tests_properties(lammps.random_particles PROPERTIES LABELS "quick;full" TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME lammps.random_particles_walls
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py particles --grainproof $<TARGET_FILE:grainproof>
          --np 2 --boundary walls --work ${CMAKE_CURRENT_BINARY_DIR}/particles_walls_work
          --report ${CMAKE_CURRENT_BINARY_DIR}/random_particles_walls.json)
set_tests_properties(lammps.random_particles_walls PROPERTIES LABELS "quick;full" TIMEOUT 300 SKIP_RETURN_CODE 77)
# grainproof verify --engine lammps (lib/validation/lammps_adapter.hpp; tests/lammps/check_verify_engine.py): cases run on
# LAMMPS and on grainproof, judged by the same checks. Without lmp both exit 77 (skipped) after checking that verify
# itself says what to install and exits 77.
#   lammps.verify_engine_quick  one case of each kind: a static snapshot passed exactly (the exported state after run 0),
#       a periodic strain case and a relaxed wall case through the sample dumps, a quad case listed as not run with
#       the reason, and extreme_overlap_quick, which LAMMPS fails where grainproof passes (an overlap of 1e-15 a from
#       absolute positions), with where they part (label quick, ~1 min on a quiet machine)
#   lammps.verify_engine_full   every quick case, with -np 2, and the outcome measured on LAMMPS 20220106 (label full)
add_test(NAME lammps.verify_engine_quick
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_verify_engine.py --grainproof $<TARGET_FILE:grainproof>
          --cases ${PROJECT_SOURCE_DIR}/verify/cases --work ${CMAKE_CURRENT_BINARY_DIR}/verify_engine_quick --np 1
          --case emt_static_P1000=pass --case table23_quick_x=pass --case table23_W_quick_x=pass
          --case fig32_energy_density_quad_n48=notrun:precision\ quad --case extreme_overlap_quick=fail)
set_tests_properties(lammps.verify_engine_quick PROPERTIES LABELS quick TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME lammps.verify_engine_full
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_verify_engine.py --grainproof $<TARGET_FILE:grainproof>
          --cases ${PROJECT_SOURCE_DIR}/verify/cases --work ${CMAKE_CURRENT_BINARY_DIR}/verify_engine_full --np 2
          --case dt_above_stability_limit=notrun:stability\ guard --case dt_below_lattice_limit=pass
          --case dt_two_body_limit_crystal=notrun:stability\ guard --case emt_slopes_quick_x=pass --case emt_slopes_quick_y=pass
          --case emt_slopes_quick_z=pass --case emt_static_P1000=pass --case extreme_overlap_quick=fail
          --case fig29_30_table10_relax_quick=pass --case fig32_energy_density_n216=pass --case fig32_energy_density_n48=pass
          --case fig32_energy_density_quad_n48=notrun:precision\ quad --case leave_out_bestfit=pass --case leave_out_volume_fraction=pass
          --case stiffness_scaling_emt=pass --case stiffness_scaling_static=fail --case table14_static_emt_quick=pass
          --case table23_W_quick_x=pass --case table23_W_quick_y=pass --case table23_W_quick_z=pass --case table23_quick_x=pass
          --case table23_quick_y=pass --case table23_quick_z=pass --case table6_wall_volume_fraction=pass
          --case table7_moving_average_quick=pass --case table8_volume_fraction=pass --case table9_contact_network_quick=pass
          --case tables11_12_contact_network_P1000=pass)
set_tests_properties(lammps.verify_engine_full PROPERTIES LABELS full TIMEOUT 3600 SKIP_RETURN_CODE 77)
#   lammps.lattice2d_static  scenes/lattice2d/hex2d_static_periodic.toml (36 disks at rest) for 444 steps, exported
#                       (dimension 2, fix enforce2d, the z slab) and run by lmp: LAMMPS' disk masses = rho pi r^2,
#                       z stays 0, its overlapping pairs and E_pot from the final dump = grainproof's run (measured
#                       2026-12-21, LAMMPS 20220106: E_pot 1.9e-13 relative, masses 1.7e-16; about a second; quick)
add_test(NAME lammps.lattice2d_static
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${GRAINPROOF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lammps.py lattice2d --grainproof $<TARGET_FILE:grainproof>
          --scene ${PROJECT_SOURCE_DIR}/scenes/lattice2d/hex2d_static_periodic.toml --set run.duration=2e-4 --set output.every=1e-4
          --np 1 --work ${CMAKE_CURRENT_BINARY_DIR}/lattice2d_work)
set_tests_properties(lammps.lattice2d_static PROPERTIES LABELS "quick;full" TIMEOUT 120 SKIP_RETURN_CODE 77)
