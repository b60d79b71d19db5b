// The engine's stability, in one place: the time step of eq. 117 ("auto" = t_c / 50), the velocity Verlet
// limit dt < 2/omega_max from the highest normal mode of the contact network, the check of an explicit time
// step against it, and the energy blow-up check of a running simulation.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/contact.hpp"
#include "lib/math/scalar.hpp"
#include "lib/dem/spec_check.hpp"
#include "lib/physics/contact_time.hpp"

namespace grainproof::dem {

namespace detail {

// y = factor K x with K the stiffness matrix of the springs: a pair (i, j, n) adds n n^T (x_j - x_i) to j and the
// opposite to i, a wall contact n n^T x_i.
template <class T>
void apply_springs(const std::vector<Contact<T>>& contacts, double factor, const std::vector<double>& x, std::vector<double>& y) {
  std::fill(y.begin(), y.end(), 0.0);
  for (const auto& c : contacts) {
    const double nv[3] = {math::to_double(c.normal[0]), math::to_double(c.normal[1]), math::to_double(c.normal[2])};
    const std::size_t i = c.i;
    if (c.j >= 0) {
      const std::size_t j = static_cast<std::size_t>(c.j);
      const double r =
          factor * (nv[0] * (x[3 * j] - x[3 * i]) + nv[1] * (x[3 * j + 1] - x[3 * i + 1]) + nv[2] * (x[3 * j + 2] - x[3 * i + 2]));
      for (int k = 0; k < 3; ++k) y[3 * j + k] += r * nv[k], y[3 * i + k] -= r * nv[k];
    } else {
      const double r = factor * (nv[0] * x[3 * i] + nv[1] * x[3 * i + 1] + nv[2] * x[3 * i + 2]);
      for (int k = 0; k < 3; ++k) y[3 * i + k] += r * nv[k];
    }
  }
}

// Power iteration on S (factor K) S for n spheres, S = diag(inv_sqrt_mass) per sphere (the identity when empty).
// Rayleigh quotients increase towards lambda_max; stop when they change by less than 1e-7 relative (or after 2000
// iterations). Returns sqrt(lambda_max); 0 without contacts.
template <class T>
T highest_mode(const std::vector<Contact<T>>& contacts, std::size_t n, double factor, const std::vector<double>& inv_sqrt_mass) {
  using std::sqrt;
  if (contacts.empty()) return T(0);
  const bool weighted = !inv_sqrt_mass.empty();
  std::vector<double> x(3 * n), y(3 * n), u(weighted ? 3 * n : 0);
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;  // fixed seed: deterministic
  for (auto& v : x) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    v = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
  }
  double lambda = 0;
  for (int it = 0; it < 2000; ++it) {
    if (weighted) {
      for (std::size_t m = 0; m < 3 * n; ++m) u[m] = x[m] * inv_sqrt_mass[m / 3];
      apply_springs(contacts, factor, u, y);
      for (std::size_t m = 0; m < 3 * n; ++m) y[m] *= inv_sqrt_mass[m / 3];
    } else {
      apply_springs(contacts, factor, x, y);
    }
    double xy = 0, xx = 0, yy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) xy += x[k] * y[k], xx += x[k] * x[k], yy += y[k] * y[k];
    const double next = xy / xx;
    if (yy == 0) return T(0);
    const double scale = 1 / std::sqrt(yy);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = y[k] * scale;
    if (it > 20 && std::abs(next - lambda) <= 1e-7 * next) {
      lambda = next;
      break;
    }
    lambda = next;
  }
  return sqrt(T(lambda));
}

}  // namespace detail

// The highest normal-mode frequency (rad/s) of the linearised network of `contacts` between n spheres of
// mass m, springs of stiffness k (k_over_m = k/m): power iteration on the mass-weighted stiffness matrix.
// 0 without contacts.
template <class T>
T highest_mode_frequency(const std::vector<Contact<T>>& contacts, std::size_t n, double k_over_m) {
  return detail::highest_mode(contacts, n, k_over_m, {});
}

