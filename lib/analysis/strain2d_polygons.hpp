// The 2D strain definitions on polygons (disks in the x-y plane, planar point sets, planar.hpp): Kruyt &
// Rothenburg (thesis sec. 2.2.2, eqs. 22-23), Kuhn (sec. 2.2.3, eqs. 24-26) on the faces of the contact graph,
// and Cambou & Dedecker (sec. 2.2.4, eqs. 27-29) on the Delaunay triangles. Gradient convention e_ij = du_i/dx_j
// (the thesis writes eq. 22 as Delta u_j h_i: the transpose), results 3x3 with the third row and column zero.
//
// The cells. Kruyt & Rothenburg's polygons and Kuhn's void cells are the same: the bounded faces of the graph
// of contacting disks in the reference snapshot (contacts as analysis::find_contacts: overlapping or touching),
// lib/tessellation/contact_faces2d.hpp. As both papers: rattlers (fewer than 2 contacts) and, repeatedly, the
// disks left with fewer than 2 (dangling chains) are non-participating, so are clusters apart from the largest
// network; their displacements do not enter and the area they sit in belongs to the void cell around them. A
// bridge between two cycles lies in one face, walked both ways (its two passes cancel). Boundary: open or walled
// packings use the bounded faces only, the region bounded by the lines through the boundary disks' centers
// (eq. 58; wall contacts are not edges); the outer face is no cell. Periodic: the faces on the torus through the
// periodic images, each once, tiling the box (their areas add up to the box's). Selection: a cell is used when
// all its disks are selected; A is the area of the used cells.
//
// Kruyt & Rothenburg (eqs. 22-23): per contact c = m -> n (branch l = x_n - x_m, Delta u = u_n - u_m) the vector
// g from the center of the polygon on the right of l to the center of the one on its left (centers: vertex
// means, as theory/lattice2d), and h = rot(g) = -e g (eq. 23, turned clockwise here: parallel to l);
// for a contact on the boundary of the used cells g runs from the middle of the branch to the polygon's center.
// e = (1/A) sum_c Delta u (x) h (eq. 22). Assembled cell by cell: the step k of a counter-clockwise cell
// (vertices x_k -> x_{k+1}, midpoint mid_k) holds h_k = rot_cw(P - mid_k), P the cell's center, so that
//   sum_k (u_{k+1} - u_k) (x) rot_cw(P - mid_k) = sum_k (u_k + u_{k+1})/2 (x) rot_cw(x_{k+1} - x_k)
//   = the boundary integral of u (x) n over the cell with u linear along each edge (summation by parts; the
// choice of P drops out since sum_k Delta u_k = 0), and A I for u = x. Hence e is exact for affine fields on any
// set of cells, and on triangles it is 2D Bagi (eq. 21), whose complementary vector d is the same sum.
//
// Kuhn (eqs. 24-26): per void cell i with m edges, vertices x_j counter-clockwise, edge j from x_j to x_{j+1},
// u^j = u_{j+1} - u_j (eq. 25's relative velocity of the two disks of edge j, here displacement), b^j =
// rot_cw(x_{j+1} - x_j) (the outward normal times the edge length),
//   L^i = 1/(6 A^i) sum_{j1, j2} Q^m_{j1 j2} u^{j1} (x) b^{j2}                                (eq. 25)
// with Q^m derived from Kuhn's assumption (velocity linear along each edge): L^i A^i = sum_k ubar_k (x) b^k,
// ubar_k = (u_k + u_{k+1})/2, and u_k - mean(u) = (1/m) sum_j ((j - k) mod m) u^j, so
//   6 (1/(2m)) [((j - k) mod m) + ((j - k - 1) mod m)]  is one Q; adding c 1^T or 1 c^T changes nothing
// (sum_j u^j = 0 = sum_k b^k); the one circulant antisymmetric choice (unique) is
//   Q^m_{j1 j2} = 3 (2 delta - m) / m,  delta = (j1 - j2) mod m in 1..m-1,  Q^m_jj = 0     (eq. 26 for m = 3)
// (kuhn_q). eq. (24): L = (1/A) sum_i A^i L^i. Per cell this is the same boundary integral as Kruyt &
// Rothenburg's, so the two agree cell by cell to round-off (two routes: per-contact vectors h, per-cell Q^m).
//
// Cambou & Dedecker (eqs. 27-29): per Delaunay triangle e (tessellation2d, as Bagi in 2D) the displacement
// linear in x, u = a^e x + u0 (eq. 28), a^e = [u1 - u0, u2 - u0] [x1 - x0, x2 - x0]^-1; epsilon^e and omega^e its
// symmetric and antisymmetric parts (eq. 29); the mean of eq. (27) is the area-weighted one, a = sum A^e a^e /
// sum A^e (so that an affine field gives itself and the mean is the continuum's; the thesis: "basically the
// same" as 2D Bagi: sum_e A^e a^e = the boundary integral = Bagi's sum, tested).
//
// Rigid rotation: u = (R - I) x gives R - I from every definition (each is exact for affine fields; the
// symmetric part, (cos theta - 1) I, is not zero: these are small-strain measures); disk spins never enter.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/planar.hpp"
#include "lib/analysis/strain2d_cells.hpp"
#include "lib/core/point_set.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/contact_faces2d.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/strain.hpp"

