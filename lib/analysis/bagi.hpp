// Bagi's strain (thesis sec. 2.2.1, eqs. 12-21) over every space cell of a snapshot or those of a selection.
//
// Space cells: the Delaunay tetrahedra of the sphere centers (lib/tessellation/tessellation.hpp: CGAL,
// exact predicates; periodic packings through images, each cell once). Geometry in the point set's scalar
// type: b and a vectors of every cell (eqs. 15-16), the complementary area vector of every edge (eq. 20),
// and the displacement gradient (eq. 21)
//   e_ij = (1/V) sum_edges Delta u_i d_j,   V = sum of the volumes of the cells used.
// Orientation: an edge runs from sphere m to sphere n (tessellation::Edge), l = x_n - x_m,
// Delta u = u_n - u_m, and d = (1/4) sum_t (a^n(t) - a^m(t)): the thesis' d^{nm} of eq. (20) (naming the
// pair n, m), so that l (x) d and Delta u (x) d are the thesis' products term by term.
// Selection: the cells whose 4 spheres are all selected; their edges; V = the volume of those cells. For a
// closed (periodic) system with everything selected V is the box volume. For any set of cells
// sum_edges l (x) d = V I holds exactly (each cell contributes V^L I, eq. 19 with u = x), so an affine
// field u = E x gives back E for every selection, boundary, and every split of degenerate holes.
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
class BagiSystem {
 public:
  // Tessellates the reference snapshot (throws what tessellation::tessellate and PointSet::validate throw,
  // and std::invalid_argument if the selection leaves no cell).
  explicit BagiSystem(const core::PointSet<T>& reference, const core::Selection& selection = {}, const tessellation::Options& options = {});

  const tessellation::Frame<T>& frame() const { return frame_; }
  const tessellation::Tessellation& tessellation() const { return tess_; }
  const tessellation::EdgeTable& edges() const { return edges_; }  // the edges of the used cells
  const std::vector<char>& sphere_selected() const { return selected_; }
  const std::vector<char>& cell_used() const { return cell_used_; }
  std::size_t cells_used() const { return cells_used_; }
  const std::vector<math::Vec3<T>>& branch() const { return branch_; }         // l per edge
  const std::vector<math::Vec3<T>>& complementary_area() const { return d_; }  // eq. (20) per edge
  const T& volume() const { return volume_; }                                  // sum of used cell volumes

  // sum over the edges of l (x) d: V I for any set of cells.
  math::Mat3<T> edge_identity() const;
  // eq. (21) from the complementary area vectors.
  tessellation::TessellationStrain<T> strain(const tessellation::Displacement<T>& u) const;
  // eq. (14) cell by cell, sum_L sum_k u^k (x) a^k / sum_L V^L: the same number by another route (a check).
  tessellation::TessellationStrain<T> strain_cellwise(const tessellation::Displacement<T>& u) const;

  tessellation::Displacement<T> affine(const math::Mat3<T>& E) const { return tessellation::affine_displacement(frame_, E); }
  tessellation::Displacement<T> displacement_to(const core::PointSet<T>& current) const {
    return tessellation::displacement_between(reference_, frame_, current);
  }

 private:
  std::array<math::Vec3<T>, 4> nodes(const tessellation::Cell& c) const;

  core::PointSet<T> reference_;
  tessellation::Frame<T> frame_;
  tessellation::Tessellation tess_;
  tessellation::EdgeTable edges_;
  std::vector<char> selected_, cell_used_;
  std::size_t cells_used_ = 0;
  std::vector<math::Vec3<T>> branch_, d_;
  T volume_ = T(0);
};

// Tessellate `reference`, take the displacements to `current` (lib/tessellation/frame.hpp), eq. (21).
template <class T>
tessellation::TessellationStrain<T> bagi_strain(const core::PointSet<T>& reference, const core::PointSet<T>& current,
                                                const core::Selection& selection = {}) {
  const BagiSystem<T> system(reference, selection);
  return system.strain(system.displacement_to(current));
}

extern template class BagiSystem<double>;
extern template class BagiSystem<math::quad>;
extern template class BagiSystem<math::mpfr50>;

}  // namespace grainproof::analysis
