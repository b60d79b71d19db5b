// Applying a Selection (point_set.hpp) to a snapshot: which spheres, and the volume the selection stands for.
#pragma once

#include <algorithm>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/cell.hpp"
#include "lib/core/point_set.hpp"

namespace grainproof::analysis {

// The axis-aligned box of the system: the periodic box, the walls, or (open) the bounding box of the centers.
template <class T>
std::array<double, 6> system_box(const core::PointSet<T>& ps) {
  std::array<double, 6> b{};
  if (ps.boundary != core::Boundary::open) {
    for (std::size_t k = 0; k < 3; ++k) {
      b[2 * k] = as_double(ps.box_low[k]);
      b[2 * k + 1] = as_double(ps.box_low[k] + ps.box_length[k]);
    }
    return b;
  }
  if (ps.size() == 0) throw std::invalid_argument("selection: an open point set without spheres has no box");
  for (std::size_t k = 0; k < 3; ++k) b[2 * k] = b[2 * k + 1] = as_double(ps.position[0][k]);
  for (const auto& x : ps.position)
    for (std::size_t k = 0; k < 3; ++k) {
      b[2 * k] = std::min(b[2 * k], as_double(x[k]));
      b[2 * k + 1] = std::max(b[2 * k + 1], as_double(x[k]));
    }
  return b;
}

// The center sub-cell of the thesis' Table 14: the system box cut `divisions` times along each axis
// (divisions + 1 equal pieces per axis; divisions = 0 is the whole box) and the piece of index
// floor((divisions + 1) / 2) per axis -- the middle piece for even `divisions` (2 -> the center of 3 x 3 x 3,
// as in Table 14 and Table 7), the piece whose lower corner is the box center for odd ones.
// Throws for divisions < 0.
template <class T>
core::Selection division_cell(const core::PointSet<T>& ps, int divisions) {
  if (divisions < 0) throw std::invalid_argument("selection: divisions = " + std::to_string(divisions) + " must be >= 0");
  const auto b = system_box(ps);
  core::Selection s;
  s.kind = core::Selection::Kind::box;
  const int pieces = divisions + 1;
  const int idx = pieces / 2;
  for (std::size_t k = 0; k < 3; ++k) {
    const double w = (b[2 * k + 1] - b[2 * k]) / pieces;
    s.box[2 * k] = b[2 * k] + idx * w;
    s.box[2 * k + 1] = (idx + 1 == pieces) ? b[2 * k + 1] : b[2 * k] + (idx + 1) * w;
  }
  return s;
}

// Membership mask of a selection: box -> centers in [x0, x1) x [y0, y1) x [z0, z1) (a periodic center is
// first wrapped into the periodic box); center:N -> the N centers nearest the box center (minimum image
// when periodic; ties broken by index, so the result is deterministic on a perfect lattice).
template <class T>
std::vector<char> select(const core::PointSet<T>& ps, const core::Selection& sel) {
  const std::size_t N = ps.size();
  std::vector<char> in(N, 0);
  if (sel.kind == core::Selection::Kind::all) {
    std::fill(in.begin(), in.end(), 1);
    return in;
  }
  auto wrapped = [&](std::size_t p) {  // core::wrapped_position: the one convention (point_set.hpp)
    const math::Vec3<T> w = core::wrapped_position(ps, ps.position[p]);
    return std::array<double, 3>{as_double(w[0]), as_double(w[1]), as_double(w[2])};
  };
  if (sel.kind == core::Selection::Kind::box) {
    for (std::size_t p = 0; p < N; ++p) {
      const auto x = wrapped(p);
      bool inside = true;
      for (std::size_t k = 0; k < 3; ++k) inside = inside && x[k] >= sel.box[2 * k] && x[k] < sel.box[2 * k + 1];
      in[p] = inside ? 1 : 0;
    }
    return in;
  }
  // center:N
  if (sel.center_count > N)
    throw std::invalid_argument("selection: center:" + std::to_string(sel.center_count) + " asks for more spheres than the " +
                                std::to_string(N) + " in the snapshot");
  const auto b = system_box(ps);
  const math::Vec3<T> c{T((b[0] + b[1]) / 2), T((b[2] + b[3]) / 2), T((b[4] + b[5]) / 2)};
  std::vector<double> d2(N);
  for (std::size_t p = 0; p < N; ++p)
    d2[p] = as_double(math::norm2(core::minimum_image(ps, core::wrapped_position(ps, ps.position[p]) - c)));
  std::vector<std::size_t> idx(N);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b2) { return d2[a] < d2[b2]; });
  for (std::size_t r = 0; r < sel.center_count; ++r) in[idx[r]] = 1;
  return in;
}

// The volume a selection stands for: `all` -> the system box (periodic: the cell volume), `box` -> the box
// volume; `center:N` has none (nullopt: the caller must give one).
template <class T>
std::optional<T> selection_volume(const core::PointSet<T>& ps, const core::Selection& sel) {
  if (sel.kind == core::Selection::Kind::center) return std::nullopt;
  if (sel.kind == core::Selection::Kind::box) return T((sel.box[1] - sel.box[0]) * (sel.box[3] - sel.box[2]) * (sel.box[5] - sel.box[4]));
  if (ps.boundary != core::Boundary::open) return ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
  return std::nullopt;
}

}  // namespace grainproof::analysis
