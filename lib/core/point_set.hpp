// The input of every analysis: sphere centers and radii in a periodic box or between walls, generic over the
// scalar type (double, float128, mpfr, or the exact field for a perfect lattice).
//
// A snapshot pair (reference, current) shares ids and order: sphere i of the reference is sphere i of the
// current snapshot. Periodic positions may lie anywhere (they are wrapped by minimum image); displacements
// between snapshots are taken by minimum image of (current - reference) unless the caller unwrapped them.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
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
  int dimension = 3;  // 2: disks in the x-y plane; z is ignored and results are 2x2 ("volume" is an area)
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
      for (std::size_t k = 0; k < 3; ++k)
        if (!(box_length[k] > T(0))) throw std::invalid_argument("point set: box length along axis " + std::to_string(k) + " must be > 0");
  }
};

// Minimum-image difference b - a in a periodic point set (identity otherwise).
template <class T>
math::Vec3<T> minimum_image(const PointSet<T>& ps, math::Vec3<T> d) {
  if (ps.boundary != Boundary::periodic) return d;
  for (std::size_t k = 0; k < 3; ++k) {
    const T L = ps.box_length[k];
    while (d[k] > L / T(2)) d[k] -= L;
    while (d[k] < -L / T(2)) d[k] += L;
  }
  return d;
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
