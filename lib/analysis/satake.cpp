// Satake's strain over the contacts of a snapshot (lib/analysis/satake.hpp), instantiated for double, quad
// and mpfr50.
#include "lib/analysis/satake.hpp"

#include <stdexcept>
#include <string>

#include "lib/tessellation/cell_geometry.hpp"
#include "lib/tessellation/power_cell.hpp"
#include "lib/tessellation/selection_mask.hpp"

namespace grainproof::analysis {

template <class T>
SatakeSystem<T>::SatakeSystem(const core::PointSet<T>& reference, const core::Selection& selection, const tessellation::Options& options,
                              SatakeHull hull)
    : reference_(reference), frame_(tessellation::make_frame(reference)) {
  tess_ = tessellation::tessellate(tessellation::combinatorial_input(reference_, frame_), tessellation::Kind::regular, options);
  selected_ = tessellation::selection_mask(reference_, frame_, selection);
  edges_ = tessellation::edge_table(tess_);
  const std::size_t ne = edges_.edges.size();
  h_.assign(ne, math::Vec3<T>{});
  branch_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& edge = edges_.edges[e];
    branch_[e] = frame_.position(tessellation::Node{edge.n, edge.r}) - frame_.x[edge.m];
  }
  tessellation::CascadeSum<T> cell_volume, volume;
  // open/walls, everything selected: the power cells cut by the hull, with the hull faces' boundary term
  const bool hull_closed =
      hull == SatakeHull::closed && reference_.boundary != core::Boundary::periodic && selection.kind == core::Selection::Kind::all;
  for (std::size_t c = 0; c < tess_.cells.size(); ++c) {
    const auto& cell = tess_.cells[c];
    const tessellation::PowerCell<T> pc = tessellation::power_cell(frame_, cell, reference_.radius);  // eqs. (44)-(47)
    const auto& x = pc.x;
    const auto& w = pc.w;
    const auto& D = pc.D;
    const auto& F = pc.F;
    cell_volume.add(tessellation::cell_geometry(x).volume);
    for (std::size_t k = 0; k < 6; ++k) {
      const auto [i, j, a, b] = tessellation::cell_edges[k];
      const math::Vec3<T> p = tessellation::power_point(x[i], x[j], w[i], w[j]);
      // The part of face i-j in this cell: quadrilateral p, F_ija (opposite b), D, F_ijb (opposite a),
      // its area vector (1/2)[(F_ija - p) x (D - p) + (D - p) x (F_ijb - p)], along x_j - x_i for a
      // positively oriented (i, j, a, b).
      const math::Vec3<T> dp = D - p;
      math::Vec3<T> piece = (math::cross(F[b] - p, dp) + math::cross(dp, F[a] - p)) / T(2);
      if (edges_.cell_edge_sign[c][k] < 0) piece = -piece;
      h_[edges_.cell_edge[c][k]] += piece;
    }
    if (hull_closed && !tess_.hull_faces.empty() && tess_.hull_faces[c] != 0)
      for (std::size_t k = 0; k < 4; ++k)
        if (tess_.hull_faces[c] & (1u << k)) add_hull_face(cell, x, k);
  }
  used_.assign(ne, 0);
  volume_c_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    volume_c_[e] = math::dot(branch_[e], h_[e]) / T(3);  // eq. (51)
    const auto& edge = edges_.edges[e];
    used_[e] = hull_closed || (selected_[edge.m] && selected_[edge.n] && !edges_.on_hull[e]);
    if (used_[e]) {
      ++contacts_used_;
      volume.add(volume_c_[e]);
    }
  }
  cell_volume_ = cell_volume.value();
  volume_ = hull_.empty() ? volume.value() : cell_volume_;  // closed hull: sum V_c = the hull's volume exactly
  if (contacts_used_ == 0)
    throw std::invalid_argument(
        "satake: the selection leaves no contact (a contact is used when both its spheres are selected and its "
        "power face is closed)");
}

// eq. (56) on a bounded packing with the hull's boundary term (satake.hpp): hull face k of a cell, as
// (node, A_f / 3) for its 3 nodes, A_f its outward area vector.
template <class T>
void SatakeSystem<T>::add_hull_face(const tessellation::Cell& cell, const std::array<math::Vec3<T>, 4>& x, std::size_t k) {
  const std::size_t a = (k + 1) % 4, b = (k + 2) % 4, c = (k + 3) % 4;
  math::Vec3<T> A = math::cross(x[b] - x[a], x[c] - x[a]) / T(2);
  if (math::dot(A, x[k] - x[a]) > T(0)) A = -A;  // outward: away from node k
  for (const std::size_t v : {a, b, c}) hull_.push_back({cell[v], A / T(3)});
}

template <class T>
math::Mat3<T> SatakeSystem<T>::branch_dual_sum() const {
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < h_.size(); ++e)
    if (used_[e]) s.add(math::outer(branch_[e], h_[e]));
  if (!hull_.empty()) {  // closed hull: the boundary integral of the positions, V I (sum_f A_f = 0: any origin)
    tessellation::CascadeSum<math::Mat3<T>> b;
    for (const auto& [node, a3] : hull_) b.add(math::outer(frame_.position(node), a3));
    return b.value();
  }
  return s.value();
}

template <class T>
tessellation::TessellationStrain<T> SatakeSystem<T>::strain(const tessellation::Displacement<T>& u) const {
  if (u.u.size() != frame_.x.size())
    throw std::invalid_argument("satake: " + std::to_string(u.u.size()) + " displacements for " + std::to_string(frame_.x.size()) +
                                " spheres");
  tessellation::CascadeSum<math::Mat3<T>> s;
  if (!hull_.empty()) {  // closed hull: eq. (56) with its boundary term, as the boundary integral (satake.hpp)
    for (const auto& [node, a3] : hull_) s.add(math::outer(u.of(frame_, node), a3));
    return tessellation::make_strain(s.value(), volume_, contacts_used_);
  }
  for (std::size_t e = 0; e < h_.size(); ++e) {
    if (!used_[e]) continue;
    const auto& edge = edges_.edges[e];
    const math::Vec3<T> uc = u.of(frame_, tessellation::Node{edge.n, edge.r}) - u.u[edge.m];
    s.add(math::outer(uc, h_[e]));  // eq. (56), gradient convention
  }
  return tessellation::make_strain(s.value(), volume_, contacts_used_);
}

template class SatakeSystem<double>;
template class SatakeSystem<math::quad>;
template class SatakeSystem<math::mpfr50>;

}  // namespace grainproof::analysis
