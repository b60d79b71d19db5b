// Bagi's space cell system of the exact HCP (thesis sec. 2.2.1, eqs. 14-21; sec. 5.3.1, Tables 16-18,
// eqs. 162-172), built from CGAL's exact Delaunay triangulation of an HCP patch in Q(sqrt2, sqrt3).
//
// The Delaunay "triangulation" of the perfect HCP is degenerate: every octahedral hole has six co-spherical
// vertices and must be split into 4 tetrahedra around one of its 3 diagonals (each joins an A and a B
// sphere). CGAL decides by symbolic perturbation; the thesis chose otherwise (Fig. 36). This interface
// offers both, and all 9 translation-consistent splittings, by name:
//   "cgal"                        what CGAL 5.5's perturbation gives. It splits every octahedron along the
//                                 diagonal perpendicular to x (the diagonal joining the 3rd and 4th of the
//                                 six vertices in x-y-z lexicographic order): "upper:7-8,lower:7-11";
//                                 delaunay_holes() reports it, the test checks it.
//   "thesis"                      = "upper:1-14,lower:1-15" (Fig. 36, Table 18).
//   "upper:<u>,lower:<l>"         u in {1-14, 2-10, 7-8}, l in {1-15, 2-13, 7-11}: every "upper" octahedron
//                                 (A triangle below, B above, e.g. 1,2,7,8,10,14) is split along the
//                                 diagonal parallel to u, every "lower" one (B below, A above, e.g.
//                                 1,2,7,11,13,15) along the one parallel to l.
// Units: lengths l (the branch length, = 1), areas l^2, volumes l^3. Sphere 1 is the A sphere at the
// origin; the thesis numbers 1..15 are those of theory/hcp/lattice.hpp: thesis_spheres(Layer::A).
// No CGAL type appears here; CGAL lives in space_cells_cgal.cpp only.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"
#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

using M3 = math::Mat3<Q23>;

// Lattice coordinates (i, j, k, s) of a site: position = i a1 + j a2 + k c + s hcp_b_offset(), s = 0 (A) or
// 1 (B). Throws std::invalid_argument naming the position if it is not an HCP lattice site.
using LatticeCoords = std::array<long, 4>;
LatticeCoords lattice_coordinates(const V3& position);

// Lattice name of a site: "1".."15" for the thesis' numbered spheres, else "A(i,j,k)" for i a1 + j a2 + k c
// or "B(i,j,k)" for the same plus hcp_b_offset(). Throws std::invalid_argument for a non-lattice point.
std::string lattice_label(const V3& position);

// One tetrahedral space cell with the vectors of eqs. (15)-(16).
struct SpaceCell {
  std::array<V3, 4> node;            // node positions
  std::array<std::string, 4> label;  // lattice_label of each node
  Q23 volume;                        // > 0
  std::array<V3, 4> b;               // eq. (15): outward area vector of the face not containing node k
  std::array<V3, 4> a;               // eq. (16): a^k = -b^k / 3
  // The labels sorted (numbers ascending, then lattice names) and joined by '-', e.g. "1-8-10-14" (Table 16).
  std::string key() const;
  // b^k / a^k of the node with this label; throws std::invalid_argument if the cell has no such node.
  const V3& b_of(std::string_view node_label) const;
  const V3& a_of(std::string_view node_label) const;
};

// An octahedral hole of the Delaunay triangulation: the 4 Delaunay cells with one exact circumcenter.
struct OctahedralHole {
  bool upper = false;  // A triangle below, B triangle above
  V3 center;           // exact common circumcenter (circumradius^2 = 1/2)
  std::array<V3, 6> vertex;
  std::array<std::pair<V3, V3>, 3> diagonal;  // (A end, B end), length sqrt2
  int cgal_diagonal = -1;                     // index into `diagonal`: the edge all 4 CGAL cells share
};

// The exact Delaunay triangulation of the HCP patch (space_cell_patch()), CGAL, Simple_cartesian<Q23>.
// Only the cells whose circumball lies inside the patch ball are kept (circumradius <= 3/4 and center within
// distance patch_radius - 3/4 of the origin): those are exactly the lattice's Delaunay holes there; they
// hold every cell touching the central periodic unit (spheres 1 and 8), so every translation class.
struct DelaunayHoles {
  std::size_t patch_points = 0;
  std::size_t finite_cells = 0;                      // of the whole patch triangulation
  std::vector<std::array<V3, 4>> tetrahedral_holes;  // kept, circumradius^2 = 3/8
  std::vector<OctahedralHole> octahedra;             // kept
  std::string cgal_upper_diagonal;                   // name of CGAL's diagonal of octahedron 1,2,7,8,10,14
  std::string cgal_lower_diagonal;                   // ... of octahedron 1,2,7,11,13,15
  bool cgal_translation_consistent = false;          // every octahedron of a class split in one direction
};

