// The input of every analysis: sphere centers and radii in a periodic box or between walls, generic over the
// scalar type (double, float128, mpfr, or the exact field for a perfect lattice).
//
// A snapshot pair (reference, current) shares ids and order: sphere i of the reference is sphere i of the
// current snapshot. Periodic positions may lie anywhere (they are wrapped by minimum image); displacements
// between snapshots are taken by minimum image of (current - reference) unless the caller unwrapped them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "lib/math/vec.hpp"

namespace grainproof::core {

enum class Boundary { periodic, walls, open };

template <class T>
struct PointSet {
  std::vector<math::Vec3<T>> position;
  std::vector<T> radius;  // one per sphere
  std::vector<long> id;   // the file's ids (thesis numbering starts at 1); may be empty -> 1..N
  Boundary boundary = Boundary::open;
  int dimension = 3;                           // 2: disks in the x-y plane; z is ignored and results are 2x2 ("volume" is an area)
  math::Vec3<T> box_low{T(0), T(0), T(0)};     // periodic: the box is [low, low + length) per axis
  math::Vec3<T> box_length{T(0), T(0), T(0)};  // periodic: box edge lengths; walls: wall positions high - low
  std::size_t size() const { return position.size(); }

  // Throws std::invalid_argument naming the field, the value and the rule.
  void validate() const {
    if (radius.size() != position.size())
      throw std::invalid_argument("point set: " + std::to_string(radius.size()) + " radii for " + std::to_string(position.size()) +
                                  " positions (one radius per sphere)");
    if (!id.empty() && id.size() != position.size())
      throw std::invalid_argument("point set: " + std::to_string(id.size()) + " ids for " + std::to_string(position.size()) + " positions");
    for (std::size_t i = 0; i < radius.size(); ++i)
      if (!(radius[i] > T(0))) throw std::invalid_argument("point set: radius of sphere " + std::to_string(i + 1) + " must be > 0");
    if (boundary != Boundary::open)
      for (std::size_t k = 0; k < (dimension == 2 ? 2u : 3u); ++k)  // 2D: z has no box
        if (!(box_length[k] > T(0))) throw std::invalid_argument("point set: box length along axis " + std::to_string(k) + " must be > 0");
  }
};

// Periodic images: one convention for every analysis (contacts, the strain definitions, selections).
//   wrapped_coordinate: a coordinate brought into [low, low + L) by subtracting floor((x - low) / L) box
//     lengths; a coordinate already inside is returned as is. The count is formed in T, never as an integer,
//     so any number of box lengths is exact (x = x0 + k L with x0 + k L representable gives back x0 bit for
//     bit, for k = 1 or 1e6 alike).
//   image_count: the nearest integer to a difference s in box lengths (ties toward zero), in T.
//   minimum_image: d - image_count(d / L) L per axis, so |result| <= L/2 (d - k L with one rounding: fma in double).
// Coordinates whose magnitude makes the wrapped value meaningless (|x - low| / L > 2^26: fewer than 26 of the
// 53 bits left below the box length) are refused before any analysis (analysis::check_input_magnitudes).
template <class T>
T image_count(const T& s) {
  using std::ceil;
  using std::floor;
  return s > T(0) ? ceil(s - T(0.5)) : floor(s + T(0.5));  // nearest image; a tie (|s| = k + 1/2) toward zero
}

template <class T>
T subtract_images(const T& d, const T& k, const T& L) {  // d - k L
  if constexpr (std::is_floating_point_v<T>)
    return std::fma(-k, L, d);
  else
    return d - k * L;
}

template <class T>
T wrapped_coordinate(const T& x, const T& low, const T& L) {
  using std::floor;
  T r = x - low;
  if (!(r < T(0) || !(r < L))) return x;  // inside: as is
  r -= floor(r / L) * L;
  if (!(r < L)) r -= L;  // rounding of the floor correction
  if (r < T(0)) r = T(0);
  return low + r;
}

// The position of a sphere wrapped into the periodic box (as is when not periodic).
template <class T>
math::Vec3<T> wrapped_position(const PointSet<T>& ps, const math::Vec3<T>& x) {
  if (ps.boundary != Boundary::periodic) return x;
  math::Vec3<T> w;
  for (std::size_t k = 0; k < 3; ++k) w[k] = wrapped_coordinate(x[k], ps.box_low[k], ps.box_length[k]);
  return w;
}
template <class T>
std::vector<math::Vec3<T>> wrapped_positions(const PointSet<T>& ps) {
  std::vector<math::Vec3<T>> w;
  w.reserve(ps.size());
  for (const auto& x : ps.position) w.push_back(wrapped_position(ps, x));
  return w;
}

// Minimum-image difference vector d in a periodic point set (identity otherwise).
template <class T>
math::Vec3<T> minimum_image(const PointSet<T>& ps, math::Vec3<T> d) {
  if (ps.boundary != Boundary::periodic) return d;
  for (std::size_t k = 0; k < 3; ++k) {
    const T L = ps.box_length[k];
    const T n = image_count(T(d[k] / L));
    if (n != T(0)) d[k] = subtract_images(d[k], n, L);
  }
  return d;
}

// The displacement of sphere p from snapshot `ref` to `cur` (same spheres, same order). Periodic: the current
// position taken at the image nearest, in fractional box coordinates, to the wrapped reference position
// (the current box may be scaled per axis): u = x_cur + k L_cur - wrap(x_ref), k = image_count(f_ref - f_cur);
// else x_cur - x_ref.
template <class T>
math::Vec3<T> displacement(const PointSet<T>& ref, const PointSet<T>& cur, std::size_t p) {
  if (ref.boundary != Boundary::periodic) return cur.position[p] - ref.position[p];
  math::Vec3<T> u;
  for (std::size_t a = 0; a < 3; ++a) {
    const T xr = wrapped_coordinate(ref.position[p][a], ref.box_low[a], ref.box_length[a]);
    const T fr = (xr - ref.box_low[a]) / ref.box_length[a];
    const T fc = (cur.position[p][a] - cur.box_low[a]) / cur.box_length[a];
    const T k = image_count(T(fr - fc));
    u[a] = cur.position[p][a] + k * cur.box_length[a] - xr;
  }
  return u;
}

// A selection of spheres (e.g. the thesis' center selection or an axis-aligned box).
struct Selection {
  enum class Kind { all, center, box } kind = Kind::all;
  std::size_t center_count = 0;  // center:N -- the N spheres nearest the box center
  std::array<double, 6> box{};   // box:x0,x1,y0,y1,z0,z1
  // Parses "all", "center:27", "box:x0,x1,y0,y1,z0,z1"; throws naming the text and the rule.
  static Selection parse(const std::string& text);
};

}  // namespace grainproof::core
