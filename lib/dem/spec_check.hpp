// How the engine refuses a scene: std::invalid_argument naming the field, its value (6 significant digits)
// and the rule it breaks; validate_spec checks what needs no scalar type (the parts check the rest).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/system.hpp"

namespace grainproof::dem::detail {

inline std::string num(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

[[noreturn]] inline void bad_value(const std::string& field, double value, const std::string& rule) {
  throw std::invalid_argument(field + " = " + num(value) + ": " + rule);
}

// A packing given sphere by sphere (SystemSpec::particles): sizes, finite positive radii and masses, unique ids,
// 2D positions in the plane z = 0, a box with positive edges, centers between the walls (the periodic box takes
// any image: positions are unwrapped). Messages name the sphere by its id.
inline void validate_particles(const SystemSpec& spec) {
  const Particles& p = *spec.particles;
  const std::size_t n = p.position.size();
  if (n == 0) throw std::invalid_argument("packing: no spheres");
  auto count = [&](const char* what, std::size_t m) {
    if (m != n)
      throw std::invalid_argument("packing particles: " + std::to_string(m) + " " + what + " for " + std::to_string(n) + " positions");
  };
  count("radii", p.radius.size());
  if (!p.mass.empty()) count("masses", p.mass.size());
  if (!p.id.empty()) count("ids", p.id.size());
  auto name = [&](std::size_t i) { return "packing particle id " + std::to_string(p.id.empty() ? std::int64_t(i + 1) : p.id[i]); };
  const auto kind = spec.packing.boundary;
  const int dim = spec.dimension;
  for (int k = 0; k < dim && kind != packing::BoundaryKind::open; ++k) {
    const std::size_t u = static_cast<std::size_t>(k);
    if (!std::isfinite(p.box_low[u]) || !std::isfinite(p.box_high[u]) || !(p.box_high[u] > p.box_low[u]))
      throw std::invalid_argument("packing box " + std::string(1, "xyz"[k]) + ": [" + num(p.box_low[u]) + ", " + num(p.box_high[u]) +
                                  "] must be finite with high > low");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    if (!(r > 0) || !std::isfinite(r)) bad_value(name(i) + " radius", r, "must be finite and > 0 (m)");
    if (!p.mass.empty() && (!(p.mass[i] > 0) || !std::isfinite(p.mass[i])))
      bad_value(name(i) + " mass", p.mass[i], "must be finite and > 0 (kg)");
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = p.position[i][k];
      const std::string field = name(i) + " " + std::string(1, "xyz"[k]);
      if (!std::isfinite(x)) bad_value(field, x, "must be finite (m)");
      if (dim == 2 && k == 2 && x != 0) bad_value(field, x, "must be 0 in 2D (dimension = 2: disks in the plane z = 0)");
      if (static_cast<int>(k) >= dim || kind == packing::BoundaryKind::open) continue;
      const double edge = p.box_high[k] - p.box_low[k];
      if (kind == packing::BoundaryKind::walls && !(x >= p.box_low[k] && x <= p.box_high[k]))
        bad_value(field, x, "lies outside the walls [" + num(p.box_low[k]) + ", " + num(p.box_high[k]) + "] (m)");
      if (!(2 * r < edge)) bad_value(name(i) + " radius", r, "its diameter must be smaller than the box edge " + num(edge) + " m");
    }
  }
  if (!p.id.empty()) {
    std::vector<std::int64_t> ids = p.id;
    std::sort(ids.begin(), ids.end());
    const auto dup = std::adjacent_find(ids.begin(), ids.end());
    if (dup != ids.end())
      throw std::invalid_argument("packing particles: id " + std::to_string(*dup) + " appears twice (ids must be unique)");
  }
  if (!spec.initial_displacement.empty())
    throw std::invalid_argument("initial displacement: a packing given sphere by sphere starts at its positions (give them there)");
}

// The material, the radius and overlap, and the sizes of the initial state, in the order a user fixes them.
inline void validate_spec(const SystemSpec& spec) {
  if (spec.dimension != 2 && spec.dimension != 3) bad_value("packing.dimension", spec.dimension, "must be 2 or 3");
  if (spec.random && !spec.particles)
    throw std::invalid_argument("packing.lattice = \"random\": the engine needs the generated particles (sim::make_random_packing)");
  if (!spec.particles) {
    if (!(spec.radius > 0)) bad_value("packing.radius", spec.radius, "must be > 0 (m)");
    if (!(spec.overlap >= 0 && spec.overlap < spec.radius))
      bad_value("packing.overlap", spec.overlap, "must satisfy 0 <= overlap < radius");
    const std::string& lat = spec.packing.lattice;
    const bool flat = lat == "hex2d" || lat == "square2d";
    if (spec.dimension == 2 && (lat == "hcp" || lat == "fcc" || lat == "sc"))
      throw std::invalid_argument("packing.lattice = \"" + lat + "\": a 3D lattice, dimension = 2 needs hex2d or square2d");
    if (spec.dimension == 3 && flat) throw std::invalid_argument("packing.lattice = \"" + lat + "\": a 2D lattice needs dimension = 2");
    if (spec.dimension == 2)
      for (std::size_t i = 0; i < spec.packing.sites.size(); ++i)
        if (spec.packing.sites[i][2] != 0)
          throw std::invalid_argument("packing: sphere " + std::to_string(i + 1) + " has a site z != 0 in 2D (dimension = 2)");
  }
  if (spec.dimension == 2) {
    if (spec.gravity[2] != 0) bad_value("gravity z", spec.gravity[2], "must be 0 in 2D (dimension = 2)");
    for (std::size_t i = 0; i < spec.initial_velocity.size(); ++i)
      if (spec.initial_velocity[i][2] != 0)
        bad_value("initial velocity z of sphere " + std::to_string(i + 1), spec.initial_velocity[i][2], "must be 0 in 2D");
    for (std::size_t i = 0; i < spec.initial_displacement.size(); ++i)
      if (spec.initial_displacement[i][2] != 0)
        bad_value("initial displacement z of sphere " + std::to_string(i + 1), spec.initial_displacement[i][2], "must be 0 in 2D");
  }
  const auto& mat = spec.material;
  if (!(mat.density > 0)) bad_value("material.density", mat.density, "must be > 0 (kg/m^3)");
  if (!(mat.stiffness > 0)) bad_value("material.stiffness", mat.stiffness, "must be > 0 (N/m)");
  if (!(mat.dashpot >= 0)) bad_value("material.dashpot", mat.dashpot, "must be >= 0 (kg/s)");
  if (!(mat.background_damping >= 0)) bad_value("material.background_damping", mat.background_damping, "must be >= 0 (kg/s)");
  if (spec.particles) validate_particles(spec);
  const std::size_t n = spec.particles ? spec.particles->position.size() : spec.packing.size();
  if (n == 0) throw std::invalid_argument("packing: no spheres");
  if (!spec.initial_velocity.empty() && spec.initial_velocity.size() != n)
    throw std::invalid_argument("initial velocity: " + std::to_string(spec.initial_velocity.size()) + " vectors for " + std::to_string(n) +
                                " spheres");
  if (!spec.initial_displacement.empty() && spec.initial_displacement.size() != n)
    throw std::invalid_argument("initial displacement: " + std::to_string(spec.initial_displacement.size()) + " vectors for " +
                                std::to_string(n) + " spheres");
}

}  // namespace grainproof::dem::detail
