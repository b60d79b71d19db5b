// The Dirichlet (Voronoi) cell of an HCP sphere, the Dirichlet centers of its Delaunay cells and Satake's
// dual branch vectors (thesis secs. 2.4 and 5.3.3, eqs. 44-56 and 191-199), exact in Q(sqrt2, sqrt3), in
// units of the branch length l.
//
// For equal spheres the Dirichlet (power) cell is the Voronoi cell: the intersection of the bisector
// half-spaces x . p <= |p|^2 / 2 of the neighbours p. For an HCP sphere the 12 nearest neighbours suffice
// (the second shell only touches the cell, at the 6 octahedral corners; tests/theory/dirichlet_test.cpp
// proves it). The cell is the trapezo-rhombic dodecahedron: 6 trapezoids (in-plane contacts 1-2 .. 1-7),
// 6 rhombi (contacts 1-8 .. 1-13), 14 corners = the centers of the 8 tetrahedral and 6 octahedral holes
// around the sphere. The B cell is the A cell turned 180 degrees about z.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

using Mat3Q = math::Mat3<Q23>;

// ---------------------------------------------------------------------------------------------------
// Half-space intersection (the cell of the origin)

// Corners of the intersection of the half-spaces x . p <= |p|^2 / 2 (p = neighbour offsets): every plane
// triple solved exactly (Cramer), kept if inside all half-spaces, deduplicated. Needs no square roots, so
// it also serves perturbed (non-lattice) neighbourhoods. Throws std::invalid_argument naming the offset if
// one is zero.
std::vector<V3> voronoi_corners(const std::vector<V3>& neighbours);

struct DirichletFace {
  V3 neighbour;                      // p: the face lies in the plane x . p = |p|^2 / 2
  V3 normal;                         // outward unit normal p / |p| (= n_{1->j} for a contact)
  std::vector<std::size_t> corners;  // indices into DirichletCell::vertices, counter-clockwise from outside
  std::vector<V3> polygon;           // the same corners as points
  Q23 area;                          // eq. (193) S_c; 0 where the plane only touches the cell
  std::string shape;                 // classify_polygon(polygon)
};

struct DirichletCell {
  std::vector<V3> vertices;          // the exact corners
  std::vector<DirichletFace> faces;  // one per neighbour, in the order the neighbours were given
  Q23 volume;                        // cell_volume_pyramids
};

// The cell of the origin among the given neighbours (|p| must lie in the field: lattice offsets do).
// Faces are ordered by exact orientation predicates (no floating point). Throws std::invalid_argument if
// the half-spaces do not close a bounded cell (the face area vectors must sum to zero).
DirichletCell voronoi_cell(const std::vector<V3>& neighbours);

// The Dirichlet cell of sphere 1 of an A or a B layer: neighbours 2..13 in contact order (contact_labels()).
DirichletCell dirichlet_cell(Layer layer);

// (1/2) sum_i v_i x v_{i+1}: the area vector of a planar polygon (right-hand rule with the vertex order).
V3 polygon_area_vector(const std::vector<V3>& polygon);
// eq. (193) S_c: area of a planar polygon, counter-clockwise about the unit normal; throws
// std::invalid_argument if it has fewer than 3 vertices or is clockwise about `unit_normal`.
Q23 polygon_area(const std::vector<V3>& polygon, const V3& unit_normal);

// Exact shape from side lengths, diagonals and parallel sides: "square", "rhombus", "rectangle",
// "parallelogram", "trapezoid" (exactly one pair of parallel sides), "kite", "quadrilateral", "triangle",
// "pentagon", "hexagon", "polygon"; "degenerate" below 3 vertices.
std::string classify_polygon(const std::vector<V3>& polygon);

// Cell volume as the sum of the pyramids from the sphere center: sum_f (1/3) dist_f S_f, dist_f = |p_f|/2.
Q23 cell_volume_pyramids(const DirichletCell& cell);
// Cell volume by the divergence theorem, V = (1/3) closed integral of (x - q) . n dA with q = the first
// corner, evaluated as signed tetrahedra (q, v_0, v_i, v_{i+1}) of each face fan: uses corners only.
Q23 cell_volume_divergence(const DirichletCell& cell);
// Total surface, sum of the face areas.
Q23 cell_surface(const DirichletCell& cell);

// Fig. 39 / eqs. (193)-(196): a trapezoid split into a rectangle over its short parallel side and the two
// right-angled triangles left and right of it, all dimensions taken from the polygon itself.
struct TrapezoidSplit {
  Q23 short_side, long_side, height;  // the parallel sides and their distance
  std::array<Q23, 2> triangle_bases;  // the legs of the two right triangles along the long side
  Q23 rectangle_area;                 // short_side * height
  Q23 triangles_area;                 // (triangle_bases[0] + triangle_bases[1]) * height / 2
};
// Throws std::invalid_argument if the polygon is not a trapezoid or a perpendicular foot of the short
// side falls outside the long side (obtuse trapezoid: no two right triangles).
TrapezoidSplit trapezoid_split(const std::vector<V3>& polygon);

// A rhombus' side and diagonals (face 1-8 in the thesis' text after Table 22); area = d1 d2 / 2.
struct RhombusDimensions {
  Q23 side, short_diagonal, long_diagonal, area;
};
// Throws std::invalid_argument if the polygon is not a rhombus or a square.
RhombusDimensions rhombus_dimensions(const std::vector<V3>& polygon);

// ---------------------------------------------------------------------------------------------------
// Satake's dual branch vectors (eqs. 49, 51)

// eq. (49) h_c = S_c n_c, n_c the outward normal of face c of polyhedron 1 (= n_{1->j}), contact order.
std::array<V3, 12> dual_branch(Layer layer);
// eq. (51) V_c = l_c . h_c / 3 with l_c = x_j - x_1, contact order.
std::array<Q23, 12> contact_volumes(Layer layer);

