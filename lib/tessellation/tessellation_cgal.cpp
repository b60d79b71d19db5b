// CGAL's Delaunay and regular triangulations behind lib/tessellation/tessellation.hpp (the only translation
// unit of lib/ that includes CGAL's triangulation headers).
#include "lib/tessellation/tessellation.hpp"
#include "lib/tessellation/huge_page_allocator.hpp"
#include "lib/tessellation/resplit.hpp"

// CGAL's cell and vertex containers (Compact_container) take their blocks from huge-page arenas: the page
// faults of first touching ~1 GB were a fifth of a 10^6-sphere run. Every CGAL type of this translation unit
// carries its own cell type (anonymous namespace), so no other unit sees a different definition.
#define CGAL_ALLOCATOR(T) ::grainproof::tessellation::HugePageAllocator<T>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace grainproof::tessellation {

bool node_less(const Node& a, const Node& b) {
  if (a.sphere != b.sphere) return a.sphere < b.sphere;
  return a.image < b.image;
}

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using WPoint = K::Weighted_point_3;

// Per CGAL cell, the completeness check's verdict once computed (a cell is checked as a kept cell and as
// the neighbour of up to 4 kept cells): bit 0 its test ball lies inside the imaged region, bit 1 so does the
// ball translated by the cell's canonical shift.
struct BallCheck {
  std::int8_t state = -1;  // -1: not yet computed
};

using DVb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using DCb = CGAL::Triangulation_cell_base_with_info_3<BallCheck, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using DTds = CGAL::Triangulation_data_structure_3<DVb, DCb>;
using DT = CGAL::Delaunay_triangulation_3<K, DTds>;

using RVb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using RCb = CGAL::Triangulation_cell_base_with_info_3<BallCheck, K, CGAL::Regular_triangulation_cell_base_3<K>>;
using RTds = CGAL::Triangulation_data_structure_3<RVb, RCb>;
using RT = CGAL::Regular_triangulation_3<K, RTds>;

// One tessellated point: a sphere or one of its images, in exact combinatorial coordinates.
struct Site {
  std::array<double, 3> q;
  double w;  // weight r^2 (regular), 0 (Delaunay)
  Node node;
};

using D3 = std::array<double, 3>;

// Center and squared radius of the ball whose emptiness makes a cell a true cell (see the header): the
// circumsphere, or for weights the orthosphere enlarged by the largest weight. In double: it only decides
// whether to trust the cell, with a slack far above its rounding error.
std::pair<D3, double> test_ball(const std::array<const Site*, 4>& s, double w_max) {
  D3 e[3];
  double rhs[3];
  for (int k = 0; k < 3; ++k) {
    for (int a = 0; a < 3; ++a) e[k][a] = s[k + 1]->q[a] - s[0]->q[a];
    rhs[k] = 0.5 * (e[k][0] * e[k][0] + e[k][1] * e[k][1] + e[k][2] * e[k][2] + s[0]->w - s[k + 1]->w);
  }
  auto cross = [](const D3& a, const D3& b) { return D3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  const D3 c12 = cross(e[1], e[2]), c20 = cross(e[2], e[0]), c01 = cross(e[0], e[1]);
  const double det = e[0][0] * c12[0] + e[0][1] * c12[1] + e[0][2] * c12[2];
  D3 c;
  for (int a = 0; a < 3; ++a) c[a] = (rhs[0] * c12[a] + rhs[1] * c20[a] + rhs[2] * c01[a]) / det;
  const double r2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - s[0]->w + w_max;
  for (int a = 0; a < 3; ++a) c[a] += s[0]->q[a];
  return {c, std::max(r2, 0.0)};
}

template <class Tr>
struct Traits;
template <>
struct Traits<DT> {
  using Input = std::pair<Point, std::uint32_t>;
  static Input make(const Site& s, std::uint32_t i) { return {Point(s.q[0], s.q[1], s.q[2]), i}; }
};
template <>
struct Traits<RT> {
  using Input = std::pair<WPoint, std::uint32_t>;
  static Input make(const Site& s, std::uint32_t i) { return {WPoint(Point(s.q[0], s.q[1], s.q[2]), s.w), i}; }
};

template <class Tr>
void triangulate(Tr& tr, const std::vector<Site>& sites, bool one_at_a_time) {
  using Tt = Traits<Tr>;
  std::vector<typename Tt::Input, HugePageAllocator<typename Tt::Input>> in;
  in.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i) in.push_back(Tt::make(sites[i], i));
  if (!one_at_a_time) {
    tr.insert(in.begin(), in.end());
    return;
  }
  typename Tr::Cell_handle hint;
  for (const auto& p : in) {
    auto v = tr.insert(p.first, hint);
    if (v != typename Tr::Vertex_handle()) {
      v->info() = p.second;
      hint = v->cell();
    }
  }
}

