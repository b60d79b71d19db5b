// Particle rotations for the contact-deformation strain (Liao, eq. 39) and its rotational part (eqs. 42-43).
//
// A sphere's rotation from the reference to the current snapshot is the matrix Q = R_cur R_ref^T of its two
// orientations. The material point of sphere p at the contact point moves by u_p + (Q_p - I)(x_c - x_p), so
//   Delta^c - Delta u^c = (Q_j - I)(x_c - x_j) - (Q_i - I)(x_c - x_i),
// which for small rotations Q = I + [phi]x (small_rotation) is eq. (43) term by term. The finite form is
// used so that a rigid rotation of the whole packing with its spheres leaves every contact point in place
// at any angle (Liao's gradient exactly zero), not only to first order in the angle.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/math/vec.hpp"

namespace grainproof::analysis {

// [phi]x + I: eq. (43)'s small rotation, (Q - I) v = phi x v.
template <class T>
math::Mat3<T> small_rotation(const math::Vec3<T>& phi) {
  math::Mat3<T> Q = math::Mat3<T>::identity();
  Q(0, 1) = -phi[2], Q(1, 0) = phi[2];
  Q(0, 2) = phi[1], Q(2, 0) = -phi[1];
  Q(1, 2) = -phi[0], Q(2, 1) = phi[0];
  return Q;
}

// Orientation from MercuryDPM's Euler angles (e1, e2, e3) = (roll about x, pitch about y, yaw about z), as
// Quaternion::getEuler() writes them: R = Rz(e3) Ry(e2) Rx(e1). A 2D file's angleZ is e3 (rotation about z).
inline math::Mat3<double> euler_xyz_orientation(double e1, double e2, double e3) {
  const double c1 = std::cos(e1), s1 = std::sin(e1), c2 = std::cos(e2), s2 = std::sin(e2), c3 = std::cos(e3), s3 = std::sin(e3);
  math::Mat3<double> R;
  R(0, 0) = c3 * c2, R(0, 1) = c3 * s2 * s1 - s3 * c1, R(0, 2) = c3 * s2 * c1 + s3 * s1;
  R(1, 0) = s3 * c2, R(1, 1) = s3 * s2 * s1 + c3 * c1, R(1, 2) = s3 * s2 * c1 - c3 * s1;
  R(2, 0) = -s2, R(2, 1) = c2 * s1, R(2, 2) = c2 * c1;
  return R;
}

// Orientation from a unit quaternion (w, i, j, k), as LAMMPS dumps quatw quati quatj quatk (atom_style
// ellipsoid/body/sphere with orientation): R v = q v q*. Normalised first; a zero quaternion is refused.
inline math::Mat3<double> quaternion_orientation(double w, double i, double j, double k) {
  const double n = std::sqrt(w * w + i * i + j * j + k * k);
  if (!(n > 0)) throw std::invalid_argument("quaternion (0, 0, 0, 0): an orientation needs a nonzero quaternion");
  w /= n, i /= n, j /= n, k /= n;
  math::Mat3<double> R;
  R(0, 0) = 1 - 2 * (j * j + k * k), R(0, 1) = 2 * (i * j - k * w), R(0, 2) = 2 * (i * k + j * w);
  R(1, 0) = 2 * (i * j + k * w), R(1, 1) = 1 - 2 * (i * i + k * k), R(1, 2) = 2 * (j * k - i * w);
  R(2, 0) = 2 * (i * k - j * w), R(2, 1) = 2 * (j * k + i * w), R(2, 2) = 1 - 2 * (i * i + j * j);
  return R;
}

// Q_p = R_cur,p R_ref,p^T per sphere; throws if the counts differ.
template <class T>
std::vector<math::Mat3<T>> relative_rotations(const std::vector<math::Mat3<T>>& ref, const std::vector<math::Mat3<T>>& cur) {
  if (ref.size() != cur.size())
    throw std::invalid_argument("rotations: " + std::to_string(ref.size()) + " reference orientations, " + std::to_string(cur.size()) +
                                " current (one per sphere in both)");
  std::vector<math::Mat3<T>> q(ref.size());
  for (std::size_t p = 0; p < ref.size(); ++p) q[p] = cur[p] * ref[p].transpose();
  return q;
}

}  // namespace grainproof::analysis
