// Bagi's strain over the space cells of a snapshot (lib/analysis/bagi.hpp), instantiated for double, quad
// and mpfr50.
#include "lib/analysis/bagi.hpp"

#include <stdexcept>
#include <string>

#include "lib/tessellation/cell_geometry.hpp"
#include "lib/tessellation/selection_mask.hpp"

namespace grainproof::analysis {

template <class T>
std::array<math::Vec3<T>, 4> BagiSystem<T>::nodes(const tessellation::Cell& c) const {
  return {frame_.position(c[0]), frame_.position(c[1]), frame_.position(c[2]), frame_.position(c[3])};
}

template <class T>
BagiSystem<T>::BagiSystem(const core::PointSet<T>& reference, const core::Selection& selection, const tessellation::Options& options)
    : reference_(reference), frame_(tessellation::make_frame(reference)) {
  tess_ = tessellation::tessellate(tessellation::combinatorial_input(reference_, frame_), tessellation::Kind::delaunay, options);
  selected_ = tessellation::selection_mask(reference_, frame_, selection);
  cell_used_.assign(tess_.cells.size(), 0);
  for (std::size_t c = 0; c < tess_.cells.size(); ++c) {
    bool all = true;
    for (const auto& n : tess_.cells[c]) all = all && selected_[n.sphere];
    cell_used_[c] = all;
    cells_used_ += all;
  }
  if (cells_used_ == 0)
    throw std::invalid_argument("bagi: the selection leaves no space cell (a cell is used when its 4 spheres are selected)");
  edges_ = tessellation::edge_table(tess_, cell_used_);
  const std::size_t ne = edges_.edges.size();
  d_.assign(ne, math::Vec3<T>{});
  branch_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& edge = edges_.edges[e];
    branch_[e] = frame_.position(tessellation::Node{edge.n, edge.r}) - frame_.x[edge.m];
  }
  tessellation::CascadeSum<T> volume;
  for (std::size_t c = 0; c < tess_.cells.size(); ++c) {
    if (!cell_used_[c]) continue;
    const auto g = tessellation::cell_geometry(nodes(tess_.cells[c]));
    volume.add(g.volume);
    for (std::size_t k = 0; k < 6; ++k) {
      const int i = tessellation::cell_edges[k][0], j = tessellation::cell_edges[k][1];
      // eq. (20): d^{ji} += (a^j - a^i) / 4 with eq. (16) a = -b/3, i.e. (b^i - b^j) / 12.
      math::Vec3<T> term = (g.b[i] - g.b[j]) / T(12);
      if (edges_.cell_edge_sign[c][k] < 0) term = -term;
      d_[edges_.cell_edge[c][k]] += term;
    }
  }
  volume_ = volume.value();
}

template <class T>
math::Mat3<T> BagiSystem<T>::edge_identity() const {
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < d_.size(); ++e) s.add(math::outer(branch_[e], d_[e]));
  return s.value();
}

template <class T>
tessellation::TessellationStrain<T> BagiSystem<T>::strain(const tessellation::Displacement<T>& u) const {
  if (u.u.size() != frame_.x.size())
    throw std::invalid_argument("bagi: " + std::to_string(u.u.size()) + " displacements for " + std::to_string(frame_.x.size()) +
                                " spheres");
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < d_.size(); ++e) {
    const auto& edge = edges_.edges[e];
    const math::Vec3<T> du = u.of(frame_, tessellation::Node{edge.n, edge.r}) - u.u[edge.m];
    s.add(math::outer(du, d_[e]));  // eq. (21)
  }
  return tessellation::make_strain(s.value(), volume_, d_.size());
}

template <class T>
tessellation::TessellationStrain<T> BagiSystem<T>::strain_cellwise(const tessellation::Displacement<T>& u) const {
  tessellation::CascadeSum<math::Mat3<T>> s;
  tessellation::CascadeSum<T> volume;
  for (std::size_t c = 0; c < tess_.cells.size(); ++c) {
    if (!cell_used_[c]) continue;
    const auto& cell = tess_.cells[c];
    const auto g = tessellation::cell_geometry(nodes(cell));
    volume.add(g.volume);
    const math::Vec3<T> u0 = u.of(frame_, cell[0]);
    // eq. (17) with u^0 = u of node 0: sum_k (u^k - u^0) (x) a^k, a^k = -b^k / 3 (eq. 16).
    math::Mat3<T> cs;
    for (std::size_t k = 1; k < 4; ++k) cs += math::outer(u.of(frame_, cell[k]) - u0, g.b[k]);
    s.add(cs);
  }
  return tessellation::make_strain(s.value() * (T(-1) / T(3)), volume.value(), d_.size());
}

template class BagiSystem<double>;
template class BagiSystem<math::quad>;
template class BagiSystem<math::mpfr50>;

}  // namespace grainproof::analysis
