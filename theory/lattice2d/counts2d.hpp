// Disk counts, boxes, contact counts, area fractions and energy densities of the 2D lattice packings of the scene
// keys (`[packing] dimension = 2, lattice = "hex2d" | "square2d", n, p, radius, overlap`), the 2D counterpart of
// secs. 4.2.1-4.2.2 (eqs. 126-142). Positions (shared interfaces of this round): n disks per row along x at spacing
// l = 2a - delta, p rows along y; hex2d rows l sqrt3/2 apart with the odd rows (0-based row index 1, 3, ...) shifted
// by l/2, square2d rows l apart.
//   periodic: box n l x p (sqrt3/2) l (hex2d, p even) or n l x p l (square2d); every disk has Z contacts.
//   walls:    four walls a - delta beyond the outermost centres (each wall overlaps its disks by delta, as the
//             HCP wall packing of eqs. 138-140), so L_x = (n - 1/2) l + 2 (a - delta) for hex2d with p >= 2
//             ((n - 1) l + 2 (a - delta) for p = 1 and for square2d), L_y = (p - 1) h l + 2 (a - delta), h = sqrt3/2
//             or 1.
#pragma once

#include <array>

#include <gmpxx.h>

#include "theory/lattice2d/lattice2d.hpp"

namespace grainproof::theory::lattice2d {

struct PackingSize {
  int n, p;  // disks per row, rows
};

struct Packing {
  Lattice lattice;
  PackingSize size;
  bool periodic;
  long long disks;                         // N = n p
  long long pair_contacts;                 // disk-disk contacts (periodic: Z N / 2)
  std::array<long long, 4> wall_contacts;  // x-, x+, y-, y+ (periodic: 0)
  std::array<Q23, 2> box;                  // L_x, L_y (exact; metres when a and delta are)
  Q23 area;
  exact::PiTimes area_fraction;  // N pi a^2 / (L_x L_y), the lenses not removed (as the ene files report it)
  // Every contact (disk-disk and disk-wall) overlaps by delta and stores (1/2) k delta^2:
  // u = energy_density_coefficient * k delta^2, units 1/area (1/m^2 when a and delta are in metres).
  Q23 energy_density_coefficient;
};

// The periodic packing; throws std::invalid_argument unless n >= 3 and p >= 3 (square2d) or p >= 4 and even
// (hex2d): a smaller box makes a disk touch the same neighbour twice through the boundary, and an odd p does not
// close the shifted rows.
Packing periodic_packing(Lattice lattice, PackingSize size, const mpq_class& a, const mpq_class& delta);
// The packing between four walls; throws std::invalid_argument unless n >= 1, p >= 1, n p >= 2, and a > delta >= 0.
Packing wall_packing(Lattice lattice, PackingSize size, const mpq_class& a, const mpq_class& delta);

// pi a^2 / (cell area l^2): the area fraction of the infinite lattice (the periodic packing of any size).
exact::PiTimes lattice_area_fraction(Lattice lattice, const mpq_class& a, const mpq_class& delta);

}  // namespace grainproof::theory::lattice2d
