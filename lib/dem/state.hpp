// The engine's per-sphere dynamic state and counters (what the integrator advances and a checkpoint holds
// besides the neighbour list and the boundaries).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace grainproof::dem {

template <class T>
struct DynamicState {
  std::size_t n = 0;
  std::int64_t step = 0;
  std::vector<T> d, v, f, vp;  // 3N: displacement, velocity, force, predicted velocity (damped runs, else empty)
  double energy_bound = 0.0;   // J: the blow-up check's bound (stability.hpp, EnergyGuard)
};

}  // namespace grainproof::dem
