// A scene (lib/io/scene.hpp) as a LAMMPS input deck and data file: the same packing, material, loads, time step,
// output times and protocol (protocol.hpp: relaxation, then the loads; the step counts of schedule.hpp), for `grainproof export lammps
// SCENE.toml --out DIR` and the round trip of tests/lammps.
//
// The mapping (every line of the deck comes from one of these; README section "LAMMPS bridge"):
//   units si, atom_style sphere, atom_modify map array; one atom type; data file line
//     "id 1 diameter density x y z" with diameter = 2a, density = rho (LAMMPS: m = 4/3 pi a^3 rho, as ours).
//   Positions: the engine's initial state (sites + initial displacement, lib/dem/engine.hpp) written with 17
//     significant digits (a double round-trips); velocities from [initial] in a Velocities section.
//   Contact law, sec. 4.1.2, f = k delta + gamma0 d(delta)/dt (no clamping), frictionless:
//     pair_style gran/hooke kn kt gamma_n gamma_t xmu dampflag with kn = k (gran/hooke: force per overlap,
//     N/m in units si, no Hertz factor; that is gran/hertz/history), gamma_n = gamma0 / m_eff with
//     m_eff = m m / (m + m) = m/2 (LAMMPS damps with m_eff gamma_n v_n), xmu = 0 (the tangential force is
//     min(xmu |F_n|, ...) = 0: no friction, so kt and gamma_t do nothing), dampflag 0. LAMMPS does not clamp
//     F_n >= 0 either.
//   Walls (boundary "walls"): one fix per wall (fix IDs wall_xlo ... wall_zhi), fix wall/gran hooke with
//     kn = k, gamma_n = gamma0 / m (a wall has infinite mass: m_eff = m), xmu = 0, on the same overlap as ours
//     (a - distance to the plane); a wall moved by a load is fix wall/gran/region (ID wall_loadN) on a plane
//     region that moves by `move v_loadN` with the eq. 119 law from t0 on. Every wall is there from step 0,
//     through the relaxation, as ours: t0 (the end of the relaxation) is an internal variable, first past the
//     relaxation's last step and set when it ends. The box is the walls at step 0, boundary f f f; LAMMPS
//     does not move the box with a region wall, so the dump's box stays there and the walls go to a file:
//   Wall file (wall scenes; DIR/grainproof.walls, read by lib/io/lammps_walls.hpp): a first line
//       # grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi
//     then one line of 14 numbers per dump snapshot: the timestep, LAMMPS' time (s), the six wall positions
//     (m) as LAMMPS has them at that step, and the force the spheres exert on each wall along its axis (N;
//     outward positive on the high walls, negative on the low ones, as our summary's wall forces). `fix print`
//     at the dump's interval (multiples of N from step 0; after a relaxation a second fix print whose next step
//     is a variable, so that a relaxation ending on a multiple of N is not printed twice: LAMMPS' dump is not
//     written twice there either) writes them in the same end of step as the dump (checked against the dump's
//     TIMESTEPs by tests/lammps); the final state's line is printed after the run, beside the final
//     write_dump. Later lines starting with '#' are comments (the second fix print's title). Positions: a
//     fixed wall is the decimal the fix was given; a moved one is $(p+v_loadN:%.17g), the region's plane
//     point plus its displacement (LAMMPS reads v_loadN back through 15 digits there: 1e-15 of a
//     displacement <= A, far below the last digit of the position; the region itself uses all digits). Forces: minus `compute reduce sum`
//     of columns 2-4 of the wall fix's per-atom `contacts` array (the wall's force on each sphere, spring and dashpot; LAMMPS 2021), also
//     in the thermo output so that they are current at the final line.
//   Periodic loads (eq. 119 on x+/y+/z+): fix deform 1 x variable v_dL v_rate remap x|none, dL(t) = -A sin^2
//     (omega (t - t0 - start) / 2) for 0 <= omega (t - ...) <= pi, -A afterwards: the same box length as ours.
//     Difference: LAMMPS changes the box symmetrically about its center (lo += -dL/2, hi += dL/2), ours keeps
//     the low corner; with `remap x` the two differ by a rigid translation dL/2 of every sphere, which changes
//     no stress and no strain. LAMMPS moves the box at the end of a step (forces of step n see the box of
//     step n-1); ours before the forces: a lag of one dt, A/(T/2 dt) relative in strain.
//     t0 enters as ${t0}: LAMMPS substitutes an equal-style variable with 15 significant digits (measured,
//     LAMMPS 2021: a v_name reference or ${name} is read back through %.15g; an internal variable is not), so
//     the load starts within 5e-16 t0 of ours; kept as it is for the periodic decks.
//   Background damping gamma_b: fix viscous gamma_b (F = -gamma_b v); gravity: fix gravity.
//   Time step: the scene's dt (auto = t_c/50 of eq. 117); integrator fix nve/sphere (velocity Verlet, as
//     ours; LAMMPS damps with the half-step velocity, ours with the predicted v(t+dt), an O(dt) difference in
//     the dashpot force only). Neighbour skin: the scene's skin (default 0.2 a), checked every step.
//   [relax]: a first run of relax steps with fix halt (every check_every, on c_ke < kinetic_energy_below,
//     error continue) = our "ends at a check when E_kin < threshold, or at time_limit"; loads start after it.
//   Output: dump custom every round(every/dt) steps (LAMMPS writes on multiples of N from step 0, as ours),
//     columns id type radius x y z vx vy vz (+ fx fy fz with forces), and the final state with write_dump
//     when the last step is not a multiple of N (ours writes the final state too).
//   Packings from a file or generated (SystemSpec::particles): per-atom diameter 2 r_i and density column
//     m_i / (4/3 pi r_i^3) -- LAMMPS' atom_style sphere sets m = 4/3 pi r^3 density in 3D and in 2D alike
//     (AtomVecSphere::data_atom_post, LAMMPS 2022), so the column is the given density in 3D and 3 rho / (4 r) for
//     grainproof's 2D disk m = rho pi r^2 (rho per unit area); masses given by the file are kept. The ids are the
//     file's. dt "auto" = t_c / 50 of eq. 117 for the lightest pair (m12 = m_min / 2), skin 0.2 r_max; the box
//     or the walls at its faces. Unequal masses with a dashpot are refused (gran/hooke has one gamma_n for all
//     pairs, gamma0 = m_eff gamma_n holds for one m_eff only).
//   dimension = 2 (particles, and the lattices hex2d / square2d, whose disks the engine places at z = 0 with
//     m = rho pi a^2, the density column as above): `dimension 2`, `fix nve/sphere disc` + `fix enforce2d`, z a
//     periodic slab -r_max..r_max about z = 0 (LAMMPS 2D needs a periodic z), boundary p p p, f f p or (open
//     lattice) s s p (no z walls: four wall fixes; the wall file's z columns are the slab and force 0).
//   Not mapped: precision quad/mpfr50 (LAMMPS runs in double; the deck says so in a comment).
#pragma once

