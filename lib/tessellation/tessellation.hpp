// Combinatorics of the space cells of a snapshot: CGAL's Delaunay triangulation (Bagi, thesis sec. 2.2.1) or
// regular triangulation with weights r^2 (Satake, eq. 44: the power diagram of unequal spheres), computed
// with exact predicates on doubles. No CGAL type appears here; CGAL lives in tessellation_cgal.cpp only.
//
// Periodic packings. CGAL 5.5's periodic triangulations need a cubic domain, HCP boxes are not cubic, so the
// points are tessellated together with their periodic images within a margin m around the box, and each
// cell is kept once: the translate whose smallest node (sphere index, then image shift) has image (0,0,0).
// Exactness of the images: the combinatorial coordinates are the wrapped positions rounded to a dyadic grid
// h ~ 2^-48 (2K+1) L_max, and the box lengths too, so that every image q + k L is an exact double and the
// images are exact translates. The perturbed predicates are then translation invariant and degenerate
// (co-spherical) holes of a lattice are split alike in every image (CGAL's symbolic perturbation orders
// points lexicographically, which translation preserves). Rounding to the grid moves a point by at most
// h/2 ~ 4e-15 L_max; the geometry (lib/analysis/bagi.hpp, satake.hpp) uses the exact positions in the
// caller's scalar type with these combinatorics.
// Completeness, checked on every run: a kept cell is a cell of the infinite periodic triangulation if its
// circumball (regular: the ball of radius sqrt(R_orth^2 + max w) about the orthocenter) lies inside the
// imaged region [-m, L + m)^3, because every periodic point there is one of the tessellated points. For every
// kept cell we require that of the cell, of each of its 4 neighbours, and of each neighbour's canonical
// translate. Then the kept cells are true cells, one per translation class, and the set is closed under
// adjacency, so (the true cells of the torus being face-connected) it is all of them. If a check fails the
// margin grows (x1.5, at most 6 rounds), else std::runtime_error.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/point_set.hpp"

namespace grainproof::tessellation {

enum class Kind {
  delaunay,  // Delaunay_triangulation_3 (Bagi's space cells)
  regular    // Regular_triangulation_3 with weights r^2 (the dual of the power diagram, Satake)
};

using Image = std::array<std::int8_t, 3>;  // periodic image shift, in box lengths per axis

struct Node {
  std::uint32_t sphere = 0;  // index into the point set
  Image image{0, 0, 0};      // position = wrapped position of `sphere` + image (x) box_length
  friend bool operator==(const Node&, const Node&) = default;
};
bool node_less(const Node& a, const Node& b);  // by sphere, then image lexicographically

using Cell = std::array<Node, 4>;  // positively oriented (CGAL's vertex order of a finite cell)

// The double-precision input of the combinatorics. Positions of a periodic set must already be wrapped into
// [0, box_length) (relative to the box's low corner); wrapped_positions() in lib/tessellation/frame.hpp does
// that in the caller's scalar type.
struct Input {
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;  // used by Kind::regular only (weight r^2)
  core::Boundary boundary = core::Boundary::open;
  std::array<double, 3> box_length{0, 0, 0};  // periodic only
};

struct Options {
  // Spheres in this order (a permutation of 0..N-1); empty = 0..N-1. For the insertion-order tests.
  std::vector<std::uint32_t> order;
  bool one_at_a_time = false;    // insert one point at a time in `order` (no spatial sort)
  double margin_spacings = 3.0;  // initial margin in mean spacings (V/N)^(1/3)
  // Delaunay only: re-split degenerate octahedra (co-spherical up to rounding) along the exact theory's
  // "cgal" diagonal (lib/tessellation/resplit.hpp), so a perfect lattice is split alike in every layer gap.
  bool resplit_octahedra = true;
  std::size_t* resplit_count = nullptr;  // if set, receives the number of octahedra re-split
};

struct Tessellation {
  Kind kind = Kind::delaunay;
  core::Boundary boundary = core::Boundary::open;
  std::size_t spheres = 0;
  std::vector<Cell> cells;               // each cell once (periodic: one per translation class), by smallest sphere
  std::vector<std::uint8_t> hull_faces;  // per cell, bit k: the face opposite node k lies on the convex hull
  // Periodic bookkeeping: final margin (same units as the input), imaged points tessellated, rounds needed.
  double margin = 0;
  std::size_t imaged_points = 0;
  int rounds = 0;
  std::size_t hidden = 0;  // regular: spheres without a power cell (no vertex); Delaunay: duplicates
};

// Throws std::invalid_argument naming the field, the value and the rule (fewer than 4 points, mismatched
// radii, non-positive box length, a periodic position outside [0, L), a bad order), std::runtime_error if
// the periodic completeness check cannot be met.
Tessellation tessellate(const Input& input, Kind kind, const Options& options = {});

// The 6 edges of a cell as (i, j, k, l): even permutations of (0, 1, 2, 3), so that (i, j, k, l) is
// positively oriented like the cell; the edge runs from node i to node j.
inline constexpr std::array<std::array<int, 4>, 6> cell_edges{
    {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}}};

// An edge, once per translation class: from sphere m (image 0) to sphere n at image r, m <= n, and for
// m == n the shift r is lexicographically positive. Its branch vector is l = x_n + r (x) L - x_m.
struct Edge {
  std::uint32_t m = 0, n = 0;
  Image r{0, 0, 0};
};

struct EdgeTable {
  std::vector<Edge> edges;
  // Per cell, per local edge (cell_edges order): index into `edges`, and +1 if the local edge i->j runs
  // the edge's way m->n, -1 if against it.
  std::vector<std::array<std::uint32_t, 6>> cell_edge;
  std::vector<std::array<std::int8_t, 6>> cell_edge_sign;
  std::vector<std::uint8_t> on_hull;  // per edge: lies in a convex-hull face (its ring of cells is open)
  // Per edge: number of tessellation cells containing it (T of eq. 20).
  std::vector<std::uint16_t> cells_around;
};

// `use_cell` (size = cells, or empty = all): only those cells enter; edges of no used cell are absent.
EdgeTable edge_table(const Tessellation& t, const std::vector<char>& use_cell = {});

}  // namespace grainproof::tessellation
