// What the engine simulates, free of the scalar type: the packing, the material, loads and initial
// state, as the scene parser (lib/io/scene.hpp) or a test fills it. Scene numbers arrive as IEEE
// doubles; those binary values are the exact inputs for every precision.
#pragma once

#include <array>
#include <cstdint>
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

struct SystemSpec {
  packing::Packing packing;
  double radius = 1e-3;  // a, m
  double overlap = 0.0;  // delta of the packing, m: the branch length is l = 2a - delta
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