#include <string>

#include "lib/io/scene.hpp"

namespace grainproof::sim {

using io::Scene;

struct LammpsExportOptions {
  bool forces = false;  // dump fx fy fz too
  std::string input_name = "in.grainproof";
  std::string data_name = "grainproof.data";
  std::string dump_name = "grainproof.dump";
  std::string walls_name = "grainproof.walls";  // wall scenes: the wall file (format above)
  // The validation's sample dumps (lib/validation/lammps_adapter.cpp), when samples > 0: during [relax] a dump
  // `relax_dump_name` at every relaxation check (multiples of relax_check from step 0, as the protocol checks);
  // from the end of the relaxation (step rs) a dump `samples_name` at the recorder's sample steps
  // rs + floor(run_steps i / (samples - 1)), i = 0..samples-1 (run_recorder.hpp; one write per distinct step),
  // by `dump_modify every v_samples_next` with `first yes` (the state at rs), and at rs + run_steps when
  // samples = 1. Both in the dump's columns and digits.
  int samples = 0;
  std::string relax_dump_name = "grainproof.relax.dump";
  std::string samples_name = "grainproof.samples.dump";
};

// The numbers the deck is made of, for tests and for the README's table.
struct LammpsMapping {
  double kn = 0;            // N/m, = k
  double gamma_n_pair = 0;  // 1/s, = gamma0 / (m/2)
  double gamma_n_wall = 0;  // 1/s, = gamma0 / m
  double mass = 0;          // kg, 4/3 pi a^3 rho
  double dt = 0;            // s
  double skin = 0;          // m
  long dump_every = 0;      // steps (0: final state only)
  long relax_steps = 0;     // time_limit / dt (0: no relaxation)
  long relax_check = 0;     // steps between E_kin checks
  long run_steps = 0;       // duration / dt
};

struct LammpsDeck {
  LammpsMapping mapping;
  std::string input;  // the input deck
  std::string data;   // the data file
};

// Throws std::invalid_argument "<scene>: <key> = <value>: <rule>" for what LAMMPS cannot run as ours does.
LammpsDeck lammps_deck(const Scene& scene, const LammpsExportOptions& options = {});

// Writes DIR/<input_name> and DIR/<data_name> (creating DIR); returns the deck.
LammpsDeck export_lammps(const Scene& scene, const std::string& dir, const LammpsExportOptions& options = {});

}  // namespace grainproof::sim