// The Table 22 edge list, "m-n" in the thesis' numbering of an A sphere 1 (10-14, 8-10, 9-10 join B spheres).
const std::array<std::string, 12>& table22_edges();
// Table 22 orientation: h^{mn} = S^{mn} (x_m - x_n)/|x_m - x_n| (eqs. 193-196: n^{1-2} = (-1, 0, 0)).
std::map<std::string, V3> table22_dual_branch();
// eq. (197) V^{mn} = l^{mn} . h^{mn} / 3 with l^{mn} = x_m - x_n.
std::map<std::string, Q23> table22_contact_volumes();

// ---------------------------------------------------------------------------------------------------
// Dirichlet centers of Delaunay cells (eqs. 44-48, 191-192)

// The thesis' spheres 1..15 (thesis_spheres) and 16..19, our extension that completes the second shell
// |x| = sqrt2 (the far corners of the 6 octahedra around sphere 1): 16 = R(14), 17 = R^2(14),
// 18 = R(15), 19 = R^2(15), R the 120 degree turn about the z axis through sphere 1. Index 0 unused.
std::array<V3, 20> delaunay_spheres(Layer layer);

// eqs. (46)-(47) for one tetrahedron: c^i = (r_i^2 - i . i)/2, b^i the outward area vector of the face
// opposite node i, V the volume, D = (1/3V) sum_i c^i b^i (Table 20 holds c^i and b^i of 1-2-3-8).
struct DirichletCenterTerms {
  std::array<Q23, 4> c;
  std::array<V3, 4> b;
  Q23 volume;
  V3 center;
};
// Throws std::invalid_argument naming the nodes if they are coplanar, or a radius if it is negative.
DirichletCenterTerms dirichlet_center_terms(const std::array<V3, 4>& nodes, const std::array<Q23, 4>& radii);
V3 dirichlet_center(const std::array<V3, 4>& nodes, const std::array<Q23, 4>& radii);  // eq. (47)
// The circumcenter by an independent route: the linear system 2 (x_k - x_0) . D = |x_k|^2 - |x_0|^2.
V3 tetrahedron_circumcenter(const std::array<V3, 4>& nodes);

// The radius of the thesis' spheres in units of l: a / (2a - delta) = 1070/2139 for a = 107/100000 m,
// delta = 1/1000000 m (sec. 5.3.3).
Q23 thesis_radius_over_l();

struct DelaunayCell {
  std::string key;                             // sorted sphere numbers joined with '-', e.g. "1-2-3-8"
  std::vector<int> spheres;                    // sorted, numbering of delaunay_spheres()
  std::string kind;                            // "tetrahedron" (4 spheres) or "octahedron" (6)
  V3 center;                                   // eq. (47) for tetrahedra, eq. (192) for octahedra
  Q23 radius2;                                 // squared distance of the center from every sphere of the cell
  std::vector<std::pair<int, int>> diagonals;  // octahedra: the 3 pairs of opposite spheres
};
// All Delaunay cells with sphere 1 as a node: every set of spheres on an empty sphere through sphere 1
// (found from all quadruples of delaunay_spheres containing 1, emptiness checked against the lattice).
// Tetrahedra use eq. (47) with equal radii `radius` (the result does not depend on it).
std::map<std::string, DelaunayCell> delaunay_cells_around(Layer layer, const Q23& radius = thesis_radius_over_l());

// eq. (192): an octahedron's center as the intersection of two of its diagonals (lines through opposite
// spheres); throws std::invalid_argument if the two lines do not meet in one point.
V3 diagonal_intersection(const V3& p, const V3& q, const V3& r, const V3& s);

// The 4 tetrahedra of an octahedron split along the diagonal p-q: {p, q, e_i, e_{i+1}} around the
// equatorial square. Throws std::invalid_argument if (p, q) is not one of the cell's diagonals.
std::vector<std::array<int, 4>> octahedron_split(const DelaunayCell& octahedron, int p, int q);

// ---------------------------------------------------------------------------------------------------
// Satake identities over one periodic cell (one A sphere at the origin, one B sphere; eqs. 56, 198)

struct SatakeContact {
  std::string key;  // Table 22 edge "m-n"
  int from, to;     // thesis sphere numbers m, n (numbering of an A sphere 1)
  Layer from_layer, to_layer;
  V3 branch;       // l_c = x_n - x_m
  V3 dual_branch;  // h_c = S_c l_c / |l_c|, S_c the face shared by the cells of m and n (eq. 49)
  Q23 volume;      // eq. (51) V_c = l_c . h_c / 3
};
// The 12 contacts of one periodic cell, each once: 3 A-A, 6 A-B, 3 B-B (the Table 22 edges).
std::vector<SatakeContact> satake_periodic_contacts();
Mat3Q satake_branch_dual_sum();  // sum_c l_c (x) h_c  (= V I, V = sqrt2)
Q23 satake_volume();             // eq. (198) V = sum_c V_c (= sqrt2)

// A displacement u(x, layer) of the lattice sites.
using DisplacementField = std::function<V3(const V3& position, Layer layer)>;
// eq. (56) in the gradient convention e_ij = du_i/dx_j: eps = (1/V) sum_c u_c (x) h_c with
// u_c = u(x_n) - u(x_m), V = satake_volume(). (The thesis writes h_c u_c, the transpose.)
Mat3Q satake_strain(const DisplacementField& u);
// eq. (56) for the pure internal shift: the B sublattice moved by s, A fixed.
Mat3Q satake_strain_of_internal_shift(const V3& s);

}  // namespace grainproof::theory
