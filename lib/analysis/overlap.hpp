// The overlap of two spheres, delta = r_i + r_j - |x_j - x_i| (linear normal spring f = k delta).
//
// Cancellation: with delta/a = 1e-12 the naive R - |d| loses 12 of 16 digits, because |d| is rounded to
// one ulp of R before the subtraction. We evaluate instead
//   delta = (R^2 - |d|^2) / (R + |d|),
// with R^2 - d_x^2 - d_y^2 - d_z^2 summed by error-free transformations (fma products, two-sum: the
// Ogita-Rump-Oishi Dot2 scheme), so the numerator is accurate to about one ulp of itself and delta to a few
// ulps -- the only error left is that of the positions (one ulp of the coordinates, and of the difference
// x_j - x_i when it is not exact by Sterbenz' lemma). In quad (113 bits) and mpfr_float_50 the plain formula
// keeps about 22 and 38 digits at delta/a = 1e-12, so they use it as is.
#pragma once

#include <cmath>
#include <type_traits>

#include "lib/analysis/scalar_ops.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::analysis {

namespace detail {
// s + e += a * b, error-free (fma), then compensated: Dot2 step.
inline void dot2_step(double& s, double& e, double a, double b) {
  const double p = a * b;
  const double pe = std::fma(a, b, -p);  // p + pe == a*b exactly
  const double t = s + p;
  const double z = t - s;
  const double te = (s - (t - z)) + (p - z);  // t + te == s + p exactly
  s = t;
  e += te + pe;
}
}  // namespace detail

// R^2 - |d|^2 for R = r_i + r_j and d = x_j - x_i: accurate to about one ulp of the result in double.
template <class T>
T contact_gap_numerator(const T& R, const math::Vec3<T>& d) {
  if constexpr (std::is_same_v<T, double>) {
    double s = 0.0, e = 0.0;
    detail::dot2_step(s, e, R, R);
    detail::dot2_step(s, e, -d[0], d[0]);
    detail::dot2_step(s, e, -d[1], d[1]);
    detail::dot2_step(s, e, -d[2], d[2]);
    return s + e;
  } else {
    return R * R - math::dot(d, d);
  }
}

// delta = r_i + r_j - |d| without cancellation (see the file comment); negative when the spheres are apart.
template <class T>
T overlap(const T& r_i, const T& r_j, const math::Vec3<T>& d) {
  const T R = r_i + r_j;
  const T dist = norm_of(d);
  return contact_gap_numerator(R, d) / (R + dist);
}

}  // namespace grainproof::analysis
