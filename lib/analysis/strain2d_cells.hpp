// The tessellation-based strain definitions in 2D (disks in the x-y plane), on planar point sets (planar.hpp).
//
// Bagi in 2D (thesis sec. 2.2.1, eqs. 12-21 with D = 2; Fig. 5): the space cells are the Delaunay triangles
// of the disk centers (lib/tessellation/tessellation2d.hpp: CGAL, exact predicates; periodic through images,
// each triangle once). Per triangle the side vectors b^k (eq. 15) and a^k = -b^k / 2 (eq. 16); per edge m -> n
// the complementary vector (eq. 20, D + 1 = 3)
//   d = (1/3) sum_t (a^n(t) - a^m(t)),
// and the gradient (eq. 21) e_ij = (1/A) sum_edges Delta u_i d_j, A the area of the triangles used. Cambou &
// Dedecker's triangles (eqs. 27-29) are the same construction (the thesis: "basically the same").
//
// Satake in 2D (sec. 2.4, eqs. 44-56 in their 2D form): the regular triangulation with weights r^2 (the dual
// of the power diagram, eq. 44). Per triangle the Dirichlet (power) center D (eq. 48); per edge c = m -> n
// the dual branch vector h_c = s_c n_c (eq. 50), the side of the power diagram between m and n, along l_c,
// assembled triangle by triangle: the triangle (i, j, k) holds the part of that side from the edge to D.
// Each part is written as rotate_cw(D - mid_ij), mid_ij the midpoint of the edge: for an edge between two
// used triangles the midpoints cancel and h_c = rotate_cw(D_left - D_right) is Satake's side exactly. For an
// edge on the boundary of the used triangles (the convex hull of an open or walled packing, the edge of a
// selection) the power diagram's side is clipped where it crosses the edge, at the power point p_ij, and
// Satake's h_c = rotate_cw(D - p_ij); we add the closing piece rotate_cw(p_ij - mid_ij) (normal to l, zero
// for equal radii) so that sum_c l_c (x) h_c = A I holds exactly for any set of triangles (the divergence
// theorem over the region, whose boundary is the polygon through the boundary disks' centers, as for every
// equivalent continuum in 2D, sec. 2.5). A_c = l_c . h_c / 2 (eq. 52) is unchanged by the closing piece (it is
// normal to l_c): the area of the triangles (m, n, D) of the contact, and sum_c A_c = A.
// Strain (eq. 56 in the gradient convention e_ij = du_i/dx_j): e = (1/A) sum_c u_c (x) h_c, u_c = u_n - u_m.
//
// Selection (both): the triangles whose 3 disks are selected; their edges; A their area. For the whole
// periodic system A is the box area. Since sum_edges l (x) d = sum_c l (x) h = A I for any set of triangles,
// u = E x gives back E for every boundary and selection.
#pragma once

#include <cstddef>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/strain.hpp"
#include "lib/tessellation/tessellation2d.hpp"

namespace grainproof::analysis {

// The triangles of a planar point set, the selection, and the edges of the used triangles (shared by Bagi
// and Satake in 2D).
template <class T>
class Triangles2d {
 public:
  // Throws what tessellate2d and PointSet::validate throw, std::invalid_argument if `reference` is not
  // 2D (dimension != 2) or if the selection leaves no triangle.
  Triangles2d(const core::PointSet<T>& reference, const core::Selection& selection, tessellation::Kind kind, const char* name);

  const core::PointSet<T>& reference() const { return reference_; }
  const tessellation::Frame<T>& frame() const { return frame_; }
  const tessellation::Tessellation2d& tessellation() const { return tess_; }
  const tessellation::EdgeTable2d& edges() const { return edges_; }  // the edges of the used triangles
  const std::vector<char>& sphere_selected() const { return selected_; }
  const std::vector<char>& triangle_used() const { return used_; }
  std::size_t triangles_used() const { return triangles_used_; }
  const std::vector<math::Vec3<T>>& branch() const { return branch_; }  // l per edge
  std::array<math::Vec3<T>, 3> nodes(const tessellation::Triangle& t) const {
    return {frame_.position(t[0]), frame_.position(t[1]), frame_.position(t[2])};
  }

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return tessellation::affine_displacement(frame_, E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const {
    return tessellation::displacement_between(reference_, frame_, current);
  }
  // sum over the used edges of Delta u (x) v_e, with the given per-edge vectors, divided by `area`.
  tessellation::TessellationStrain<T> edge_strain(const tessellation::Displacement<T>& u, const std::vector<math::Vec3<T>>& v,
                                                  const T& area, const char* name) const;

 private:
  core::PointSet<T> reference_;
  tessellation::Frame<T> frame_;
  tessellation::Tessellation2d tess_;
  tessellation::EdgeTable2d edges_;
  std::vector<char> selected_, used_;
  std::size_t triangles_used_ = 0;
  std::vector<math::Vec3<T>> branch_;
};

template <class T>
class Bagi2dSystem {
 public:
  explicit Bagi2dSystem(const core::PointSet<T>& reference, const core::Selection& selection = {});

  const Triangles2d<T>& triangles() const { return tri_; }
  const std::vector<math::Vec3<T>>& complementary() const { return d_; }  // eq. (20) per edge
  const T& area() const { return area_; }                                 // sum of the used triangles' areas

  math::Mat3<T> edge_identity() const;                                                       // sum_edges l (x) d = A I
  tessellation::TessellationStrain<T> strain(const tessellation::Displacement<T>& u) const;  // eq. (21)
  // eq. (14) triangle by triangle, sum_L sum_k u^k (x) a^k / sum_L A^L: the same number by another route.
  tessellation::TessellationStrain<T> strain_cellwise(const tessellation::Displacement<T>& u) const;

 private:
  Triangles2d<T> tri_;
  std::vector<math::Vec3<T>> d_;
  T area_ = T(0);
};

template <class T>
class Satake2dSystem {
 public:
  explicit Satake2dSystem(const core::PointSet<T>& reference, const core::Selection& selection = {});

  const Triangles2d<T>& triangles() const { return tri_; }
  const std::vector<math::Vec3<T>>& dual_branch() const { return h_; }  // eq. (50) h_c per edge (with the closing piece)
  const std::vector<T>& contact_area() const { return area_c_; }        // eq. (52) A_c per edge
  const T& area() const { return area_; }                               // sum of A_c

  math::Mat3<T> branch_dual_sum() const;                                                     // sum_c l_c (x) h_c = A I
  tessellation::TessellationStrain<T> strain(const tessellation::Displacement<T>& u) const;  // eq. (56)

 private:
  Triangles2d<T> tri_;
  std::vector<math::Vec3<T>> h_;
  std::vector<T> area_c_;
  T area_ = T(0);
};

extern template class Triangles2d<double>;
extern template class Triangles2d<math::quad>;
extern template class Triangles2d<math::mpfr50>;
extern template class Bagi2dSystem<double>;
extern template class Bagi2dSystem<math::quad>;
extern template class Bagi2dSystem<math::mpfr50>;
extern template class Satake2dSystem<double>;
extern template class Satake2dSystem<math::quad>;
extern template class Satake2dSystem<math::mpfr50>;

}  // namespace grainproof::analysis
