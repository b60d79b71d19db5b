// The thesis' HCP packings (sec. 4.2, eqs. 120-141, Appendix B), in the close-packed integer frame.
// Numbering is the thesis' (Appendix B): layer by layer (A/B pairs), row by row (odd/even row pairs),
// sphere by sphere along x, so index i is the thesis' sphere number i + 1.
#pragma once

#include "lib/packing/packing.hpp"

namespace grainproof::packing {

// Periodic HCP (eqs. 120-130): n spheres a row, p odd/even row pairs, q A/B layer pairs; N = 4npq
// (eq. 130). Throws std::invalid_argument below the thesis' minimum n >= 3, p >= 2, q >= 2 (sec. 4.2.1:
// a sphere may not touch another one twice through the boundary).
Packing hcp_periodic(int n, int p, int q);

// HCP between six walls (eqs. 131-141): A layers have odd rows of n and even rows of n - 1 spheres, B
// layers the reverse, with one row less; N = (4np - 2p - n) q (eq. 141). Needs n >= 2, p >= 1, q >= 1.
Packing hcp_walls(int n, int p, int q);

}  // namespace grainproof::packing
