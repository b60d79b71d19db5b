// Per-particle strain from one Delaunay tessellation (lib/analysis/particle_strain.hpp), instantiated for
// double, quad and mpfr50.
#include "lib/analysis/particle_strain.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "lib/analysis/scalar_ops.hpp"

namespace grainproof::analysis {

template <class T>
bool local_bestfit(const math::Mat3<T>& F, const math::Mat3<T>& D, math::Mat3<T>& L) {
  const T tr = F(0, 0) + F(1, 1) + F(2, 2);
  if (!(tr > T(0))) return false;  // no neighbour
  const T m = tr / T(3);
  // det F <= sqrt(eps) (tr/3)^3: the branch vectors (nearly) coplanar, cond F > 27 / sqrt(eps)
  if (!(math::determinant(F) > sqrt_of(std::numeric_limits<T>::epsilon()) * m * m * m)) return false;
  // L F = D  <=>  F L^T = D^T (F symmetric)
  L = solve3(F, D.transpose(), "bestfit particle strain").transpose();
  return true;
}

template <class T>
ParticleStrainSystem<T>::ParticleStrainSystem(const core::PointSet<T>& reference, const core::Selection& selection,
                                              const tessellation::Options& options)
    : bagi_(reference, selection, options) {
  const auto& tess = bagi_.tessellation();
  const auto& frame = bagi_.frame();
  const std::size_t N = frame.x.size();
  // A sphere sums the ~20-30 cells around it: plain sums (a cascade pays only for long sums, and would cost
  // ~60 numbers per sphere).
  std::vector<T> trib(N, T(0));
  for (std::size_t c = 0; c < tess.cells.size(); ++c) {
    if (!bagi_.cell_used()[c]) continue;
    const T V = geometry(c).volume;
    for (const auto& n : tess.cells[c]) trib[n.sphere] += V;  // once per node: m_pc
  }
  tributary_.resize(N);
  for (std::size_t p = 0; p < N; ++p) tributary_[p] = trib[p] / T(4);  // V_p = (1/4) sum_c m_pc V^c
  lxl_.assign(N, math::Mat3<T>{});
  edges_at_.assign(N, 0);
  const auto& edges = bagi_.edges().edges;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const math::Mat3<T> ll = math::outer(bagi_.branch()[e], bagi_.branch()[e]);
    // the edge is a neighbour of both ends; an edge from a sphere to its own image counts twice (+l and -l)
    lxl_[edges[e].m] += ll;
    lxl_[edges[e].n] += ll;
    ++edges_at_[edges[e].m];
    ++edges_at_[edges[e].n];
  }
}

template <class T>
tessellation::CellGeometry<T> ParticleStrainSystem<T>::geometry(std::size_t c) const {
  const auto& cell = bagi_.tessellation().cells[c];
  const auto& f = bagi_.frame();
  return tessellation::cell_geometry<T>({f.position(cell[0]), f.position(cell[1]), f.position(cell[2]), f.position(cell[3])});
}

template <class T>
void ParticleStrainSystem<T>::check(const tessellation::Displacement<T>& u) const {
  if (u.u.size() != size())
    throw std::invalid_argument("particle strain: " + std::to_string(u.u.size()) + " displacements for " + std::to_string(size()) +
                                " spheres (one per sphere of the reference)");
}

template <class T>
ParticleStrains<T> ParticleStrainSystem<T>::bagi_strain(const tessellation::Displacement<T>& u) const {
  check(u);
  const auto& tess = bagi_.tessellation();
  const auto& frame = bagi_.frame();
  const std::size_t N = size();
  std::vector<math::Mat3<T>> sum(N);  // plain sums over the ~20-30 cells of a sphere
  std::vector<T> vol(N, T(0));
  ParticleStrains<T> r;
  r.name = "bagi";
  r.n_used.assign(N, 0);
  for (std::size_t c = 0; c < tess.cells.size(); ++c) {
    if (!bagi_.cell_used()[c]) continue;
    const auto& cell = tess.cells[c];
    const auto g = geometry(c);  // recomputed, not stored: 13 numbers per cell, ~7 cells per sphere
    const math::Vec3<T> u0 = u.of(frame, cell[0]);
    // eq. (17) with u^0 = u of node 0 and eq. (16) a^k = -b^k / 3: V^c e^c = -(1/3) sum_k (u^k - u^0) (x) b^k
    math::Mat3<T> Ve;
    for (std::size_t k = 1; k < 4; ++k) Ve += math::outer(u.of(frame, cell[k]) - u0, g.b[k]);
    Ve = Ve * (T(-1) / T(3));
    for (const auto& n : cell) {
      sum[n.sphere] += Ve;
      vol[n.sphere] += g.volume;
      ++r.n_used[n.sphere];
    }
  }
  r.gradient.assign(N, math::Mat3<T>{});
  r.symmetric.assign(N, math::Mat3<T>{});
  r.valid.assign(N, 0);
  for (std::size_t p = 0; p < N; ++p) {
    if (r.n_used[p] == 0) continue;
    const T V = vol[p];
    if (!(V > T(0))) continue;  // only flat cells around p
    r.gradient[p] = sum[p] * (T(1) / V);
    r.symmetric[p] = math::symmetric_part(r.gradient[p]);
    r.valid[p] = 1;
  }
  return r;
}

template <class T>
ParticleStrains<T> ParticleStrainSystem<T>::bestfit_strain(const tessellation::Displacement<T>& u) const {
  check(u);
  const auto& frame = bagi_.frame();
  const auto& edges = bagi_.edges().edges;
  const std::size_t N = size();
  std::vector<math::Mat3<T>> D(N);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto& edge = edges[e];
    const math::Vec3<T> du = u.of(frame, tessellation::Node{edge.n, edge.r}) - u.u[edge.m];
    const math::Mat3<T> dl = math::outer(du, bagi_.branch()[e]);  // (-du) (x) (-l) from the other end: the same
    D[edge.m] += dl;
    D[edge.n] += dl;
  }
  ParticleStrains<T> r;
  r.name = "bestfit";
  r.n_used = edges_at_;
  r.gradient.assign(N, math::Mat3<T>{});
  r.symmetric.assign(N, math::Mat3<T>{});
  r.valid.assign(N, 0);
  for (std::size_t p = 0; p < N; ++p) {
    math::Mat3<T> L;
    if (!local_bestfit(lxl_[p], D[p], L)) continue;
    r.gradient[p] = L;
    r.symmetric[p] = math::symmetric_part(L);
    r.valid[p] = 1;
  }
  return r;
}

template bool local_bestfit<double>(const math::Mat3<double>&, const math::Mat3<double>&, math::Mat3<double>&);
template bool local_bestfit<math::quad>(const math::Mat3<math::quad>&, const math::Mat3<math::quad>&, math::Mat3<math::quad>&);
template bool local_bestfit<math::mpfr50>(const math::Mat3<math::mpfr50>&, const math::Mat3<math::mpfr50>&, math::Mat3<math::mpfr50>&);
template class ParticleStrainSystem<double>;
template class ParticleStrainSystem<math::quad>;
template class ParticleStrainSystem<math::mpfr50>;

}  // namespace grainproof::analysis
