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

template <class T>
void write_scalar(std::ostream& os, const T& x) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    os.write(reinterpret_cast<const char*>(&x), sizeof(T));
  } else {
    const std::string s = x.str(0, std::ios_base::scientific);  // all digits: exact round trip (MPFR)
    const std::uint32_t len = static_cast<std::uint32_t>(s.size());
    os.write(reinterpret_cast<const char*>(&len), sizeof len);
    os.write(s.data(), len);
  }
}
template <class T>
void read_scalar(std::istream& is, T& x) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    is.read(reinterpret_cast<char*>(&x), sizeof(T));
  } else {
    std::uint32_t len = 0;
    is.read(reinterpret_cast<char*>(&len), sizeof len);
    std::string s(len, '\0');
    is.read(s.data(), len);
    x = T(s);
  }
}
template <class T>
void write_pod(std::ostream& os, const T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T>
void read_pod(std::istream& is, T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  is.read(reinterpret_cast<char*>(&x), sizeof(T));
}

}  // namespace detail

template <class T>
T Engine<T>::contact_time(const SystemSpec& spec) {
  using std::sqrt;
  const T a(spec.radius);
  const T m = T(spec.material.density) * T(4) / T(3) * pi<T>() * a * a * a;
  const T m12 = m / T(2);                          // eq. 118 for equal spheres
  const T eta0 = T(spec.material.dashpot) / (T(2) * m12);
  const T omega2 = T(spec.material.stiffness) / m12 - eta0 * eta0;  // eq. 117
  if (!(omega2 > T(0)))
    throw std::invalid_argument("material.dashpot = " + detail::num(spec.material.dashpot) +
                                ": the contact is overdamped (k/m12 - eta0^2 <= 0 in eq. 117), it has no contact time");
  return pi<T>() / sqrt(omega2);
}

template <class T>
T Engine<T>::stability_limit(const SystemSpec& spec) {
  using std::sqrt;
  const T a(spec.radius);
  const T m = T(spec.material.density) * T(4) / T(3) * pi<T>() * a * a * a;
  return T(2) / sqrt(T(spec.material.stiffness) / (m / T(2)));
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
  mass_ = T(spec_.material.density) * T(4) / T(3) * pi<T>() * a_ * a_ * a_;
  inv_mass_ = T(1) / mass_;
  law_ = {T(spec_.material.stiffness), T(spec_.material.dashpot)};
  gamma_b_ = T(spec_.material.background_damping);
  damped_ = law_.velocity_dependent() || gamma_b_ != T(0);
  for (int k = 0; k < 3; ++k) gravity_[static_cast<std::size_t>(k)] = T(spec_.gravity[static_cast<std::size_t>(k)]);
  skin_ = spec_.skin < 0 ? T(0.2) * a_ : T(spec_.skin);
  if (!(skin_ > T(0))) bad("run.skin", spec_.skin, "must be > 0 (m)");

  // Time step: eq. 117 and the velocity Verlet limit.
  const T limit = stability_limit(spec_);
  if (spec_.dt > 0) {
    dt_ = T(spec_.dt);
    if (!(dt_ < limit)) {
      const T omega = T(2) / limit;
      throw std::invalid_argument("run.dt = " + detail::num(spec_.dt) +
                                  " s: exceeds the velocity Verlet stability limit dt < 2/omega0 = " +
                                  detail::num(to_double(limit)) + " s of the stiffest contact (sphere-sphere, omega0 = sqrt(k/m12) = " +
                                  detail::num(to_double(omega)) + " rad/s, m12 = m/2; a sphere-wall contact has omega0/sqrt2)");
    }
  } else {
    dt_ = contact_time(spec_) / T(50);  // dt = "auto": t_c / 50 (sec. 4.1.1: 40-50 steps a collision)
  }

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
                                    detail::num(to_double(L0_[k])) + " m must exceed twice the neighbour cutoff 2a + skin = " +
                                    detail::num(to_double(two_a_ + skin_)) + " m (minimum image)");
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
  energy_bound_ = to_double(T(n_) * law_.energy(a_)) + 10.0 * to_double(kinetic_energy() + potential_energy());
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
    if (periodic_ && !(std::abs(ld.amplitude) < 0.5 * to_double(L0_[static_cast<std::size_t>(ld.axis)])))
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
void Engine<T>::relative_displacement(const Pair& p, T& dx, T& dy, T& dz) const {
  const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
  dx = d_[j3] - d_[i3];
  dy = d_[j3 + 1] - d_[i3 + 1];
  dz = d_[j3 + 2] - d_[i3 + 2];
  if (deforming_) {  // the periodic image moves with the box: M (L - L0)
    dx += T(p.image[0]) * dL_[0];
    dy += T(p.image[1]) * dL_[1];
    dz += T(p.image[2]) * dL_[2];
  }
}

