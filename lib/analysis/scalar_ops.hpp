// The few scalar operations the analysis needs, written once for double, boost float128 and mpfr_float_50
// (ADL picks boost's overloads), plus the conversion of exact theory values into the working type.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::analysis {

template <class T>
T sqrt_of(const T& x) {
  using std::sqrt;
  return sqrt(x);
}
template <class T>
T abs_of(const T& x) {
  using std::abs;
  return abs(x);
}
template <class T>
double as_double(const T& x) {
  return static_cast<double>(x);
}

// An exact value of the theory (Q(sqrt2, sqrt3)) in the working type, correctly rounded for double and to
// more digits than the type holds otherwise.
template <class T>
T from_exact(const exact::Q23& q) {
  if constexpr (std::is_same_v<T, double>) {
    return q.to_double();
  } else {
    return T(q.decimal(std::numeric_limits<T>::digits10 + 8).c_str());
  }
}
template <class T>
math::Vec3<T> from_exact(const math::Vec3<exact::Q23>& v) {
  return {from_exact<T>(v[0]), from_exact<T>(v[1]), from_exact<T>(v[2])};
}

template <class T>
T norm_of(const math::Vec3<T>& a) {
  return sqrt_of(math::dot(a, a));
}

// Frobenius norm of a 3x3 matrix.
template <class T>
T frobenius(const math::Mat3<T>& a) {
  T s(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) s += a(i, j) * a(i, j);
  return sqrt_of(s);
}

// Solves A X = B (3x3 A) by Gaussian elimination with partial pivoting (floating scalars; the exact
// math::solve_exact pivots on the first non-zero entry, which is right only for exact numbers).
// Throws std::domain_error naming `what` if A is singular to working precision.
template <class T, std::size_t M>
math::Mat<T, 3, M> solve3(math::Mat3<T> A, math::Mat<T, 3, M> B, const std::string& what) {
  T scale(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) scale = std::max<T>(scale, abs_of(A(i, j)));
  const T tiny = scale * std::numeric_limits<T>::epsilon() * T(16);
  for (std::size_t col = 0; col < 3; ++col) {
    std::size_t piv = col;
    for (std::size_t r = col + 1; r < 3; ++r)
      if (abs_of(A(r, col)) > abs_of(A(piv, col))) piv = r;
    if (!(abs_of(A(piv, col)) > tiny))
      throw std::domain_error(what +
                              ": the 3x3 normal matrix is singular (the points or branch vectors span "
                              "fewer than 3 dimensions)");
    std::swap(A.m[piv], A.m[col]);
    std::swap(B.m[piv], B.m[col]);
    for (std::size_t r = col + 1; r < 3; ++r) {
      const T f = A(r, col) / A(col, col);
      for (std::size_t c = col; c < 3; ++c) A(r, c) -= f * A(col, c);
      for (std::size_t c = 0; c < M; ++c) B(r, c) -= f * B(col, c);
    }
  }
  math::Mat<T, 3, M> X;
  for (std::size_t c = 0; c < M; ++c)
    for (std::size_t r = 3; r-- > 0;) {
      T s = B(r, c);
      for (std::size_t k = r + 1; k < 3; ++k) s -= A(r, k) * X(k, c);
      X(r, c) = s / A(r, r);
    }
  return X;
}

}  // namespace grainproof::analysis
