#include "lib/analysis/explain.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/analysis/strain_bestfit.hpp"
#include "lib/tessellation/cell_geometry.hpp"
#include "theory/hcp/space_cells.hpp"

namespace grainproof::analysis {

namespace {

using theory::Q23;
using theory::V3;
using D3 = math::Vec3<double>;

std::string num(double x) { return fmt::format("{:.12g}", x == 0 ? 0.0 : x); }
std::string vec(const D3& v) { return "(" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + ")"; }
std::string vec(const V3& v) { return "(" + v[0].str() + ", " + v[1].str() + ", " + v[2].str() + ")"; }
D3 to_d(const V3& v) { return {v[0].to_double(), v[1].to_double(), v[2].to_double()}; }
double norm(const D3& v) { return std::sqrt(math::dot(v, v)); }

// The double value agrees with the exact one (times l^power) within 1e-12 relative to the scale l^power.
bool matches(const D3& d, const V3& exact, double scale) {
  const D3 e = to_d(exact) * scale;
  return norm(d - e) <= 1e-12 * scale;
}

std::string matrix(const math::Mat3<double>& m) {
  std::string s = "| | 1 | 2 | 3 |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < 3; ++i) s += fmt::format("| {} | {} | {} | {} |\n", i + 1, num(m(i, 0)), num(m(i, 1)), num(m(i, 2)));
  return s;
}

// Nearest HCP site (A sublattice through the origin) to r (units of l), if within tol.
std::optional<V3> snap(const D3& r, double tol) {
  const double s23 = std::sqrt(2.0 / 3.0), s32 = std::sqrt(3.0) / 2;
  const long nz = std::lround(r[2] / s23);
  const long s = ((nz % 2) + 2) % 2, k = (nz - s) / 2;
  const D3 b = to_d(theory::hcp_b_offset()), c = to_d(theory::hcp_c());
  const D3 rem = r - b * double(s) - c * double(k);
  const long j = std::lround(rem[1] / s32);
  const long i = std::lround(rem[0] - 0.5 * double(j));
  V3 e = theory::hcp_a1() * Q23(i) + theory::hcp_a2() * Q23(j) + theory::hcp_c() * Q23(k);
  if (s) e += theory::hcp_b_offset();
  if (norm(to_d(e) - r) > tol * std::max(1.0, norm(r))) return std::nullopt;
  return e;
}

struct NodeRef {  // a node of the periodic system: snapshot sphere and image
  std::size_t sphere = 0;
  tessellation::Image image{0, 0, 0};
};

std::string node_name(const PointSet<double>& ps, const NodeRef& n) {
  std::string s = std::to_string(ps.id.empty() ? long(n.sphere + 1) : ps.id[n.sphere]);
  if (n.image != tessellation::Image{0, 0, 0}) s += fmt::format("[{},{},{}]", int(n.image[0]), int(n.image[1]), int(n.image[2]));
  return s;
}

D3 node_pos(const tessellation::Frame<double>& f, const NodeRef& n) {
  return f.position(tessellation::Node{static_cast<std::uint32_t>(n.sphere), n.image});
}

// One space cell around the edge in the explanation: 4 nodes, the edge nodes' indices, double and exact b.
struct ExplainedCell {
  std::array<NodeRef, 4> node;
  std::size_t im = 0, in = 0;  // local index of m and n
  tessellation::CellGeometry<double> g;
  std::optional<tessellation::CellGeometry<Q23>> exact;
  std::array<std::string, 4> label;  // lattice labels (exact) or ids
};

}  // namespace

std::size_t sphere_index(const PointSet<double>& ps, long id) {
  if (ps.id.empty()) {
    if (id < 1 || static_cast<std::size_t>(id) > ps.size())
      throw std::invalid_argument(fmt::format("explain: sphere id {} is not in 1..{}", id, ps.size()));
    return static_cast<std::size_t>(id - 1);
  }
  const auto it = std::find(ps.id.begin(), ps.id.end(), id);
  if (it == ps.id.end()) throw std::invalid_argument(fmt::format("explain: sphere id {} is not in the snapshot", id));
  return static_cast<std::size_t>(it - ps.id.begin());
}

std::optional<ExactLattice> exact_hcp_lattice(const tessellation::Frame<double>& f, const PointSet<double>& ps,
                                              std::size_t centre, double rel_tol) {
  const std::size_t N = ps.size();
  if (N < 2) return std::nullopt;
  const Cell<double> cell = Cell<double>::of(ps);
  double l = INFINITY;
  for (std::size_t p = 0; p < N; ++p)
    if (p != centre) l = std::min(l, norm(cell.minimum_image(f.x[p] - f.x[centre])));
  if (!(l > 0) || !std::isfinite(l)) return std::nullopt;
  for (int layer = 0; layer < 2; ++layer) {
    ExactLattice e;
    e.l = l;
    e.origin = f.x[centre] - (layer ? to_d(theory::hcp_b_offset()) * l : D3{});
    bool ok = true;
    for (std::size_t p = 0; p < N && ok; ++p) {
      const auto s = snap((f.x[p] - e.origin) / l, rel_tol);
      if (!s) ok = false;
      else e.site.push_back(*s);
    }
    if (ok && ps.boundary == Boundary::periodic)
      for (std::size_t a = 0; a < 3 && ok; ++a) {
        D3 v{};
        v[a] = f.length[a] / l;
        const auto s = snap(v, rel_tol);
        if (!s || theory::lattice_coordinates(*s)[3] != 0) ok = false;
        else e.box[a] = (*s)[a];
      }
    if (ok) return e;
  }
  return std::nullopt;
}

// The index of edge m-n of a tessellation-based system (the shortest periodic image if there are several),
// or -1 if m and n are not joined.
template <class System>
long shortest_edge(const System& sys, std::size_t m, std::size_t n) {
  const auto& edges = sys.edges();
  long best = -1;
  double best_len = INFINITY;
  for (std::size_t e = 0; e < edges.edges.size(); ++e) {
    const auto& ed = edges.edges[e];
    if ((ed.m == m && ed.n == n) || (ed.m == n && ed.n == m)) {
      const double len = norm(sys.branch()[e]);
      if (len < best_len) best_len = len, best = static_cast<long>(e);
    }
  }
  return best;
}

std::string explain_bagi_edge(const BagiSystem<double>& sys, const PointSet<double>& ps,
                              const tessellation::Displacement<double>& u, long id_m, long id_n, const std::string& split) {
  const auto& f = sys.frame();
  const auto& edges = sys.edges();
  const std::size_t M = sphere_index(ps, id_m), Nn = sphere_index(ps, id_n);
  const long best = shortest_edge(sys, M, Nn);  // the edge (shortest image if several)
  if (best < 0)
    throw std::invalid_argument(fmt::format("explain bagi: {}-{} is not an edge of the used space cells (eq. 20 needs an edge)", id_m, id_n));
  const auto& ed = edges.edges[static_cast<std::size_t>(best)];
  const bool forward = ed.m == M;  // user's m is the edge's m
  // Node of M and N in the edge's own frame: M at image 0 if forward.
  const auto& tess = sys.tessellation();
  std::vector<ExplainedCell> cells;
  for (std::size_t c = 0; c < tess.cells.size(); ++c) {
    if (!sys.cell_used()[c]) continue;
    for (std::size_t k = 0; k < 6; ++k) {
      if (edges.cell_edge[c][k] != static_cast<std::uint32_t>(best)) continue;
      ExplainedCell ec;
      for (std::size_t q = 0; q < 4; ++q) ec.node[q] = NodeRef{tess.cells[c][q].sphere, tess.cells[c][q].image};
      const std::size_t i = static_cast<std::size_t>(tessellation::cell_edges[k][0]), j = static_cast<std::size_t>(tessellation::cell_edges[k][1]);
      const std::size_t node_em = edges.cell_edge_sign[c][k] > 0 ? i : j;  // the edge's m node
      const std::size_t node_en = edges.cell_edge_sign[c][k] > 0 ? j : i;
      ec.im = forward ? node_em : node_en;
      ec.in = forward ? node_en : node_em;
      cells.push_back(ec);
    }
  }
  const double V = sys.volume();
  // Exact lattice about M.
  const auto lat = exact_hcp_lattice(f, ps, M);
  auto exact_node = [&](const NodeRef& n) {
    V3 p = lat->site[n.sphere];
    for (std::size_t a = 0; a < 3; ++a) p[a] += lat->box[a] * Q23(long(n.image[a]));
    return p;
  };
  std::string out;
  out += fmt::format("## Bagi: edge {}-{} (thesis sec. 2.2.1, eqs. 12-21; layout of Tables 16-17, eqs. 162-170)\n\n", id_m, id_n);
  out += fmt::format("Reference snapshot: {} spheres, {} space cells used, volume V = {} (sum of the used cells).\n", ps.size(),
                     sys.cells_used(), num(V));
  if (lat)
    out += fmt::format("The positions are an exact HCP lattice (within 1e-12 l) with branch length l = {}: exact values are in "
                       "units of l (areas l^2, volumes l^3), sphere {} at {} of the thesis' numbering (theory/hcp/lattice.hpp).\n",
                       num(lat->l), id_m, theory::lattice_label(lat->site[M]) == "1" ? "the origin (sphere 1)" : theory::lattice_label(lat->site[M]));
  else
    out += "The positions are not an exact HCP lattice (within 1e-12 l): double values only.\n";
  // Thesis split: the cells of the theory's subdivision around the exact edge.
  const bool use_theory = lat && split != "cgal";
  std::optional<theory::SpaceCellSystem> theory_sys;
  if (lat) theory_sys = theory::space_cells(split);
  if (use_theory) {
    const V3 pm = lat->site[M];
    // N's node of the edge, exactly: pm + snapped branch.
    const D3 lmn = forward ? sys.branch()[static_cast<std::size_t>(best)] : -sys.branch()[static_cast<std::size_t>(best)];
    const V3 pn = pm + *snap(lmn / lat->l, 1e-12);
    std::vector<ExplainedCell> tc;
    std::set<std::string> seen;
    for (const auto& uc : theory_sys->unit_cells)
      for (std::size_t k = 0; k < 4; ++k) {
        const V3 t = pm - uc.node[k];
        theory::LatticeCoords lc;
        try {
          lc = theory::lattice_coordinates(t);
        } catch (const std::invalid_argument&) {
          continue;
        }
        if (lc[3] != 0) continue;
        long kn = -1;
        for (std::size_t q = 0; q < 4; ++q)
          if (uc.node[q] + t == pn) kn = static_cast<long>(q);
        if (kn < 0) continue;
        std::array<V3, 4> x;
        std::string key;
        for (std::size_t q = 0; q < 4; ++q) x[q] = uc.node[q] + t, key += vec(x[q]);
        if (!seen.insert(key).second) continue;
        ExplainedCell ec;
        ec.im = k;
        ec.in = static_cast<std::size_t>(kn);
        // map each exact node to a snapshot sphere and image
        for (std::size_t q = 0; q < 4; ++q) {
          const D3 world = lat->origin + to_d(x[q]) * lat->l;
          NodeRef best_node;
          double bd = INFINITY;
          for (std::size_t p = 0; p < ps.size(); ++p) {
            D3 d = world - f.x[p];
            tessellation::Image im{0, 0, 0};
            if (ps.boundary == Boundary::periodic)
              for (std::size_t a = 0; a < 3; ++a) {
                const double r = std::round(d[a] / f.length[a]);
                im[a] = static_cast<std::int8_t>(r);
                d[a] -= r * f.length[a];
              }
            if (norm(d) < bd) bd = norm(d), best_node = NodeRef{p, im};
          }
          if (bd > 1e-6 * lat->l)
            throw std::invalid_argument(fmt::format("explain bagi: the {} split's cell around {}-{} reaches beyond the snapshot "
                                                    "(open boundary): no sphere at {}",
                                                    split, id_m, id_n, vec(world)));
          ec.node[q] = best_node;
        }
        tc.push_back(ec);
      }
    cells = std::move(tc);
    out += fmt::format("Cells: the \"{}\" subdivision of the exact theory (theory/hcp/space_cells.hpp; upper {}, lower {}); the "
                       "snapshot's own tessellation uses the \"cgal\" split.\n",
                       split, theory_sys->upper_diagonal, theory_sys->lower_diagonal);
  } else {
    out += "Cells: the snapshot's Delaunay tessellation (CGAL, degenerate octahedra re-split along the theory's \"cgal\" "
           "diagonal, lib/tessellation/resplit.hpp).\n";
  }
  bool exact_ok = lat.has_value();
  for (auto& ec : cells) {
    std::array<D3, 4> x;
    const D3 xm = node_pos(f, ec.node[ec.im]);
    for (std::size_t q = 0; q < 4; ++q) x[q] = node_pos(f, ec.node[q]) - xm;
    ec.g = tessellation::cell_geometry(x);
    if (ec.g.volume < 0) {  // theory cells may be negatively ordered: reorder, keep m and n
      std::swap(ec.node[0], ec.node[1]);
      if (ec.im == 0) ec.im = 1; else if (ec.im == 1) ec.im = 0;
      if (ec.in == 0) ec.in = 1; else if (ec.in == 1) ec.in = 0;
      for (std::size_t q = 0; q < 4; ++q) x[q] = node_pos(f, ec.node[q]) - xm;
      ec.g = tessellation::cell_geometry(x);
    }
    for (std::size_t q = 0; q < 4; ++q) ec.label[q] = node_name(ps, ec.node[q]);
    if (lat) {
      std::array<V3, 4> xe;
      const V3 em = exact_node(ec.node[ec.im]);
      for (std::size_t q = 0; q < 4; ++q) xe[q] = exact_node(ec.node[q]) - em + lat->site[M];
      ec.exact = tessellation::cell_geometry(xe);
      for (std::size_t q = 0; q < 4; ++q) {
        ec.label[q] += " (" + theory::lattice_label(xe[q]) + ")";
        exact_ok = exact_ok && matches(ec.g.b[q], ec.exact->b[q], lat->l * lat->l);
      }
    }
  }
  const double l2 = lat ? lat->l * lat->l : 1.0;
  out += fmt::format("\n### Space cells containing edge {}-{} (Table 16)\n\nT = {} cells (the T of eq. 20).\n\n", id_m, id_n, cells.size());
  out += exact_ok ? "| t | spheres (lattice label) | volume | exact volume / l^3 |\n|---|---|---|---|\n"
                  : "| t | spheres | volume |\n|---|---|---|\n";
  for (std::size_t t = 0; t < cells.size(); ++t) {
    const auto& ec = cells[t];
    std::string sph = ec.label[0] + ", " + ec.label[1] + ", " + ec.label[2] + ", " + ec.label[3];
    if (exact_ok) out += fmt::format("| {} | {} | {} | {} |\n", t + 1, sph, num(ec.g.volume), ec.exact->volume.str());
    else out += fmt::format("| {} | {} | {} |\n", t + 1, sph, num(ec.g.volume));
  }
  out += fmt::format("\n### Vectors b and a of the edge nodes (eq. 15 b = outward face area vector, eq. 16 a = -b/3; Table 17)\n\n");
  out += exact_ok ? "| t | node | b (double) | a (double) | b exact / l^2 | a exact / l^2 |\n|---|---|---|---|---|---|\n"
                  : "| t | node | b | a |\n|---|---|---|---|\n";
  D3 dsum{};
  V3 dexact{};
  for (std::size_t t = 0; t < cells.size(); ++t) {
    const auto& ec = cells[t];
    for (const std::size_t q : {ec.im, ec.in}) {
      const D3 a = ec.g.b[q] * (-1.0 / 3.0);
      const std::string name = fmt::format("{}({})", q == ec.im ? id_m : id_n, t + 1);
      if (exact_ok) {
        const V3 ae = ec.exact->b[q] * Q23::rational(-1, 3);
        out += fmt::format("| {} | {} | {} | {} | {} | {} |\n", t + 1, name, vec(ec.g.b[q]), vec(a), vec(ec.exact->b[q]), vec(ae));
      } else {
        out += fmt::format("| {} | {} | {} | {} |\n", t + 1, name, vec(ec.g.b[q]), vec(a));
      }
    }
    dsum += (ec.g.b[ec.in] - ec.g.b[ec.im]) * (1.0 / 12.0);  // (a^m - a^n)/4 with a = -b/3
    if (exact_ok) dexact += (ec.exact->b[ec.in] - ec.exact->b[ec.im]) * Q23::rational(1, 12);
  }
  out += fmt::format("\n### Complementary area vector, eq. (20): d^{{{0}-{1}}} = (1/4) sum_t (a^{{{0}(t)}} - a^{{{1}(t)}})\n\n", id_m, id_n);
  out += fmt::format("d^{{{}-{}}} = {}\n", id_m, id_n, vec(dsum));
  if (exact_ok && matches(dsum, dexact, l2)) {
    out += fmt::format("\nexact: d^{{{}-{}}} = {} l^2\n", id_m, id_n, vec(dexact));
    if (theory_sys) {
      const V3 pm = lat->site[M];
      const D3 lmn = forward ? sys.branch()[static_cast<std::size_t>(best)] : -sys.branch()[static_cast<std::size_t>(best)];
      const V3 pn = pm + *snap(lmn / lat->l, 1e-12);
      const V3 dt = theory::complementary_area(*theory_sys, pm, pn);
      out += fmt::format("(theory space_cells(\"{}\"): {} -- {})\n", split, vec(dt), dt == dexact ? "the same" : "DIFFERENT");
    }
  } else if (lat) {
    out += "\n(exact values not printed: the double ones differ from the lattice's by more than 1e-12 relative)\n";
  }
  if (!forward || true) {
    const D3 dsys = forward ? -sys.complementary_area()[static_cast<std::size_t>(best)] : sys.complementary_area()[static_cast<std::size_t>(best)];
    if (!use_theory) out += fmt::format("(the strain's own d, summed over all cells: {})\n", vec(dsys));
    else out += fmt::format("(the snapshot's tessellation, \"cgal\" split, gives d = {})\n", vec(dsys));
  }
  // Displacement and contribution (eq. 21).
  const NodeRef nm{M, {0, 0, 0}};
  D3 du;
  {
    const auto& e0 = ed;
    const D3 un = u.of(f, tessellation::Node{e0.n, e0.r}), um = u.u[e0.m];
    du = forward ? um - un : un - um;  // u^m - u^n in the user's naming
  }
  (void)nm;
  out += fmt::format("\n### Displacement and contribution to e-bar, eq. (21)\n\nDelta u^{{{0}-{1}}} = u^{0} - u^{1} = {2}\n\n", id_m, id_n, vec(du));
  out += fmt::format("contribution (1/V) Delta u^{{{}-{}}} (x) d^{{{}-{}}} (V = {}), gradient convention e_ij = du_i/dx_j:\n\n", id_m, id_n,
                     id_m, id_n, num(V));
  out += matrix(math::outer(du, use_theory ? (forward ? -sys.complementary_area()[static_cast<std::size_t>(best)]
                                                       : sys.complementary_area()[static_cast<std::size_t>(best)])
                                           : dsum) *
                (1.0 / V));
  if (use_theory) out += "\n(with the tessellation's d: the strain the analysis reports uses its own split)\n";
  return out;
}

std::string explain_satake_edge(const SatakeSystem<double>& sys, const PointSet<double>& ps,
                                const tessellation::Displacement<double>& u, long id_m, long id_n) {
  const auto& f = sys.frame();
  const auto& edges = sys.edges();
  const std::size_t M = sphere_index(ps, id_m), Nn = sphere_index(ps, id_n);
  const long best = shortest_edge(sys, M, Nn);
  if (best < 0) throw std::invalid_argument(fmt::format("explain satake: {}-{} is not a (real or virtual) contact of the tessellation", id_m, id_n));
  const std::size_t e = static_cast<std::size_t>(best);
  const auto& ed = edges.edges[e];
  const bool forward = ed.m == M;
  const double sg = forward ? 1.0 : -1.0;  // thesis orientation: l_c from m to n
  const D3 l = sys.branch()[e] * sg, h = sys.dual_branch()[e] * sg;
  const double S = norm(h), Vc = sys.contact_volume()[e], V = sys.volume();
  const D3 uc = (u.of(f, tessellation::Node{ed.n, ed.r}) - u.u[ed.m]) * sg;
  const auto lat = exact_hcp_lattice(f, ps, M);
  std::string out = fmt::format("## Satake: contact {}-{} (thesis sec. 2.4, eqs. 44-56)\n\n", id_m, id_n);
  out += fmt::format("Reference snapshot: {} spheres, {} contacts used, volume V = sum V_c = {}.\n", ps.size(), sys.contacts_used(), num(V));
  out += edges.on_hull[e] ? "The face is open (convex hull): the contact is not used.\n" : "";
  // The face: the Dirichlet (power) centres of the cells around the edge, eq. (47); exact when a lattice.
  const auto& tess = sys.tessellation();
  out += "\n### The power (Dirichlet) face: Dirichlet centres of the cells around the contact (eq. 47)\n\n";
  // The face's vertices in cyclic order (counter-clockwise about +l_c): the cells around the edge sorted by
  // the angle of D about the vertices' mean in the plane normal to l_c (a power face is convex); cells of one
  // degenerate hole share their centre and sit side by side.
  struct FaceVertex {
    std::size_t cell = 0;
    D3 D;
    std::optional<V3> De;
    double angle = 0;
  };
  std::vector<FaceVertex> face;
  const D3 ln = l / norm(l);
  const D3 e1 = std::abs(ln[0]) < 0.9 ? math::cross(ln, D3{1, 0, 0}) : math::cross(ln, D3{0, 1, 0});
  const D3 b1 = e1 / norm(e1), b2 = math::cross(ln, b1);
  V3 h_exact{};
  bool exact_ok = lat.has_value();
  std::size_t t = 0;
  for (std::size_t c = 0; c < tess.cells.size(); ++c)
    for (std::size_t k = 0; k < 6; ++k) {
      if (edges.cell_edge[c][k] != e) continue;
      const auto& cell = tess.cells[c];
      const auto [i, j, a, b] = tessellation::cell_edges[k];
      const bool em_is_i = edges.cell_edge_sign[c][k] > 0;
      const NodeRef mref = em_is_i == forward ? NodeRef{cell[i].sphere, cell[i].image} : NodeRef{cell[j].sphere, cell[j].image};
      const D3 xm = node_pos(f, mref);
      std::array<D3, 4> x;
      std::array<double, 4> w;
      for (std::size_t q = 0; q < 4; ++q) {
        x[q] = node_pos(f, NodeRef{cell[q].sphere, cell[q].image}) - xm;
        w[q] = ps.radius[cell[q].sphere] * ps.radius[cell[q].sphere];
      }
      const D3 D = tessellation::power_centre(x, w);
      ++t;
      if (lat) {
        std::array<V3, 4> xe;
        auto ex = [&](const NodeRef& n) {
          V3 p = lat->site[n.sphere];
          for (std::size_t ax = 0; ax < 3; ++ax) p[ax] += lat->box[ax] * Q23(long(n.image[ax]));
          return p;
        };
        const V3 em = ex(mref);
        for (std::size_t q = 0; q < 4; ++q) xe[q] = ex(NodeRef{cell[q].sphere, cell[q].image}) - em;
        const std::array<Q23, 4> we{Q23(0), Q23(0), Q23(0), Q23(0)};  // equal spheres: equal weights
        const V3 De = tessellation::power_centre(xe, we);
        exact_ok = exact_ok && matches(D, De, lat->l);
        // the face piece of this cell (satake.cpp), exact
        std::array<V3, 4> F;
        F[0] = tessellation::power_centre(xe[1], xe[2], xe[3], we[1], we[2], we[3]);
        F[1] = tessellation::power_centre(xe[0], xe[2], xe[3], we[0], we[2], we[3]);
        F[2] = tessellation::power_centre(xe[0], xe[1], xe[3], we[0], we[1], we[3]);
        F[3] = tessellation::power_centre(xe[0], xe[1], xe[2], we[0], we[1], we[2]);
        const V3 p = tessellation::power_point(xe[i], xe[j], we[i], we[j]);
        const V3 dp = De - p;
        V3 piece = (math::cross(F[b] - p, dp) + math::cross(dp, F[a] - p)) / Q23(2);
        const int s = edges.cell_edge_sign[c][k] * (forward ? 1 : -1);
        if (s < 0) piece = -piece;
        h_exact += piece;
        face.push_back(FaceVertex{c, D, De, 0});
      } else {
        face.push_back(FaceVertex{c, D, std::nullopt, 0});
      }
    }
  {
    // about the mean of the vertices: inside the convex face (the edge's power point need not be, for unequal radii)
    D3 p{};
    for (const auto& v : face) p += v.D / double(face.size());
    for (auto& v : face) v.angle = std::atan2(math::dot(v.D - p, b2), math::dot(v.D - p, b1));
    std::stable_sort(face.begin(), face.end(), [](const FaceVertex& x, const FaceVertex& y) { return x.angle < y.angle; });
  }
  out += lat ? "| vertex | cell | D - x_m | exact / l |\n|---|---|---|---|\n" : "| vertex | cell | D - x_m |\n|---|---|---|\n";
  for (std::size_t k = 0; k < face.size(); ++k) {
    if (face[k].De) out += fmt::format("| {} | {} | {} | {} |\n", k + 1, face[k].cell, vec(face[k].D), vec(*face[k].De));
    else out += fmt::format("| {} | {} | {} |\n", k + 1, face[k].cell, vec(face[k].D));
  }
  // The polygon in this order has the vector area (1/2) sum_k D_k x D_{k+1} (about x_m): it is h_c (eq. 49)
  // only if the order is cyclic -- printed as the check of the order.
  D3 shoelace{};
  V3 shoelace_exact{};
  bool all_exact = !face.empty();
  for (std::size_t k = 0; k < face.size(); ++k) {
    const auto& v = face[k];
    const auto& w = face[(k + 1) % face.size()];
    shoelace += math::cross(v.D, w.D) * 0.5;
    if (v.De && w.De) shoelace_exact += math::cross(*v.De, *w.De) / Q23(2);
    else all_exact = false;
  }
  (void)t;
  exact_ok = exact_ok && matches(h, h_exact, lat ? lat->l * lat->l : 1.0);
  out += fmt::format("\n### Contact region\n\nl_c = x_{1} - x_{0} = {2}\n\nface area S_c = |h_c| = {3}\n\n"
                     "dual branch vector h_c = S_c n_c (eq. 49) = {4}\n\nV_c = l_c . h_c / 3 (eq. 51) = {5}\n",
                     id_m, id_n, vec(l), num(S), vec(h), num(Vc));
  out += fmt::format("\nvector area of the face polygon in the order above, (1/2) sum_k D_k x D_(k+1) = {}\n", vec(shoelace));
  if (exact_ok) {
    const V3 le = *snap(l / lat->l, 1e-12);
    out += fmt::format("\nexact (units of l): l_c = {}, h_c = {} l^2, S_c^2 = {} l^4, V_c = {} l^3\n", vec(le), vec(h_exact),
                       math::dot(h_exact, h_exact).str(), (math::dot(le, h_exact) / Q23(3)).str());
    if (all_exact)
      out += fmt::format("\nexact polygon area vector in the order above = {} l^2 ({})\n", vec(shoelace_exact),
                         shoelace_exact == h_exact ? "= h_c: the vertices are in cyclic order" : "DIFFERENT from h_c");
  } else if (lat) {
    out += "\n(exact values not printed: the double ones differ from the lattice's by more than 1e-12 relative)\n";
  }
  out += fmt::format("\n### Displacement and contribution to the strain, eq. (56)\n\nu_c = u_{1} - u_{0} = {2}\n\n"
                     "contribution (1/V) u_c (x) h_c (gradient convention e_ij = du_i/dx_j; the thesis writes h u):\n\n",
                     id_m, id_n, vec(uc));
  out += matrix(math::outer(uc, h) * (1.0 / V));
  return out;
}

std::string explain_bestfit_sphere(const PointSet<double>& ps, const std::vector<D3>& u, const std::vector<char>& in, long id) {
  const std::size_t p = sphere_index(ps, id);
  const auto r = bestfit_translations(ps, u, in);
  D3 xm{}, um{};
  std::size_t n = 0;
  for (std::size_t q = 0; q < ps.size(); ++q)
    if (in.empty() || in[q]) xm += ps.position[q], um += u[q], ++n;
  xm = xm / double(n);
  um = um / double(n);
  const D3 x = ps.position[p] - xm, v = u[p] - um, fit = r.gradient * x, res = v - fit;
  std::string out = fmt::format("## Best-fit on particle translations: sphere {} (thesis eqs. 30-33)\n\n", id);
  out += fmt::format("Spheres in the fit: {}{}. The fit minimises sum_p |u^p - e x^p|^2 with x and u relative to their means "
                     "(e = B A^-1, A = sum x x^T, B = sum u x^T).\n\n",
                     n, (in.empty() || in[p]) ? "" : fmt::format(" (sphere {} is not one of them)", id));
  out += fmt::format("x^p - x_mean = {}\n\nu^p - u_mean = {}\n\nfitted e (x^p - x_mean) = {}\n\nresidual = {} (|residual| = {})\n", vec(x),
                     vec(v), vec(fit), vec(res), num(norm(res)));
  // Exact column: when the reference is an exact HCP lattice, the geometry of the fit is exact -- x^p - x_mean
  // and the normal matrix A = sum (x - x_mean)(x - x_mean)^T in units of l (the displacements are data).
  // The exact sums cost ~10 field operations a sphere: skipped for big snapshots.
  constexpr std::size_t exact_limit = 20000;
  if (ps.size() <= exact_limit) {
    tessellation::Frame<double> as_stored;
    as_stored.x = ps.position;
    as_stored.low = ps.box_low;
    as_stored.length = ps.box_length;
    if (const auto lat = exact_hcp_lattice(as_stored, ps, p)) {
      V3 mean{};
      for (std::size_t q = 0; q < ps.size(); ++q)
        if (in.empty() || in[q]) mean += lat->site[q];
      mean = mean / Q23(long(n));
      math::Mat3<Q23> A;
      for (std::size_t q = 0; q < ps.size(); ++q)
        if (in.empty() || in[q]) A += math::outer(lat->site[q] - mean, lat->site[q] - mean);
      const V3 xe = lat->site[p] - mean;
      const bool ok = matches(x, xe, lat->l);
      if (ok) {
        out += fmt::format("\nThe positions are an exact HCP lattice (within 1e-12 l), l = {}. Exact, in units of l:\n\n"
                           "x^p - x_mean = {}\n\nA / l^2 = sum_p (x^p - x_mean) (x^p - x_mean)^T =\n\n",
                           num(lat->l), vec(xe));
        std::string t = "| | 1 | 2 | 3 |\n|---|---|---|---|\n";
        for (std::size_t i = 0; i < 3; ++i) t += fmt::format("| {} | {} | {} | {} |\n", i + 1, A(i, 0).str(), A(i, 1).str(), A(i, 2).str());
        out += t;
      } else {
        out += "\n(exact values not printed: the double ones differ from the lattice's by more than 1e-12 relative)\n";
      }
    } else {
      out += "\nThe positions are not an exact HCP lattice (within 1e-12 l): double values only.\n";
    }
  } else {
    out += fmt::format("\n(exact column skipped: more than {} spheres)\n", exact_limit);
  }
  return out;
}

}  // namespace grainproof::analysis