// The patch: all lattice points within distance patch_radius of sphere 1 (checked against a larger patch).
inline constexpr int patch_radius = 3;
std::vector<V3> space_cell_patch();

// Computed once per process (about 1 s: every predicate is evaluated in Q(sqrt2, sqrt3)).
const DelaunayHoles& delaunay_holes();

// Every finite cell of the exact Delaunay triangulation of `points`, inserted one at a time in the given
// order: each cell's vertices sorted by coefficients, the list sorted. Equal lists = the same triangulation.
std::vector<std::array<V3, 4>> delaunay_cells(const std::vector<V3>& points);

// The 9 translation-consistent subdivisions "upper:<u>,lower:<l>" (u-major, in the orders listed above).
std::vector<std::string> translation_consistent_subdivisions();

// An edge of the periodic representative unit (one per translation class), named in the thesis numbering.
struct UnitEdge {
  std::string name;  // "m-n" (Table 18), or "(x, y, z)" = x_m - x_n when not between numbered spheres
  V3 m, n;           // node positions
  Layer m_layer = Layer::A, n_layer = Layer::A;
  V3 branch;      // x_m - x_n
  V3 d;           // eq. (20) complementary area vector d^{mn}, summed over all cells around the edge
  int cells = 0;  // T of eq. (20): number of space cells that contain the edge
};

struct SpaceCellSystem {
  std::string subdivision;                                    // as requested
  std::string upper_diagonal, lower_diagonal;                 // resolved: "1-14" | "2-10" | "7-8", "1-15" | "2-13" | "7-11"
  std::vector<SpaceCell> cells;                               // every tetrahedron of the kept region of delaunay_holes()
  std::vector<SpaceCell> unit_cells;                          // one per translation class (12), numbered nodes preferred;
                                                              // their translates tile space: the periodic system
  std::vector<std::array<LatticeCoords, 4>> unit_cell_sites;  // lattice_coordinates of the unit cells' nodes
  std::map<std::string, UnitEdge> unit_edges;                 // one per translation class (14), keyed by name
  Q23 unit_volume;                                            // sum of the unit cells' volumes
  // Translation classes (cells of the 3-torus R^3 / lattice): vertices, edges, triangles, tetrahedra.
  int vertex_classes = 0, edge_classes = 0, face_classes = 0, cell_classes = 0;
};

// Throws std::invalid_argument naming the subdivision and the rule if the name is not one of the above.
SpaceCellSystem space_cells(std::string_view subdivision);

// eq. (20): d^{mn} = (1/4) sum over the cells t containing edge m-n of (a^{m(t)} - a^{n(t)}), the cells
// being the translates of the unit cells that contain the edge (any edge of the infinite periodic system).
// Throws std::invalid_argument if m-n is no edge, std::logic_error if its ring of cells is not closed.
V3 complementary_area(const SpaceCellSystem& system, const V3& m, const V3& n);

// The cells containing edge m-n of numbered spheres (1..15), keyed by SpaceCell::key() (Table 16/17).
std::map<std::string, SpaceCell> cells_around_edge(const SpaceCellSystem& system, int m, int n);

// sum over the unit edges of (x_m - x_n) (x) d^{mn}; equals unit_volume * I for a closed periodic system.
M3 edge_identity(const SpaceCellSystem& system);

// eq. (21): e_ij = (1/V) sum over the unit edges of (u^m - u^n)_i d^{mn}_j with V = unit_volume, for a
// displacement u(site) whose differences along edges are translation invariant (affine plus periodic).
M3 bagi_displacement_gradient(const SpaceCellSystem& system, const std::function<V3(const LatticeSite&)>& u);
// u = E x.
M3 bagi_gradient_affine(const SpaceCellSystem& system, const M3& E);
// u = 0 on the A sublattice, u = s on the B sublattice (the internal shift of the B spheres).
M3 bagi_gradient_internal_shift(const SpaceCellSystem& system, const V3& s);

}  // namespace grainproof::theory