namespace grainproof::analysis {

// eq. (26) Kuhn's Q^m (any m >= 3), row-major m x m: Q_{j1 j2} = 3 (2 delta - m) / m, delta = (j1 - j2) mod m.
template <class T>
std::vector<T> kuhn_q(std::size_t m) {
  if (m < 3) throw std::invalid_argument("kuhn Q^m: m = " + std::to_string(m) + " (a void cell has at least 3 edges)");
  std::vector<T> q(m * m, T(0));
  for (std::size_t j1 = 0; j1 < m; ++j1)
    for (std::size_t j2 = 0; j2 < m; ++j2) {
      const std::size_t delta = (j1 + m - j2) % m;
      if (delta != 0) q[j1 * m + j2] = T(3) * (T(int(2 * delta)) - T(int(m))) / T(int(m));
    }
  return q;
}

template <class T>
struct CellGradient {
  math::Mat3<T> gradient;  // e_ij = du_i / dx_j, third row and column zero
  T area;                  // the cell's area (shoelace, positive for a counter-clockwise cell)
};

// Twice the signed area of the closed polygon x (shoelace about x[0]).
template <class T>
T twice_polygon_area(const std::vector<math::Vec3<T>>& x) {
  T s(0);
  for (std::size_t k = 1; k + 1 < x.size(); ++k) s += cross_z(x[k] - x[0], x[k + 1] - x[0]);
  return s;
}

// eq. (25)'s vectors of one void cell (vertices x counter-clockwise): b^j = rot_cw(x_{j+1} - x_j), the outward
// normal of edge j times its length (Kuhn's Fig. 8).
template <class T>
std::vector<math::Vec3<T>> kuhn_edge_vectors(const std::vector<math::Vec3<T>>& x) {
  const std::size_t m = x.size();
  std::vector<math::Vec3<T>> b(m);
  for (std::size_t j = 0; j < m; ++j) b[j] = rotate_cw(math::Vec3<T>(x[(j + 1) % m] - x[j]));
  return b;
}

// eq. (25)'s relative displacements of one void cell: u^j = u_{j+1} - u_j (x-y components) along edge j.
template <class T>
std::vector<math::Vec3<T>> kuhn_relative_displacements(const std::vector<math::Vec3<T>>& u) {
  const std::size_t m = u.size();
  std::vector<math::Vec3<T>> du(m);
  for (std::size_t j = 0; j < m; ++j) {
    du[j] = u[(j + 1) % m] - u[j];
    du[j][2] = T(0);
  }
  return du;
}

// eq. (25) one void cell: vertices x (counter-clockwise, m >= 3) and their displacements u.
template <class T>
CellGradient<T> kuhn_cell_gradient(const std::vector<math::Vec3<T>>& x, const std::vector<math::Vec3<T>>& u) {
  const std::size_t m = x.size();
  if (u.size() != m || m < 3)
    throw std::invalid_argument("kuhn (2D): a void cell of " + std::to_string(m) + " vertices and " + std::to_string(u.size()) +
                                " displacements (needs m >= 3 of each)");
  const auto Q = kuhn_q<T>(m);
  const auto du = kuhn_relative_displacements(u);
  const auto b = kuhn_edge_vectors(x);
  CellGradient<T> c;
  c.area = twice_polygon_area(x) / T(2);
  math::Mat3<T> s;
  for (std::size_t j1 = 0; j1 < m; ++j1)
    for (std::size_t j2 = 0; j2 < m; ++j2)
      if (Q[j1 * m + j2] != T(0)) s += math::outer(du[j1], b[j2]) * Q[j1 * m + j2];
  c.gradient = s * (T(1) / (T(6) * c.area));
  return c;
}

// eqs. (28)-(29) one Delaunay triangle (Cambou & Dedecker): nodes x (counter-clockwise) and their displacements d;
// a^e [x1 - x0, x2 - x0] = [u1 - u0, u2 - u0], solved by Cramer's rule on the 2x2 block; area = the triangle's.
template <class T>
CellGradient<T> cambou_dedecker_triangle_gradient(const std::array<math::Vec3<T>, 3>& x, const std::array<math::Vec3<T>, 3>& d) {
  const math::Vec3<T> p = x[1] - x[0], q = x[2] - x[0], dp = d[1] - d[0], dq = d[2] - d[0];
  const T det = cross_z(p, q);  // twice the area (counter-clockwise)
  CellGradient<T> c;
  for (std::size_t i = 0; i < 2; ++i) {
    c.gradient(i, 0) = (dp[i] * q[1] - dq[i] * p[1]) / det;
    c.gradient(i, 1) = (dq[i] * p[0] - dp[i] * q[0]) / det;
  }
  c.area = det / T(2);
  return c;
}

// eq. (23) one polygon's share of Kruyt & Rothenburg's h per step k (x_k -> x_{k+1}): rot_cw(P - mid_k), P the
// vertex mean (the polygon's center).
// eq. (23)'s polygon center P (the vertex mean, as theory/lattice2d), relative to x[0]: P - x[0].
template <class T>
math::Vec3<T> polygon_center_offset(const std::vector<math::Vec3<T>>& x) {
  math::Vec3<T> P;
  for (const auto& p : x) P += p - x[0];
  return P / T(int(x.size()));
}

template <class T>
std::vector<math::Vec3<T>> kruyt_rothenburg_pieces(const std::vector<math::Vec3<T>>& x) {
  const std::size_t m = x.size();
  const math::Vec3<T> P = polygon_center_offset(x);
  std::vector<math::Vec3<T>> h(m);
  for (std::size_t k = 0; k < m; ++k) h[k] = rotate_cw(math::Vec3<T>(P - ((x[k] - x[0]) + (x[(k + 1) % m] - x[0])) / T(2)));
  return h;
}

// The displacements of `nodes` (periodic images included), x-y components only: what enters eqs. (22)-(29).
template <class T>
std::vector<math::Vec3<T>> planar_node_displacements(const tessellation::Frame<T>& frame, const tessellation::Displacement<T>& u,
                                                     const std::vector<tessellation::Node>& nodes) {
  std::vector<math::Vec3<T>> d;
  d.reserve(nodes.size());
  for (const auto& v : nodes) {
    math::Vec3<T> x = u.of(frame, v);
    x[2] = T(0);  // planar: only the x-y components enter
    d.push_back(x);
  }
  return d;
}

// One cell of a definition: its disks (Nodes, counter-clockwise), area and gradient.
template <class T>
struct PolygonCell {
  std::vector<tessellation::Node> vertices;
  T area;
  math::Mat3<T> gradient;
};

template <class T>
struct PolygonStrain {
  tessellation::TessellationStrain<T> strain;
  std::vector<PolygonCell<T>> cells;  // the used cells: sum area * gradient / sum area = strain.gradient
};

// The faces of the reference contact graph (contact_faces2d.hpp) with their geometry in T and the selection.
template <class T>
class ContactPolygons2d {
 public:
  // Throws std::invalid_argument if `reference` is not planar 2D, what contact_faces2d throws, or if the
  // selection leaves no cell.
  ContactPolygons2d(const core::PointSet<T>& reference, const core::Selection& selection, const char* name);

