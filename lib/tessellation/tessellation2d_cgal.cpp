// CGAL's 2D Delaunay and regular triangulations behind lib/tessellation/tessellation2d.hpp (with
// tessellation_cgal.cpp the only translation units of lib/ that include CGAL's triangulation headers).
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "lib/tessellation/tessellation2d.hpp"

namespace grainproof::tessellation {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using WPoint = K::Weighted_point_2;

struct DiskCheck {
  std::int8_t state = -1;  // -1: not yet computed; bit 0 inside, bit 1 inside when canonically translated
};

using DVb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using DFb = CGAL::Triangulation_face_base_with_info_2<DiskCheck, K>;
using DTds = CGAL::Triangulation_data_structure_2<DVb, DFb>;
using DT = CGAL::Delaunay_triangulation_2<K, DTds>;

using RVb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K, CGAL::Regular_triangulation_vertex_base_2<K>>;
using RFb = CGAL::Triangulation_face_base_with_info_2<DiskCheck, K, CGAL::Regular_triangulation_face_base_2<K>>;
using RTds = CGAL::Triangulation_data_structure_2<RVb, RFb>;
using RT = CGAL::Regular_triangulation_2<K, RTds>;

using D2 = std::array<double, 2>;

struct Site {
  D2 q;
  double w;  // r^2 (regular), 0 (Delaunay)
  Node node;
};

template <class Tr>
struct Traits;
template <>
struct Traits<DT> {
  using Input = std::pair<Point, std::uint32_t>;
  static Input make(const Site& s, std::uint32_t i) { return {Point(s.q[0], s.q[1]), i}; }
};
template <>
struct Traits<RT> {
  using Input = std::pair<WPoint, std::uint32_t>;
  static Input make(const Site& s, std::uint32_t i) { return {WPoint(Point(s.q[0], s.q[1]), s.w), i}; }
};

template <class Tr>
void triangulate(Tr& tr, const std::vector<Site>& sites) {
  using Tt = Traits<Tr>;
  std::vector<typename Tt::Input> in;
  in.reserve(sites.size());
  for (std::uint32_t i = 0; i < sites.size(); ++i) in.push_back(Tt::make(sites[i], i));
  tr.insert(in.begin(), in.end());
}

// The disk whose emptiness makes a triangle a true triangle: the circumdisk, or for weights the orthodisk
// enlarged by the largest weight. In double: it only decides whether to trust a triangle, with a slack far
// above its rounding error.
std::pair<D2, double> test_disk(const std::array<const Site*, 3>& s, double w_max) {
  const D2 e1{s[1]->q[0] - s[0]->q[0], s[1]->q[1] - s[0]->q[1]};
  const D2 e2{s[2]->q[0] - s[0]->q[0], s[2]->q[1] - s[0]->q[1]};
  const double r1 = 0.5 * (e1[0] * e1[0] + e1[1] * e1[1] + s[0]->w - s[1]->w);
  const double r2 = 0.5 * (e2[0] * e2[0] + e2[1] * e2[1] + s[0]->w - s[2]->w);
  const double det = e1[0] * e2[1] - e1[1] * e2[0];
  const D2 c{(r1 * e2[1] - r2 * e1[1]) / det, (e1[0] * r2 - e2[0] * r1) / det};
  const double rr = c[0] * c[0] + c[1] * c[1] - s[0]->w + w_max;
  return {{c[0] + s[0]->q[0], c[1] + s[0]->q[1]}, std::max(rr, 0.0)};
}

std::string axis_name(std::size_t k) { return std::string(1, "xy"[k]); }

template <class Tr>
void tessellate_open(const std::vector<Site>& sites, Tessellation2d& t) {
  Tr tr;
  triangulate(tr, sites);
  if (tr.dimension() < 2)
    throw std::invalid_argument("tessellate2d: the " + std::to_string(sites.size()) +
                                " positions lie on one line (a 2D tessellation needs 3 points not on a line)");
  t.hidden = sites.size() - tr.number_of_vertices();
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) tri[k] = sites[f->vertex(k)->info()].node;
    t.triangles.push_back(tri);
  }
}

