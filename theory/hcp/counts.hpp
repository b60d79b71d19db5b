// Sphere counts, boxes and volume fractions of the thesis' packings (secs. 4.2.1-4.2.2, eqs. 126-142).
#pragma once

#include <vector>

#include "theory/hcp/cell.hpp"

namespace grainproof::theory {

struct PackingSize {
  int n, p, q;  // spheres per row, row pairs per layer, A/B layer pairs
};

struct PackingVolume {
  PackingSize size;
  long long spheres;  // N
  V3 box;             // box lengths (exact, metres for the thesis parameters)
  Q23 volume;
  PiTimes volume_fraction;  // N (4/3) pi a^3 / V, as the ene files report it
};

// eq. (141) N = (4np - 2p - n) q: spheres of the wall packing (integer, any n, p, q; the lattice generator and
// the theory both count with it)
long long wall_sphere_count(PackingSize s);
// eq. (130) N = 4npq: spheres of the periodic packing
long long periodic_sphere_count(PackingSize s);

// eq. (141) N = (4np - 2p - n) q; walls at eqs. (138)-(140); radius a and overlap delta exact.
PackingVolume wall_packing(PackingSize s, const mpq_class& a, const mpq_class& delta);
// eq. (130) N = 4npq; box from eqs. (127)-(129): l n, sqrt3 l p, 2 sqrt(2/3) l q.
PackingVolume periodic_packing(PackingSize s, const mpq_class& a, const mpq_class& delta);

// The limit of the wall-packing volume fraction for n, p, q -> infinity: with the box of eqs. 138-140 it is
// N (4/3) pi a^3 / (2 sqrt2 l^3 n p q) * ... = (8/3) pi a^3 / (sqrt2 l^3), the periodic value.
PiTimes wall_volume_fraction_limit(const mpq_class& a, const mpq_class& delta);

// eq. (142): the least-squares line eta N = slope N + intercept through the given packings.
struct LineFit {
  PiTimes slope, intercept;
  double r_squared;  // coefficient of determination (not exact: evaluated from the exact residuals)
};
LineFit fit_eta_times_n(const std::vector<PackingVolume>& packings);

}  // namespace grainproof::theory
