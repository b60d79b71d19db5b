// Dense linear algebra through Eigen for the analysis' floating working types: double, boost float128 and
// mpfr_float_50 (Eigen takes the Boost.Multiprecision ones through boost/multiprecision/eigen.hpp's NumTraits).
// The exact field Q(sqrt2, sqrt3) stays with math::solve_exact (Eigen's pivoting needs a magnitude ordering an
// exact field does not need, and theory/exact defines no Eigen NumTraits).
//
// What stays hand-written and why (tests/analysis/solve3_eigen_test.cpp, bench/linalg_bench.cpp):
//   solve3 (scalar_ops.hpp), the strain fits' 3x3 solve: Eigen's PartialPivLU factorises identically but
//     substitutes in another order, so 95% of solves differ in the last bit and every printed strain would change;
//   Vec3/Mat3 (lib/math/vec.hpp): they also carry Q23 through the tessellation and the theory.
#pragma once

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>

#include <stdexcept>
#include <string>

#include "lib/analysis/scalar_ops.hpp"

namespace grainproof::analysis {

template <class T>
Eigen::Matrix<T, 3, 3> to_eigen(const math::Mat3<T>& a) {
  Eigen::Matrix<T, 3, 3> e;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) e(Eigen::Index(i), Eigen::Index(j)) = a(i, j);
  return e;
}

template <class T>
math::Mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3>& e) {
  math::Mat3<T> a;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) a(i, j) = e(Eigen::Index(i), Eigen::Index(j));
  return a;
}

// The inverse of a 3x3 matrix by Eigen's LU with partial pivoting. Throws std::domain_error naming `what`
// when a pivot is below 16 eps max |A_ij| (singular to working precision, the rule of solve3).
template <class T>
math::Mat3<T> inverse3(const math::Mat3<T>& A, const std::string& what) {
  const Eigen::PartialPivLU<Eigen::Matrix<T, 3, 3>> lu(to_eigen(A));
  T scale(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) scale = std::max<T>(scale, abs_of(A(i, j)));
  const T tiny = scale * std::numeric_limits<T>::epsilon() * T(16);
  for (Eigen::Index k = 0; k < 3; ++k)
    if (!(abs_of(T(lu.matrixLU()(k, k))) > tiny)) throw std::domain_error(what + ": the 3x3 matrix is singular to working precision");
  return from_eigen<T>(lu.inverse());
}

}  // namespace grainproof::analysis
