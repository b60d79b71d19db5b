// The engine's member functions for a packing given sphere by sphere (engine.hpp: own radii, masses and ids;
// the particle pair path of particle_loops.hpp): its initialisation and its step. Included at the end of
// engine_impl.hpp only (not installed).
#pragma once

#include "lib/dem/engine_impl.hpp"

namespace grainproof::dem {

// A packing given sphere by sphere (engine.hpp): d = the absolute positions, own radii and masses.
template <class T, class Law>
void Engine<T, Law>::init_particles() {
  particles_ = true;
  const Particles& p = *spec_.particles;
  const std::size_t n = p.position.size();
  radius_.resize(n);
  id_.resize(n);
  T r_max(0);
  for (std::size_t i = 0; i < n; ++i) {
    radius_[i] = T(p.radius[i]);
    r_max = std::max(r_max, radius_[i]);
    id_[i] = p.id.empty() ? std::int64_t(i) + 1 : p.id[i];
  }
  pmass_ = detail::particle_masses<T>(spec_);
  mass_ = *std::min_element(pmass_.begin(), pmass_.end());
  mass_max_ = *std::max_element(pmass_.begin(), pmass_.end());
  inv_mass_ = T(1) / mass_;
  m12_min_ = detail::smallest_reduced_mass(pmass_);
  emb_.init_particles(n, r_max);
  law_ = Law::from_material(spec_.material);
  gamma_b_ = T(spec_.material.background_damping);
  damped_ = law_.velocity_dependent() || gamma_b_ != T(0);
  for (std::size_t k = 0; k < 3; ++k) gravity_[k] = T(spec_.gravity[k]);
  skin_ = spec_.skin < 0 ? T(0.2) * r_max : T(spec_.skin);
  if (!(skin_ > T(0))) detail::bad_value("run.skin", spec_.skin, "must be > 0 (m)");
  dt_ = spec_.dt > 0 ? T(spec_.dt) : law_.contact_time(m12_min_) / T(50);  // eqs. 117-118, as contact_time(spec)
  bd_.init_particles(p, spec_.packing.boundary, dim_, emb_.two_a + skin_);
  bd_.validate_loads(spec_.loads);
  bd_.deforming = bd_.periodic && !spec_.loads.empty();
  s_.n = n;
  s_.d.assign(3 * n, T(0));
  s_.v.assign(3 * n, T(0));
  s_.f.assign(3 * n, T(0));
  nl_.d_build.assign(3 * n, 0.0);
  half_inv_mass_.resize(n);
  const T half = dt_ / T(2);
  for (std::size_t i = 0; i < n; ++i) {
    half_inv_mass_[i] = half * (T(1) / pmass_[i]);
    for (std::size_t k = 0; k < 3; ++k) {
      s_.d[3 * i + k] = T(p.position[i][k]);
      if (!spec_.initial_velocity.empty()) s_.v[3 * i + k] = T(spec_.initial_velocity[i][k]);
    }
  }
  if (damped_) s_.vp = s_.v;
  rebuild();
  compute_forces();
  if (spec_.dt > 0)
    check_time_step(spec_.dt, dt_, stability_limit_of_reduced_mass(law_.linear_stiffness(), m12_min_, highest_mode_frequency()));
  s_.energy_bound = math::to_double(T(n) * law_.energy(r_max)) + 10.0 * math::to_double(kinetic_energy() + potential_energy());
}

// The step of a packing given sphere by sphere: the same sequence as step(), with one mass per sphere and the
// particle pair path over the Dim axes.
template <class T, class Law>
template <int Dim>
void Engine<T, Law>::particle_step() {
  T* d = s_.d.data();
  T* v = s_.v.data();
  T* f = s_.f.data();
  T* vp = damped_ ? s_.vp.data() : nullptr;
  ++s_.step;
  std::array<T, 3> dL, scale;
  const bool remap = bd_.move_to(spec_.loads, time(), spec_.remap, dL, scale);
  nl_.max_disp = VelocityVerlet<T>::template kick_drift_particles<Dim>(emb_.n, dt_, half_inv_mass_.data(), remap, scale, bd_.low, d, v, f,
                                                                       vp, nl_.d_build.data());
  if (bd_.periodic && dL != bd_.dL) {
    bd_.dL = dL;
    nl_.refresh_kinds(bd_);
  }
  if (nl_.needs_rebuild(bd_, skin_)) rebuild();
  external_forces();
  typename VelocityVerlet<T>::template ClosingKickPerSphere<Dim> kick{half_inv_mass_.data(), v, f};
  const auto L = box_edges();
  if (law_.velocity_dependent())
    kick = particle_pair_forces<true, Dim>(nl_, law_, emb_.n, radius_.data(), L, d, s_.vp.data(), f, kick);
  else
    kick = particle_pair_forces<false, Dim>(nl_, law_, emb_.n, radius_.data(), L, d, s_.vp.data(), f, kick);
  const EnergyGuard guard{s_.energy_bound};
  if constexpr (std::is_same_v<T, double>) {
    if (!guard.plausible(0.5 * math::to_double(mass_max_) * kick.v2))  // >= E_kin: the exact check only when needed
      guard.check(s_.step, math::to_double(time()), math::to_double(kinetic_energy()));
  } else {
    if (EnergyGuard::due(s_.step)) guard.check(s_.step, math::to_double(time()), math::to_double(kinetic_energy()));
  }
}

}  // namespace grainproof::dem
