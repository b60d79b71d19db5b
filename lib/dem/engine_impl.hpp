// Definitions of Engine<T> (engine.hpp). Included only by the engine_<type>.cpp files that instantiate it.
//
// Time integration: velocity Verlet (kick-drift-kick). Without velocity-dependent forces it is the
// symplectic, time-reversible Stoermer-Verlet scheme (energy error O(dt^2), no drift). With the dashpot
// or background damping the forces at t + dt need v(t + dt), which is not known yet; they use the
// prediction v* = v(t) + dt a(t) (error O(dt^2)), which keeps the scheme second order (a plain
// half-step velocity would make it first order).
#pragma once

#include <algorithm>
#include <cmath>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "lib/dem/engine.hpp"
#include "lib/dem/serialize.hpp"

namespace grainproof::dem {

namespace detail {

inline std::string num(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

[[noreturn]] inline void bad_value(const std::string& field, double value, const std::string& rule) {
  throw std::invalid_argument(field + " = " + num(value) + ": " + rule);
}

// Neumaier's compensated sum: energies are sums of ~6N equal terms; a plain sum would lose log2(N) bits.
template <class T>
struct CompensatedSum {
  T sum{0}, c{0};
  void add(const T& x) {
    using std::abs;
    const T t = sum + x;
    if (abs(sum) >= abs(x))
      c += (sum - t) + x;
    else
      c += (x - t) + sum;
    sum = t;
  }
  T value() const { return sum + c; }
};

using serialize::read_pod;
using serialize::read_scalar;
using serialize::write_pod;
using serialize::write_scalar;

}  // namespace detail

template <class T>
T Engine<T>::contact_time(const SystemSpec& spec) {
  using std::sqrt;
  const T a(spec.radius);
  const T m = T(spec.material.density) * T(4) / T(3) * math::pi<T>() * a * a * a;
  const T m12 = m / T(2);                          // eq. 118 for equal spheres
  const T eta0 = T(spec.material.dashpot) / (T(2) * m12);
  const T omega2 = T(spec.material.stiffness) / m12 - eta0 * eta0;  // eq. 117
  if (!(omega2 > T(0)))
    throw std::invalid_argument("material.dashpot = " + detail::num(spec.material.dashpot) +
                                ": the contact is overdamped (k/m12 - eta0^2 <= 0 in eq. 117), it has no contact time");
  return math::pi<T>() / sqrt(omega2);
}

template <class T>
T Engine<T>::stability_limit(const SystemSpec& spec) {
  using std::sqrt;
  SystemSpec probe = spec;
  probe.dt = 0;  // "auto": the probe only builds the contact network
  const Engine<T> e(std::move(probe));
  const T a(spec.radius);
  const T m = T(spec.material.density) * T(4) / T(3) * math::pi<T>() * a * a * a;
  const T omega0 = sqrt(T(spec.material.stiffness) / (m / T(2)));
  const T omega = std::max(omega0, e.highest_mode_frequency());
  return T(2) / omega;
}

template <class T>
T Engine<T>::highest_mode_frequency() const {
  using std::sqrt;
  // y = (K/m) x with K the stiffness of the springs: a pair (i, j, n) adds k n n^T (x_j - x_i) to j and the
  // opposite to i, a wall contact k n n^T x_i. Rayleigh quotients of the power iteration increase towards
  // lambda_max; stop when they change by less than 1e-7 relative (or after 2000 iterations).
  const auto cs = contacts();
  if (cs.empty()) return T(0);
  const double km = math::to_double(law_.stiffness) / math::to_double(mass_);
  std::vector<double> x(3 * n_), y(3 * n_);
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;  // fixed seed: deterministic
  for (auto& v : x) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    v = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
  }
  double lambda = 0;
  for (int it = 0; it < 2000; ++it) {
    std::fill(y.begin(), y.end(), 0.0);
    for (const auto& c : cs) {
      const double n[3] = {math::to_double(c.normal[0]), math::to_double(c.normal[1]), math::to_double(c.normal[2])};
      const std::size_t i = c.i;
      if (c.j >= 0) {
        const std::size_t j = static_cast<std::size_t>(c.j);
        const double r = km * (n[0] * (x[3 * j] - x[3 * i]) + n[1] * (x[3 * j + 1] - x[3 * i + 1]) + n[2] * (x[3 * j + 2] - x[3 * i + 2]));
        for (int k = 0; k < 3; ++k) y[3 * j + k] += r * n[k], y[3 * i + k] -= r * n[k];
      } else {
        const double r = km * (n[0] * x[3 * i] + n[1] * x[3 * i + 1] + n[2] * x[3 * i + 2]);
        for (int k = 0; k < 3; ++k) y[3 * i + k] += r * n[k];
      }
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

template <class T>
Engine<T>::Engine(SystemSpec spec) : spec_(std::move(spec)) {
  using std::sqrt;
  const auto& pk = spec_.packing;
  auto bad = [](const std::string& field, double value, const std::string& rule) {
    throw std::invalid_argument(field + " = " + detail::num(value) + ": " + rule);
  };
  if (!(spec_.radius > 0)) bad("packing.radius", spec_.radius, "must be > 0 (m)");
  if (!(spec_.overlap >= 0 && spec_.overlap < spec_.radius))
    bad("packing.overlap", spec_.overlap, "must satisfy 0 <= overlap < radius");
  if (!(spec_.material.density > 0)) bad("material.density", spec_.material.density, "must be > 0 (kg/m^3)");
  if (!(spec_.material.stiffness > 0)) bad("material.stiffness", spec_.material.stiffness, "must be > 0 (N/m)");
  if (!(spec_.material.dashpot >= 0)) bad("material.dashpot", spec_.material.dashpot, "must be >= 0 (kg/s)");
  if (!(spec_.material.background_damping >= 0))
    bad("material.background_damping", spec_.material.background_damping, "must be >= 0 (kg/s)");
  n_ = pk.size();
  if (n_ == 0) throw std::invalid_argument("packing: no spheres");
  if (!spec_.initial_velocity.empty() && spec_.initial_velocity.size() != n_)
    throw std::invalid_argument("initial velocity: " + std::to_string(spec_.initial_velocity.size()) +
                                " vectors for " + std::to_string(n_) + " spheres");
  if (!spec_.initial_displacement.empty() && spec_.initial_displacement.size() != n_)
    throw std::invalid_argument("initial displacement: " + std::to_string(spec_.initial_displacement.size()) +
                                " vectors for " + std::to_string(n_) + " spheres");

  a_ = T(spec_.radius);
  delta_ = T(spec_.overlap);
  two_a_ = T(2) * a_;
  l_ = two_a_ - delta_;
  c0_nn_ = delta_ * (T(4) * a_ - delta_);  // (2a)^2 - l^2 without cancellation
  mass_ = T(spec_.material.density) * T(4) / T(3) * math::pi<T>() * a_ * a_ * a_;
  inv_mass_ = T(1) / mass_;
  law_ = {T(spec_.material.stiffness), T(spec_.material.dashpot)};
  gamma_b_ = T(spec_.material.background_damping);
  damped_ = law_.velocity_dependent() || gamma_b_ != T(0);
  for (int k = 0; k < 3; ++k) gravity_[static_cast<std::size_t>(k)] = T(spec_.gravity[static_cast<std::size_t>(k)]);
  skin_ = spec_.skin < 0 ? T(0.2) * a_ : T(spec_.skin);
  if (!(skin_ > T(0))) bad("run.skin", spec_.skin, "must be > 0 (m)");

  // Time step: eq. 117 ("auto": t_c/50, sec. 4.1.1: 40-50 steps a collision); an explicit dt is checked against
  // the velocity Verlet limit once the contact network exists (end of the constructor).
  dt_ = spec_.dt > 0 ? T(spec_.dt) : contact_time(spec_) / T(50);

  for (int k = 0; k < 3; ++k) {
    const auto& r = pk.frame.unit_sq[static_cast<std::size_t>(k)];
    wl_[static_cast<std::size_t>(k)] = sqrt(T(r.num) / T(r.den)) * l_;
    origin_[static_cast<std::size_t>(k)] = T(pk.origin_a) * a_ + T(pk.origin_delta) * delta_;
  }
  periodic_ = pk.boundary == packing::BoundaryKind::periodic;
  walls_ = pk.boundary == packing::BoundaryKind::walls;
  for (std::size_t k = 0; k < 3; ++k) {
    L0_[k] = periodic_ ? T(pk.box_units[k]) * wl_[k] : T(0);
    dL_[k] = T(0);
  }
  for (std::size_t w = 0; w < 6; ++w) {
    wall_u_[w] = T(0);
    wall_v_[w] = T(0);
    wall_force_[w] = Vec{};
  }
  if (periodic_)
    for (std::size_t k = 0; k < 3; ++k)
      if (!(L0_[k] > T(2) * (two_a_ + skin_)))
        throw std::invalid_argument("packing: periodic box edge " + std::string(1, "xyz"[k]) + " = " +
                                    detail::num(math::to_double(L0_[k])) + " m must exceed twice the neighbour cutoff 2a + skin = " +
                                    detail::num(math::to_double(two_a_ + skin_)) + " m (minimum image)");
  validate_loads();
  deforming_ = periodic_ && !spec_.loads.empty();

  site_.resize(3 * n_);
  d_.assign(3 * n_, T(0));
  v_.assign(3 * n_, T(0));
  f_.assign(3 * n_, T(0));
  d_build_.assign(3 * n_, 0.0);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      site_[3 * i + k] = static_cast<std::int32_t>(pk.sites[i][k]);
      if (!spec_.initial_displacement.empty()) d_[3 * i + k] = T(spec_.initial_displacement[i][k]);
      if (!spec_.initial_velocity.empty()) v_[3 * i + k] = T(spec_.initial_velocity[i][k]);
    }
  if (damped_) vp_ = v_;
  rebuild();
  compute_forces();
  if (spec_.dt > 0) {
    const T omega0 = sqrt(law_.stiffness / (mass_ / T(2)));
    const T omega_net = highest_mode_frequency();
    const T omega = std::max(omega0, omega_net);
    if (!(dt_ < T(2) / omega))
      throw std::invalid_argument(
          "run.dt = " + detail::num(spec_.dt) + " s: exceeds the velocity Verlet stability limit dt < 2/omega_max = " +
          detail::num(math::to_double(T(2) / omega)) + " s (omega_max = " + detail::num(math::to_double(omega)) +
          " rad/s, the highest normal mode of the scene's contact network; a single sphere-sphere contact has omega0 = "
          "sqrt(k/m12) = " + detail::num(math::to_double(omega0)) + " rad/s)");
  }
  energy_bound_ = math::to_double(T(n_) * law_.energy(a_)) + 10.0 * math::to_double(kinetic_energy() + potential_energy());
}

template <class T>
void Engine<T>::validate_loads() const {
  const auto& pk = spec_.packing;
  for (const auto& ld : spec_.loads) {
    const std::string b = std::string(1, "xyz"[std::clamp(ld.axis, 0, 2)]) + (ld.side > 0 ? "+" : "-");
    if (ld.axis < 0 || ld.axis > 2) detail::bad_value("load.boundary axis", ld.axis, "must be x, y or z");
    if (!(ld.period > 0)) detail::bad_value("load.period", ld.period, "must be > 0 (s)");
    if (!(ld.start >= 0)) detail::bad_value("load.start", ld.start, "must be >= 0 (s)");
    if (pk.boundary == packing::BoundaryKind::open)
      throw std::invalid_argument("load.boundary = \"" + b + "\": an open packing has no boundary to move");
    if (periodic_ && ld.side < 0)
      throw std::invalid_argument("load.boundary = \"" + b +
                                  "\": a periodic box is deformed through its high faces x+, y+, z+ (the low faces stay at 0)");
    if (periodic_ && !(std::abs(ld.amplitude) < 0.5 * math::to_double(L0_[static_cast<std::size_t>(ld.axis)])))
      detail::bad_value("load.amplitude", ld.amplitude, "must be smaller than half the box edge");
  }

}

template <class T>
void Engine<T>::set_loads(std::vector<Load> loads) {
  spec_.loads = std::move(loads);
  validate_loads();
  deforming_ = periodic_ && (deforming_ || !spec_.loads.empty());
}

template <class T>
void Engine<T>::refresh_kinds() {
  // The image of j moves with the box: s = s0 + M dL. With u = M dL, |s|^2 = |s0|^2 + (2 s0.u + u.u)
  // and c0 = c0(rest) - (2 s0.u + u.u): the small change is formed on its own, never as a difference
  // of two nearly equal numbers (absolute error ~ eps l |dL|, as the displacements carry).
  kinds_.resize(kinds_base_.size());
  for (std::size_t c = 0; c < kinds_base_.size(); ++c) {
    const Kind& k0 = kinds_base_[c];
    Kind& k = kinds_[c];
    k = k0;
    if (!deforming_) continue;
    T u[3], e{0};
    bool moved = false;
    for (std::size_t m = 0; m < 3; ++m) {
      u[m] = T(k0.image[m]) * dL_[m];
      moved = moved || u[m] != T(0);
    }
    if (!moved) continue;
    for (std::size_t m = 0; m < 3; ++m) {
      e += T(2) * k0.s[m] * u[m] + u[m] * u[m];
      k.s[m] = k0.s[m] + u[m];
    }
    k.c0 = k0.c0 - e;
    k.l2q = k0.l2q + e;
  }
}

template <class T>
void Engine<T>::index_rows() {
  row_.assign(n_ + 1, 0);
  for (const auto& p : pairs_) ++row_[std::size_t(p.i) + 1];
  for (std::size_t i = 0; i < n_; ++i) row_[i + 1] += row_[i];
}

template <class T>
bool Engine<T>::pair_geometry(const Pair& p, PairGeometry& g) const {
  using std::sqrt;
  const Kind& k = kinds_[p.kind];
  const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
  const T dx = d_[j3] - d_[i3], dy = d_[j3 + 1] - d_[i3 + 1], dz = d_[j3 + 2] - d_[i3 + 2];
  // |b|^2 - |s|^2 = 2 s.dd + dd.dd; overlap = (c0 - that) / (2a + |b|)  (header comment)
  const T e = T(2) * (k.s[0] * dx + k.s[1] * dy + k.s[2] * dz) + (dx * dx + dy * dy + dz * dz);
  const T num = k.c0 - e;
  if (num < T(0)) return false;
  g.length = sqrt(k.l2q + e);
  g.overlap = num / (two_a_ + g.length);
  const T inv = T(1) / g.length;
  g.normal = Vec{(k.s[0] + dx) * inv, (k.s[1] + dy) * inv, (k.s[2] + dz) * inv};
  return true;
}

// The pair loop, row by row (pairs_ sorted by i, j > i): the force on i is summed in registers and
// written once; after row i no later pair touches sphere i, so with Kick its closing half-kick
// v += dt/2 f/m is done right there (one pass over the spheres less per step), and v2 collects |v|^2
// for the blow-up check. External forces (walls, gravity, background damping) are in f_ before.
template <class T>
template <bool Damped, bool Kick>
void Engine<T>::pair_forces(double* v2out) {
  using std::sqrt;
  const Pair* P = pairs_.data();
  const Kind* K = kinds_.data();
  const std::uint32_t* row = row_.data();
  const T* d = d_.data();
  const T* vp = vp_.data();
  T* f = f_.data();
  T* v = v_.data();
  const T half_inv_mass = dt_ / T(2) * inv_mass_;
  double v2 = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t i3 = 3 * i;
    const T dix = d[i3], diy = d[i3 + 1], diz = d[i3 + 2];
    T vix{0}, viy{0}, viz{0};
    if constexpr (Damped) vix = vp[i3], viy = vp[i3 + 1], viz = vp[i3 + 2];
    T fix{0}, fiy{0}, fiz{0};
    for (std::uint32_t c = row[i], ce = row[i + 1]; c < ce; ++c) {
      const std::size_t j3 = 3 * std::size_t(P[c].j);
      const Kind& k = K[P[c].kind];
      const T dx = d[j3] - dix, dy = d[j3 + 1] - diy, dz = d[j3 + 2] - diz;
      // Same formula as pair_geometry(), inlined for speed.
      const T e = T(2) * (k.s[0] * dx + k.s[1] * dy + k.s[2] * dz) + (dx * dx + dy * dy + dz * dz);
      const T num = k.c0 - e;
      if (num < T(0)) continue;
      const T len = sqrt(k.l2q + e);
      const T overlap = num / (two_a_ + len);
      const T inv = T(1) / len;
      const T nx = (k.s[0] + dx) * inv, ny = (k.s[1] + dy) * inv, nz = (k.s[2] + dz) * inv;
      T fn;
      if constexpr (Damped) {
        const T rate = -((vp[j3] - vix) * nx + (vp[j3 + 1] - viy) * ny + (vp[j3 + 2] - viz) * nz);
        fn = law_.force(overlap, rate);
      } else {
        fn = law_.elastic_force(overlap);
      }
      const T fx = fn * nx, fy = fn * ny, fz = fn * nz;
      fix -= fx;
      fiy -= fy;
      fiz -= fz;
      f[j3] += fx;
      f[j3 + 1] += fy;
      f[j3 + 2] += fz;
    }
    f[i3] += fix;
    f[i3 + 1] += fiy;
    f[i3 + 2] += fiz;
    if constexpr (Kick) {
      for (std::size_t m = i3; m < i3 + 3; ++m) {
        v[m] += half_inv_mass * f[m];
        if constexpr (std::is_same_v<T, double>) v2 += v[m] * v[m];
      }
    }
  }
  if (v2out) *v2out = v2;
}

template <class T>
void Engine<T>::wall_forces_into() {
  for (auto& w : wall_force_) w = Vec{};
  const T* vp = damped_ ? vp_.data() : v_.data();
  for (const auto& wc : wall_candidates_) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    const T overlap = wc.c0 + sigma * (d_[idx] - wall_u_[w]);
    if (overlap < T(0)) continue;
    const T fn = law_.force(overlap, sigma * (vp[idx] - wall_v_[w]));
    f_[idx] -= sigma * fn;
    wall_force_[w][ax] += sigma * fn;
  }
}

template <class T>
void Engine<T>::external_forces() {
  if (walls_) wall_forces_into();
  const bool gravity = gravity_[0] != T(0) || gravity_[1] != T(0) || gravity_[2] != T(0);
  if (gamma_b_ != T(0) || gravity) {
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        f_[3 * i + k] += mass_ * gravity_[k];
        if (gamma_b_ != T(0)) f_[3 * i + k] -= gamma_b_ * vp_[3 * i + k];
      }
  }
}

