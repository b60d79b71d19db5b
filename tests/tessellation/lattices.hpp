// Periodic lattice snapshots for the tessellation and strain tests: exact lattice positions (theory's
// Q(sqrt2, sqrt3)) rounded once to the scalar type, optionally perturbed.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "lib/core/point_set.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::testing {

template <class T>
T from_q23(const exact::Q23& q) {
  if constexpr (std::is_same_v<T, double>)
    return q.to_double();
  else
    return T(q.decimal(60));
}

// The thesis' sphere: a = 1.07e-3, delta = 1e-6, branch length l = 2a - delta (sec. 5.3.3).
template <class T>
T thesis_radius() {
  return T(107) / T(100000);
}
template <class T>
T thesis_branch() {
  return T(2) * thesis_radius<T>() - T(1) / T(1000000);
}

// Periodic HCP of ni x 2 nrow_pairs x 2 nlayer_pairs spheres per sublattice in an orthorhombic box
// (ni l, nrow_pairs sqrt3 l, nlayer_pairs 2 sqrt(8/3) l = 2 nlayer_pairs layers of sqrt(2/3) l): A sites (i + (j mod 2)/2, j sqrt3/2, 2k sqrt(2/3))
// and B sites offset by hcp_b_offset() = (1/2, 1/(2 sqrt3), sqrt(2/3)) -- theory/hcp/lattice.hpp modulo
// the box. `perturb` moves every coordinate by a uniform random amount in [-perturb, perturb] l.
template <class T>
core::PointSet<T> periodic_hcp(int ni, int nrow_pairs, int nlayer_pairs, double perturb = 0.0,
                                   std::uint32_t seed = 1) {
  using exact::Q23;
  const T l = thesis_branch<T>();
  core::PointSet<T> ps;
  ps.boundary = core::Boundary::periodic;
  const Q23 half = Q23::rational(1, 2);
  const Q23 s3h = Q23::sqrt3() * half;                         // sqrt3/2
  const Q23 s6o3 = Q23::sqrt6() * Q23::rational(1, 3);         // sqrt(2/3)
  const Q23 boff_y = Q23::sqrt3() * Q23::rational(1, 6);       // 1/(2 sqrt3)
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-perturb, perturb);
  for (int k = 0; k < 2 * nlayer_pairs; ++k)
    for (int j = 0; j < 2 * nrow_pairs; ++j)
      for (int i = 0; i < ni; ++i) {
        const int s = k % 2;  // A layers even, B layers odd
        const Q23 x = Q23::rational(i) + Q23::rational(j % 2, 2) + (s ? half : Q23(0));
        const Q23 y = s3h * Q23::rational(j) + (s ? boff_y : Q23(0));
        const Q23 z = s6o3 * Q23::rational(k);
        math::Vec3<T> p{l * from_q23<T>(x), l * from_q23<T>(y), l * from_q23<T>(z)};
        if (perturb > 0)
          for (std::size_t a = 0; a < 3; ++a) p[a] += l * T(jitter(rng));
        ps.position.push_back(p);
        ps.radius.push_back(thesis_radius<T>());
      }
  ps.box_length = {l * T(ni), l * from_q23<T>(Q23::sqrt3() * Q23::rational(nrow_pairs)),
                   l * from_q23<T>(s6o3 * Q23::rational(2 * nlayer_pairs))};
  return ps;
}

// Whether sphere index i of periodic_hcp is a B sphere.
inline bool hcp_is_b(std::size_t i, int ni, int nrow_pairs) { return (i / std::size_t(ni * 2 * nrow_pairs)) % 2 == 1; }

// Simple cubic (basis 1) or FCC (conventional cubic cell with 4 sites, cube edge sqrt2 l) in a cubic box
// of n cells per axis, spacing such that nearest neighbours are l apart.
template <class T>
core::PointSet<T> periodic_cubic(int n, bool fcc, double perturb = 0.0, std::uint32_t seed = 2) {
  const T l = thesis_branch<T>();
  const T edge = fcc ? l * from_q23<T>(exact::Q23::sqrt2()) : l;
  core::PointSet<T> ps;
  ps.boundary = core::Boundary::periodic;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-perturb, perturb);
  const int basis[4][3] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (int b = 0; b < (fcc ? 4 : 1); ++b) {
          math::Vec3<T> p{edge * (T(i) + T(basis[b][0]) / T(2)), edge * (T(j) + T(basis[b][1]) / T(2)),
                          edge * (T(k) + T(basis[b][2]) / T(2))};
          if (perturb > 0)
            for (std::size_t a = 0; a < 3; ++a) p[a] += l * T(jitter(rng));
          ps.position.push_back(p);
          ps.radius.push_back(thesis_radius<T>());
        }
  ps.box_length = {edge * T(n), edge * T(n), edge * T(n)};
  return ps;
}

// A fixed non-symmetric displacement gradient with entries of order 1e-3 (every component different).
template <class T>
math::Mat3<T> test_gradient() {
  math::Mat3<T> E;
  const int v[3][3] = {{13, -7, 3}, {5, -11, 2}, {-4, 9, 17}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) E(i, j) = T(v[i][j]) / T(10000);
  return E;
}

template <class T>
T max_abs(const math::Mat3<T>& a) {
  T m(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) m = std::max(m, T(a(i, j) < T(0) ? -a(i, j) : a(i, j)));
  return m;
}

}  // namespace grainproof::testing