std::string axis_name(std::size_t k) { return std::string(1, "xyz"[k]); }

// Open or walled packing: every finite cell, hull faces marked.
template <class Tr>
Tessellation tessellate_open(const std::vector<Site>& sites, const Options& opt, Tessellation t) {
  Tr tr;
  triangulate(tr, sites, opt.one_at_a_time);
  if (tr.dimension() < 3)
    throw std::invalid_argument("tessellate: the " + std::to_string(sites.size()) +
                                " positions are coplanar (a 3D tessellation needs 4 points not in one plane)");
  t.hidden = sites.size() - tr.number_of_vertices();
  t.cells.reserve(tr.number_of_finite_cells());
  t.hull_faces.reserve(tr.number_of_finite_cells());
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    Cell cell;
    std::uint8_t hull = 0;
    for (int k = 0; k < 4; ++k) {
      cell[k] = sites[c->vertex(k)->info()].node;
      if (tr.is_infinite(c->neighbor(k))) hull |= std::uint8_t(1u << k);
    }
    t.cells.push_back(cell);
    t.hull_faces.push_back(hull);
  }
  return t;
}

// Periodic packing through images (see the header for the completeness argument).
template <class Tr>
bool tessellate_periodic_round(const Input& in, const std::vector<std::uint32_t>& order, const Options& opt, double margin,
                               Tessellation& t) {
  const std::size_t n = in.position.size();
  const double lmax = std::max({in.box_length[0], in.box_length[1], in.box_length[2]});
  std::array<int, 3> kmax{};
  for (std::size_t a = 0; a < 3; ++a) {
    kmax[a] = int(std::ceil(margin / in.box_length[a]));
    if (kmax[a] > 60)
      throw std::runtime_error("tessellate: the margin " + std::to_string(margin) + " needs " + std::to_string(kmax[a]) + " images along " +
                               axis_name(a) + " (at most 60): too few spheres in the box");
  }
  const int kk = std::max({kmax[0], kmax[1], kmax[2]});
  // Dyadic grid: all |q + k L| < (2K + 3) L_max < 2^50 h, so sums of grid values are exact doubles.
  const double h = std::ldexp(1.0, std::ilogb((2 * kk + 3) * lmax) + 1 - 50);
  auto grid = [h](double x) { return std::nearbyint(x / h) * h; };
  std::array<double, 3> lq{};
  for (std::size_t a = 0; a < 3; ++a) lq[a] = grid(in.box_length[a]);

  double w_max = 0;
  std::vector<Site> sites;
  sites.reserve(std::size_t(double(n) * (1.0 + 8.0 * margin / lmax)) + 64);
  for (std::uint32_t idx = 0; idx < n; ++idx) {
    const std::uint32_t i = order[idx];
    const double w = t.kind == Kind::regular ? in.radius[i] * in.radius[i] : 0.0;
    w_max = std::max(w_max, w);
    std::array<double, 3> q{};
    for (std::size_t a = 0; a < 3; ++a) q[a] = grid(in.position[i][a]);
    for (int i0 = -kmax[0]; i0 <= kmax[0]; ++i0) {
      const double x = q[0] + i0 * lq[0];
      if (x < -margin || x >= lq[0] + margin) continue;
      for (int i1 = -kmax[1]; i1 <= kmax[1]; ++i1) {
        const double y = q[1] + i1 * lq[1];
        if (y < -margin || y >= lq[1] + margin) continue;
        for (int i2 = -kmax[2]; i2 <= kmax[2]; ++i2) {
          const double z = q[2] + i2 * lq[2];
          if (z < -margin || z >= lq[2] + margin) continue;
          sites.push_back(Site{{x, y, z}, w, Node{i, Image{std::int8_t(i0), std::int8_t(i1), std::int8_t(i2)}}});
        }
      }
    }
  }
  // Locality: the images of a sphere lie far apart, so keep each image block together (the spheres in their
  // given order within it); the cells' lookups of their sites then stay near each other in memory. The
  // triangulation itself does not depend on the insertion order (symbolic perturbation). one_at_a_time keeps
  // the caller's order literally.
  if (!opt.one_at_a_time)
    std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.node.image < b.node.image; });
  Tr tr;
  triangulate(tr, sites, opt.one_at_a_time);
  t.imaged_points = sites.size();
  t.margin = margin;

  const double slack = 1e-9 * lmax;
  auto ball_inside = [&](const D3& c, double r2, const Image& shift) {
    const double r = std::sqrt(r2);
    for (std::size_t a = 0; a < 3; ++a) {
      const double ca = c[a] - shift[a] * lq[a];
      if (ca - r < -margin + slack || ca + r > lq[a] + margin - slack) return false;
    }
    return true;
  };
  auto cell_sites = [&](typename Tr::Cell_handle c) {
    std::array<const Site*, 4> s{};
    for (int k = 0; k < 4; ++k) s[k] = &sites[c->vertex(k)->info()];
    return s;
  };
  auto canonical = [](const std::array<const Site*, 4>& s) {
    const Site* best = s[0];
    for (int k = 1; k < 4; ++k)
      if (node_less(s[k]->node, best->node)) best = s[k];
    return best->node.image;
  };
  const Image zero{0, 0, 0};
  auto check = [&](typename Tr::Cell_handle c) {
    std::int8_t& state = c->info().state;
    if (state < 0) {
      const auto cs = cell_sites(c);
      const auto [cc, cr2] = test_ball(cs, w_max);
      state = std::int8_t((ball_inside(cc, cr2, zero) ? 1 : 0) | (ball_inside(cc, cr2, canonical(cs)) ? 2 : 0));
    }
    return state;
  };

  t.cells.clear();
  t.hull_faces.clear();
  // About n / imaged of CGAL's cells are kept; reserving all of them costs address space only (untouched
  // pages are never faulted in), and spares the copies of a growing vector.
  t.cells.reserve(tr.number_of_finite_cells());
  t.hull_faces.reserve(tr.number_of_finite_cells());
  std::vector<std::uint32_t> sphere_seen(n, 0);
  for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c) {
    const auto s = cell_sites(c);
    if (canonical(s) != zero) continue;
    if (!(check(c) & 1)) return false;
    for (int k = 0; k < 4; ++k) {
      const auto nb = c->neighbor(k);
      if (tr.is_infinite(nb)) return false;
      if (check(nb) != 3) return false;
    }
    Cell cell;
    for (int k = 0; k < 4; ++k) {
      cell[k] = s[k]->node;
      sphere_seen[cell[k].sphere] = 1;
    }
    t.cells.push_back(cell);
    t.hull_faces.push_back(0);
  }
  t.hidden = n - std::size_t(std::accumulate(sphere_seen.begin(), sphere_seen.end(), std::size_t(0)));
  return true;
}

