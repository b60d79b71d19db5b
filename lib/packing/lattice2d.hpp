// The 2D lattices (SystemSpec::dimension = 2: disks in the plane z = 0), in the same exact site form as the 3D ones
// (integer sites in a LatticeFrame, z sites 0), so that their overlaps keep the 3D lattices' accuracy:
//   hex2d     triangular: n disks per row along x (spacing l = 2a - delta), p rows along y at row spacing l sqrt3/2,
//             odd rows shifted by l/2. Frame w = (1/2, sqrt3/2, 1): a disk is X = 2i + (r mod 2), Y = r.
//   square2d  n disks along x, p along y, spacing l. Frame w = (1, 1, 1): X = i, Y = j.
// Numbering: row by row (y), along x in a row, as the 3D lattices. Periodic: the box is n l by p sqrt3/2 l (hex2d;
// p even, so that the shifted rows repeat) or n l by p l (square2d), the first disk a/2 from the low faces;
// walls: four walls a - delta beyond the outermost disks (the first disk a - delta from the low walls), as
// the wall HCP (eqs. 131-140). The z entries (box_units[2], walls[4..5]) are unused in 2D.
#pragma once

#include "lib/packing/packing.hpp"

namespace grainproof::packing {

// w = (1/2, sqrt3/2, 1)
LatticeFrame hex2d_frame();

// Needs n >= 3 and an even p >= 4 (below it a disk touches another one twice through the periodic boundary).
Packing hex2d_periodic(int n, int p);
// Needs n >= 1, p >= 1; the x walls touch the first disk of the even rows and the last one of the odd rows.
Packing hex2d_walls(int n, int p);
// Needs n, p >= 3.
Packing square2d_periodic(int n, int p);
// Needs n, p >= 1.
Packing square2d_walls(int n, int p);

}  // namespace grainproof::packing