template <class Tr>
bool tessellate_periodic_round(const Input2d& in, double margin, Tessellation2d& t) {
  const std::size_t n = in.position.size();
  const double lmax = std::max(in.box_length[0], in.box_length[1]);
  std::array<int, 2> kmax{};
  for (std::size_t a = 0; a < 2; ++a) {
    kmax[a] = int(std::ceil(margin / in.box_length[a]));
    if (kmax[a] > 60)
      throw std::runtime_error("tessellate2d: the margin " + std::to_string(margin) + " needs " + std::to_string(kmax[a]) +
                               " images along " + axis_name(a) + " (at most 60): too few disks in the box");
  }
  const int kk = std::max(kmax[0], kmax[1]);
  // Dyadic grid (as in 3D): all |q + k L| < (2K + 3) L_max < 2^50 h, so every image is an exact double.
  const double h = std::ldexp(1.0, std::ilogb((2 * kk + 3) * lmax) + 1 - 50);
  auto grid = [h](double x) { return std::nearbyint(x / h) * h; };
  const D2 lq{grid(in.box_length[0]), grid(in.box_length[1])};
  double w_max = 0;
  std::vector<Site> sites;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double w = t.kind == Kind::regular ? in.radius[i] * in.radius[i] : 0.0;
    w_max = std::max(w_max, w);
    const D2 q{grid(in.position[i][0]), grid(in.position[i][1])};
    for (int i0 = -kmax[0]; i0 <= kmax[0]; ++i0) {
      const double x = q[0] + i0 * lq[0];
      if (x < -margin || x >= lq[0] + margin) continue;
      for (int i1 = -kmax[1]; i1 <= kmax[1]; ++i1) {
        const double y = q[1] + i1 * lq[1];
        if (y < -margin || y >= lq[1] + margin) continue;
        sites.push_back(Site{{x, y}, w, Node{i, Image{std::int8_t(i0), std::int8_t(i1), 0}}});
      }
    }
  }
  Tr tr;
  triangulate(tr, sites);
  t.imaged_points = sites.size();
  t.margin = margin;
  if (tr.dimension() < 2) return false;
  const double slack = 1e-9 * lmax;
  auto disk_inside = [&](const D2& c, double r2, const Image& shift) {
    const double r = std::sqrt(r2);
    for (std::size_t a = 0; a < 2; ++a) {
      const double ca = c[a] - shift[a] * lq[a];
      if (ca - r < -margin + slack || ca + r > lq[a] + margin - slack) return false;
    }
    return true;
  };
  auto face_sites = [&](typename Tr::Face_handle f) {
    return std::array<const Site*, 3>{&sites[f->vertex(0)->info()], &sites[f->vertex(1)->info()], &sites[f->vertex(2)->info()]};
  };
  auto canonical = [](const std::array<const Site*, 3>& s) {
    const Site* best = s[0];
    for (int k = 1; k < 3; ++k)
      if (node_less(s[k]->node, best->node)) best = s[k];
    return best->node.image;
  };
  const Image zero{0, 0, 0};
  auto check = [&](typename Tr::Face_handle f) {
    std::int8_t& state = f->info().state;
    if (state < 0) {
      const auto fs = face_sites(f);
      const auto [c, r2] = test_disk(fs, w_max);
      state = std::int8_t((disk_inside(c, r2, zero) ? 1 : 0) | (disk_inside(c, r2, canonical(fs)) ? 2 : 0));
    }
    return state;
  };
  t.triangles.clear();
  std::vector<char> seen(n, 0);
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    const auto s = face_sites(f);
    if (canonical(s) != zero) continue;
    if (!(check(f) & 1)) return false;
    for (int k = 0; k < 3; ++k) {
      const auto nb = f->neighbor(k);
      if (tr.is_infinite(nb)) return false;
      if (check(nb) != 3) return false;
    }
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      tri[k] = s[k]->node;
      seen[tri[k].sphere] = 1;
    }
    t.triangles.push_back(tri);
  }
  t.hidden = n - std::size_t(std::count(seen.begin(), seen.end(), 1));
  return true;
}

template <class Tr>
void run(const Input2d& in, const Options2d& opt, Tessellation2d& t) {
  const std::size_t n = in.position.size();
  if (in.boundary != core::Boundary::periodic) {
    std::vector<Site> sites;
    sites.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i)
      sites.push_back(Site{in.position[i], t.kind == Kind::regular ? in.radius[i] * in.radius[i] : 0.0, Node{i, Image{0, 0, 0}}});
    tessellate_open<Tr>(sites, t);
    return;
  }
  double margin = opt.margin_spacings * std::sqrt(in.box_length[0] * in.box_length[1] / double(n));
  for (int round = 1; round <= 6; ++round, margin *= 1.5) {
    t.rounds = round;
    if (tessellate_periodic_round<Tr>(in, margin, t)) return;
  }
  throw std::runtime_error("tessellate2d: no margin up to " + std::to_string(margin) +
                           " makes every kept triangle's circumdisk lie inside the imaged region");
}

// Triangles in a deterministic order: each rotated so that its smallest node comes first (keeping the
// counter-clockwise order), then sorted by their nodes.
void canonical_order(Tessellation2d& t) {
  for (auto& tri : t.triangles) {
    int first = 0;
    for (int k = 1; k < 3; ++k)
      if (node_less(tri[k], tri[first])) first = k;
    std::rotate(tri.begin(), tri.begin() + first, tri.end());
  }
  std::sort(t.triangles.begin(), t.triangles.end(), [](const Triangle& a, const Triangle& b) {
    for (int k = 0; k < 3; ++k) {
      if (node_less(a[k], b[k])) return true;
      if (node_less(b[k], a[k])) return false;
    }
    return false;
  });
}

}  // namespace

