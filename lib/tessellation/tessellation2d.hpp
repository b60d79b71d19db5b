// Combinatorics of the space cells of a 2D snapshot (disks in the x-y plane, PointSet::dimension == 2): CGAL's
// Delaunay triangulation of the centers (Bagi's space cells in 2D, thesis sec. 2.2.1, Fig. 5; Cambou's
// triangles, Fig. 9) or the regular triangulation with weights r^2 (the dual of the power diagram, Satake
// in 2D, eqs. 44, 48), with exact predicates on doubles. No CGAL type appears here; CGAL lives in
// tessellation2d_cgal.cpp only. The 3D counterpart is tessellation.hpp, whose Node, Image and Edge this uses
// (image[2] is always 0 here).
//
// Periodic packings: as in 3D (tessellation.hpp), through periodic images within a margin m around the box,
// the combinatorial coordinates rounded to a dyadic grid so that every image is an exact translate, each
// triangle kept once (the translate whose smallest node has image (0,0)). Completeness, checked on every
// run: a kept triangle is a triangle of the infinite periodic triangulation if its circumdisk (regular: the
// disk of radius sqrt(R_orth^2 + max w) about the orthocenter) lies inside the imaged region [-m, L + m)^2;
// we require it of every kept triangle, of its 3 neighbours and of each neighbour's canonical translate, so
// the kept set is closed under adjacency and is every triangle of the torus once. Else the margin grows
// (x1.5, at most 6 rounds), then std::runtime_error.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

using Triangle = std::array<Node, 3>;  // counter-clockwise

// The double-precision input. Periodic positions must be wrapped into [0, box_length) per axis.
struct Input2d {
  std::vector<std::array<double, 2>> position;
  std::vector<double> radius;  // Kind::regular only (weight r^2)
  core::Boundary boundary = core::Boundary::open;
  std::array<double, 2> box_length{0, 0};  // periodic only
};

struct Options2d {
  double margin_spacings = 3.0;  // initial margin in mean spacings (A/N)^(1/2)
};

struct Tessellation2d {
  Kind kind = Kind::delaunay;
  core::Boundary boundary = core::Boundary::open;
  std::size_t spheres = 0;
  std::vector<Triangle> triangles;  // each once (periodic: one per translation class)
  double margin = 0;
  std::size_t imaged_points = 0;
  int rounds = 0;
  std::size_t hidden = 0;  // regular: disks without a power cell; Delaunay: duplicate points
};

// Throws std::invalid_argument naming the field, the value and the rule (fewer than 3 points, all on one
// line, mismatched radii, a non-finite position, a periodic position outside [0, L], a bad box length),
// std::runtime_error if the periodic completeness check cannot be met.
Tessellation2d tessellate2d(const Input2d& input, Kind kind, const Options2d& options = {});

// The 3 edges of a counter-clockwise triangle as (i, j, k): edge i -> j with the triangle on its left,
// k the node opposite the edge.
inline constexpr std::array<std::array<int, 3>, 3> triangle_edges{{{0, 1, 2}, {1, 2, 0}, {2, 0, 1}}};

// Edges once per translation class (tessellation::Edge: from m at image 0 to n at image r, m <= n).
struct EdgeTable2d {
  std::vector<Edge> edges;
  std::vector<std::array<std::uint32_t, 3>> triangle_edge;     // per triangle, per local edge: index into edges
  std::vector<std::array<std::int8_t, 3>> triangle_edge_sign;  // +1: local i -> j runs m -> n; -1: against
  std::vector<std::uint8_t> triangles_around;                  // per edge: 1 (a boundary edge of the used set) or 2
};

// `use` (one per triangle, or empty = all): only those triangles enter.
EdgeTable2d edge_table2d(const Tessellation2d& t, const std::vector<char>& use = {});

}  // namespace grainproof::tessellation
