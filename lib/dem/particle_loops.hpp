// The contact loops of a packing given sphere by sphere (SystemSpec::particles; the lattices: contact_loops.hpp).
// Sphere i is stored at its absolute position d_i (sites and origin 0) with its own radius r_i. The branch
// vector of pair p through its periodic image M (the box edges L of the current box) is
//   b = (d_j - d_i) + M L,
// and the overlap is delta = (r_i + r_j) - |b|. The subtraction d_j - d_i is one rounding of two exact
// numbers (relative error eps/2 on each component), |b| adds about 2 eps |b|, and r_i + r_j - |b| is exact
// whenever |b| >= (r_i + r_j) / 2 (Sterbenz): the overlap has an absolute error of a few eps (r_i + r_j)
// (plus eps |M L| through a periodic face), instead of the lattice's relative error (engine.hpp).
// Without a lattice there is no exact reference vector to subtract first; the positions themselves carry the
// rounding of the integration (about eps |x| per step), as in any DEM code.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/contact_loops.hpp"
#include "lib/dem/neighbor_list.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

// The overlap of the header comment for pair p; false when the pair does not touch. Dim: 2 (z skipped) or 3.
template <int Dim, class T>
bool particle_pair_geometry(const typename NeighborList<T>::Pair& p, const T* r, const std::array<T, 3>& L, const T* d,
                            PairGeometry<T>& g) {
  using std::sqrt;
  const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
  T b[3] = {T(0), T(0), T(0)}, len2{0};
  for (std::size_t k = 0; k < std::size_t(Dim); ++k) {
    b[k] = (d[j3 + k] - d[i3 + k]) + T(p.image[k]) * L[k];
    len2 += b[k] * b[k];
  }
  const T R = r[p.i] + r[p.j];  // the contact distance r_i + r_j
  if (!(len2 < R * R)) return false;
  g.length = sqrt(len2);
  g.overlap = R - g.length;  // exact subtraction (Sterbenz): the error is that of |b|
  const T inv = T(1) / g.length;
  g.normal = math::Vec3<T>{b[0] * inv, b[1] * inv, b[2] * inv};
  return true;
}

// The pair loop of contact_loops.hpp's pair_forces for spheres of their own radii (same row structure, the
// closing half-kick at row_end(i)).
template <bool Damped, int Dim, class T, class Law, class RowEnd>
RowEnd particle_pair_forces(const NeighborList<T>& nl, const Law& law, std::size_t n, const T* r, const std::array<T, 3>& L, const T* d,
                            const T* vp, T* f, RowEnd row_end) {
  using std::sqrt;
  const auto* P = nl.pairs.data();
  const std::uint32_t* row = nl.row.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i3 = 3 * i;
    const T ri = r[i];
    T di[3], vi[3] = {T(0), T(0), T(0)}, fi[3] = {T(0), T(0), T(0)};
    for (std::size_t k = 0; k < std::size_t(Dim); ++k) {
      di[k] = d[i3 + k];
      if constexpr (Damped) vi[k] = vp[i3 + k];
    }
    for (std::uint32_t c = row[i], ce = row[i + 1]; c < ce; ++c) {
      const std::size_t j = P[c].j, j3 = 3 * j;
      T b[Dim], len2{0};
      for (std::size_t k = 0; k < std::size_t(Dim); ++k) {
        b[k] = (d[j3 + k] - di[k]) + T(P[c].image[k]) * L[k];  // same formula as particle_pair_geometry()
        len2 += b[k] * b[k];
      }
      const T R = ri + r[j];
      if (!(len2 < R * R)) continue;
      const T len = sqrt(len2);
      const T overlap = R - len;
      const T inv = T(1) / len;
      T nv[Dim];
      for (std::size_t k = 0; k < std::size_t(Dim); ++k) nv[k] = b[k] * inv;
      T fn;
      if constexpr (Damped) {
        T rate{0};
        for (std::size_t k = 0; k < std::size_t(Dim); ++k) rate -= (vp[j3 + k] - vi[k]) * nv[k];
        fn = law.force(overlap, rate);
      } else {
        fn = law.elastic_force(overlap);
      }
      for (std::size_t k = 0; k < std::size_t(Dim); ++k) {
        const T fk = fn * nv[k];
        fi[k] -= fk;
        f[j3 + k] += fk;
      }
    }
    for (std::size_t k = 0; k < std::size_t(Dim); ++k) f[i3 + k] += fi[k];
    row_end(i);
  }
  return row_end;
}

// The overlap of sphere i (radius r = the candidate's c0) with wall w of the absolute walls: r minus the
// distance from the center to the wall, (W - x) formed first (one rounding when the wall is at rest).
template <class T>
T particle_wall_overlap(const typename NeighborList<T>::WallCandidate& wc, const Boundaries<T>& bd, const T* d) {
  const std::size_t w = wc.wall, idx = 3 * std::size_t(wc.i) + w / 2;
  const T sigma = (w % 2) ? T(1) : T(-1);
  return wc.c0 - sigma * ((bd.wall_rest[w] + bd.wall_u[w]) - d[idx]);
}

template <class T, class Law>
void particle_wall_forces(const NeighborList<T>& nl, const Law& law, const T* d, const T* v, Boundaries<T>& bd, T* f) {
  for (auto& w : bd.wall_force) w = math::Vec3<T>{};
  for (const auto& wc : nl.wall_candidates) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    const T overlap = particle_wall_overlap(wc, bd, d);
    if (overlap < T(0)) continue;
    const T fn = law.force(overlap, sigma * (v[idx] - bd.wall_v[w]));
    f[idx] -= sigma * fn;
    bd.wall_force[w][ax] += sigma * fn;
  }
}

// Every touching contact as contact_loops.hpp's for_each_contact: fn(i, j, geometry, force), j = -w - 1 for wall w;
// a wall contact's length is the center-to-wall distance r_i - delta.
template <int Dim, class T, class Law, class F>
void for_each_particle_contact(const NeighborList<T>& nl, const Law& law, const Boundaries<T>& bd, const T* r, const std::array<T, 3>& L,
                               const T* d, const T* v, F&& fn) {
  PairGeometry<T> g;
  for (const auto& p : nl.pairs) {
    if (!particle_pair_geometry<Dim>(p, r, L, d, g)) continue;
    T force = law.elastic_force(g.overlap);
    if (law.velocity_dependent()) {
      const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
      T rate{0};
      for (std::size_t k = 0; k < std::size_t(Dim); ++k) rate -= (v[j3 + k] - v[i3 + k]) * g.normal[k];
      force = law.force(g.overlap, rate);
    }
    fn(std::size_t(p.i), long(p.j), g, force);
  }
  for (const auto& wc : nl.wall_candidates) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    g.overlap = particle_wall_overlap(wc, bd, d);
    if (g.overlap < T(0)) continue;
    g.length = wc.c0 - g.overlap;
    g.normal = math::Vec3<T>{};
    g.normal[ax] = sigma;
    const T force = law.force(g.overlap, sigma * (v[idx] - bd.wall_v[w]));
    fn(std::size_t(wc.i), -long(w) - 1, g, force);
  }
}

}  // namespace grainproof::dem
