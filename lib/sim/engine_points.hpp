// The engine's current state as the point set the analysis reads: wrapped positions, radii, box or walls
// (what a snapshot file of the same state holds); per-sphere radii, the dimension.
#pragma once

#include "lib/core/point_set.hpp"
#include "lib/dem/engine.hpp"

namespace grainproof::sim {

template <class T>
core::PointSet<T> engine_points(const dem::Engine<T>& engine) {
  core::PointSet<T> ps;
  const auto kind = engine.spec().packing.boundary;
  ps.boundary = kind == packing::BoundaryKind::periodic ? core::Boundary::periodic
                : kind == packing::BoundaryKind::walls  ? core::Boundary::walls
                                                        : core::Boundary::open;
  const auto lo = engine.box_low(), hi = engine.box_high();
  for (std::size_t k = 0; k < 3; ++k) ps.box_low[k] = lo[k], ps.box_length[k] = hi[k] - lo[k];
  ps.position.reserve(engine.size());
  for (std::size_t i = 0; i < engine.size(); ++i) ps.position.push_back(engine.wrapped_position(i));
  ps.radius.reserve(engine.size());
  for (std::size_t i = 0; i < engine.size(); ++i) ps.radius.push_back(engine.radius(i));
  ps.dimension = engine.dimension();
  return ps;
}

}  // namespace grainproof::sim
