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
// Contacts used, periodic: both spheres selected. For the whole periodic system V is the box volume and
// sum_c l_c (x) h_c = V I exactly (the power cells tile the box), so an affine field gives back E.
// Open or walled packing, everything selected, SatakeHull::closed: the power cells are cut by the convex hull
// of the centers (in each cell of the triangulation the quadrilaterals above split it into the signed parts
// R_i of its 4 spheres), and the hull faces f add the boundary term of the divergence theorem that a periodic
// assembly does not have:
//   eps = (1/V) [ sum_c u_c (x) h_c + sum_f sum_{i in f} (int_{f n R_i} (u~ - u_i) dA) (x) n_f ],
// u~ the linear interpolation of the node displacements on f. With it an affine field gives back E. By the
// divergence theorem on the piecewise-constant field u_i on R_i, sum_c u_c (x) h_c = sum_f sum_i u_i (x)
// |f n R_i| n_f exactly, so the bracket is the boundary integral of u~ over the hull:
//   eps = (1/V) sum_f ((u_a + u_b + u_c) / 3) (x) A_f,   V = the hull's volume (the triangulation's cells),
// for any displacement -- the same number as Bagi's eq. (21) over the hull (when the hull faces are split
// alike): on a whole bounded packing the boundary-corrected Satake strain carries no information of its own.
// It is computed in this second form: in the first, the flat cells on the hull have power centers ~1e5 cell
// sizes away, whose huge face pieces cancel and lose up to ~1e-11 relative in double (observed on jittered
// polydisperse packings; quad agrees with the second form to 1e-30). hull_terms() holds (node, A_f / 3).
// SatakeHull::dropped (the default: eq. 56 as Satake wrote it, the thesis' Table 23 wall rows), and every
// other selection (open, walls or periodic): the contacts with both spheres selected and a closed face (not
// on the hull); the identity then holds only up to the selection's boundary faces: eps of an affine field is
// E (sum l (x) h)/V, reported as is (the thesis' center selections).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/strain.hpp"
#include "lib/tessellation/tessellation.hpp"

namespace grainproof::analysis {

// What an open or walled packing's hull does to eq. (56) (see above; no effect on a periodic packing).
enum class SatakeHull {
  dropped,  // the contacts whose power face is open are left out: an affine field gives E (sum l (x) h) / V
  closed    // everything selected: every contact, plus the hull faces' boundary term: an affine field gives E
};

template <class T>
class SatakeSystem {
 public:
  // Throws what tessellation::tessellate and PointSet::validate throw, and std::invalid_argument if the
  // selection leaves no contact.
  explicit SatakeSystem(const core::PointSet<T>& reference, const core::Selection& selection = {},
                        const tessellation::Options& options = {}, SatakeHull hull = SatakeHull::dropped);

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
  // Open/walls with everything selected, SatakeHull::closed: the hull faces as (node v, A_f / 3), the strain
  // being (1/V) sum u_v (x) A_f / 3 (empty otherwise; see above).
  const std::vector<std::pair<tessellation::Node, math::Vec3<T>>>& hull_terms() const { return hull_; }

  // sum over the used contacts of l_c (x) h_c (= V I for the whole periodic system).
  math::Mat3<T> branch_dual_sum() const;
  // eq. (56) over the used contacts.
  tessellation::TessellationStrain<T> strain(const tessellation::Displacement<T>& u) const;

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return tessellation::affine_displacement(frame_, E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const {
    return tessellation::displacement_between(reference_, frame_, current);
  }

 private:
  void add_hull_face(const tessellation::Cell& cell, const std::array<math::Vec3<T>, 4>& x, std::size_t k);

  core::PointSet<T> reference_;
  tessellation::Frame<T> frame_;
  tessellation::Tessellation tess_;
  tessellation::EdgeTable edges_;
  std::vector<char> selected_, used_;
  std::size_t contacts_used_ = 0;
  std::vector<math::Vec3<T>> branch_, h_;
  std::vector<T> volume_c_;
  std::vector<std::pair<tessellation::Node, math::Vec3<T>>> hull_;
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