// Cells in the order of their smallest sphere (a stable counting sort): the edge table and the geometry
// that walk the cells then touch the spheres nearly in order instead of in CGAL's storage order.
void sort_cells_by_sphere(Tessellation& t) {
  const std::size_t nc = t.cells.size();
  std::vector<std::uint32_t> key(nc), start(t.spheres + 1, 0);
  for (std::size_t c = 0; c < nc; ++c) {
    const Cell& cell = t.cells[c];
    key[c] = std::min({cell[0].sphere, cell[1].sphere, cell[2].sphere, cell[3].sphere});
    ++start[key[c] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Cell> cells(nc);
  std::vector<std::uint8_t> hull(t.hull_faces.size());
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t to = start[key[c]]++;
    cells[to] = t.cells[c];
    if (!hull.empty()) hull[to] = t.hull_faces[c];
  }
  t.cells = std::move(cells);
  t.hull_faces = std::move(hull);
}

template <class Tr>
Tessellation run(const Input& in, const Options& opt, Tessellation t) {
  const std::size_t n = in.position.size();
  std::vector<std::uint32_t> order = opt.order;
  if (order.empty()) {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0u);
  }
  if (in.boundary != core::Boundary::periodic) {
    std::vector<Site> sites;
    sites.reserve(n);
    for (const auto i : order) {
      const double w = t.kind == Kind::regular ? in.radius[i] * in.radius[i] : 0.0;
      sites.push_back(Site{in.position[i], w, Node{i, Image{0, 0, 0}}});
    }
    return tessellate_open<Tr>(sites, opt, std::move(t));
  }
  const double volume = in.box_length[0] * in.box_length[1] * in.box_length[2];
  double margin = opt.margin_spacings * std::cbrt(volume / double(n));
  for (int round = 1; round <= 6; ++round, margin *= 1.5) {
    t.rounds = round;
    if (tessellate_periodic_round<Tr>(in, order, opt, margin, t)) return t;
  }
  throw std::runtime_error("tessellate: no margin up to " + std::to_string(margin) +
                           " makes every kept cell's circumball lie inside the imaged region");
}

}  // namespace

