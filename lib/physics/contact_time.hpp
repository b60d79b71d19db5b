// The linear spring-dashpot contact's time scales (sec. 4.1): reduced mass, damped frequency, contact time and the
// explicit integrator's stability limit. The engine, the validation runner, the theory document and the studies
// all take them from here.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/math/scalar.hpp"

namespace grainproof::physics {

// eq. (118) m12 = m1 m2 / (m1 + m2); m/2 for equal spheres
template <class T>
T reduced_mass(const T& m1, const T& m2) {
  return m1 * m2 / (m1 + m2);
}

// eq. (117) omega^2 = k/m12 - eta0^2 with eta0 = c / (2 m12); <= 0 means overdamped (no contact time)
template <class T>
T damped_frequency_squared(const T& stiffness, const T& dashpot, const T& m12) {
  const T eta0 = dashpot / (T(2) * m12);
  return stiffness / m12 - eta0 * eta0;
}

// eq. (118) for two equal spheres of mass m: m12 = m / 2 (exactly, unlike reduced_mass(m, m))
template <class T>
T reduced_mass_of_equal(const T& m) {
  return m / T(2);
}

// eq. (117) t_c = pi / omega; throws std::invalid_argument when the contact is overdamped, naming the scene field
// material.dashpot with 6 significant digits (the engine's spec messages)
template <class T>
T contact_time(const T& stiffness, const T& dashpot, const T& m12) {
  using std::sqrt;
  const T omega2 = damped_frequency_squared(stiffness, dashpot, m12);
  if (!(omega2 > T(0))) {
    std::ostringstream value;
    value.precision(6);
    value << math::to_double(dashpot);
    throw std::invalid_argument("material.dashpot = " + value.str() +
                                ": the contact is overdamped (k/m12 - eta0^2 <= 0 in eq. 117), it has no contact time");
  }
  return math::pi<T>() / sqrt(omega2);
}

// Undamped contact frequency omega0 = sqrt(k / m12) (eq. 117 with eta0 = 0)
template <class T>
T undamped_frequency(const T& stiffness, const T& m12) {
  using std::sqrt;
  return sqrt(stiffness / m12);
}

// Velocity Verlet (leapfrog) is stable for dt < 2 / omega_max, omega_max the highest normal-mode frequency.
template <class T>
T verlet_stability_limit(const T& omega_max) {
  return T(2) / omega_max;
}

}  // namespace grainproof::physics
