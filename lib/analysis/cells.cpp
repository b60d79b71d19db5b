// Per-cell results, 3D, and what every dimension shares (lib/analysis/cells.hpp).
#include "lib/analysis/cells.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/analysis/contact_listing.hpp"
#include "lib/tessellation/cell_geometry.hpp"
#include "lib/tessellation/power_cell.hpp"

namespace grainproof::analysis {

const std::vector<std::string>& cell_definitions(int dimension) {
  static const std::vector<std::string> d3{"bagi", "satake"};
  static const std::vector<std::string> d2{"bagi", "kruyt_rothenburg", "kuhn", "cambou_dedecker", "satake"};
  return dimension == 2 ? d2 : d3;
}

void check_cells_request(const AnalysisRequest& q, int dimension) {
  if (!q.cells) return;
  for (const auto& name : cell_definitions(dimension))
    if (strain_asked(q, name, dimension)) return;
  std::string asked, with;
  for (const auto& s : q.strains) asked += (asked.empty() ? "" : ",") + s;
  for (const auto& s : cell_definitions(dimension)) with += (with.empty() ? "" : ", ") + s;
  throw std::invalid_argument(
      fmt::format("--cells: none of the strains asked (--strain {}) has cells; in {}D the definitions with cells are {}",
                  asked.empty() ? "none" : asked, dimension, with));
}

namespace {

bool finite(const math::Mat3<double>& m) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (!std::isfinite(m(i, j))) return false;
  return true;
}

}  // namespace

void order_cells_by_strains(AnalysisResult& out) {
  const auto rank = [&](const std::string& name) {
    for (std::size_t k = 0; k < out.strains.size(); ++k)
      if (out.strains[k].name == name) return k;
    return out.strains.size();
  };
  std::stable_sort(out.cells.begin(), out.cells.end(), [&](const CellSet& a, const CellSet& b) { return rank(a.name) < rank(b.name); });
}

math::Mat3<double> tetrahedron_gradient(const std::array<math::Vec3<double>, 4>& x, const std::array<math::Vec3<double>, 4>& u,
                                        double& volume) {
  // Local coordinates about node 0: the cell's size sets the round-off, not its distance from the origin.
  std::array<math::Vec3<double>, 4> e;
  for (std::size_t k = 0; k < 4; ++k) e[k] = x[k] - x[0];
  const auto g = tessellation::cell_geometry(e);
  volume = g.volume;
  if (!(volume > 0)) return {};
  // eq. (14) with eq. (17)'s u^0 = u of node 0: (1/V) sum_{k=1..3} (u^k - u^0) (x) a^k, a^k = -b^k / 3 (eq. 16).
  math::Mat3<double> s;
  for (std::size_t k = 1; k < 4; ++k) s += math::outer(u[k] - u[0], g.b[k]);
  return s * (-1.0 / (3.0 * volume));
}

namespace {

// Every used cell of a 3D tessellation, with its node positions: one loop for the results
// and the pictures, so they list the cells in the same order.
template <class F>
void for_each_cell(const tessellation::Frame<double>& frame, const tessellation::Tessellation& tess, const std::vector<char>& used, F f) {
  for (std::size_t c = 0; c < tess.cells.size(); ++c) {
    if (!used.empty() && !used[c]) continue;
    const auto& cell = tess.cells[c];
    std::array<math::Vec3<double>, 4> x;
    for (std::size_t k = 0; k < 4; ++k) x[k] = frame.position(cell[k]);
    f(cell, x);
  }
}

CellSet tetrahedron_cells(const char* name, const core::PointSet<double>& R, const tessellation::Frame<double>& frame,
                          const tessellation::Tessellation& tess, const std::vector<char>& used,
                          const tessellation::Displacement<double>& u) {
  CellSet set;
  set.name = name;
  for_each_cell(frame, tess, used, [&](const tessellation::Cell& cell, const std::array<math::Vec3<double>, 4>& x) {
    std::array<math::Vec3<double>, 4> uk;
    CellResult r;
    for (std::size_t k = 0; k < 4; ++k) {
      uk[k] = u.of(frame, cell[k]);
      r.vertices.push_back(sphere_id(R, cell[k].sphere));
    }
    r.gradient = tetrahedron_gradient(x, uk, r.measure);
    if (!(r.measure > 0) || !finite(r.gradient))
      throw std::domain_error(fmt::format("--cells {}: tetrahedron {} {} {} {}: {}", name, r.vertices[0], r.vertices[1], r.vertices[2],
                                          r.vertices[3],
                                          r.measure > 0 ? "the gradient is not finite (a displacement beyond the range of double?)"
                                                        : fmt::format("volume {:.3e} (flat in double precision): no gradient", r.measure)));
    set.cells.push_back(std::move(r));
  });
  return set;
}

// Satake's cells exist when eq. (56) is exact for affine fields (cells.hpp): a periodic packing with every
// contact used, or a bounded one with the hull's boundary term.
void check_satake_cells(const SatakeSystem<double>& s, const core::PointSet<double>& R) {
  const bool periodic_whole = R.boundary == core::Boundary::periodic && s.contacts_used() == s.edges().edges.size();
  if (periodic_whole || !s.hull_terms().empty()) return;
  throw std::invalid_argument(
      "--cells with --strain satake: needs --select all and, on an open or walled packing, --satake-hull closed; with the open "
      "faces dropped or a selection, eq. (56) of an affine field u = E x is E (sum l (x) h) / V, not E, so it is no volume "
      "average of cell gradients that are each exact (lib/analysis/cells.hpp); ask --strain bagi for cells of a selection");
}

}  // namespace

