// Contact laws: small stateless evaluators (HOOMD style), the engine's `Law` template parameter
// (engine.hpp). The engine's loops (contact_loops.hpp) call only these members, so a new law is a new
// struct, not a new loop. A law provides:
//   static Law from_material(const Material&)   its parameters from the scene's [material]
//   bool velocity_dependent() const             whether force() needs the overlap rate
//   T force(overlap, overlap_rate) const        normal force on the pair, positive = repulsive
//   T elastic_force(overlap) const              force() at zero rate
//   T energy(overlap) const                     elastic energy stored in the contact
//   T linear_stiffness() const                  d force / d overlap, for the normal modes (stability.hpp)
//   T contact_time(m12) const                   duration of a binary collision; "auto" dt = t_c / 50
#pragma once

#include "lib/dem/system.hpp"
#include "lib/physics/contact_time.hpp"

namespace grainproof::dem {

// Linear spring-dashpot normal contact (thesis sec. 4.1.2, the "simplest linear contact model ... in
// combination with a linear damping coefficient"): normal force on the pair, positive = repulsive,
//   f = k delta + gamma0 d(delta)/dt,
// delta the overlap and d(delta)/dt its rate (= minus the normal relative velocity). The same law holds
// between a sphere and a wall. No clamping to f >= 0: the analytic solution of eq. 117 (contact time
// pi/omega, restitution exp(-eta0 pi/omega)) is that of this linear law.
template <class T>
struct LinearSpringDashpot {
  T stiffness;  // k, N/m
  T dashpot;    // gamma_0 of eq. 117, kg/s

  static LinearSpringDashpot from_material(const Material& m) { return {T(m.stiffness), T(m.dashpot)}; }
  bool velocity_dependent() const { return dashpot != T(0); }
  T force(const T& overlap, const T& overlap_rate) const { return stiffness * overlap + dashpot * overlap_rate; }
  T elastic_force(const T& overlap) const { return stiffness * overlap; }
  T energy(const T& overlap) const { return stiffness * overlap * overlap / T(2); }  // elastic energy k delta^2 / 2
  T linear_stiffness() const { return stiffness; }
  // eq. (117) t_c = pi / sqrt(k/m12 - eta0^2); throws std::invalid_argument when overdamped
  T contact_time(const T& m12) const { return physics::contact_time(stiffness, dashpot, m12); }
};

}  // namespace grainproof::dem
