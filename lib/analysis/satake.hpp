// Satake's strain (thesis sec. 2.4, eqs. 44-56) over every contact of a snapshot or those of a selection.
//
// Cells: the regular triangulation of the sphere centers with weights r^2 (lib/tessellation: CGAL, exact
// predicates; periodic packings through images), dual of the power diagram -- eq. (44) makes the Dirichlet
// cells of unequal spheres power cells; for equal spheres it is the Delaunay/Voronoi pair. Every edge m -> n
// of the triangulation is a (real or virtual) contact c with
//   l_c = x_n - x_m,
//   h_c = S_c n_c (eq. 49): the area vector of the power face between m and n, oriented along l_c,
//   V_c = l_c . h_c / 3 (eq. 51): the volume of the contact region R_c (two pyramids on the face).
// The face is assembled cell by cell (Satake: "a part of R_c belongs to one of such tetrahedrons"): in a
// cell (i, j, k, l) the part of face i-j is the quadrilateral p_ij, F_ijk, D, F_ijl of the power point on
// the edge, the power centers of the two faces containing the edge, and the cell's power center (eq. 47),
// with signs, so that the pieces of one face add up to its area vector whatever the shape of the cells.
// Strain, in the gradient convention e_ij = du_i/dx_j (the thesis writes eq. 56 as h u, the transpose):
//   eps = (1/V) sum_c u_c (x) h_c,  u_c = u_n - u_m,  V = sum_c V_c over the contacts used.
// Contacts used: both spheres selected and the face closed (not on the convex hull of an open/walled
// packing). For the whole periodic system V is the box volume and sum_c l_c (x) h_c = V I exactly (the power
// cells tile the box), so an affine field gives back E. For a selection the identity holds only up to the
// selection's boundary faces: Satake's eps of an affine field is then E (sum l (x) h)/V, reported as is.
#pragma once

#include <cstddef>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/strain.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::analysis {

template <class T>
class SatakeSystem {
 public:
  // Throws what tessellation::tessellate and PointSet::validate throw, and std::invalid_argument if the
  // selection leaves no contact.
  explicit SatakeSystem(const core::PointSet<T>& reference, const core::Selection& selection = {},
                        const tessellation::Options& options = {});

  const tessellation::Frame<T>& frame() const { return frame_; }
  const tessellation::Tessellation& tessellation() const { return tess_; }
  const tessellation::EdgeTable& edges() const { return edges_; }  // every edge of the triangulation
  const std::vector<char>& sphere_selected() const { return selected_; }
  const std::vector<char>& contact_used() const { return used_; }  // per edge
  std::size_t contacts_used() const { return contacts_used_; }
  const std::vector<math::Vec3<T>>& branch() const { return branch_; }  // l_c per edge
  const std::vector<math::Vec3<T>>& dual_branch() const { return h_; }  // eq. (49) h_c per edge
  const std::vector<T>& contact_volume() const { return volume_c_; }    // eq. (51) V_c per edge
  const T& volume() const { return volume_; }                           // sum of V_c over used contacts
  const T& cell_volume() const { return cell_volume_; }                 // sum of the triangulation's cells

  // sum over the used contacts of l_c (x) h_c (= V I for the whole periodic system).
  math::Mat3<T> branch_dual_sum() const;
  // eq. (56) over the used contacts.
  tessellation::TessellationStrain<T> strain(const tessellation::Displacement<T>& u) const;

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return tessellation::affine_displacement(frame_, E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const {
    return tessellation::displacement_between(reference_, frame_, current);
  }

 private:
  core::PointSet<T> reference_;
  tessellation::Frame<T> frame_;
  tessellation::Tessellation tess_;
  tessellation::EdgeTable edges_;
  std::vector<char> selected_, used_;
  std::size_t contacts_used_ = 0;
  std::vector<math::Vec3<T>> branch_, h_;
  std::vector<T> volume_c_;
  T volume_ = T(0), cell_volume_ = T(0);
};

template <class T>
tessellation::TessellationStrain<T> satake_strain(const core::PointSet<T>& reference, const core::PointSet<T>& current,
                                                  const core::Selection& selection = {}) {
  const SatakeSystem<T> system(reference, selection);
  return system.strain(system.displacement_to(current));
}

extern template class SatakeSystem<double>;
extern template class SatakeSystem<math::quad>;
extern template class SatakeSystem<math::mpfr50>;

}  // namespace grainproof::analysis
