// Integer lattice frames: a site of a lattice packing is three integers (X, Y, Z); its position, in
// units of the branch length l = 2a - delta, is (X w_x, Y w_y, Z w_z) with w_k = sqrt(r_k), r_k rational.
//
// Why integers: the DEM engine stores a sphere as (site, displacement), and the overlap of a pair is
// computed from the exact squared site distance q l^2 (q = sum r_k dX_k^2, an exact rational here), so
// that an overlap of 1e-12 a is not lost to cancellation in 2a - |x_j - x_i| (GUIDE: pbrt numerics).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::packing {

using Int3 = std::array<std::int64_t, 3>;

// p/q with q > 0, reduced.
struct Fraction {
  std::int64_t num = 0;
  std::int64_t den = 1;
  friend bool operator==(const Fraction&, const Fraction&) = default;
};

struct LatticeFrame {
  std::string name;                   // "hcp-axes" (units l/2, l sqrt3/6, l sqrt(2/3)), "cubic"
  std::array<Fraction, 3> unit_sq{};  // r_k: squared unit length along axis k, in units of l^2

  // Exact squared length, in units of l^2, of the integer vector d: sum_k r_k d_k^2 (reduced).
  Fraction norm2(const Int3& d) const;
  // Exact unit length w_k = sqrt(r_k) in Q(sqrt2, sqrt3) (throws if it is not in the field).
  exact::Q23 unit(int axis) const;
  // Exact position (units of l) of the integer vector d.
  math::Vec3<exact::Q23> exact_position(const Int3& d) const;
};

// The frame of the close-packed lattices in the thesis' axes (x along a row, z normal to the layers):
// w = (1/2, sqrt3/6, sqrt(2/3)), so every HCP and FCC site of eqs. 120-125 and 131-137 has integer
// coordinates: a row step is X + 2, a row-pair step Y + 6, the B offset of eq. 65 is (1, 1, 1).
LatticeFrame close_packed_frame();
// w = (1, 1, 1): simple cubic with spacing l.
LatticeFrame cubic_frame();

}  // namespace grainproof::packing