template <class T>
void Engine<T>::compute_forces() {
  std::fill(f_.begin(), f_.end(), T(0));
  external_forces();
  if (law_.velocity_dependent()) pair_forces<true, false>(nullptr);
  else pair_forces<false, false>(nullptr);
}

template <class T>
T Engine<T>::load_displacement(const Load& ld, const T& t) const {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T theta = T(2) * math::pi<T>() / T(ld.period) * tau;  // omega (t - start), omega = 2 pi / period
  if (theta >= math::pi<T>()) return T(ld.amplitude);
  // eq. 119: z0 - z(t) = (z0 - zf)/2 (1 - cos omega t), written as A sin^2(omega t / 2) (no cancellation)
  const T s = sin(theta / T(2));
  return T(ld.amplitude) * s * s;
}

template <class T>
T Engine<T>::load_velocity(const Load& ld, const T& t) const {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T omega = T(2) * math::pi<T>() / T(ld.period);
  const T theta = omega * tau;
  if (theta >= math::pi<T>()) return T(0);
  return T(ld.amplitude) / T(2) * omega * sin(theta);  // d/dt of eq. 119
}

// One step: kick-drift (with the box remap and the skin bookkeeping in the same pass), boundary
// motion, neighbour list if needed, forces with the closing half-kick fused into the pair loop.
template <class T>
void Engine<T>::step() {
  const T half = dt_ / T(2);
  const T half_inv_mass = half * inv_mass_;
  T* d = d_.data();
  T* v = v_.data();
  T* f = f_.data();
  T* vp = damped_ ? vp_.data() : nullptr;
  ++step_;
  // Boundaries at the new time (eq. 119). Periodic with remap: every position is scaled about the low
  // box corner by (L_new / L_old) after the drift (LAMMPS fix deform ... remap x).
  const T t = time();
  std::array<T, 3> dL = dL_, scale{T(0), T(0), T(0)};
  bool remap = false;
  if (!spec_.loads.empty()) {
    if (periodic_) {
      dL = {T(0), T(0), T(0)};
      for (const auto& ld : spec_.loads) dL[static_cast<std::size_t>(ld.axis)] -= load_displacement(ld, t);
      if (spec_.remap)
        for (std::size_t k = 0; k < 3; ++k)
          if (dL[k] != dL_[k]) {
            scale[k] = (dL[k] - dL_[k]) / (L0_[k] + dL_[k]);
            remap = true;
          }
    }
    if (walls_) {
      for (std::size_t w = 0; w < 6; ++w) wall_u_[w] = wall_v_[w] = T(0);
      for (const auto& ld : spec_.loads) {
        const std::size_t w = static_cast<std::size_t>(2 * ld.axis + (ld.side > 0 ? 1 : 0));
        const T inward = ld.side > 0 ? T(-1) : T(1);
        wall_u_[w] += inward * load_displacement(ld, t);
        wall_v_[w] += inward * load_velocity(ld, t);
      }
    }
  }
  double md2 = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    double r2 = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t m = 3 * i + k;
      const T hk = half_inv_mass * f[m];
      v[m] += hk;
      d[m] += dt_ * v[m];
      if (remap && scale[k] != T(0)) d[m] += (origin_[k] + T(site_[m]) * wl_[k] + d[m]) * scale[k];
      if (vp) vp[m] = v[m] + hk;  // v* = v(t) + dt a(t): the predicted v(t + dt) for the dashpot
      f[m] = T(0);
      const double x = math::to_double(d[m]) - d_build_[m];
      r2 += x * x;
    }
    md2 = std::max(md2, r2);
  }
  max_disp_ = std::sqrt(md2);
  if (periodic_ && dL != dL_) {
    dL_ = dL;
    refresh_kinds();
  }
  double boundary_change = 0.0;
  for (std::size_t k = 0; k < 3; ++k) boundary_change = std::max(boundary_change, std::abs(math::to_double(dL_[k]) - dL_build_[k]));
  for (std::size_t w = 0; w < 6; ++w)
    boundary_change = std::max(boundary_change, std::abs(math::to_double(wall_u_[w]) - wall_u_build_[w]));
  if (2.0 * max_disp_ + 2.0 * boundary_change > math::to_double(skin_)) rebuild();
  external_forces();
  double v2 = 0.0;
  if (law_.velocity_dependent()) pair_forces<true, true>(&v2);
  else pair_forces<false, true>(&v2);
  if constexpr (std::is_same_v<T, double>) {
    if (!(0.5 * math::to_double(mass_) * v2 <= energy_bound_)) check_energy();  // every step: one fused sum in double
  } else {
    if (step_ % 64 == 0) check_energy();
  }
}

