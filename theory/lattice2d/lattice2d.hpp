// The exact 2D lattices of equal disks (thesis ch. 2, Fig. 6; issue 12 item 6, issue 13 item 4): the triangular
// lattice `hex2d` and the square lattice `square2d`, in units of the branch length l = 2a - delta, in Q(sqrt2, sqrt3)
// (the triangular lattice needs sqrt3 only). Disk 1 sits at the origin; its neighbours are numbered 2, 3, ...
// counter-clockwise from +x (the 2D form of the thesis' numbering rule, Fig. 14), derived from the lattice by exact
// distance, not typed in. Contact order 1-2, 1-3, ...
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::theory::lattice2d {

using exact::Q23;
using M2 = math::Mat<Q23, 2, 2>;

// A point or vector of the plane (x, y), exact.
struct V2 {
  Q23 x, y;
  V2& operator+=(const V2& o) {
    x += o.x, y += o.y;
    return *this;
  }
  V2& operator-=(const V2& o) {
    x -= o.x, y -= o.y;
    return *this;
  }
  friend V2 operator+(V2 a, const V2& b) { return a += b; }
  friend V2 operator-(V2 a, const V2& b) { return a -= b; }
  friend V2 operator-(const V2& a) { return {-a.x, -a.y}; }
  friend V2 operator*(const V2& a, const Q23& s) { return {a.x * s, a.y * s}; }
  friend V2 operator*(const Q23& s, const V2& a) { return {a.x * s, a.y * s}; }
  friend V2 operator/(const V2& a, const Q23& s) { return {a.x / s, a.y / s}; }
  friend bool operator==(const V2& a, const V2& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const V2& a, const V2& b) { return !(a == b); }
  const Q23& operator[](std::size_t i) const { return i == 0 ? x : y; }
};
inline Q23 dot(const V2& a, const V2& b) { return a.x * b.x + a.y * b.y; }
inline Q23 cross(const V2& a, const V2& b) { return a.x * b.y - a.y * b.x; }  // z of a x b
inline Q23 norm2(const V2& a) { return dot(a, a); }
M2 outer(const V2& a, const V2& b);
V2 operator*(const M2& m, const V2& v);

enum class Lattice { hex2d, square2d };
inline constexpr std::array<Lattice, 2> all_lattices{Lattice::hex2d, Lattice::square2d};

std::string_view name(Lattice lattice);  // "hex2d", "square2d" (the scene's packing.lattice)
// "hex2d" | "square2d"; throws std::invalid_argument naming the text and the accepted names.
Lattice parse_lattice(std::string_view text);

// Primitive vectors (units l): a1 = (1, 0) along a row; a2 = (1/2, sqrt3/2) (hex2d: the next row, shifted by l/2)
// or (0, 1) (square2d). One disk per primitive cell: both are Bravais lattices.
V2 primitive_a1(Lattice lattice);
V2 primitive_a2(Lattice lattice);
// |a1 x a2|: the area per disk, sqrt3/2 (hex2d) or 1 (square2d), units l^2.
Q23 cell_area(Lattice lattice);

// All sites i a1 + j a2 with |i|, |j| <= extent.
std::vector<V2> patch(Lattice lattice, int extent);

// The neighbours of disk 1 (the origin) at the exact distance 1 (contacts), counter-clockwise from +x: the thesis'
// numbering 2, 3, ... (index 0 is disk 2). Derived from a patch; the nearest distance is checked to be 1.
std::vector<V2> contact_neighbours(Lattice lattice);
// "1-2", "1-3", ...: one label per contact of disk 1.
std::vector<std::string> contact_labels(Lattice lattice);
// eq. (61) n = l / |l| for the branch vectors l = x_j - x_1 of contact_neighbours (eq. 59); |l| = 1.
std::vector<V2> contact_normals(Lattice lattice);
// The coordination number Z: contacts per disk (6, 4).
std::size_t coordination_number(Lattice lattice);

// Whether contact c of disk 1 is its "own" (counted once per disk for the cell sums): the neighbour's angle from
// +x is in [0, pi). Each contact of the infinite lattice is the own contact of exactly one of its two disks.
bool is_own_contact(const V2& branch);

// Fabric tensors of one disk's contacts: sum_c n n (2x2), its mean (1/Z) sum_c n n (the fabric tensor of Satake /
// Oda, trace 1), and sum_c n_i n_j n_k n_l in 2D Voigt form (order 11, 22, 12; tensor components, no factors 2),
// the 2D eq. (79).
M2 fabric_sum(Lattice lattice);
M2 fabric_tensor(Lattice lattice);
using Voigt3 = math::Mat<Q23, 3, 3>;
inline constexpr std::array<std::pair<std::size_t, std::size_t>, 3> voigt2_pairs{{{0, 0}, {1, 1}, {0, 1}}};
Voigt3 fabric_of_contact(const V2& n);  // eq. (78) in 2D
Voigt3 fabric_voigt(Lattice lattice);   // eq. (79) in 2D

// Unit Voigt strain number I (0: eps11, 1: eps22, 2: engineering shear gamma12 = 1, i.e. eps12 = 1/2).
M2 unit_voigt_strain(std::size_t I);

}  // namespace grainproof::theory::lattice2d
