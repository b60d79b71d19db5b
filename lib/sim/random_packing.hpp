// lattice = "random": a disordered packing of SystemSpec::random's spheres (disks in 2D) at a target volume
// (area) fraction, made by grainproof's own DEM engine. The protocol, every step deterministic:
//   1. Random numbers: xoshiro256** seeded through splitmix64 from `seed`; a uniform double in [0, 1) is the
//      top 53 bits of a draw times 2^-53, an integer in [0, m) the high 64 bits of draw * m. No library
//      distribution, so the numbers are the same on every platform.
//   2. Radii: uniform, r = radius_min + (radius_max - radius_min) u, one draw per sphere; or the discrete
//      `radii` with number fractions `fractions`: counts floor(N f_k / sum f) plus one for the largest
//      remainders (ties: the lower k), in the order of k, then shuffled (Fisher-Yates).
//   3. The box: a cube (square in 2D) of edge L with sum V_i / L^d = volume_fraction (V_i = 4/3 pi r^3, 2D
//      pi r^2; the cube root by Newton's iteration in basic operations), the low corner at 0.
//   4. Random sequential addition in the dilute box of edge 1.6 L (fraction / 1.6^d): each sphere at a uniform
//      random position (walls: its center at least r_i from every wall) that overlaps no sphere placed before
//      (minimum image), up to 10^6 tries per sphere.
//   5. DEM compression (the engine, the scene's stiffness and density, a dashpot gamma0 = sqrt(k m12)/2 and a
//      background damping sqrt(k m_min)/10 for the lightest pair and sphere): 100 stages from 1.6 L down to L,
//      the box edge linear in the stage (the last stage exactly L); each stage scales the positions about the
//      low corner onto the new box (the walls are the box faces; a center a contact pushed beyond a wall is put
//      back onto it) and runs 200 steps of dt = t_c/50, the velocities carried from stage to stage.
//   6. Relaxation at L with the same damping until E_kin < 1e-12 N k r_mean^2 (checked every 500 steps) or 40000 steps.
// The result: the positions (periodic: wrapped into [0, L)), the radii, ids 1..N, no masses (from the density,
// as a file read back gives them), box [0, L]^d (2D: z = 0). Everything runs in IEEE double with +, -, *, /,
// sqrt and floor only, so the bytes are the same on every run and on every IEEE platform that does not contract
// a * b + c into one rounding (x86-64's default; elsewhere build with -ffp-contract=off).
// The fraction reached is volume_fraction to rounding (the box edge); overlaps are not subtracted (as eqs. 131/142).
// Walls: the fraction is that of the box between the walls (sum V_i / L^d, the box [0, L]^d the engine's volume()
// and the summary's volume_fraction report). A box between walls jams below the bulk random close packing: the
// layer at each wall is loose (no center nearer a wall than its radius). Measured 2026-12-21 for 400 spheres of
// r in [0.8, 1.2] mm (L = 7 diameters): 3D relaxed at 0.55 (overlaps 6e-8 r), jammed at 0.58 (2.7e-2 r) and 0.62
// (0.12 r, E_pot 0.09 J), the same with 10x slower compression (2000 steps a stage); 2D relaxed at 0.78, jammed at 0.82 (1.1e-3 r). Above
// that the protocol ends in a jammed, overlapping packing (what a compressed start needs; [packing] file = reads it back only with a larger
// max_initial_overlap). A periodic box of the same N jams near 0.64 (3D).
#pragma once

#include "lib/dem/system.hpp"
#include "lib/io/mercury.hpp"

namespace grainproof::sim {

// Throws std::invalid_argument naming the field (packing.count, packing.radius, packing.radii,
// packing.fractions, packing.volume_fraction, packing.boundary) for bad parameters, std::runtime_error
// when the dilute box cannot be filled.
dem::Particles make_random_packing(const dem::SystemSpec& spec);

// The packing as a MercuryDPM .data snapshot at t = 0 (radii per sphere, velocities 0; 2D: format 8), for
// [packing] file = ... to read back bit for bit when written with 17 digits.
io::DataSnapshot packing_snapshot(const dem::Particles& p, int dimension);

}  // namespace grainproof::sim
