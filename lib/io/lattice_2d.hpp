// The 2D lattices of `[packing] lattice = "hex2d" | "square2d"` (scenes/README.md) as packing::Packing sites, so
// that disks keep the exact site + displacement form of the 3D lattices (lib/packing/lattice_frame.hpp).
//   hex2d:    n disks per row along x (spacing l = 2a - delta), p rows along y (row spacing l sqrt3/2, odd rows
//             shifted by l/2): the close-packed frame (units l/2, l sqrt3/6), site (2i + j mod 2, 3j, 0).
//   square2d: n along x, p along y, spacing l: the cubic frame, site (i, j, 0).
// Periodic boxes only; the box is n l x p l sqrt3/2 (hex2d) or n l x p l (square2d); the z edge (one unit of
// the frame) is unused in 2D. Site (0, 0, 0) lies a/2 from the low faces, as in the periodic HCP (eq. 120).
// These belong in lib/packing beside hcp.hpp once that module has 2D lattices of its own.
#pragma once

#include "lib/packing/packing.hpp"

namespace grainproof::io {

// Throw std::invalid_argument "packing.<n|p> = <value>: <rule>" for too few disks (a disk may not touch
// another one twice through the periodic boundary) or an odd p for hex2d (the row shift must repeat).
packing::Packing hex2d_periodic(int n, int p);
packing::Packing square2d_periodic(int n, int p);

}  // namespace grainproof::io