template <class T>
void Engine<T>::check_energy() const {
  const double ke = math::to_double(kinetic_energy());
  if (!(ke <= energy_bound_) || !std::isfinite(ke)) {
    throw std::runtime_error("energy blow-up at step " + std::to_string(step_) + ", t = " + detail::num(math::to_double(time())) +
                             " s: kinetic energy " + detail::num(ke) + " J exceeds N k a^2/2 + 10 E(0) = " +
                             detail::num(energy_bound_) + " J (is the time step too large for this packing?)");
  }
}

template <class T>
void Engine<T>::advance(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

template <class T>
void Engine<T>::rebuild() {
  const auto& pk = spec_.packing;
  const double cut = math::to_double(two_a_ + skin_);
  std::vector<double> x(3 * n_);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t k = 0; k < 3; ++k) x[3 * i + k] = math::to_double(origin_[k] + T(site_[3 * i + k]) * wl_[k] + d_[3 * i + k]);
  std::array<double, 3> lo{}, ext{}, L{};
  std::array<int, 3> nc{};
  for (std::size_t k = 0; k < 3; ++k) {
    if (periodic_) {
      L[k] = math::to_double(L0_[k] + dL_[k]);
      lo[k] = 0.0;
      ext[k] = L[k];
    } else {
      double mn = x[k], mx = x[k];
      for (std::size_t i = 0; i < n_; ++i) mn = std::min(mn, x[3 * i + k]), mx = std::max(mx, x[3 * i + k]);
      lo[k] = mn;
      ext[k] = mx - mn;
    }
    nc[k] = std::max(1, static_cast<int>(std::floor(ext[k] / cut)));
  }
  // Keep the cell count O(N) for dilute open systems.
  while (static_cast<double>(nc[0]) * nc[1] * nc[2] > 4.0 * static_cast<double>(n_) + 64.0) {
    auto big = std::max_element(nc.begin(), nc.end());
    *big = std::max(1, *big / 2);
  }
  auto cell_of = [&](std::size_t i, std::array<int, 3>& c) {
    for (std::size_t k = 0; k < 3; ++k) {
      double xk = x[3 * i + k] - lo[k];
      if (periodic_) xk -= std::floor(xk / L[k]) * L[k];
      const int ci = ext[k] > 0 ? static_cast<int>(xk / ext[k] * nc[k]) : 0;
      c[k] = std::clamp(ci, 0, nc[k] - 1);
    }
    return (c[2] * nc[1] + c[1]) * nc[0] + c[0];
  };
  const int ncells = nc[0] * nc[1] * nc[2];
  std::vector<int> start(static_cast<std::size_t>(ncells) + 1, 0), cell(n_);
  std::vector<std::array<int, 3>> cc(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    cell[i] = cell_of(i, cc[i]);
    ++start[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (int c = 0; c < ncells; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)];
  std::vector<std::uint32_t> members(n_);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n_; ++i) members[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell[i])]++)] = static_cast<std::uint32_t>(i);
  }
  std::vector<Pair> pairs;
  pairs.reserve(pairs_.size() + 8 * n_);
  std::map<std::pair<packing::Int3, std::array<int, 3>>, std::uint32_t> kind_index;
  std::vector<Kind> kinds;
  std::vector<std::array<std::int64_t, 3>> pair_vec;  // lattice vector of each pair, until kinds are assigned
  std::vector<int> nbcells;
  for (int c = 0; c < ncells; ++c) {
    const int cx = c % nc[0], cy = (c / nc[0]) % nc[1], cz = c / (nc[0] * nc[1]);
    nbcells.clear();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int q[3] = {cx + dx, cy + dy, cz + dz};
          bool ok = true;
          for (std::size_t k = 0; k < 3; ++k) {
            if (periodic_) q[k] = (q[k] % nc[k] + nc[k]) % nc[k];
            else if (q[k] < 0 || q[k] >= nc[k]) ok = false;
          }
          if (ok) nbcells.push_back((q[2] * nc[1] + q[1]) * nc[0] + q[0]);
        }
    std::sort(nbcells.begin(), nbcells.end());
    nbcells.erase(std::unique(nbcells.begin(), nbcells.end()), nbcells.end());
    for (int a = start[static_cast<std::size_t>(c)]; a < start[static_cast<std::size_t>(c) + 1]; ++a) {
      const std::uint32_t i = members[static_cast<std::size_t>(a)];
      for (int nbc : nbcells)
        for (int b = start[static_cast<std::size_t>(nbc)]; b < start[static_cast<std::size_t>(nbc) + 1]; ++b) {
          const std::uint32_t j = members[static_cast<std::size_t>(b)];
          if (j <= i) continue;
          double r2 = 0.0;
          Pair p{i, j, 0, {0, 0, 0}, 0};
          for (std::size_t k = 0; k < 3; ++k) {
            double dk = x[3 * j + k] - x[3 * i + k];
            if (periodic_) {
              const double m = -std::nearbyint(dk / L[k]);
              dk += m * L[k];
              p.image[k] = static_cast<std::int8_t>(m);
            }
            r2 += dk * dk;
          }
          if (r2 < cut * cut) pairs.push_back(p);
        }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  for (auto& p : pairs) {
    packing::Int3 dv{};
    for (std::size_t k = 0; k < 3; ++k)
      dv[k] = std::int64_t(site_[3 * std::size_t(p.j) + k]) - site_[3 * std::size_t(p.i) + k] +
              std::int64_t(p.image[k]) * pk.box_units[k];
    const std::array<int, 3> image{p.image[0], p.image[1], p.image[2]};
    auto [it, inserted] = kind_index.try_emplace({dv, image}, static_cast<std::uint32_t>(kinds.size()));
    if (inserted) {
      Kind kd;
      for (std::size_t k = 0; k < 3; ++k) kd.image[k] = image[k];
      for (std::size_t k = 0; k < 3; ++k) kd.s[k] = T(dv[k]) * wl_[k];
      const packing::Fraction q = pk.frame.norm2(dv);
      if (q.num == q.den) {
        kd.l2q = l_ * l_;
        kd.c0 = c0_nn_;
      } else {
        kd.l2q = l_ * l_ * T(q.num) / T(q.den);
        kd.c0 = two_a_ * two_a_ - kd.l2q;
      }
      kinds.push_back(kd);
    }
    p.kind = it->second;
  }
  pairs_ = std::move(pairs);
  kinds_base_ = std::move(kinds);
  index_rows();
  refresh_kinds();

  wall_candidates_.clear();
  if (walls_) {
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t w = 0; w < 6; ++w) {
        const auto& wall = pk.walls[w];
        const std::size_t ax = static_cast<std::size_t>(wall.axis);
        const std::int64_t gap = std::abs(std::int64_t(site_[3 * i + ax]) - wall.site_coordinate);
        const T c0 = delta_ - T(gap) * wl_[ax];
        const T sigma = wall.side > 0 ? T(1) : T(-1);
        if (c0 + sigma * (d_[3 * i + ax] - wall_u_[w]) > -skin_)
          wall_candidates_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), c0});
      }
  }
  for (std::size_t k = 0; k < 3 * n_; ++k) d_build_[k] = math::to_double(d_[k]);
  for (std::size_t k = 0; k < 3; ++k) dL_build_[k] = math::to_double(dL_[k]);
  for (std::size_t w = 0; w < 6; ++w) wall_u_build_[w] = math::to_double(wall_u_[w]);
  max_disp_ = 0.0;
  ++stats_.rebuilds;
  stats_.pairs = pairs_.size();
  stats_.wall_candidates = wall_candidates_.size();
  stats_.lattice_vectors = kinds_base_.size();
}

