// The unit cell and volume fraction of the HCP (secs. 3.4-3.5, eqs. 82-90), and the overlap-corrected
// solid fraction of a periodic packing (sec. 5.2.1).
#pragma once

#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

using exact::PiTimes;

// The hexagonal prism of Fig. 16 in units of l, step by step as eqs. (83)-(88) derive it.
struct UnitCell {
  Q23 triangle_height;      // eq. (84): b = tan(30 deg) l/2
  Q23 triangle_area;        // eq. (85)
  Q23 hexagon_area;         // eq. (86): 12 triangles
  Q23 prism_height;         // eq. (87): two layer spacings
  Q23 volume;               // eq. (88): hexagon area x height
  Q23 lattice_volume;       // |det(a1, a2, c)| of the lattice: the same cell, derived independently
  PiTimes sphere_volume;    // eq. (89): two spheres of diameter l
  PiTimes volume_fraction;  // eq. (90): pi / (3 sqrt2)
};
UnitCell hcp_unit_cell();

// Perfect periodic HCP of spheres of radius a on a lattice of spacing l = 2a - delta (a, delta in any
// length unit, exact rationals): neighbouring spheres overlap in lenses of two caps of height delta/2.
struct OverlapFraction {
  mpq_class radius, overlap, branch;      // a, delta, l = 2a - delta
  PiTimes lens_volume;                    // one contact: 2 caps, pi h^2 (3a - h)/3 with h = delta/2
  PiTimes sphere_volume_over_box;         // N (4/3) pi a^3 / V (what the DEM ene files report)
  PiTimes solid_fraction_lens_corrected;  // (N (4/3) pi a^3 - N_contacts lens) / V
};
OverlapFraction hcp_overlap_fraction(const mpq_class& radius, const mpq_class& overlap);

}  // namespace grainproof::theory
