// The point set the analysis reads, of whatever state the observables measure: grainproof's engine
// (sim::engine_points) or another engine's imported state (imported_state.hpp), the same fields either way.
#pragma once

#include "lib/core/point_set.hpp"
#include "lib/dem/engine.hpp"
#include "lib/sim/engine_points.hpp"
#include "lib/validation/imported_state.hpp"

namespace grainproof::validation {

template <class T>
core::PointSet<T> points_of(const dem::Engine<T>& engine) {
  return sim::engine_points(engine);
}

inline core::PointSet<double> points_of(const ImportedState& s) {
  core::PointSet<double> ps;
  const auto kind = s.spec().packing.boundary;
  ps.boundary = kind == packing::BoundaryKind::periodic ? core::Boundary::periodic
                : kind == packing::BoundaryKind::walls  ? core::Boundary::walls
                                                        : core::Boundary::open;
  const auto lo = s.box_low(), hi = s.box_high();
  for (std::size_t k = 0; k < 3; ++k) ps.box_low[k] = lo[k], ps.box_length[k] = hi[k] - lo[k];
  ps.position.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) ps.position.push_back(s.wrapped_position(i));
  ps.radius.assign(s.size(), s.radius());
  return ps;
}

}  // namespace grainproof::validation