template <class T>
template <class F>
void Engine<T>::for_each_contact(F&& fn) const {
  const T* vp = damped_ ? vp_.data() : v_.data();
  PairGeometry g;
  for (const auto& p : pairs_) {
    if (!pair_geometry(p, g)) continue;
    T force = law_.elastic_force(g.overlap);
    if (law_.velocity_dependent()) {
      const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
      const T rate = -((vp[j3] - vp[i3]) * g.normal[0] + (vp[j3 + 1] - vp[i3 + 1]) * g.normal[1] +
                       (vp[j3 + 2] - vp[i3 + 2]) * g.normal[2]);
      force = law_.force(g.overlap, rate);
    }
    fn(std::size_t(p.i), long(p.j), g, force);
  }
  for (const auto& wc : wall_candidates_) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    g.overlap = wc.c0 + sigma * (d_[idx] - wall_u_[w]);
    if (g.overlap < T(0)) continue;
    g.length = a_ - g.overlap;
    g.normal = Vec{};
    g.normal[ax] = sigma;
    const T force = law_.force(g.overlap, sigma * (vp[idx] - wall_v_[w]));
    fn(std::size_t(wc.i), -long(w) - 1, g, force);
  }
}

template <class T>
T Engine<T>::kinetic_energy() const {
  detail::CompensatedSum<T> s;
  for (std::size_t k = 0; k < 3 * n_; ++k) s.add(v_[k] * v_[k]);
  return mass_ * s.value() / T(2);
}

