// 2D snapshots (PointSet::dimension == 2: disks in the x-y plane) as the 3D machinery sees them, and the
// 2x2 linear algebra of the 2D definitions. Generic over the scalar type.
//
// A 2D point set keeps its 3D layout (Vec3 positions, z ignored). planar() makes the copy every 2D analysis
// works on: z = 0 for every disk, the z range [-z_length/2, z_length/2) of length `z_length` > 0 that the caller chooses
// once for a snapshot pair (planar_z_length), so that the 3D contact search (contacts.hpp), the periodic
// frame (lib/tessellation/frame.hpp) and the displacements between the two snapshots (box gradient zz = 0)
// apply unchanged and every branch vector, displacement and gradient has zero z components. The results
// are 3x3 matrices whose third row and column are exactly zero; their 2x2 block is the 2D result.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/scalar_ops.hpp"
#include "lib/core/point_set.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::analysis {

// A z box length for planar() shared by both snapshots of a pair: larger than twice the contact distance of
// the largest disk (the contact search needs a periodic width >= 2 x 2 r_max) and than the x-y box.
template <class T>
T planar_z_length(const core::PointSet<T>& a, const core::PointSet<T>& b) {
  double s = 1;
  for (const auto* ps : {&a, &b}) {
    for (const auto& r : ps->radius) s = std::max(s, 8 * std::abs(as_double(r)));
    for (std::size_t k = 0; k < 2; ++k) s = std::max(s, 2 * std::abs(as_double(ps->box_length[k])));
  }
  return T(std::ldexp(1.0, std::ilogb(s) + 1));  // a power of two: exact in every scalar type
}

// The planar copy of a 2D snapshot (see above). Throws std::invalid_argument naming the field, the value and
// the rule (PointSet::validate's rules for the x and y axes; z is not checked).
template <class T>
core::PointSet<T> planar(const core::PointSet<T>& ps, const T& z_length) {
  core::PointSet<T> p = ps;
  p.dimension = 2;
  for (auto& x : p.position) x[2] = T(0);
  p.box_low[2] = -z_length / T(2);  // the box is centered on z = 0 (selections by distance to the center)
  p.box_length[2] = z_length;
  p.validate();
  return p;
}

// The box of a 2D selection: box:x0,x1,y0,y1[,z0,z1] with the z range ignored (every disk lies at z = 0).
inline core::Selection planar_selection(core::Selection s) {
  if (s.kind == core::Selection::Kind::box) s.box[4] = -1, s.box[5] = 1;
  return s;
}

// The area a 2D selection stands for: all -> the x-y box (periodic or walls), box -> its x-y rectangle,
// center:N and an open set's all -> none.
template <class T>
std::optional<T> planar_selection_area(const core::PointSet<T>& ps, const core::Selection& sel) {
  if (sel.kind == core::Selection::Kind::center) return std::nullopt;
  if (sel.kind == core::Selection::Kind::box) return T((sel.box[1] - sel.box[0]) * (sel.box[3] - sel.box[2]));
  if (ps.boundary != core::Boundary::open) return ps.box_length[0] * ps.box_length[1];
  return std::nullopt;
}

// 90 degrees clockwise in the x-y plane, (x, y) -> (y, -x): the outward normal of a counter-clockwise edge.
template <class T>
math::Vec3<T> rotate_cw(const math::Vec3<T>& v) {
  return {v[1], -v[0], T(0)};
}

// z component of a x b (twice the signed area of the triangle a, b).
template <class T>
T cross_z(const math::Vec3<T>& a, const math::Vec3<T>& b) {
  return a[0] * b[1] - a[1] * b[0];
}

// Solves e A = B for e in 2D: A the symmetric 2x2 normal matrix of a best fit (top-left block of a 3x3 whose
// third row and column are zero), by Cramer's rule on the 2x2 block. The result's third row and column are
// zero. Throws std::domain_error naming `what` if A is singular to working precision (the points or branch
// vectors lie on one line).
template <class T>
math::Mat3<T> solve_planar_normal(const math::Mat3<T>& A, const math::Mat3<T>& B, const std::string& what) {
  const T det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
  const T scale = abs_of(A(0, 0) * A(1, 1)) + abs_of(A(0, 1) * A(1, 0));
  if (!(abs_of(det) > scale * std::numeric_limits<T>::epsilon() * T(16)))
    throw std::domain_error(what + ": the 2x2 normal matrix is singular (the points or branch vectors lie on one line)");
  // e = B A^-1, A^-1 = [[a11, -a01], [-a10, a00]] / det
  math::Mat3<T> e;
  for (std::size_t i = 0; i < 2; ++i) {
    e(i, 0) = (B(i, 0) * A(1, 1) - B(i, 1) * A(1, 0)) / det;
    e(i, 1) = (B(i, 1) * A(0, 0) - B(i, 0) * A(0, 1)) / det;
  }
  return e;
}

}  // namespace grainproof::analysis