// The same for spheres of their own masses: power iteration on M^(-1/2) K M^(-1/2), inv_sqrt_mass[i] = 1/sqrt(m_i),
// K the springs of stiffness k.
template <class T>
T highest_mode_frequency(const std::vector<Contact<T>>& contacts, const std::vector<double>& inv_sqrt_mass, double stiffness) {
  return detail::highest_mode(contacts, inv_sqrt_mass.size(), stiffness, inv_sqrt_mass);
}

// The velocity Verlet limit of a scene: omega_max is the highest normal mode of its contact network and at
// least that of one sphere-sphere contact, omega0 = sqrt(k/m12), m12 = m/2 (a contact that forms later).
template <class T>
struct StabilityLimit {
  T omega0;     // eq. 117 with eta0 = 0, m12 = m/2
  T omega_max;  // max(omega0, highest mode of the network)
  T dt_max;     // 2 / omega_max
};

template <class T>
StabilityLimit<T> stability_limit(const T& stiffness, const T& mass, const T& network_frequency) {
  StabilityLimit<T> s;
  s.omega0 = physics::undamped_frequency(stiffness, physics::reduced_mass_of_equal(mass));
  s.omega_max = std::max(s.omega0, network_frequency);
  s.dt_max = physics::verlet_stability_limit(s.omega_max);
  return s;
}

// The same for spheres of their own masses: omega0 = sqrt(k/m12) with m12 the smallest reduced mass of any pair
// (eq. 118, the two lightest spheres; the stiffness is the same for every pair).
template <class T>
StabilityLimit<T> stability_limit_of_reduced_mass(const T& stiffness, const T& m12, const T& network_frequency) {
  StabilityLimit<T> s;
  s.omega0 = physics::undamped_frequency(stiffness, m12);
  s.omega_max = std::max(s.omega0, network_frequency);
  s.dt_max = physics::verlet_stability_limit(s.omega_max);
  return s;
}

// An explicit time step (run.dt = requested) must lie below the limit.
template <class T>
void check_time_step(double requested, const T& dt, const StabilityLimit<T>& s) {
  if (!(dt < s.dt_max))
    throw std::invalid_argument(
        "run.dt = " + detail::num(requested) + " s: exceeds the velocity Verlet stability limit dt < 2/omega_max = " +
        detail::num(math::to_double(s.dt_max)) + " s (omega_max = " + detail::num(math::to_double(s.omega_max)) +
        " rad/s, the highest normal mode of the scene's contact network; a single sphere-sphere contact has omega0 = "
        "sqrt(k/m12) = " +
        detail::num(math::to_double(s.omega0)) + " rad/s)");
}

// The energy blow-up check: the kinetic energy may never exceed N k a^2/2 + 10 E(0) (a contact at full
// overlap a for every sphere, plus ten times the initial energy). Checked every step in double (from the
// |v|^2 the closing kick sums) and every 64 steps in the slower precisions.
struct EnergyGuard {
  double bound = 0.0;  // J

  // Cheap test of a step's summed |v|^2 (double runs): false means check() must look closer.
  bool plausible(double half_mass_times_v2) const { return half_mass_times_v2 <= bound; }
  static bool due(std::int64_t step) { return step % 64 == 0; }

  void check(std::int64_t step, double time, double kinetic) const {
    if (!(kinetic <= bound) || !std::isfinite(kinetic)) {
      throw std::runtime_error("energy blow-up at step " + std::to_string(step) + ", t = " + detail::num(time) + " s: kinetic energy " +
                               detail::num(kinetic) + " J exceeds N k a^2/2 + 10 E(0) = " + detail::num(bound) +
                               " J (is the time step too large for this packing?)");
    }
  }
};

}  // namespace grainproof::dem
