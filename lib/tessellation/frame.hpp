// A point set in the caller's scalar type as the tessellation sees it: positions wrapped into the periodic
// box, the double-precision input of the combinatorics, node positions x + image (x) L, and the
// displacement of a node. Generic over T (double, float128, mpfr_float_50).
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

template <class T>
struct Frame {
  std::vector<math::Vec3<T>> x;  // periodic: wrapped into [low, low + L); else as given
  math::Vec3<T> low, length;     // the periodic box (zero otherwise)

  math::Vec3<T> image_offset(const Image& im) const {
    return {T(int(im[0])) * length[0], T(int(im[1])) * length[1], T(int(im[2])) * length[2]};
  }
  math::Vec3<T> position(const Node& n) const { return x[n.sphere] + image_offset(n.image); }
};

template <class T>
Frame<T> make_frame(const core::PointSet<T>& ps) {
  ps.validate();
  Frame<T> f;
  f.x = ps.position;
  if (ps.boundary != core::Boundary::periodic) return f;
  f.low = ps.box_low;
  f.length = ps.box_length;
  for (auto& p : f.x) p = core::wrapped_position(ps, p);  // one convention: lib/core/point_set.hpp
  return f;
}

// The combinatorial input: wrapped positions relative to the box's low corner, as doubles.
template <class T>
Input combinatorial_input(const core::PointSet<T>& ps, const Frame<T>& f) {
  Input in;
  in.boundary = ps.boundary;
  in.position.resize(f.x.size());
  in.radius.resize(f.x.size());
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    for (std::size_t a = 0; a < 3; ++a) in.position[i][a] = static_cast<double>(f.x[i][a] - f.low[a]);
    in.radius[i] = static_cast<double>(ps.radius[i]);
  }
  if (ps.boundary == core::Boundary::periodic)
    for (std::size_t a = 0; a < 3; ++a) in.box_length[a] = static_cast<double>(ps.box_length[a]);
  return in;
}

// Displacements from the reference state: node (sphere i, image k) moves by u[i] + box_gradient * (k (x) L).
// The box gradient is the homogeneous deformation of a periodic box (zero for a fixed box); with it an
// affine field u = E x is represented exactly across the periodic boundary (box_gradient = E).
template <class T>
struct Displacement {
  std::vector<math::Vec3<T>> u;
  math::Mat3<T> box_gradient;

  math::Vec3<T> of(const Frame<T>& f, const Node& n) const {
    if (n.image == Image{0, 0, 0}) return u[n.sphere];
    return u[n.sphere] + box_gradient * f.image_offset(n.image);
  }
};

// u = E x on the wrapped reference positions (box gradient E): every definition must give back E.
template <class T>
Displacement<T> affine_displacement(const Frame<T>& f, const math::Mat3<T>& E) {
  Displacement<T> d;
  d.box_gradient = E;
  d.u.reserve(f.x.size());
  for (const auto& x : f.x) d.u.push_back(E * x);
  return d;
}

// Displacements between two snapshots of the same spheres (same order). Periodic: the current box may be
// scaled per axis (box_gradient = diag(L_cur / L_ref - 1)); each current position is taken at the image
// nearest, in fractional box coordinates, to its reference position. Throws std::invalid_argument if the
// snapshots differ in size or boundary kind.
template <class T>
Displacement<T> displacement_between(const core::PointSet<T>& ref, const Frame<T>& f, const core::PointSet<T>& cur) {
  if (cur.size() != ref.size())
    throw std::invalid_argument("displacement: current snapshot has " + std::to_string(cur.size()) + " spheres, reference " +
                                std::to_string(ref.size()) + " (must be the same spheres)");
  if (cur.boundary != ref.boundary)
    throw std::invalid_argument("displacement: current and reference snapshots have different boundary kinds");
  Displacement<T> d;
  d.u.resize(ref.size());
  if (ref.boundary != core::Boundary::periodic) {
    for (std::size_t i = 0; i < ref.size(); ++i) d.u[i] = cur.position[i] - ref.position[i];
    return d;
  }
  cur.validate();
  (void)f;  // f.x[i] is core::wrapped_position(ref, x_ref[i]), which core::displacement forms itself
  for (std::size_t a = 0; a < 3; ++a) d.box_gradient(a, a) = cur.box_length[a] / ref.box_length[a] - T(1);
  for (std::size_t i = 0; i < ref.size(); ++i) d.u[i] = core::displacement(ref, cur, i);
  return d;
}

}  // namespace grainproof::tessellation
