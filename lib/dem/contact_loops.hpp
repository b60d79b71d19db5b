// The loops over the neighbour list that evaluate a contact law (HOOMD's PotentialPair: the evaluator is a
// small stateless struct, contact_law.hpp; the loops are written once here and do not know which law they
// run). A law provides velocity_dependent(), force(overlap, rate), elastic_force(overlap) and energy(overlap).
//
// The overlap of a pair (engine.hpp): with b = s + dd its branch vector, s the exact lattice vector of its
// kind and dd = d_j - d_i,
//   delta = 2a - |b| = (c0 - 2 s.dd - dd.dd) / (2a + |b|),   c0 = (2a)^2 - |s|^2,
// so no difference of two nearly equal numbers is ever formed.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/neighbor_list.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

template <class T>
struct PairGeometry {
  T overlap;
  T length;
  math::Vec3<T> normal;
};

// The overlap formula of the header comment for pair p; false when the pair does not touch.
template <class T>
bool pair_geometry(const NeighborList<T>& nl, const typename NeighborList<T>::Pair& p, const T& two_a, const T* d, PairGeometry<T>& g) {
  using std::sqrt;
  const auto& k = nl.kinds[p.kind];
  const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
  const T dx = d[j3] - d[i3], dy = d[j3 + 1] - d[i3 + 1], dz = d[j3 + 2] - d[i3 + 2];
  // |b|^2 - |s|^2 = 2 s.dd + dd.dd; overlap = (c0 - that) / (2a + |b|)  (header comment)
  const T e = T(2) * (k.s[0] * dx + k.s[1] * dy + k.s[2] * dz) + (dx * dx + dy * dy + dz * dz);
  const T num = k.c0 - e;
  if (num < T(0)) return false;
  g.length = sqrt(k.l2q + e);
  g.overlap = num / (two_a + g.length);
  const T inv = T(1) / g.length;
  g.normal = math::Vec3<T>{(k.s[0] + dx) * inv, (k.s[1] + dy) * inv, (k.s[2] + dz) * inv};
  return true;
}

// The pair loop, row by row (pairs sorted by i, j > i): the force on i is summed in registers and written
// once; after row i no later pair touches sphere i, so row_end(i) may finish sphere i right there (the
// integrator's closing half-kick, integrator.hpp). Damped: the law sees the overlap rate from the predicted
// velocities vp. Forces are added to f (external forces already in it). Returns row_end (std::for_each style).
template <bool Damped, class T, class Law, class RowEnd>
RowEnd pair_forces(const NeighborList<T>& nl, const Law& law, std::size_t n, const T& two_a, const T* d, const T* vp, T* f,
                   RowEnd row_end) {
  using std::sqrt;
  const auto* P = nl.pairs.data();
  const auto* K = nl.kinds.data();
  const std::uint32_t* row = nl.row.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i3 = 3 * i;
    const T dix = d[i3], diy = d[i3 + 1], diz = d[i3 + 2];
    T vix{0}, viy{0}, viz{0};
    if constexpr (Damped) vix = vp[i3], viy = vp[i3 + 1], viz = vp[i3 + 2];
    T fix{0}, fiy{0}, fiz{0};
    for (std::uint32_t c = row[i], ce = row[i + 1]; c < ce; ++c) {
      const std::size_t j3 = 3 * std::size_t(P[c].j);
      const auto& k = K[P[c].kind];
      const T dx = d[j3] - dix, dy = d[j3 + 1] - diy, dz = d[j3 + 2] - diz;
      // Same formula as pair_geometry(), inlined for speed.
      const T e = T(2) * (k.s[0] * dx + k.s[1] * dy + k.s[2] * dz) + (dx * dx + dy * dy + dz * dz);
      const T num = k.c0 - e;
      if (num < T(0)) continue;
      const T len = sqrt(k.l2q + e);
      const T overlap = num / (two_a + len);
      const T inv = T(1) / len;
      const T nx = (k.s[0] + dx) * inv, ny = (k.s[1] + dy) * inv, nz = (k.s[2] + dz) * inv;
      T fn;
      if constexpr (Damped) {
        const T rate = -((vp[j3] - vix) * nx + (vp[j3 + 1] - viy) * ny + (vp[j3 + 2] - viz) * nz);
        fn = law.force(overlap, rate);
      } else {
        fn = law.elastic_force(overlap);
      }
      const T fx = fn * nx, fy = fn * ny, fz = fn * nz;
      fix -= fx;
      fiy -= fy;
      fiz -= fz;
      f[j3] += fx;
      f[j3 + 1] += fy;
      f[j3 + 2] += fz;
    }
    f[i3] += fix;
    f[i3 + 1] += fiy;
    f[i3 + 2] += fiz;
    row_end(i);
  }
  return row_end;
}

// Sphere-wall contacts: wall w (x-, x+, y-, ...) pushes sphere i along its axis; the overlap is the
// candidate's reference c0 plus the sphere's and the wall's displacements. v: the velocities the law sees.
template <class T, class Law>
void wall_forces(const NeighborList<T>& nl, const Law& law, const T* d, const T* v, Boundaries<T>& bd, T* f) {
  for (auto& w : bd.wall_force) w = math::Vec3<T>{};
  for (const auto& wc : nl.wall_candidates) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    const T overlap = wc.c0 + sigma * (d[idx] - bd.wall_u[w]);
    if (overlap < T(0)) continue;
    const T fn = law.force(overlap, sigma * (v[idx] - bd.wall_v[w]));
    f[idx] -= sigma * fn;
    bd.wall_force[w][ax] += sigma * fn;
  }
}

// Every touching contact, sphere pairs first (in list order), then walls: fn(i, j, geometry, force) with
// j = -w - 1 for wall w and force the law's normal force (repulsive positive).
template <class T, class Law, class F>
void for_each_contact(const NeighborList<T>& nl, const Law& law, const Boundaries<T>& bd, const T& a, const T& two_a, const T* d,
                      const T* v, F&& fn) {
  PairGeometry<T> g;
  for (const auto& p : nl.pairs) {
    if (!pair_geometry(nl, p, two_a, d, g)) continue;
    T force = law.elastic_force(g.overlap);
    if (law.velocity_dependent()) {
      const std::size_t i3 = 3 * std::size_t(p.i), j3 = 3 * std::size_t(p.j);
      const T rate = -((v[j3] - v[i3]) * g.normal[0] + (v[j3 + 1] - v[i3 + 1]) * g.normal[1] + (v[j3 + 2] - v[i3 + 2]) * g.normal[2]);
      force = law.force(g.overlap, rate);
    }
    fn(std::size_t(p.i), long(p.j), g, force);
  }
  for (const auto& wc : nl.wall_candidates) {
    const std::size_t w = wc.wall, ax = w / 2, idx = 3 * std::size_t(wc.i) + ax;
    const T sigma = (w % 2) ? T(1) : T(-1);
    g.overlap = wc.c0 + sigma * (d[idx] - bd.wall_u[w]);
    if (g.overlap < T(0)) continue;
    g.length = a - g.overlap;
    g.normal = math::Vec3<T>{};
    g.normal[ax] = sigma;
    const T force = law.force(g.overlap, sigma * (v[idx] - bd.wall_v[w]));
    fn(std::size_t(wc.i), -long(w) - 1, g, force);
  }
}

}  // namespace grainproof::dem