Tessellation tessellate(const Input& in, Kind kind, const Options& opt) {
  const std::size_t n = in.position.size();
  if (n < 4) throw std::invalid_argument("tessellate: " + std::to_string(n) + " positions (at least 4 are needed)");
  if (n >= (std::size_t(1) << 31)) throw std::invalid_argument("tessellate: " + std::to_string(n) + " positions (at most 2^31)");
  if (kind == Kind::regular && in.radius.size() != n)
    throw std::invalid_argument("tessellate: " + std::to_string(in.radius.size()) + " radii for " + std::to_string(n) +
                                " positions (a regular triangulation needs one radius per sphere)");
  if (!opt.order.empty()) {
    std::vector<char> seen(n, 0);
    bool ok = opt.order.size() == n;
    for (const auto i : opt.order) ok = ok && i < n && !seen[i] && (seen[i] = 1);
    if (!ok) throw std::invalid_argument("tessellate: options.order is not a permutation of 0.." + std::to_string(n - 1));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < 3; ++a) {
      const double x = in.position[i][a];
      if (!std::isfinite(x))
        throw std::invalid_argument("tessellate: position " + axis_name(a) + " of sphere " + std::to_string(i + 1) + " is " +
                                    std::to_string(x) + " (must be finite)");
      if (in.boundary == core::Boundary::periodic && !(x >= 0 && x <= in.box_length[a]))
        throw std::invalid_argument("tessellate: position " + axis_name(a) + " = " + std::to_string(x) + " of sphere " +
                                    std::to_string(i + 1) + " is outside the periodic box [0, " + std::to_string(in.box_length[a]) +
                                    "] (wrap positions first)");
    }
  if (in.boundary == core::Boundary::periodic)
    for (std::size_t a = 0; a < 3; ++a)
      if (!(in.box_length[a] > 0) || !std::isfinite(in.box_length[a]))
        throw std::invalid_argument("tessellate: box length along " + axis_name(a) + " is " + std::to_string(in.box_length[a]) +
                                    " (must be finite and > 0)");
  Tessellation t;
  t.kind = kind;
  t.boundary = in.boundary;
  t.spheres = n;
  if (kind == Kind::regular) {
    t = run<RT>(in, opt, std::move(t));
  } else {
    t = run<DT>(in, opt, std::move(t));
    sort_cells_by_sphere(t);  // first, so that the re-split pass too walks the cells in sphere order
    const std::size_t resplit = opt.resplit_octahedra ? resplit_degenerate_octahedra(in, t) : 0;
    if (opt.resplit_count) *opt.resplit_count = resplit;
    return t;
  }
  sort_cells_by_sphere(t);
  return t;
}

}  // namespace grainproof::tessellation
