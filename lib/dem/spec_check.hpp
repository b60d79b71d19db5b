// How the engine refuses a scene: std::invalid_argument naming the field, its value (6 significant digits)
// and the rule it breaks; validate_spec checks what needs no scalar type (the parts check the rest).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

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

// The material, the radius and overlap, and the sizes of the initial state, in the order a user fixes them.
inline void validate_spec(const SystemSpec& spec) {
  if (!(spec.radius > 0)) bad_value("packing.radius", spec.radius, "must be > 0 (m)");
  if (!(spec.overlap >= 0 && spec.overlap < spec.radius)) bad_value("packing.overlap", spec.overlap, "must satisfy 0 <= overlap < radius");
  const auto& mat = spec.material;
  if (!(mat.density > 0)) bad_value("material.density", mat.density, "must be > 0 (kg/m^3)");
  if (!(mat.stiffness > 0)) bad_value("material.stiffness", mat.stiffness, "must be > 0 (N/m)");
  if (!(mat.dashpot >= 0)) bad_value("material.dashpot", mat.dashpot, "must be >= 0 (kg/s)");
  if (!(mat.background_damping >= 0)) bad_value("material.background_damping", mat.background_damping, "must be >= 0 (kg/s)");
  const std::size_t n = spec.packing.size();
  if (n == 0) throw std::invalid_argument("packing: no spheres");
  if (!spec.initial_velocity.empty() && spec.initial_velocity.size() != n)
    throw std::invalid_argument("initial velocity: " + std::to_string(spec.initial_velocity.size()) + " vectors for " + std::to_string(n) +
                                " spheres");
  if (!spec.initial_displacement.empty() && spec.initial_displacement.size() != n)
    throw std::invalid_argument("initial displacement: " + std::to_string(spec.initial_displacement.size()) + " vectors for " +
                                std::to_string(n) + " spheres");
}

}  // namespace grainproof::dem::detail
