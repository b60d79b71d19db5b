// Voigt notation for fourth-order tensors with the minor symmetries (eqs. 69-71).
// Order 11, 22, 33, 23, 13, 12. A Voigt matrix holds tensor components M_IJ = T_ijkl (no factors 2);
// strains in Voigt vectors carry engineering shear (eps_4 = gamma_23 = 2 eps_23), so sigma_I = C_IJ eps_J.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

#include "lib/math/vec.hpp"

namespace grainproof::math {

template <class T>
using Voigt6 = Mat<T, 6, 6>;

// The index pair (i, j) of Voigt index I.
constexpr std::array<std::pair<std::size_t, std::size_t>, 6> voigt_pairs{{{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};

// Voigt index of the pair (i, j), symmetric in i, j.
constexpr std::size_t voigt_index(std::size_t i, std::size_t j) {
  if (i == j) return i;
  const std::size_t s = i + j;  // (1,2) -> 3, (0,2) -> 4, (0,1) -> 5
  return s == 3 ? 3 : s == 2 ? 4 : 5;
}

// eq. (76)-(78): the fabric of one contact, n_i n_j n_k n_l in Voigt form.
template <class T>
Voigt6<T> nnnn_voigt(const Vec3<T>& n) {
  Voigt6<T> F;
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) {
      const auto [i, j] = voigt_pairs[I];
      const auto [k, l] = voigt_pairs[J];
      F(I, J) = n[i] * n[j] * n[k] * n[l];
    }
  return F;
}

// The symmetric strain tensor of a Voigt strain vector with engineering shear.
template <class T>
Mat3<T> strain_from_voigt(const std::array<T, 6>& e) {
  Mat3<T> eps;
  for (std::size_t I = 0; I < 6; ++I) {
    const auto [i, j] = voigt_pairs[I];
    const T v = I < 3 ? e[I] : e[I] / T(2);
    eps(i, j) = v;
    eps(j, i) = v;
  }
  return eps;
}

// Unit Voigt strain number I (engineering shear) as a tensor.
template <class T>
Mat3<T> unit_voigt_strain(std::size_t I) {
  std::array<T, 6> e{T(0), T(0), T(0), T(0), T(0), T(0)};
  e[I] = T(1);
  return strain_from_voigt(e);
}

}  // namespace grainproof::math
