// Geometry of one tetrahedral cell, generic over the scalar type: the face area vectors of Bagi's space
// cells (eqs. 15-16) and the power (Dirichlet) centers of Satake's construction (eqs. 44-47). All formulas
// work on the edge vectors e_k = x_k - x_0, so that a cell far from the origin loses no digits.
#pragma once

#include <array>

#include "lib/math/vec.hpp"

namespace grainproof::tessellation {

template <class T>
struct CellGeometry {
  T volume;                        // e_1 . (e_2 x e_3) / 6, > 0 for a positively oriented cell
  std::array<math::Vec3<T>, 4> b;  // eq. (15): outward area vector of the face opposite node k
};

// eq. (15) b^k = |b| n^k, the outward area vector of the face not containing node k; a^k = -b^k/3 (eq. 16).
template <class T>
CellGeometry<T> cell_geometry(const std::array<math::Vec3<T>, 4>& x) {
  const math::Vec3<T> e1 = x[1] - x[0], e2 = x[2] - x[0], e3 = x[3] - x[0];
  CellGeometry<T> g;
  const math::Vec3<T> c23 = math::cross(e2, e3);
  g.volume = math::dot(e1, c23) / T(6);
  g.b[1] = math::cross(e3, e2) / T(2);   // face (0, 2, 3), away from node 1
  g.b[2] = math::cross(e1, e3) / T(2);   // face (0, 1, 3)
  g.b[3] = math::cross(e2, e1) / T(2);   // face (0, 1, 2)
  g.b[0] = -(g.b[1] + g.b[2] + g.b[3]);  // the closed surface: sum of the b^k is zero
  return g;
}

// eqs. (44)-(47): the power center D of a tetrahedron, the point of equal power |D - x_i|^2 - w_i with
// respect to its 4 nodes (w = r^2; equal weights: the circumcenter). Solved relative to x_0:
// e_k . (D - x_0) = (|e_k|^2 + w_0 - w_k) / 2, i.e. D - x_0 = sum_k rhs_k (e_l x e_m) / (e_1 . e_2 x e_3),
// which is eq. (47) D = (1/3V) sum_i c^i b^i written with the b vectors of cell_geometry.
template <class T>
math::Vec3<T> power_center(const std::array<math::Vec3<T>, 4>& x, const std::array<T, 4>& w) {
  const math::Vec3<T> e1 = x[1] - x[0], e2 = x[2] - x[0], e3 = x[3] - x[0];
  const T r1 = (math::norm2(e1) + w[0] - w[1]) / T(2);
  const T r2 = (math::norm2(e2) + w[0] - w[2]) / T(2);
  const T r3 = (math::norm2(e3) + w[0] - w[3]) / T(2);
  const math::Vec3<T> c23 = math::cross(e2, e3), c31 = math::cross(e3, e1), c12 = math::cross(e1, e2);
  const T det = math::dot(e1, c23);
  return x[0] + (r1 * c23 + r2 * c31 + r3 * c12) / det;
}

// eq. (44) on a face: the power center of the triangle (x_0, x_1, x_2) in its plane,
// D - x_0 = (A (e_2 x n) + B (n x e_1)) / |n|^2 with n = e_1 x e_2, A = (|e_1|^2 + w_0 - w_1)/2, B likewise.
template <class T>
math::Vec3<T> power_center(const math::Vec3<T>& x0, const math::Vec3<T>& x1, const math::Vec3<T>& x2, const T& w0, const T& w1,
                           const T& w2) {
  const math::Vec3<T> e1 = x1 - x0, e2 = x2 - x0;
  const math::Vec3<T> n = math::cross(e1, e2);
  const T A = (math::norm2(e1) + w0 - w1) / T(2);
  const T B = (math::norm2(e2) + w0 - w2) / T(2);
  return x0 + (A * math::cross(e2, n) + B * math::cross(n, e1)) / math::norm2(n);
}

// eq. (44) on an edge: the point of equal power on the line x_0 -> x_1 (the midpoint for equal weights).
template <class T>
math::Vec3<T> power_point(const math::Vec3<T>& x0, const math::Vec3<T>& x1, const T& w0, const T& w1) {
  const math::Vec3<T> e = x1 - x0;
  return x0 + e * ((T(1) + (w0 - w1) / math::norm2(e)) / T(2));
}

}  // namespace grainproof::tessellation
