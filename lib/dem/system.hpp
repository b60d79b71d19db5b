// What the engine simulates, free of the scalar type: the packing, the material, loads and initial
// state, as the scene parser (lib/io/scene.hpp) or a test fills it. Scene numbers arrive as IEEE
// doubles; those binary values are the exact inputs for every precision.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "lib/packing/packing.hpp"

namespace grainproof::dem {

struct Material {
  double density = 2000.0;          // kg/m^3
  double stiffness = 1e5;           // k, N/m
  double dashpot = 0.0;             // gamma_0 of eq. 117, kg/s
  double background_damping = 0.0;  // gamma_b, kg/s: force -gamma_b v on every sphere
};

// Eq. 119: a boundary moves inward by s(t) = amplitude/2 (1 - cos(omega (t - start))), omega = 2 pi /
// period, for 0 <= omega (t - start) <= pi, and stays at s = amplitude afterwards.
struct Load {
  int axis = 0;            // 0, 1, 2 = x, y, z
  int side = +1;           // +1: the high face/wall ("x+"), -1: the low wall ("x-", walls only)
  double amplitude = 0.0;  // m
  double period = 0.0;     // s
  double start = 0.0;      // s, time at which the motion starts
};

// A packing given sphere by sphere ([packing] file = ..., or made by the random generator): absolute positions
// and one radius and one mass per sphere. The lattice packings keep their exact site + displacement form.
struct Particles {
  std::vector<std::array<double, 3>> position;  // m, unwrapped (any periodic image is allowed); 2D: z = 0
  std::vector<double> radius;                   // m, one per sphere
  std::vector<double> mass;                     // kg, one per sphere; empty: from material.density (below)
  std::vector<std::int64_t> id;                 // the file's ids, kept in every output; empty: 1..N
  std::array<double, 3> box_low{}, box_high{};  // the periodic box, or the walls at the box faces; 2D: z unused
};
// Mass convention: 3D m = rho 4/3 pi r^3; 2D m = rho pi r^2 with rho per unit area (a disk of unit thickness).

// lattice = "random": the generator's parameters (the protocol: lib/sim/random_packing.hpp, scenes/README.md).
struct RandomPacking {
  std::size_t count = 0;
  double radius_min = 0.0, radius_max = 0.0;  // uniform radii in [min, max] when `radii` is empty
  std::vector<double> radii;                  // a discrete distribution: radii[k] with number fraction fractions[k]
  std::vector<double> fractions;
  double volume_fraction = 0.0;  // the target (area fraction in 2D)
  std::uint64_t seed = 1;
};

struct SystemSpec {
  int dimension = 3;  // 2: disks in the x-y plane (z of positions, velocities and forces stays 0)
  // A lattice (hcp, fcc, sc, hex2d, square2d). With `particles` or `random` only packing.boundary is used.
  packing::Packing packing;
  std::optional<Particles> particles;   // [packing] file = ..., or the generator's result
  std::optional<RandomPacking> random;  // lattice = "random": resolved into `particles` before the engine is built
  double radius = 1e-3;                 // a, m
  double overlap = 0.0;                 // delta of the packing, m: the branch length is l = 2a - delta
  Material material;
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // m/s^2
  double dt = 0.0;                               // s; <= 0 means "auto" = t_c / 50 (eq. 117)
  double skin = -1.0;                            // Verlet skin, m; < 0 means the default 0.2 a
  bool remap = true;                             // periodic box deformation: remap positions affinely (LAMMPS fix deform remap x)
  std::vector<Load> loads;
  // Optional initial state (empty = zero): displacement from the site and velocity, per sphere.
  std::vector<std::array<double, 3>> initial_displacement;
  std::vector<std::array<double, 3>> initial_velocity;
};

}  // namespace grainproof::dem
