// Helpers shared by the translation units of space_cells.hpp (space_cells_cgal.cpp, space_cell_system.cpp);
// not public.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "theory/hcp/space_cells.hpp"

namespace grainproof::theory::space_cells_internal {

using Tet = std::array<V3, 4>;

// A total order on exact points (by coefficients, not geometric): for maps, sets and canonical cell lists.
struct V3Less {
  bool operator()(const V3& a, const V3& b) const {
    const Q23::CoeffLess lt;
    for (std::size_t i = 0; i < 3; ++i) {
      if (lt(a[i], b[i])) return true;
      if (lt(b[i], a[i])) return false;
    }
    return false;
  }
};

bool tet_less(const Tet& a, const Tet& b);
Tet sorted(Tet t);
std::string vec_str(const V3& v);

// ---- lattice coordinates -------------------------------------------------------------------------------

using Coords = LatticeCoords;

Coords lattice_coords(const V3& p);
Layer layer_of(const V3& p);
// The lattice translation t0 a1 + t1 a2 + t2 c.
V3 translation(long t0, long t1, long t2);

// Canonical representative of the translation class of a set of sites: translate so that the smallest
// site (lexicographic in (i, j, k, s), an order that translations preserve) has i = j = k = 0, then sort.
template <std::size_t N>
std::array<Coords, N> class_key(std::array<Coords, N> c) {
  const Coords lo = *std::min_element(c.begin(), c.end());
  for (auto& x : c)
    for (std::size_t q = 0; q < 3; ++q) x[q] -= lo[q];
  std::sort(c.begin(), c.end());
  return c;
}

// The thesis' numbered spheres 1..15 with sphere 1 an A sphere (Fig. 36).
const std::array<V3, 16>& numbered();
int sphere_number(const V3& p);

// ---- subdivision names ---------------------------------------------------------------------------------

struct Diagonal {
  const char* name;
  int a_end, b_end;  // thesis numbers: an A sphere and a B sphere
};
inline constexpr std::array<Diagonal, 3> upper_diagonals{{{"1-14", 1, 14}, {"2-10", 2, 10}, {"7-8", 7, 8}}};
inline constexpr std::array<Diagonal, 3> lower_diagonals{{{"1-15", 1, 15}, {"2-13", 2, 13}, {"7-11", 7, 11}}};

V3 direction(const Diagonal& d);
const std::string& subdivision_rule();
int diagonal_index(const std::array<Diagonal, 3>& list, std::string_view name, std::string_view which, std::string_view subdivision);

}  // namespace grainproof::theory::space_cells_internal
