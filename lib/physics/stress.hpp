// The average stress of a contact network, eq. (11), one term at a time, tension positive:
//   sigma_ij = (1/V) sum_c l_i F_j, l = x_2 - x_1 the branch vector, F the contact force on sphere 1.
// A repulsive (compressive) contact has F = -f n with n = l/|l|, so its term is -|l| f n (x) n.
#pragma once

#include <cstddef>

#include "lib/math/vec.hpp"

namespace grainproof::physics {

// eq. (11): add the contact's l (x) F_on_1 to the sum (divide by V at the end, see stress_from_sum)
template <class T>
void add_contact_stress(math::Mat3<T>& sum, const math::Vec3<T>& branch, const math::Vec3<T>& force_on_first) {
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q) sum(p, q) += branch[p] * force_on_first[q];
}

// eq. (11): a normal contact of branch length |l|, unit normal n (from sphere 1 to 2) and repulsive force f >= 0
template <class T>
void add_normal_contact_stress(math::Mat3<T>& sum, const T& branch_length, const math::Vec3<T>& normal, const T& repulsive_force) {
  // (n_p n_q) (|l| f), each product rounded on its own (also for MPFR, whose expression templates would fuse a
  // longer expression into an fma): the same roundings as math::outer(n, n) * (|l| f)
  const T s = branch_length * repulsive_force;
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q) {
      T term = normal[p] * normal[q];
      term *= s;
      sum(p, q) -= term;
    }
}

// eq. (11): a repulsive contact given by its branch vector l (sphere 1 to 2), unit normal n = l/|l| and force f >= 0:
// -(l_p n_q) f, each product rounded on its own (the analysis of a snapshot, whose contacts carry l itself)
template <class T>
void add_branch_contact_stress(math::Mat3<T>& sum, const math::Vec3<T>& branch, const math::Vec3<T>& normal, const T& repulsive_force) {
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q) {
      T term = branch[p] * normal[q];
      term *= repulsive_force;
      sum(p, q) -= term;
    }
}

// eq. (11): the sum over the contacts divided by the volume
template <class T>
math::Mat3<T> stress_from_sum(math::Mat3<T> sum, const T& volume) {
  sum *= T(1) / volume;
  return sum;
}

}  // namespace grainproof::physics
