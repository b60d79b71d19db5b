// Bagi's and Satake's strains in 2D (lib/analysis/strain2d_cells.hpp), instantiated for double, quad and mpfr50.
#include "lib/analysis/strain2d_cells.hpp"

#include <stdexcept>
#include <string>

#include "lib/analysis/planar.hpp"
#include "lib/tessellation/selection_mask.hpp"
#include "lib/tessellation/triangle_geometry.hpp"

namespace grainproof::analysis {

namespace {

template <class T>
tessellation::Input2d input_2d(const core::PointSet<T>& ps, const tessellation::Frame<T>& f) {
  tessellation::Input2d in;
  in.boundary = ps.boundary;
  in.position.resize(f.x.size());
  in.radius.resize(f.x.size());
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    for (std::size_t a = 0; a < 2; ++a) in.position[i][a] = static_cast<double>(f.x[i][a] - f.low[a]);
    in.radius[i] = static_cast<double>(ps.radius[i]);
  }
  if (ps.boundary == core::Boundary::periodic)
    for (std::size_t a = 0; a < 2; ++a) in.box_length[a] = static_cast<double>(ps.box_length[a]);
  return in;
}

}  // namespace

template <class T>
Triangles2d<T>::Triangles2d(const core::PointSet<T>& reference, const core::Selection& selection, tessellation::Kind kind, const char* name)
    : reference_(reference) {
  if (reference.dimension != 2)
    throw std::invalid_argument(std::string(name) + " (2D): the point set has dimension " + std::to_string(reference.dimension) +
                                " (needs 2: disks in the x-y plane)");
  for (const auto& x : reference.position)
    if (x[2] != T(0)) throw std::invalid_argument(std::string(name) + " (2D): a position has z != 0 (take the planar copy, planar.hpp)");
  frame_ = tessellation::make_frame(reference_);
  tess_ = tessellation::tessellate2d(input_2d(reference_, frame_), kind);
  selected_ = tessellation::selection_mask(reference_, frame_, planar_selection(selection));
  used_.assign(tess_.triangles.size(), 0);
  for (std::size_t c = 0; c < tess_.triangles.size(); ++c) {
    const auto& t = tess_.triangles[c];
    used_[c] = selected_[t[0].sphere] && selected_[t[1].sphere] && selected_[t[2].sphere];
    triangles_used_ += used_[c];
  }
  if (triangles_used_ == 0)
    throw std::invalid_argument(std::string(name) +
                                " (2D): the selection leaves no triangle (a triangle is used when its 3 disks are selected)");
  edges_ = tessellation::edge_table2d(tess_, used_);
  branch_.resize(edges_.edges.size());
  for (std::size_t e = 0; e < edges_.edges.size(); ++e) {
    const auto& edge = edges_.edges[e];
    branch_[e] = frame_.position(tessellation::Node{edge.n, edge.r}) - frame_.x[edge.m];
  }
}

template <class T>
tessellation::TessellationStrain<T> Triangles2d<T>::edge_strain(const tessellation::Displacement<T>& u, const std::vector<math::Vec3<T>>& v,
                                                                const T& area, const char* name) const {
  if (u.u.size() != frame_.x.size())
    throw std::invalid_argument(std::string(name) + " (2D): " + std::to_string(u.u.size()) + " displacements for " +
                                std::to_string(frame_.x.size()) + " disks");
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < v.size(); ++e) {
    const auto& edge = edges_.edges[e];
    math::Vec3<T> du = u.of(frame_, tessellation::Node{edge.n, edge.r}) - u.u[edge.m];
    du[2] = T(0);  // planar: only the x-y components enter
    s.add(math::outer(du, v[e]));
  }
  return tessellation::make_strain(s.value(), area, v.size());
}

template <class T>
Bagi2dSystem<T>::Bagi2dSystem(const core::PointSet<T>& reference, const core::Selection& selection)
    : tri_(reference, selection, tessellation::Kind::delaunay, "bagi") {
  const auto& et = tri_.edges();
  const auto& ts = tri_.tessellation().triangles;
  d_.assign(et.edges.size(), math::Vec3<T>{});
  tessellation::CascadeSum<T> area;
  for (std::size_t c = 0; c < ts.size(); ++c) {
    if (!tri_.triangle_used()[c]) continue;
    const auto g = tessellation::triangle_geometry(tri_.nodes(ts[c]));
    area.add(g.area);
    for (std::size_t k = 0; k < 3; ++k) {
      const int i = tessellation::triangle_edges[k][0], j = tessellation::triangle_edges[k][1];
      // eq. (20), D = 2: d^{ji} += (a^j - a^i) / 3 with eq. (16) a = -b/2, i.e. (b^i - b^j) / 6.
      math::Vec3<T> term = (g.b[i] - g.b[j]) / T(6);
      if (et.triangle_edge_sign[c][k] < 0) term = -term;
      d_[et.triangle_edge[c][k]] += term;
    }
  }
  area_ = area.value();
}

