// One active contact of the engine's state (overlap >= 0), for output, analysis and the normal modes.
#pragma once

#include <cstddef>

#include "lib/math/vec.hpp"

namespace grainproof::dem {

template <class T>
struct Contact {
  std::size_t i = 0;
  long j = 0;            // j >= 0: sphere j; j = -w - 1: wall w (MercuryDPM's convention)
  math::Vec3<T> normal;  // unit normal from i towards j (for a wall: from the sphere center into the wall)
  math::Vec3<T> point;   // contact point x_i + (a - delta/2) normal
  T overlap{0};          // delta, m
  T force{0};            // normal force magnitude, N (positive = repulsive; includes the dashpot)
  T branch_length{0};    // |x_j - x_i|, or the center-to-wall distance for a wall
};

}  // namespace grainproof::dem
