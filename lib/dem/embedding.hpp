// Where the packing's integer lattice sites sit in space for the engine: sphere i is its site X_i plus a
// displacement d_i, at origin + l w X_i + d_i (l = 2a - delta the branch length, w the frame's unit steps,
// lib/packing/lattice_frame.hpp). The exact lattice is what makes the overlap free of cancellation (engine.hpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/math/scalar.hpp"
#include "lib/dem/system.hpp"

namespace grainproof::dem {

template <class T>
struct Embedding {
  std::size_t n = 0;
  T a, delta, l, two_a;
  T c0_nn;                         // delta (4a - delta) = (2a)^2 - l^2: c0 of a lattice vector with q = 1
  std::array<T, 3> wl;             // w_k l
  std::array<T, 3> origin;         // position of site (0,0,0)
  std::vector<std::int32_t> site;  // 3N: X_i

  // Spec already validated (radius > 0, 0 <= overlap < radius).
  void init(const SystemSpec& spec) {
    using std::sqrt;
    const auto& pk = spec.packing;
    n = pk.size();
    a = T(spec.radius);
    delta = T(spec.overlap);
    two_a = T(2) * a;
    l = two_a - delta;
    c0_nn = delta * (T(4) * a - delta);  // (2a)^2 - l^2 without cancellation
    for (int k = 0; k < 3; ++k) {
      const auto& r = pk.frame.unit_sq[static_cast<std::size_t>(k)];
      wl[static_cast<std::size_t>(k)] = sqrt(T(r.num) / T(r.den)) * l;
      origin[static_cast<std::size_t>(k)] = T(pk.origin_a) * a + T(pk.origin_delta) * delta;
    }
    if (spec.dimension == 2) origin[2] = T(0);  // the disks lie in the plane z = 0
    site.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 3; ++k) site[3 * i + k] = static_cast<std::int32_t>(pk.sites[i][k]);
  }

  // A packing given sphere by sphere: every site 0, origin 0, so that the displacement d_i is the absolute
  // position (coordinate() = 0 + 0 * 0 + d exactly); a = r_max, the cell lists' radius.
  void init_particles(std::size_t count, const T& r_max) {
    n = count;
    a = r_max;
    delta = T(0);
    two_a = T(2) * a;
    l = two_a;
    c0_nn = T(0);
    for (std::size_t k = 0; k < 3; ++k) wl[k] = T(0), origin[k] = T(0);
    site.assign(3 * n, 0);
  }

  // Component k of sphere i's unwrapped position, given its displacement component d (m = 3 i + k).
  T coordinate(std::size_t m, std::size_t k, const T& d) const { return origin[k] + T(site[m]) * wl[k] + d; }
};

}  // namespace grainproof::dem