template <class T>
T Engine<T>::potential_energy() const {
  detail::CompensatedSum<T> s;
  for_each_contact([&](std::size_t, long, const PairGeometry& g, const T&) { s.add(law_.energy(g.overlap)); });
  return s.value();
}

template <class T>
math::Mat3<T> Engine<T>::stress() const {
  math::Mat3<T> sum;
  for_each_contact([&](std::size_t, long j, const PairGeometry& g, const T& force) {
    // sphere pair: l = g.length n, F on sphere i = -force n; wall: l = (a - delta/2) n, F = -force n
    const T arm = j >= 0 ? g.length : a_ - g.overlap / T(2);
    sum -= math::outer(g.normal, g.normal) * (arm * force);
  });
  const T V = volume();
  return V > T(0) ? sum * (T(1) / V) : sum;
}

template <class T>
T Engine<T>::volume() const {
  const auto lo = box_low(), hi = box_high();
  if (spec_.packing.boundary == packing::BoundaryKind::open) return T(0);
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

template <class T>
std::vector<Contact<T>> Engine<T>::contacts() const {
  std::vector<Contact<T>> out;
  for_each_contact([&](std::size_t i, long j, const PairGeometry& g, const T& force) {
    Contact<T> c;
    c.i = i;
    c.j = j;
    c.normal = g.normal;
    c.overlap = g.overlap;
    c.force = force;
    c.branch_length = g.length;
    c.point = position(i) + g.normal * (a_ - g.overlap / T(2));
    out.push_back(std::move(c));
  });
  return out;
}

template <class T>
std::size_t Engine<T>::contact_count() const {
  std::size_t n = 0;
  for_each_contact([&](std::size_t, long, const PairGeometry&, const T&) { ++n; });
  return n;
}

template <class T>
typename Engine<T>::Vec Engine<T>::position(std::size_t i) const {
  Vec x;
  for (std::size_t k = 0; k < 3; ++k) x[k] = origin_[k] + T(site_[3 * i + k]) * wl_[k] + d_[3 * i + k];
  return x;
}

template <class T>
typename Engine<T>::Vec Engine<T>::wrapped_position(std::size_t i) const {
  using std::floor;
  Vec x = position(i);
  if (periodic_)
    for (std::size_t k = 0; k < 3; ++k) {
      const T L = L0_[k] + dL_[k];
      x[k] -= floor(x[k] / L) * L;
    }
  return x;
}

template <class T>
typename Engine<T>::Vec Engine<T>::velocity(std::size_t i) const {
  return Vec{v_[3 * i], v_[3 * i + 1], v_[3 * i + 2]};
}

template <class T>
typename Engine<T>::Vec Engine<T>::displacement(std::size_t i) const {
  return Vec{d_[3 * i], d_[3 * i + 1], d_[3 * i + 2]};
}

template <class T>
typename Engine<T>::Vec Engine<T>::centre_of_mass() const {
  Vec c;
  for (std::size_t i = 0; i < n_; ++i) c += position(i);
  return c / T(n_);
}

template <class T>
T Engine<T>::wall_reference(std::size_t w) const {
  const auto& wall = spec_.packing.walls[w];
  const std::size_t ax = static_cast<std::size_t>(wall.axis);
  const T gap = a_ - delta_;  // eqs. 138-140: a - delta beyond the last sites
  return origin_[ax] + T(wall.site_coordinate) * wl_[ax] + (wall.side > 0 ? gap : -gap);
}

template <class T>
std::array<T, 6> Engine<T>::wall_positions() const {
  std::array<T, 6> out;
  for (std::size_t w = 0; w < 6; ++w) out[w] = walls_ ? wall_reference(w) + wall_u_[w] : T(0);
  return out;
}

template <class T>
std::array<T, 3> Engine<T>::box_low() const {
  std::array<T, 3> lo{T(0), T(0), T(0)};
  if (walls_)
    for (std::size_t k = 0; k < 3; ++k) lo[k] = wall_reference(2 * k) + wall_u_[2 * k];
  if (spec_.packing.boundary == packing::BoundaryKind::open)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = position(0)[k] - a_;
      for (std::size_t i = 1; i < n_; ++i) lo[k] = std::min<T>(lo[k], position(i)[k] - a_);
    }
  return lo;
}

