// Bagi's space cells in 2D (thesis eqs. 12-21: the Delaunay triangles of the disk centres) and Satake's dual cells
// (eq. 49: the Voronoi polygons, equal radii), exact, for the hex2d and square2d lattices (issue 13 item 4).
//
// hex2d: the Delaunay triangulation is unique (equilateral triangles, every edge a contact). square2d: the four
// centres of a square are cocircular, so the Delaunay "cell" is the square and a triangulation has to choose a
// diagonal (as the HCP's octahedra, theory/CONVENTIONS.md): `ne` splits every square along a1 + a2 (the diagonal
// neighbours (1,1) and (-1,-1) become Delaunay edges of disk 1), `nw` along a2 - a1. The Bagi sum of
// (x_m - x_n) (x) d^{mn} equals A I for both; the single d vectors differ.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "theory/lattice2d/lattice2d.hpp"

namespace grainproof::theory::lattice2d {

enum class Diagonal { ne, nw };  // square2d only; hex2d ignores it
std::string_view name(Diagonal d);

struct Triangle {
  std::array<V2, 3> node;  // counter-clockwise
  Q23 area;
  std::array<V2, 3> b;  // eq. (15): b^k normal to the edge opposite node k, outward, |b^k| = its length
  std::array<V2, 3> a;  // eq. (16): a^k = -b^k / D, D = 2
};
// eqs. (15)-(16) for the triangle p0, p1, p2 (any orientation; returned counter-clockwise). Throws
// std::invalid_argument for a degenerate triangle.
Triangle triangle_geometry(const V2& p0, const V2& p1, const V2& p2);

// The Delaunay triangles of one primitive cell (two triangles, together the cell area): hex2d (0, a1, a2) and
// (a1, a1 + a2, a2); square2d ne (0, a1, a1 + a2) and (0, a1 + a2, a2), nw (0, a1, a2) and (a1, a1 + a2, a2).
std::array<Triangle, 2> cell_triangles(Lattice lattice, Diagonal diagonal = Diagonal::ne);

// The Delaunay neighbours of disk 1: the contacts first (contact_neighbours: 2, 3, ...), then the Delaunay edges
// that are not contacts (square2d: the chosen diagonal, counter-clockwise from +x), numbered on.
std::vector<V2> delaunay_neighbours(Lattice lattice, Diagonal diagonal = Diagonal::ne);

struct EdgeVectors {
  std::string label;  // "1-j"
  V2 branch;          // l = x_j - x_1 (eq. 59)
  bool contact;       // |l| = 1
  V2 complementary;   // eq. (20): d^{1j} = (1/(D+1)) sum over the triangles containing edge 1-j of (a^1 - a^j)
  V2 dual;            // eq. (49): h_{1j} = S_{1j} n_{1->j}, S the Voronoi edge between 1 and j (0 if they meet at a vertex)
  Q23 dual_length;    // S_{1j}
  Q23 contact_area;   // V_c = l . h / D: the kite between both centres and the Voronoi edge (D = 2)
};
// One entry per Delaunay neighbour of disk 1, in the order of delaunay_neighbours. The triangles containing an edge
// are found among the translates of cell_triangles; the Voronoi edge joins the circumcentres of the two triangles
// on either side of the Delaunay edge.
std::vector<EdgeVectors> edge_vectors(Lattice lattice, Diagonal diagonal = Diagonal::ne);

// Identities over one periodic cell (each edge class once: the neighbours with angle in [0, pi)):
// sum (x_m - x_n) (x) d^{mn} = A I (Bagi, eq. 21 for an affine field); sum l (x) h = A I and sum V_c = A (Satake).
struct CellIdentities {
  M2 bagi_sum_l_outer_d;
  M2 satake_sum_l_outer_h;
  Q23 satake_sum_contact_areas;
  Q23 triangle_area_sum;
};
CellIdentities cell_identities(Lattice lattice, Diagonal diagonal = Diagonal::ne);

// Kruyt & Rothenburg (eqs. 22-23): the polygons of the contact graph (only touching disks joined: hex2d triangles,
// square2d squares), and for each contact 1-j (branch l = x_j - x_1, relative translation u_j - u_1) the vector g
// joining the centres (vertex means) of the two polygons beside it, from the one on the left of l to the one on the
// right, and h_i = -e_ij g_j (h = g turned by +90 degrees, parallel to l), so that eq. (22)
// e_ij = (1/A) sum_c (u_j - u_1)_j h_i holds for affine fields: sum over a cell's contacts of l (x) h = A I.
struct PolygonVectors {
  std::string label;  // "1-j", the contact order of contact_neighbours
  V2 branch;
  std::vector<V2> left, right;  // the polygons' vertices, counter-clockwise from disk 1
  V2 g, h;
};
std::vector<PolygonVectors> kruyt_rothenburg_vectors(Lattice lattice);
// sum over a cell's contacts (each once) of l (x) h: A I for eq. (22) to be exact for affine fields.
M2 kruyt_rothenburg_sum_l_outer_h(Lattice lattice);

// The circumcentre of a triangle (eqs. 44-47 for equal radii: the Voronoi vertex).
V2 circumcentre(const Triangle& t);

}  // namespace grainproof::theory::lattice2d
