// Contact laws: small stateless evaluators (HOOMD style). The engine's loops call only these members,
// so a new law is a new struct, not a new loop.
#pragma once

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

  bool velocity_dependent() const { return dashpot != T(0); }
  T force(const T& overlap, const T& overlap_rate) const { return stiffness * overlap + dashpot * overlap_rate; }
  T elastic_force(const T& overlap) const { return stiffness * overlap; }
  T energy(const T& overlap) const { return stiffness * overlap * overlap / T(2); }  // elastic energy k delta^2 / 2
};

}  // namespace grainproof::dem
