// Shared set-ups of the DEM engine tests (thesis Table 15 material unless a test says otherwise).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lib/dem/system.hpp"
#include "lib/packing/hcp.hpp"

namespace grainproof::testing {

// Table 15: a = 1.07e-3 m, delta = 1e-6 m, k = 1e5 N/m, rho = 2000 kg/m^3, gamma0 = 4e-2 kg/s.
inline dem::SystemSpec table15_spec(packing::Packing pk) {
  dem::SystemSpec s;
  s.packing = std::move(pk);
  s.radius = 1.07e-3;
  s.overlap = 1e-6;
  s.material = {2000.0, 1e5, 4e-2, 0.0};
  return s;
}

// Deterministic uniform numbers in [-1, 1) (splitmix64), identical on every platform.
inline double uniform_pm1(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

inline std::vector<std::array<double, 3>> random_vectors(std::size_t n, double magnitude, std::uint64_t seed) {
  std::vector<std::array<double, 3>> v(n);
  std::array<double, 3> mean{};
  for (auto& x : v)
    for (std::size_t k = 0; k < 3; ++k) {
      x[k] = magnitude * uniform_pm1(seed);
      mean[k] += x[k] / static_cast<double>(n);
    }
  for (auto& x : v)
    for (std::size_t k = 0; k < 3; ++k) x[k] -= mean[k];  // no net momentum
  return v;
}

}  // namespace grainproof::testing