template <class T>
std::array<T, 3> Engine<T>::box_high() const {
  std::array<T, 3> hi{T(0), T(0), T(0)};
  if (periodic_)
    for (std::size_t k = 0; k < 3; ++k) hi[k] = L0_[k] + dL_[k];
  if (walls_)
    for (std::size_t k = 0; k < 3; ++k) hi[k] = wall_reference(2 * k + 1) + wall_u_[2 * k + 1];
  if (spec_.packing.boundary == packing::BoundaryKind::open)
    for (std::size_t k = 0; k < 3; ++k) {
      hi[k] = position(0)[k] + a_;
      for (std::size_t i = 1; i < n_; ++i) hi[k] = std::max<T>(hi[k], position(i)[k] + a_);
    }
  return hi;
}

template <class T>
std::array<typename Engine<T>::Vec, 6> Engine<T>::wall_forces() const {
  return wall_force_;
}

template <class T>
void Engine<T>::save(std::ostream& os) const {
  const char magic[8] = {'G', 'P', 'C', 'K', 'P', 'T', '0', '2'};
  os.write(magic, 8);
  detail::write_pod(os, static_cast<std::int32_t>(math::ScalarTraits<T>::precision));
  detail::write_pod(os, static_cast<std::uint64_t>(n_));
  detail::write_pod(os, step_);
  auto vec = [&](const std::vector<T>& x) {
    detail::write_pod(os, static_cast<std::uint64_t>(x.size()));
    for (const auto& e : x) detail::write_scalar(os, e);
  };
  vec(d_);
  vec(v_);
  vec(f_);
  vec(vp_);
  for (const auto& e : d_build_) detail::write_pod(os, e);
  for (std::size_t k = 0; k < 3; ++k) detail::write_scalar(os, dL_[k]), detail::write_pod(os, dL_build_[k]);
  for (std::size_t w = 0; w < 6; ++w) {
    detail::write_scalar(os, wall_u_[w]);
    detail::write_scalar(os, wall_v_[w]);
    detail::write_pod(os, wall_u_build_[w]);
    for (std::size_t k = 0; k < 3; ++k) detail::write_scalar(os, wall_force_[w][k]);
  }
  detail::write_pod(os, static_cast<std::uint64_t>(pairs_.size()));
  for (const auto& p : pairs_) detail::write_pod(os, p);
  detail::write_pod(os, static_cast<std::uint64_t>(kinds_base_.size()));
  for (const auto& k : kinds_base_) {
    for (std::size_t c = 0; c < 3; ++c) detail::write_scalar(os, k.s[c]);
    detail::write_scalar(os, k.c0);
    detail::write_scalar(os, k.l2q);
    for (std::size_t c = 0; c < 3; ++c) detail::write_pod(os, k.image[c]);
  }
  detail::write_pod(os, static_cast<std::uint8_t>(deforming_));
  detail::write_pod(os, static_cast<std::uint64_t>(wall_candidates_.size()));
  for (const auto& w : wall_candidates_) {
    detail::write_pod(os, w.i);
    detail::write_pod(os, w.wall);
    detail::write_scalar(os, w.c0);
  }
  detail::write_pod(os, max_disp_);
  detail::write_pod(os, energy_bound_);
  detail::write_pod(os, stats_);
}