template <class T>
math::Mat3<T> Bagi2dSystem<T>::edge_identity() const {
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < d_.size(); ++e) s.add(math::outer(tri_.branch()[e], d_[e]));
  return s.value();
}

template <class T>
tessellation::TessellationStrain<T> Bagi2dSystem<T>::strain(const tessellation::Displacement<T>& u) const {
  return tri_.edge_strain(u, d_, area_, "bagi");  // eq. (21)
}

template <class T>
tessellation::TessellationStrain<T> Bagi2dSystem<T>::strain_cellwise(const tessellation::Displacement<T>& u) const {
  const auto& ts = tri_.tessellation().triangles;
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t c = 0; c < ts.size(); ++c) {
    if (!tri_.triangle_used()[c]) continue;
    const auto g = tessellation::triangle_geometry(tri_.nodes(ts[c]));
    const math::Vec3<T> u0 = u.of(tri_.frame(), ts[c][0]);
    // eq. (17) with u^0 = u of node 0: sum_k (u^k - u^0) (x) a^k, a^k = -b^k / 2 (eq. 16, D = 2).
    math::Mat3<T> cs;
    for (std::size_t k = 1; k < 3; ++k) {
      math::Vec3<T> du = u.of(tri_.frame(), ts[c][k]) - u0;
      du[2] = T(0);
      cs += math::outer(du, g.b[k]);
    }
    s.add(cs);
  }
  return tessellation::make_strain(s.value() * (T(-1) / T(2)), area_, d_.size());
}

template <class T>
Satake2dSystem<T>::Satake2dSystem(const core::PointSet<T>& reference, const core::Selection& selection)
    : tri_(reference, selection, tessellation::Kind::regular, "satake") {
  const auto& et = tri_.edges();
  const auto& ts = tri_.tessellation().triangles;
  const auto& R = tri_.reference();
  h_.assign(et.edges.size(), math::Vec3<T>{});
  for (std::size_t c = 0; c < ts.size(); ++c) {
    if (!tri_.triangle_used()[c]) continue;
    // Local coordinates about node 0: the triangle's size sets the round-off, not its distance from the origin.
    auto x = tri_.nodes(ts[c]);
    const math::Vec3<T> origin = x[0];
    std::array<T, 3> w;
    for (std::size_t k = 0; k < 3; ++k) {
      x[k] -= origin;
      w[k] = R.radius[ts[c][k].sphere] * R.radius[ts[c][k].sphere];  // eq. (44): weight r^2
    }
    const math::Vec3<T> D = tessellation::power_center_2d(x, w);  // eq. (48) Dirichlet center
    for (std::size_t k = 0; k < 3; ++k) {
      const int i = tessellation::triangle_edges[k][0], j = tessellation::triangle_edges[k][1];
      // eq. (50): this triangle's part of the side between i and j, from the edge to D, turned clockwise so
      // that it points along l = x_j - x_i (see the header for the midpoint).
      math::Vec3<T> piece = rotate_cw(D - (x[i] + x[j]) / T(2));
      if (et.triangle_edge_sign[c][k] < 0) piece = -piece;
      h_[et.triangle_edge[c][k]] += piece;
    }
  }
  area_c_.resize(h_.size());
  tessellation::CascadeSum<T> area;
  for (std::size_t e = 0; e < h_.size(); ++e) {
    area_c_[e] = math::dot(tri_.branch()[e], h_[e]) / T(2);  // eq. (52)
    area.add(area_c_[e]);
  }
  area_ = area.value();
}

template <class T>
math::Mat3<T> Satake2dSystem<T>::branch_dual_sum() const {
  tessellation::CascadeSum<math::Mat3<T>> s;
  for (std::size_t e = 0; e < h_.size(); ++e) s.add(math::outer(tri_.branch()[e], h_[e]));
  return s.value();
}

template <class T>
tessellation::TessellationStrain<T> Satake2dSystem<T>::strain(const tessellation::Displacement<T>& u) const {
  return tri_.edge_strain(u, h_, area_, "satake");  // eq. (56), gradient convention
}

template class Triangles2d<double>;
template class Triangles2d<math::quad>;
template class Triangles2d<math::mpfr50>;
template class Bagi2dSystem<double>;
template class Bagi2dSystem<math::quad>;
template class Bagi2dSystem<math::mpfr50>;
template class Satake2dSystem<double>;
template class Satake2dSystem<math::quad>;
template class Satake2dSystem<math::mpfr50>;

}  // namespace grainproof::analysis