template <class T>
bool Engine<T>::pair_geometry(const Pair& p, PairGeometry& g) const {
  using std::sqrt;
  const Kind& k = kinds_[p.kind];
  T dx, dy, dz;
  relative_displacement(p, dx, dy, dz);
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

template <class T>
template <bool Damped, bool Deform>
void Engine<T>::pair_forces() {
  using std::sqrt;
  const Pair* P = pairs_.data();
  const Kind* K = kinds_.data();
  const T* d = d_.data();
  const T* vp = vp_.data();
  T* f = f_.data();
  const std::size_t np = pairs_.size();
  for (std::size_t c = 0; c < np; ++c) {
    const Pair& p = P[c];
    const Kind& k = K[p.kind];
    const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
    T dx = d[j3] - d[i3], dy = d[j3 + 1] - d[i3 + 1], dz = d[j3 + 2] - d[i3 + 2];
    if constexpr (Deform) {
      dx += T(p.image[0]) * dL_[0];
      dy += T(p.image[1]) * dL_[1];
      dz += T(p.image[2]) * dL_[2];
    }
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
      const T rate = -((vp[j3] - vp[i3]) * nx + (vp[j3 + 1] - vp[i3 + 1]) * ny + (vp[j3 + 2] - vp[i3 + 2]) * nz);
      fn = law_.force(overlap, rate);
    } else {
      fn = law_.elastic_force(overlap);
    }
    const T fx = fn * nx, fy = fn * ny, fz = fn * nz;
    f[i3] -= fx;
    f[i3 + 1] -= fy;
    f[i3 + 2] -= fz;
    f[j3] += fx;
    f[j3 + 1] += fy;
    f[j3 + 2] += fz;
  }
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
void Engine<T>::compute_forces() {
  std::fill(f_.begin(), f_.end(), T(0));
  const bool dv = law_.velocity_dependent();
  if (dv && deforming_) pair_forces<true, true>();
  else if (dv) pair_forces<true, false>();
  else if (deforming_) pair_forces<false, true>();
  else pair_forces<false, false>();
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
T Engine<T>::load_displacement(const Load& ld, const T& t) const {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T theta = T(2) * pi<T>() / T(ld.period) * tau;  // omega (t - start), omega = 2 pi / period
  if (theta >= pi<T>()) return T(ld.amplitude);
  // eq. 119: z0 - z(t) = (z0 - zf)/2 (1 - cos omega t), written as A sin^2(omega t / 2) (no cancellation)
  const T s = sin(theta / T(2));
  return T(ld.amplitude) * s * s;
}

template <class T>
T Engine<T>::load_velocity(const Load& ld, const T& t) const {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T omega = T(2) * pi<T>() / T(ld.period);
  const T theta = omega * tau;
  if (theta >= pi<T>()) return T(0);
  return T(ld.amplitude) / T(2) * omega * sin(theta);  // d/dt of eq. 119
}

template <class T>
void Engine<T>::update_boundaries() {
  if (spec_.loads.empty()) return;
  const T t = time();
  if (periodic_) {
    std::array<T, 3> dL{T(0), T(0), T(0)};
    for (const auto& ld : spec_.loads) dL[static_cast<std::size_t>(ld.axis)] -= load_displacement(ld, t);
    if (spec_.remap) {  // affine remap about the low box corner (LAMMPS fix deform ... remap x)
      for (std::size_t k = 0; k < 3; ++k) {
        if (dL[k] == dL_[k]) continue;
        const T scale = (dL[k] - dL_[k]) / (L0_[k] + dL_[k]);
        for (std::size_t i = 0; i < n_; ++i) {
          const std::size_t idx = 3 * i + k;
          d_[idx] += (origin_[k] + T(site_[idx]) * wl_[k] + d_[idx]) * scale;
        }
      }
    }
    dL_ = dL;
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

template <class T>
void Engine<T>::step() {
  const T half = dt_ / T(2);
  T* d = d_.data();
  T* v = v_.data();
  const T* f = f_.data();
  const std::size_t n3 = 3 * n_;
  if (damped_) {
    T* vp = vp_.data();
    for (std::size_t k = 0; k < n3; ++k) {
      const T hk = half * f[k] * inv_mass_;
      v[k] += hk;
      d[k] += dt_ * v[k];
      vp[k] = v[k] + hk;  // v* = v(t) + dt a(t): the predicted v(t + dt) for the dashpot
    }
  } else {
    for (std::size_t k = 0; k < n3; ++k) {
      v[k] += half * f[k] * inv_mass_;
      d[k] += dt_ * v[k];
    }
  }
  ++step_;
  update_boundaries();
  double md2 = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double x = to_double(d[3 * i]) - d_build_[3 * i], y = to_double(d[3 * i + 1]) - d_build_[3 * i + 1],
                 z = to_double(d[3 * i + 2]) - d_build_[3 * i + 2];
    md2 = std::max(md2, x * x + y * y + z * z);
  }
  max_disp_ = std::sqrt(md2);
  double boundary_change = 0.0;
  for (std::size_t k = 0; k < 3; ++k) boundary_change = std::max(boundary_change, std::abs(to_double(dL_[k]) - dL_build_[k]));
  for (std::size_t w = 0; w < 6; ++w)
    boundary_change = std::max(boundary_change, std::abs(to_double(wall_u_[w]) - wall_u_build_[w]));
  if (2.0 * max_disp_ + 2.0 * boundary_change > to_double(skin_)) rebuild();
  compute_forces();
  if constexpr (std::is_same_v<T, double>) {
    double v2 = 0.0;  // the blow-up check every step costs one fused sum in double
    for (std::size_t k = 0; k < n3; ++k) {
      v[k] += half * f_[k] * inv_mass_;
      v2 += v[k] * v[k];
    }
    if (!(0.5 * mass_ * v2 <= energy_bound_)) check_energy();
  } else {
    for (std::size_t k = 0; k < n3; ++k) v[k] += half * f_[k] * inv_mass_;
    if (step_ % 64 == 0) check_energy();
  }
}

template <class T>
void Engine<T>::check_energy() const {
  const double ke = to_double(kinetic_energy());
  if (!(ke <= energy_bound_) || !std::isfinite(ke)) {
    throw std::runtime_error("energy blow-up at step " + std::to_string(step_) + ", t = " + detail::num(to_double(time())) +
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
  const double cut = to_double(two_a_ + skin_);
  std::vector<double> x(3 * n_);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t k = 0; k < 3; ++k) x[3 * i + k] = to_double(origin_[k] + T(site_[3 * i + k]) * wl_[k] + d_[3 * i + k]);
  std::array<double, 3> lo{}, ext{}, L{};
  std::array<int, 3> nc{};
  for (std::size_t k = 0; k < 3; ++k) {
    if (periodic_) {
      L[k] = to_double(L0_[k] + dL_[k]);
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
  std::map<packing::Int3, std::uint32_t> kind_index;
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
    auto [it, inserted] = kind_index.try_emplace(dv, static_cast<std::uint32_t>(kinds.size()));
    if (inserted) {
      Kind kd;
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
  kinds_ = std::move(kinds);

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
  for (std::size_t k = 0; k < 3 * n_; ++k) d_build_[k] = to_double(d_[k]);
  for (std::size_t k = 0; k < 3; ++k) dL_build_[k] = to_double(dL_[k]);
  for (std::size_t w = 0; w < 6; ++w) wall_u_build_[w] = to_double(wall_u_[w]);
  max_disp_ = 0.0;
  ++stats_.rebuilds;
  stats_.pairs = pairs_.size();
  stats_.wall_candidates = wall_candidates_.size();
  stats_.lattice_vectors = kinds_.size();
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
  const char magic[8] = {'G', 'P', 'C', 'K', 'P', 'T', '0', '1'};
  os.write(magic, 8);
  detail::write_pod(os, static_cast<std::int32_t>(ScalarTraits<T>::precision));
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
  detail::write_pod(os, static_cast<std::uint64_t>(kinds_.size()));
  for (const auto& k : kinds_) {
    for (std::size_t c = 0; c < 3; ++c) detail::write_scalar(os, k.s[c]);
    detail::write_scalar(os, k.c0);
    detail::write_scalar(os, k.l2q);
  }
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
  if (!is || std::string(magic, 8) != "GPCKPT01") throw std::runtime_error("checkpoint: not a grainproof checkpoint");
  std::int32_t prec = 0;
  std::uint64_t n = 0;
  detail::read_pod(is, prec);
  detail::read_pod(is, n);
  if (prec != static_cast<std::int32_t>(ScalarTraits<T>::precision))
    throw std::runtime_error("checkpoint: written in precision " + std::string(precision_name(static_cast<Precision>(prec))) +
                             ", the scene asks for " + precision_name(ScalarTraits<T>::precision));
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
  kinds_.resize(sz);
  for (auto& k : kinds_) {
    for (std::size_t c = 0; c < 3; ++c) detail::read_scalar(is, k.s[c]);
    detail::read_scalar(is, k.c0);
    detail::read_scalar(is, k.l2q);
  }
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
}

}  // namespace grainproof::dem
