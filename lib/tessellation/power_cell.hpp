// The points of Satake's construction inside one tetrahedral cell of the regular (power) triangulation, in local
// coordinates about the cell's node 0: node positions, weights r^2, the cell's power (Dirichlet) center and the
// power centers of its faces (eqs. 44-47). One place for what SatakeSystem (the strain) and the cell output
// (the power faces drawn piece by piece) both need. Generic over T.
#pragma once

#include <array>
#include <vector>

#include "lib/math/vec.hpp"
#include "lib/tessellation/cell_geometry.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

template <class T>
struct PowerCell {
  math::Vec3<T> origin;            // the position of node 0 (local coordinates are relative to it)
  std::array<math::Vec3<T>, 4> x;  // node k - node 0: the cell's size sets the round-off, not its distance from the origin
  std::array<T, 4> w;              // eq. (44): weight r^2 of node k
  math::Vec3<T> D;                 // eq. (47): the power center of the cell
  std::array<math::Vec3<T>, 4> F;  // eq. (44) on a face: the power center of the face opposite node k
};

template <class T>
PowerCell<T> power_cell(const Frame<T>& frame, const Cell& cell, const std::vector<T>& radius) {
  PowerCell<T> p;
  p.origin = frame.position(cell[0]);
  for (std::size_t k = 0; k < 4; ++k) {
    p.x[k] = frame.position(cell[k]) - p.origin;
    p.w[k] = radius[cell[k].sphere] * radius[cell[k].sphere];  // eq. (44): weight r^2
  }
  const auto& x = p.x;
  const auto& w = p.w;
  p.D = power_center(x, w);  // eq. (47) Dirichlet center
  p.F[0] = power_center(x[1], x[2], x[3], w[1], w[2], w[3]);
  p.F[1] = power_center(x[0], x[2], x[3], w[0], w[2], w[3]);
  p.F[2] = power_center(x[0], x[1], x[3], w[0], w[1], w[3]);
  p.F[3] = power_center(x[0], x[1], x[2], w[0], w[1], w[2]);
  return p;
}

}  // namespace grainproof::tessellation
