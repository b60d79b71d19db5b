// Verification lattices beside the HCP: FCC (ABC stacking of the same close-packed layers) and simple
// cubic, both periodic. Same numbering rule as hcp.hpp: layer by layer, row by row, along x.
#pragma once

#include "lib/packing/packing.hpp"

namespace grainproof::packing {

// FCC with periodic boundaries: n spheres a row, p row pairs, q ABC layer triples; N = 6npq.
// Needs n >= 3, p >= 2, q >= 1 (the same no-double-contact rule as the periodic HCP).
Packing fcc_periodic(int n, int p, int q);

// Simple cubic with spacing l and periodic boundaries: n x p x q spheres; needs n, p, q >= 3.
Packing sc_periodic(int n, int p, int q);

}  // namespace grainproof::packing
