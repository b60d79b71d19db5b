// Which spheres a Selection (lib/core/point_set.hpp) picks, as a mask (1 = selected).
//   all        every sphere
//   center:N   the N spheres nearest the center (periodic and walls: of the box; open: of the bounding box),
//              distances by minimum image; ties broken by sphere index
//   box:...    spheres whose (wrapped, for periodic) center lies in [x0, x1] x [y0, y1] x [z0, z1]
#pragma once

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/tessellation/frame.hpp"

namespace grainproof::tessellation {

template <class T>
std::vector<char> selection_mask(const core::PointSet<T>& ps, const Frame<T>& f, const core::Selection& sel) {
  const std::size_t n = f.x.size();
  std::vector<char> mask(n, sel.kind == core::Selection::Kind::all ? 1 : 0);
  if (sel.kind == core::Selection::Kind::box) {
    for (std::size_t a = 0; a < 3; ++a)
      if (!(sel.box[2 * a] <= sel.box[2 * a + 1]))
        throw std::invalid_argument("selection box: " + std::string(1, "xyz"[a]) + "0 = " + std::to_string(sel.box[2 * a]) + " > " +
                                    std::string(1, "xyz"[a]) + "1 = " + std::to_string(sel.box[2 * a + 1]) + " (need low <= high)");
    for (std::size_t i = 0; i < n; ++i) {
      bool in = true;
      for (std::size_t a = 0; a < 3; ++a) {
        const double x = static_cast<double>(f.x[i][a]);
        in = in && x >= sel.box[2 * a] && x <= sel.box[2 * a + 1];
      }
      mask[i] = in;
    }
  } else if (sel.kind == core::Selection::Kind::center) {
    if (sel.center_count == 0 || sel.center_count > n)
      throw std::invalid_argument("selection center:" + std::to_string(sel.center_count) + ": must be 1.." + std::to_string(n) +
                                  " (the number of spheres)");
    math::Vec3<T> center;
    if (ps.boundary == core::Boundary::open) {
      math::Vec3<T> lo = f.x[0], hi = f.x[0];
      for (const auto& x : f.x)
        for (std::size_t a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], x[a]);
          hi[a] = std::max(hi[a], x[a]);
        }
      center = (lo + hi) / T(2);
    } else {
      center = ps.box_low + ps.box_length / T(2);
    }
    std::vector<std::pair<T, std::size_t>> dist(n);
    for (std::size_t i = 0; i < n; ++i) dist[i] = {math::norm2(core::minimum_image(ps, f.x[i] - center)), i};
    std::nth_element(dist.begin(), dist.begin() + std::ptrdiff_t(sel.center_count - 1), dist.end());
    for (std::size_t k = 0; k < sel.center_count; ++k) mask[dist[k].second] = 1;
  }
  return mask;
}

}  // namespace grainproof::tessellation
