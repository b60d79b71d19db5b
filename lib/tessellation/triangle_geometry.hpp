// Geometry of one triangle of a 2D tessellation (disks in the x-y plane, z = 0), generic over the scalar type:
// the side vectors of Bagi's 2D space cells (eqs. 15-16 with D = 2, Fig. 5) and the power (Dirichlet) center of
// Satake's construction (eqs. 44-46, 48). Formulas on the edge vectors e_k = x_k - x_0, so that a triangle far
// from the origin loses no digits.
#pragma once

#include <array>

#include "lib/math/vec.hpp"

namespace grainproof::tessellation {

template <class T>
struct TriangleGeometry {
  T area;                          // (e_1 x e_2)_z / 2, > 0 for a counter-clockwise triangle
  std::array<math::Vec3<T>, 3> b;  // eq. (15): outward normal of the side opposite node k, |b| its length
};

// eq. (15) in 2D: b^k = |b| n^k for the side not containing node k; a^k = -b^k / 2 (eq. 16, D = 2).
// Counter-clockwise (x_0, x_1, x_2): the side opposite k runs x_{k+1} -> x_{k+2}, its outward normal is that
// direction turned clockwise, (x, y) -> (y, -x).
template <class T>
TriangleGeometry<T> triangle_geometry(const std::array<math::Vec3<T>, 3>& x) {
  const math::Vec3<T> e1 = x[1] - x[0], e2 = x[2] - x[0];
  TriangleGeometry<T> g;
  g.area = (e1[0] * e2[1] - e1[1] * e2[0]) / T(2);
  const math::Vec3<T> s12 = x[2] - x[1];
  g.b[0] = {s12[1], -s12[0], T(0)};  // side (1, 2)
  g.b[1] = {-e2[1], e2[0], T(0)};    // side (2, 0): direction x_0 - x_2 = -e2
  g.b[2] = {e1[1], -e1[0], T(0)};    // side (0, 1): direction e1
  return g;
}

// eqs. (44)-(46), (48): the power center D of a triangle, the point of equal power |D - x_i|^2 - w_i with
// respect to its 3 nodes (w = r^2; equal weights: the circumcenter). Relative to x_0:
// e_k . (D - x_0) = (|e_k|^2 + w_0 - w_k) / 2 for k = 1, 2 (eq. 45), solved by Cramer's rule; this is
// eq. (48) D = (1/2A) sum_i c^i b^i written with the edge vectors.
template <class T>
math::Vec3<T> power_center_2d(const std::array<math::Vec3<T>, 3>& x, const std::array<T, 3>& w) {
  const math::Vec3<T> e1 = x[1] - x[0], e2 = x[2] - x[0];
  const T r1 = (e1[0] * e1[0] + e1[1] * e1[1] + w[0] - w[1]) / T(2);
  const T r2 = (e2[0] * e2[0] + e2[1] * e2[1] + w[0] - w[2]) / T(2);
  const T det = e1[0] * e2[1] - e1[1] * e2[0];
  return x[0] + math::Vec3<T>{(r1 * e2[1] - r2 * e1[1]) / det, (e1[0] * r2 - e2[0] * r1) / det, T(0)};
}

}  // namespace grainproof::tessellation