void add_cells(const AnalysisRequest& q, AnalysisResult& out) {
  check_cells_request(q, 3);
  out.stages.push_back("cells");
  if (q.on_stage) q.on_stage("cells");
  const auto& R = q.reference.points;
  if (strain_asked(q, "bagi", 3) && out.bagi) {
    const auto& b = *out.bagi;
    const auto u = out.bagi_displacement ? *out.bagi_displacement : b.displacement_to(q.current.points);
    out.cells.push_back(tetrahedron_cells("bagi", R, b.frame(), b.tessellation(), b.cell_used(), u));
  }
  if (strain_asked(q, "satake", 3) && out.satake) {
    const auto& s = *out.satake;
    check_satake_cells(s, R);
    out.cells.push_back(tetrahedron_cells("satake", R, s.frame(), s.tessellation(), {}, s.displacement_to(q.current.points)));
  }
  order_cells_by_strains(out);
}

std::vector<std::array<math::Vec3<double>, 4>> tetrahedron_corners(const AnalysisResult& out, const std::string& name) {
  std::vector<std::array<math::Vec3<double>, 4>> corners;
  const auto add = [&](const tessellation::Cell&, const std::array<math::Vec3<double>, 4>& x) { corners.push_back(x); };
  if (name == "bagi" && out.bagi)
    for_each_cell(out.bagi->frame(), out.bagi->tessellation(), out.bagi->cell_used(), add);
  else if (name == "satake" && out.satake)
    for_each_cell(out.satake->frame(), out.satake->tessellation(), {}, add);
  else
    throw std::invalid_argument("tetrahedron_corners: \"" + name + "\" is not a 3D definition with tetrahedra that was computed");
  return corners;
}

std::vector<PowerFacePiece> power_face_pieces(const SatakeSystem<double>& s, const core::PointSet<double>& reference) {
  const auto& tess = s.tessellation();
  const auto& frame = s.frame();
  const auto& et = s.edges();
  if (reference.size() != frame.x.size())
    throw std::invalid_argument(fmt::format("power_face_pieces: {} spheres for a system of {}", reference.size(), frame.x.size()));
  std::vector<PowerFacePiece> pieces;
  pieces.reserve(6 * tess.cells.size());
  for (std::size_t c = 0; c < tess.cells.size(); ++c) {
    const auto& cell = tess.cells[c];
    // The points of satake.cpp (one function), in the same local coordinates about node 0.
    const tessellation::PowerCell<double> pc = tessellation::power_cell(frame, cell, reference.radius);  // eqs. (44)-(47)
    const auto& origin = pc.origin;
    const auto& x = pc.x;
    const auto& w = pc.w;
    const auto& D = pc.D;
    const auto& F = pc.F;
    for (std::size_t k = 0; k < 6; ++k) {
      const auto [i, j, a, b] = tessellation::cell_edges[k];
      const math::Vec3<double> p = tessellation::power_point(x[i], x[j], w[i], w[j]);
      const bool along = et.cell_edge_sign[c][k] > 0;  // local i -> j runs the edge's m -> n
      // the edge's frame: sphere m at image 0, so shift by the image of the node that is m
      const auto& m_node = along ? cell[i] : cell[j];
      const math::Vec3<double> shift = origin - frame.image_offset(m_node.image);
      PowerFacePiece piece;
      piece.edge = et.cell_edge[c][k];
      // oriented along l_c = x_n - x_m (as satake.cpp's piece): p, F_ija, D, F_ijb for i -> j along m -> n
      piece.corners = along ? std::array<math::Vec3<double>, 4>{p, F[b], D, F[a]} : std::array<math::Vec3<double>, 4>{p, F[a], D, F[b]};
      for (auto& v : piece.corners) v += shift;
      pieces.push_back(piece);
    }
  }
  return pieces;
}

}  // namespace grainproof::analysis