Tessellation2d tessellate2d(const Input2d& in, Kind kind, const Options2d& opt) {
  const std::size_t n = in.position.size();
  if (n < 3) throw std::invalid_argument("tessellate2d: " + std::to_string(n) + " positions (at least 3 are needed)");
  if (n >= (std::size_t(1) << 31)) throw std::invalid_argument("tessellate2d: " + std::to_string(n) + " positions (at most 2^31)");
  if (kind == Kind::regular && in.radius.size() != n)
    throw std::invalid_argument("tessellate2d: " + std::to_string(in.radius.size()) + " radii for " + std::to_string(n) +
                                " positions (a regular triangulation needs one radius per disk)");
  if (in.boundary == core::Boundary::periodic)
    for (std::size_t a = 0; a < 2; ++a)
      if (!(in.box_length[a] > 0) || !std::isfinite(in.box_length[a]))
        throw std::invalid_argument("tessellate2d: box length along " + axis_name(a) + " is " + std::to_string(in.box_length[a]) +
                                    " (must be finite and > 0)");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < 2; ++a) {
      const double x = in.position[i][a];
      if (!std::isfinite(x))
        throw std::invalid_argument("tessellate2d: position " + axis_name(a) + " of disk " + std::to_string(i + 1) + " is " +
                                    std::to_string(x) + " (must be finite)");
      if (in.boundary == core::Boundary::periodic && !(x >= 0 && x <= in.box_length[a]))
        throw std::invalid_argument("tessellate2d: position " + axis_name(a) + " = " + std::to_string(x) + " of disk " +
                                    std::to_string(i + 1) + " is outside the periodic box [0, " + std::to_string(in.box_length[a]) +
                                    "] (wrap positions first)");
    }
  Tessellation2d t;
  t.kind = kind;
  t.boundary = in.boundary;
  t.spheres = n;
  if (kind == Kind::regular)
    run<RT>(in, opt, t);
  else
    run<DT>(in, opt, t);
  canonical_order(t);
  return t;
}

EdgeTable2d edge_table2d(const Tessellation2d& t, const std::vector<char>& use) {
  if (!use.empty() && use.size() != t.triangles.size())
    throw std::invalid_argument("edge_table2d: use has " + std::to_string(use.size()) + " entries for " +
                                std::to_string(t.triangles.size()) + " triangles (one per triangle or none)");
  struct Ref {
    Edge edge;
    std::uint32_t tri;
    std::uint8_t k;
    std::int8_t sign;
  };
  std::vector<Ref> refs;
  refs.reserve(3 * t.triangles.size());
  for (std::uint32_t c = 0; c < t.triangles.size(); ++c) {
    if (!use.empty() && !use[c]) continue;
    const Triangle& tri = t.triangles[c];
    for (std::uint8_t k = 0; k < 3; ++k) {
      const Node& a = tri[triangle_edges[k][0]];
      const Node& b = tri[triangle_edges[k][1]];
      Edge e{a.sphere, b.sphere, Image{std::int8_t(b.image[0] - a.image[0]), std::int8_t(b.image[1] - a.image[1]), 0}};
      std::int8_t sign = 1;
      if (a.sphere > b.sphere || (a.sphere == b.sphere && e.r < Image{0, 0, 0})) {
        e = Edge{b.sphere, a.sphere, Image{std::int8_t(-e.r[0]), std::int8_t(-e.r[1]), 0}};
        sign = -1;
      }
      refs.push_back(Ref{e, c, k, sign});
    }
  }
  const auto key = [](const Edge& e) { return std::tie(e.m, e.n, e.r); };
  std::stable_sort(refs.begin(), refs.end(), [&](const Ref& x, const Ref& y) { return key(x.edge) < key(y.edge); });
  EdgeTable2d et;
  et.triangle_edge.assign(t.triangles.size(), {0, 0, 0});
  et.triangle_edge_sign.assign(t.triangles.size(), {0, 0, 0});
  for (std::size_t r = 0; r < refs.size(); ++r) {
    if (r == 0 || key(refs[r].edge) != key(refs[r - 1].edge)) {
      et.edges.push_back(refs[r].edge);
      et.triangles_around.push_back(0);
    }
    const auto index = std::uint32_t(et.edges.size() - 1);
    ++et.triangles_around[index];
    et.triangle_edge[refs[r].tri][refs[r].k] = index;
    et.triangle_edge_sign[refs[r].tri][refs[r].k] = refs[r].sign;
  }
  return et;
}

}  // namespace grainproof::tessellation
