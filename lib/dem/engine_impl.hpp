// Definitions of Engine<T, Law> (engine.hpp): the parts put together. Included only by the engine_<type>.cpp
// files that instantiate it. The time step is velocity Verlet (integrator.hpp); the loops that run the law
// are contact_loops.hpp; the neighbour list, the boundaries, the stability checks and the checkpoint are
// parts of their own (engine.hpp lists them).
#pragma once

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "lib/dem/checkpoint.hpp"
#include "lib/dem/contact_loops.hpp"
#include "lib/dem/engine.hpp"
#include "lib/dem/integrator.hpp"
#include "lib/dem/particle_loops.hpp"
#include "lib/dem/spec_check.hpp"
#include "lib/dem/stability.hpp"
#include "lib/physics/contact_time.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/physics/stress.hpp"

namespace grainproof::dem {

namespace detail {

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

// The masses of a packing given sphere by sphere: the given ones, else from the density (3D m = rho 4/3 pi r^3,
// 2D m = rho pi r^2, rho per unit area).
template <class T>
std::vector<T> particle_masses(const SystemSpec& spec) {
  const Particles& p = *spec.particles;
  std::vector<T> m(p.radius.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = !p.mass.empty()       ? T(p.mass[i])
           : spec.dimension == 2 ? physics::disk_mass(T(spec.material.density), T(p.radius[i]))
                                 : physics::sphere_mass(T(spec.material.density), T(p.radius[i]));
  return m;
}

// eq. (118) the smallest reduced mass of any pair: that of the two lightest spheres (one sphere: its wall contact, m)
template <class T>
T smallest_reduced_mass(const std::vector<T>& m) {
  if (m.size() == 1) return m[0];
  T a = std::min(m[0], m[1]), b = std::max(m[0], m[1]);
  for (std::size_t i = 2; i < m.size(); ++i) {
    if (m[i] < a)
      b = a, a = m[i];
    else if (m[i] < b)
      b = m[i];
  }
  return a == b ? physics::reduced_mass_of_equal(a) : physics::reduced_mass(a, b);
}

}  // namespace detail

template <class T, class Law>
T Engine<T, Law>::contact_time(const SystemSpec& spec) {
  if (spec.particles)
    return Law::from_material(spec.material).contact_time(detail::smallest_reduced_mass(detail::particle_masses<T>(spec)));
  if (spec.dimension == 2)
    return Law::from_material(spec.material)
        .contact_time(physics::reduced_mass_of_equal(physics::disk_mass(T(spec.material.density), T(spec.radius))));
  const T m = physics::sphere_mass(T(spec.material.density), T(spec.radius));
  return Law::from_material(spec.material).contact_time(physics::reduced_mass_of_equal(m));  // eqs. 117-118
}

template <class T, class Law>
T Engine<T, Law>::stability_limit(const SystemSpec& spec) {
  SystemSpec probe = spec;
  probe.dt = 0;  // "auto": the probe only builds the contact network
  const Engine e(std::move(probe));
  if (e.particles_) return stability_limit_of_reduced_mass(e.law_.linear_stiffness(), e.m12_min_, e.highest_mode_frequency()).dt_max;
  return dem::stability_limit(e.law_.linear_stiffness(), e.mass_, e.highest_mode_frequency()).dt_max;
}

template <class T, class Law>
T Engine<T, Law>::highest_mode_frequency() const {
  if (particles_) {
    std::vector<double> w(emb_.n);
    for (std::size_t i = 0; i < emb_.n; ++i) w[i] = 1.0 / std::sqrt(math::to_double(pmass_[i]));
    return dem::highest_mode_frequency(contacts(), w, math::to_double(law_.linear_stiffness()));
  }
  return dem::highest_mode_frequency(contacts(), emb_.n, math::to_double(law_.linear_stiffness()) / math::to_double(mass_));
}

template <class T, class Law>
Engine<T, Law>::Engine(SystemSpec spec) : spec_(std::move(spec)) {
  detail::validate_spec(spec_);
  dim_ = spec_.dimension;
  if (spec_.particles) {
    init_particles();
    return;
  }
  const auto& pk = spec_.packing;
  emb_.init(spec_);
  mass_ = dim_ == 2 ? physics::disk_mass(T(spec_.material.density), emb_.a) : physics::sphere_mass(T(spec_.material.density), emb_.a);
  inv_mass_ = T(1) / mass_;
  law_ = Law::from_material(spec_.material);
  gamma_b_ = T(spec_.material.background_damping);
  damped_ = law_.velocity_dependent() || gamma_b_ != T(0);
  for (int k = 0; k < 3; ++k) gravity_[static_cast<std::size_t>(k)] = T(spec_.gravity[static_cast<std::size_t>(k)]);
  skin_ = spec_.skin < 0 ? T(0.2) * emb_.a : T(spec_.skin);
  if (!(skin_ > T(0))) detail::bad_value("run.skin", spec_.skin, "must be > 0 (m)");

  // Time step: eq. 117 ("auto": t_c/50, sec. 4.1.1: 40-50 steps a collision); an explicit dt is checked against
  // the velocity Verlet limit once the contact network exists (end of the constructor).
  dt_ = spec_.dt > 0 ? T(spec_.dt) : contact_time(spec_) / T(50);

  bd_.init(pk, emb_, skin_, dim_);
  bd_.validate_loads(spec_.loads);
  bd_.deforming = bd_.periodic && !spec_.loads.empty();

  const std::size_t n = emb_.n;
  s_.n = n;
  s_.d.assign(3 * n, T(0));
  s_.v.assign(3 * n, T(0));
  s_.f.assign(3 * n, T(0));
  nl_.d_build.assign(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      if (!spec_.initial_displacement.empty()) s_.d[3 * i + k] = T(spec_.initial_displacement[i][k]);
      if (!spec_.initial_velocity.empty()) s_.v[3 * i + k] = T(spec_.initial_velocity[i][k]);
    }
  if (damped_) s_.vp = s_.v;
  rebuild();
  compute_forces();
  if (spec_.dt > 0) check_time_step(spec_.dt, dt_, dem::stability_limit(law_.linear_stiffness(), mass_, highest_mode_frequency()));
  s_.energy_bound = math::to_double(T(n) * law_.energy(emb_.a)) + 10.0 * math::to_double(kinetic_energy() + potential_energy());
}

template <class T, class Law>
std::array<T, 3> Engine<T, Law>::box_edges() const {
  std::array<T, 3> L;
  for (std::size_t k = 0; k < 3; ++k) L[k] = bd_.wrap[k] ? bd_.L0[k] + bd_.dL[k] : T(0);
  return L;
}

template <class T, class Law>
T Engine<T, Law>::total_mass() const {
  if (!particles_) return mass_ * T(emb_.n);
  detail::CompensatedSum<T> s;
  for (const auto& m : pmass_) s.add(m);
  return s.value();
}

template <class T, class Law>
void Engine<T, Law>::set_loads(std::vector<Load> loads) {
  spec_.loads = std::move(loads);
  bd_.validate_loads(spec_.loads);
  bd_.deforming = bd_.periodic && (bd_.deforming || !spec_.loads.empty());
}

template <class T, class Law>
void Engine<T, Law>::rebuild() {
  if (particles_)
    nl_.build_particles(emb_, bd_, skin_, s_.d, radius_);
  else
    nl_.build(spec_.packing, emb_, bd_, skin_, s_.d);
}

template <class T, class Law>
void Engine<T, Law>::external_forces() {
  T* f = s_.f.data();
  if (particles_) {
    if (bd_.walls) dem::particle_wall_forces(nl_, law_, s_.d.data(), damped_ ? s_.vp.data() : s_.v.data(), bd_, f);
    const bool gravity = gravity_[0] != T(0) || gravity_[1] != T(0) || gravity_[2] != T(0);
    if (gamma_b_ != T(0) || gravity)
      for (std::size_t i = 0; i < emb_.n; ++i)
        for (std::size_t k = 0; k < std::size_t(dim_); ++k) {
          f[3 * i + k] += pmass_[i] * gravity_[k];
          if (gamma_b_ != T(0)) f[3 * i + k] -= gamma_b_ * s_.vp[3 * i + k];
        }
    return;
  }
  if (bd_.walls) dem::wall_forces(nl_, law_, s_.d.data(), damped_ ? s_.vp.data() : s_.v.data(), bd_, f);
  const bool gravity = gravity_[0] != T(0) || gravity_[1] != T(0) || gravity_[2] != T(0);
  if (gamma_b_ != T(0) || gravity) {
    for (std::size_t i = 0; i < emb_.n; ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        f[3 * i + k] += mass_ * gravity_[k];
        if (gamma_b_ != T(0)) f[3 * i + k] -= gamma_b_ * s_.vp[3 * i + k];
      }
  }
}

template <class T, class Law>
void Engine<T, Law>::compute_forces() {
  std::fill(s_.f.begin(), s_.f.end(), T(0));
  external_forces();
  using NoKick = typename VelocityVerlet<T>::NoKick;
  if (particles_) {
    const auto L = box_edges();
    const bool v = law_.velocity_dependent();
    const T *r = radius_.data(), *d = s_.d.data(), *vp = s_.vp.data();
    if (dim_ == 2)
      v ? particle_pair_forces<true, 2>(nl_, law_, emb_.n, r, L, d, vp, s_.f.data(), NoKick{})
        : particle_pair_forces<false, 2>(nl_, law_, emb_.n, r, L, d, vp, s_.f.data(), NoKick{});
    else
      v ? particle_pair_forces<true, 3>(nl_, law_, emb_.n, r, L, d, vp, s_.f.data(), NoKick{})
        : particle_pair_forces<false, 3>(nl_, law_, emb_.n, r, L, d, vp, s_.f.data(), NoKick{});
    return;
  }
  if (law_.velocity_dependent())
    pair_forces<true>(nl_, law_, emb_.n, emb_.two_a, s_.d.data(), s_.vp.data(), s_.f.data(), NoKick{});
  else
    pair_forces<false>(nl_, law_, emb_.n, emb_.two_a, s_.d.data(), s_.vp.data(), s_.f.data(), NoKick{});
}

// One step: boundary motion (eq. 119), kick-drift (with the box remap and the skin bookkeeping in the same
// pass), the pair kinds of the new box, the neighbour list if needed, forces with the closing half-kick
// fused into the pair loop, the energy blow-up check.
template <class T, class Law>
void Engine<T, Law>::step() {
  if (particles_) {
    if (dim_ == 2)
      particle_step<2>();
    else
      particle_step<3>();
    return;
  }
  const T half = dt_ / T(2);
  const T half_inv_mass = half * inv_mass_;
  T* d = s_.d.data();
  T* v = s_.v.data();
  T* f = s_.f.data();
  T* vp = damped_ ? s_.vp.data() : nullptr;
  ++s_.step;
  // Boundaries at the new time. Periodic with remap: every position is scaled about the low box corner by
  // (L_new / L_old) after the drift (LAMMPS fix deform ... remap x).
  std::array<T, 3> dL, scale;
  const bool remap = bd_.move_to(spec_.loads, time(), spec_.remap, dL, scale);
  nl_.max_disp = VelocityVerlet<T>::kick_drift(emb_, dt_, half_inv_mass, remap, scale, d, v, f, vp, nl_.d_build.data());
  if (bd_.periodic && dL != bd_.dL) {
    bd_.dL = dL;
    nl_.refresh_kinds(bd_);
  }
  if (nl_.needs_rebuild(bd_, skin_)) rebuild();
  external_forces();
  typename VelocityVerlet<T>::ClosingKick kick{dt_ / T(2) * inv_mass_, v, f};
  if (law_.velocity_dependent())
    kick = pair_forces<true>(nl_, law_, emb_.n, emb_.two_a, d, s_.vp.data(), f, kick);
  else
    kick = pair_forces<false>(nl_, law_, emb_.n, emb_.two_a, d, s_.vp.data(), f, kick);
  const EnergyGuard guard{s_.energy_bound};
  if constexpr (std::is_same_v<T, double>) {
    // every step: one fused sum in double
    if (!guard.plausible(0.5 * math::to_double(mass_) * kick.v2))
      guard.check(s_.step, math::to_double(time()), math::to_double(kinetic_energy()));
  } else {
    if (EnergyGuard::due(s_.step)) guard.check(s_.step, math::to_double(time()), math::to_double(kinetic_energy()));
  }
}

template <class T, class Law>
void Engine<T, Law>::advance(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

template <class T, class Law>
template <class F>
void Engine<T, Law>::for_each_contact(F&& fn) const {
  const T* v = damped_ ? s_.vp.data() : s_.v.data();
  if (particles_) {
    const auto L = box_edges();
    if (dim_ == 2)
      dem::for_each_particle_contact<2>(nl_, law_, bd_, radius_.data(), L, s_.d.data(), v, fn);
    else
      dem::for_each_particle_contact<3>(nl_, law_, bd_, radius_.data(), L, s_.d.data(), v, fn);
    return;
  }
  dem::for_each_contact(nl_, law_, bd_, emb_.a, emb_.two_a, s_.d.data(), v, fn);
}

template <class T, class Law>
T Engine<T, Law>::kinetic_energy() const {
  detail::CompensatedSum<T> s;
  if (particles_) {
    for (std::size_t i = 0; i < emb_.n; ++i) {
      const T* v = &s_.v[3 * i];
      s.add(pmass_[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    return s.value() / T(2);
  }
  for (std::size_t k = 0; k < 3 * emb_.n; ++k) s.add(s_.v[k] * s_.v[k]);
  return mass_ * s.value() / T(2);
}

template <class T, class Law>
T Engine<T, Law>::potential_energy() const {
  detail::CompensatedSum<T> s;
  for_each_contact([&](std::size_t, long, const PairGeometry<T>& g, const T&) { s.add(law_.energy(g.overlap)); });
  return s.value();
}

template <class T, class Law>
math::Mat3<T> Engine<T, Law>::stress() const {
  math::Mat3<T> sum;
  for_each_contact([&](std::size_t i, long j, const PairGeometry<T>& g, const T& force) {
    // sphere pair: l = g.length n, F on sphere i = -force n; wall: l = (a - delta/2) n, F = -force n
    const T arm = j >= 0 ? g.length : radius(i) - g.overlap / T(2);
    physics::add_normal_contact_stress(sum, arm, g.normal, force);  // eq. (11)
  });
  const T V = volume();
  return V > T(0) ? physics::stress_from_sum(sum, V) : sum;
}

template <class T, class Law>
T Engine<T, Law>::volume() const {
  const auto lo = box_low(), hi = box_high();
  if (bd_.kind == packing::BoundaryKind::open) return T(0);
  if (dim_ == 2) return (hi[0] - lo[0]) * (hi[1] - lo[1]);  // the area
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

template <class T, class Law>
std::vector<Contact<T>> Engine<T, Law>::contacts() const {
  std::vector<Contact<T>> out;
  for_each_contact([&](std::size_t i, long j, const PairGeometry<T>& g, const T& force) {
    Contact<T> c;
    c.i = i;
    c.j = j;
    c.normal = g.normal;
    c.overlap = g.overlap;
    c.force = force;
    c.branch_length = g.length;
    c.point = position(i) + g.normal * (radius(i) - g.overlap / T(2));
    out.push_back(std::move(c));
  });
  return out;
}

template <class T, class Law>
std::size_t Engine<T, Law>::contact_count() const {
  std::size_t n = 0;
  for_each_contact([&](std::size_t, long, const PairGeometry<T>&, const T&) { ++n; });
  return n;
}

template <class T, class Law>
typename Engine<T, Law>::Vec Engine<T, Law>::position(std::size_t i) const {
  Vec x;
  for (std::size_t k = 0; k < 3; ++k) x[k] = emb_.coordinate(3 * i + k, k, s_.d[3 * i + k]);
  return x;
}

template <class T, class Law>
typename Engine<T, Law>::Vec Engine<T, Law>::wrapped_position(std::size_t i) const {
  using std::floor;
  Vec x = position(i);
  if (bd_.periodic)
    for (std::size_t k = 0; k < 3; ++k) {
      if (!bd_.wrap[k]) continue;
      const T L = bd_.L0[k] + bd_.dL[k];
      if (particles_) {
        x[k] -= floor((x[k] - bd_.low[k]) / L) * L;
        if (x[k] >= bd_.low[k] + L) x[k] -= L;  // rounding up to the high face
      } else {
        x[k] -= floor(x[k] / L) * L;
      }
    }
  return x;
}

template <class T, class Law>
typename Engine<T, Law>::Vec Engine<T, Law>::velocity(std::size_t i) const {
  return Vec{s_.v[3 * i], s_.v[3 * i + 1], s_.v[3 * i + 2]};
}

template <class T, class Law>
typename Engine<T, Law>::Vec Engine<T, Law>::displacement(std::size_t i) const {
  if (particles_) {
    const auto& x0 = spec_.particles->position[i];
    return Vec{s_.d[3 * i] - T(x0[0]), s_.d[3 * i + 1] - T(x0[1]), s_.d[3 * i + 2] - T(x0[2])};
  }
  return Vec{s_.d[3 * i], s_.d[3 * i + 1], s_.d[3 * i + 2]};
}

template <class T, class Law>
typename Engine<T, Law>::Vec Engine<T, Law>::center_of_mass() const {
  Vec c;
  if (particles_) {
    for (std::size_t i = 0; i < emb_.n; ++i) c += position(i) * pmass_[i];
    return c / total_mass();
  }
  for (std::size_t i = 0; i < emb_.n; ++i) c += position(i);
  return c / T(emb_.n);
}

template <class T, class Law>
std::array<T, 6> Engine<T, Law>::wall_positions() const {
  std::array<T, 6> out;
  for (std::size_t w = 0; w < 6; ++w) out[w] = w < bd_.wall_count() ? bd_.wall_reference(spec_.packing, emb_, w) + bd_.wall_u[w] : T(0);
  return out;
}

template <class T, class Law>
std::array<T, 3> Engine<T, Law>::box_low() const {
  std::array<T, 3> lo{T(0), T(0), T(0)};
  if (bd_.periodic) lo = bd_.low;
  if (bd_.walls)
    for (std::size_t k = 0; k < 3; ++k) lo[k] = bd_.wall_reference(spec_.packing, emb_, 2 * k) + bd_.wall_u[2 * k];
  if (bd_.kind == packing::BoundaryKind::open)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = position(0)[k] - radius(0);
      for (std::size_t i = 1; i < emb_.n; ++i) lo[k] = std::min<T>(lo[k], position(i)[k] - radius(i));
    }
  if (dim_ == 2) lo[2] = T(0);
  return lo;
}

template <class T, class Law>
std::array<T, 3> Engine<T, Law>::box_high() const {
  std::array<T, 3> hi{T(0), T(0), T(0)};
  if (bd_.periodic)
    for (std::size_t k = 0; k < 3; ++k) hi[k] = particles_ ? T(bd_.low[k] + (bd_.L0[k] + bd_.dL[k])) : T(bd_.L0[k] + bd_.dL[k]);
  if (bd_.walls)
    for (std::size_t k = 0; k < 3; ++k) hi[k] = bd_.wall_reference(spec_.packing, emb_, 2 * k + 1) + bd_.wall_u[2 * k + 1];
  if (bd_.kind == packing::BoundaryKind::open)
    for (std::size_t k = 0; k < 3; ++k) {
      hi[k] = position(0)[k] + radius(0);
      for (std::size_t i = 1; i < emb_.n; ++i) hi[k] = std::max<T>(hi[k], position(i)[k] + radius(i));
    }
  if (dim_ == 2) hi[2] = T(0);
  return hi;
}

template <class T, class Law>
std::array<typename Engine<T, Law>::Vec, 6> Engine<T, Law>::wall_forces() const {
  return bd_.wall_force;
}

template <class T, class Law>
void Engine<T, Law>::save(std::ostream& os) const {
  save_checkpoint(os, s_, nl_, bd_);
}

template <class T, class Law>
void Engine<T, Law>::load(std::istream& is) {
  load_checkpoint(is, s_, nl_, bd_);
}

}  // namespace grainproof::dem

// The sphere-by-sphere parts of the engine (init_particles, particle_step) in their own file.
#include "lib/dem/engine_particles_impl.hpp"