template <class T>
void Engine<T>::load(std::istream& is) {
  char magic[8];
  is.read(magic, 8);
  if (!is || std::string(magic, 8) != "GPCKPT02") throw std::runtime_error("checkpoint: not a grainproof checkpoint");
  std::int32_t prec = 0;
  std::uint64_t n = 0;
  detail::read_pod(is, prec);
  detail::read_pod(is, n);
  if (prec != static_cast<std::int32_t>(math::ScalarTraits<T>::precision))
    throw std::runtime_error("checkpoint: written in precision " + std::string(math::precision_name(static_cast<math::Precision>(prec))) +
                             ", the scene asks for " + math::precision_name(math::ScalarTraits<T>::precision));
  if (n != n_) throw std::runtime_error("checkpoint: " + std::to_string(n) + " spheres, the scene has " + std::to_string(n_));
  detail::read_pod(is, step_);
  auto vec = [&](std::vector<T>& x) {
    std::uint64_t sz = 0;
    detail::read_pod(is, sz);
    x.resize(sz);
    for (auto& e : x) detail::read_scalar(is, e);
  };
  vec(d_);
  vec(v_);
  vec(f_);
  vec(vp_);
  for (auto& e : d_build_) detail::read_pod(is, e);
  for (std::size_t k = 0; k < 3; ++k) detail::read_scalar(is, dL_[k]), detail::read_pod(is, dL_build_[k]);
  for (std::size_t w = 0; w < 6; ++w) {
    detail::read_scalar(is, wall_u_[w]);
    detail::read_scalar(is, wall_v_[w]);
    detail::read_pod(is, wall_u_build_[w]);
    for (std::size_t k = 0; k < 3; ++k) detail::read_scalar(is, wall_force_[w][k]);
  }
  std::uint64_t sz = 0;
  detail::read_pod(is, sz);
  pairs_.resize(sz);
  for (auto& p : pairs_) detail::read_pod(is, p);
  detail::read_pod(is, sz);
  kinds_base_.resize(sz);
  for (auto& k : kinds_base_) {
    for (std::size_t c = 0; c < 3; ++c) detail::read_scalar(is, k.s[c]);
    detail::read_scalar(is, k.c0);
    detail::read_scalar(is, k.l2q);
    for (std::size_t c = 0; c < 3; ++c) detail::read_pod(is, k.image[c]);
  }
  std::uint8_t deforming = 0;
  detail::read_pod(is, deforming);
  deforming_ = deforming != 0;
  detail::read_pod(is, sz);
  wall_candidates_.resize(sz);
  for (auto& w : wall_candidates_) {
    detail::read_pod(is, w.i);
    detail::read_pod(is, w.wall);
    detail::read_scalar(is, w.c0);
  }
  detail::read_pod(is, max_disp_);
  detail::read_pod(is, energy_bound_);
  detail::read_pod(is, stats_);
  if (!is) throw std::runtime_error("checkpoint: truncated file");
  index_rows();
  refresh_kinds();
}

}  // namespace grainproof::dem