  const core::PointSet<T>& reference() const { return reference_; }
  const tessellation::Frame<T>& frame() const { return frame_; }
  const std::vector<tessellation::Edge>& edges() const { return edges_; }  // the contacts
  const tessellation::ContactFaces2d& faces() const { return faces_; }
  const std::vector<char>& face_used() const { return used_; }
  const std::vector<T>& face_area() const { return face_area_; }
  const T& area() const { return area_; }  // of the used faces
  std::size_t faces_used() const { return faces_used_; }
  std::vector<math::Vec3<T>> vertices(const tessellation::ContactFace& f) const;

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return tessellation::affine_displacement(frame_, E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const {
    return tessellation::displacement_between(reference_, frame_, current);
  }

 private:
  core::PointSet<T> reference_;
  tessellation::Frame<T> frame_;
  std::vector<tessellation::Edge> edges_;
  tessellation::ContactFaces2d faces_;
  std::vector<char> used_;
  std::vector<T> face_area_;
  T area_ = T(0);
  std::size_t faces_used_ = 0;
};

// eq. (23) h per contact (edges() order; zero for a contact outside the used cells).
template <class T>
std::vector<math::Vec3<T>> kruyt_rothenburg_vectors(const ContactPolygons2d<T>& p);
// eq. (22) with the per-polygon gradients; n_used = the contacts that entered.
template <class T>
PolygonStrain<T> kruyt_rothenburg_strain(const ContactPolygons2d<T>& p, const tessellation::Displacement<T>& u);
// eqs. (24)-(25); n_used = the void cells.
template <class T>
PolygonStrain<T> kuhn_strain(const ContactPolygons2d<T>& p, const tessellation::Displacement<T>& u);
// eqs. (27)-(29) over the used Delaunay triangles of `t` (Kind::delaunay); n_used = the triangles.
template <class T>
PolygonStrain<T> cambou_dedecker_strain(const Triangles2d<T>& t, const tessellation::Displacement<T>& u);

extern template class ContactPolygons2d<double>;
extern template class ContactPolygons2d<math::quad>;
extern template class ContactPolygons2d<math::mpfr50>;

}  // namespace grainproof::analysis
