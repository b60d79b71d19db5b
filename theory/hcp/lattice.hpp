// The exact HCP lattice (thesis sec. 3.2, eqs. 59-67), in units of the branch length l = 2a - delta.
// Layer A lies in z = 0 and contains the origin (the thesis' sphere 1); the B layer above sits over the
// centroid of the A triangle (0,0), (1,0), (1/2, sqrt3/2), as in Fig. 12/14.
#pragma once

#include <array>
#include <vector>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::theory {

using exact::Q23;
using V3 = math::Vec3<Q23>;

enum class Layer { A, B };

struct LatticeSite {
  V3 position;
  Layer layer;
};

V3 hcp_a1();        // (1, 0, 0): spacing within a row (eq. 120)
V3 hcp_a2();        // (1/2, sqrt3/2, 0): to the next row (eqs. 121-123)
V3 hcp_c();         // (0, 0, 2 sqrt(2/3)): from an A layer to the next A layer (eqs. 124-125)
V3 hcp_b_offset();  // (1/2, 1/(2 sqrt3), sqrt(2/3)): the B site of the cell, eq. 65 times l

// All sites i a1 + j a2 + k c (layer A) and the same plus hcp_b_offset() (layer B) for
// |i| <= ni, |j| <= nj, |k| <= nk.
std::vector<LatticeSite> hcp_patch(int ni, int nj, int nk);

// The 12 nearest neighbours of the sphere at `center` among `sites` (exact distance 1), as offsets.
std::vector<V3> nearest_neighbour_offsets(const std::vector<LatticeSite>& sites, const V3& center);

// Positions of the thesis' numbered spheres 1..15 (Figs. 14, 33, 36; index 0 unused), derived from the
// lattice by the thesis' numbering rule: 2..7 the in-plane neighbours counter-clockwise from +x; 8, 9, 10
// the neighbours above with x > 0, x < 0, x = 0; 11, 12, 13 the same below; 14 = 10 + a1 (eq. 163),
// 15 = 13 + a1. `layer` says whether sphere 1 is an A or a B sphere (B: the upper and lower triples are
// the A sites above and below, eq. 67).
std::array<V3, 16> thesis_spheres(Layer layer);

}  // namespace grainproof::theory
