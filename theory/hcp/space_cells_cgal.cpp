// The Delaunay holes of the exact HCP from CGAL's exact Delaunay triangulation, on which Bagi's space cells are
// built (see space_cells.hpp; the space cells themselves are in space_cell_system.cpp). The only translation
// unit that includes CGAL's triangulation headers for this.
#include "theory/hcp/space_cells.hpp"
#include "theory/hcp/space_cells_internal.hpp"

// clang-format off
#include "theory/exact/q23_cgal.hpp"  // before any CGAL kernel: makes Q23 a CGAL number type
// clang-format on

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

namespace grainproof::theory {

namespace {

using namespace space_cells_internal;

using K = CGAL::Simple_cartesian<Q23>;
using Delaunay = CGAL::Delaunay_triangulation_3<K>;

// ---- the exact Delaunay triangulation --------------------------------------------------------------------

K::Point_3 to_point(const V3& p) { return {p[0], p[1], p[2]}; }
V3 to_v3(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

// Circumcenter c of a tetrahedron: 2 (p_i - p_0) . c = |p_i|^2 - |p_0|^2, i = 1, 2, 3 (exact).
V3 circumcenter(const Tet& t) {
  math::Mat<Q23, 3, 3> A;
  math::Mat<Q23, 3, 1> rhs;
  for (std::size_t i = 0; i < 3; ++i) {
    const V3 e = t[i + 1] - t[0];
    for (std::size_t j = 0; j < 3; ++j) A(i, j) = Q23(2) * e[j];
    rhs(i, 0) = math::norm2(t[i + 1]) - math::norm2(t[0]);
  }
  const auto c = math::solve_exact(A, rhs);
  return {c(0, 0), c(1, 0), c(2, 0)};
}

std::vector<Tet> finite_cells(const Delaunay& dt) {
  std::vector<Tet> out;
  out.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    Tet t;
    for (int i = 0; i < 4; ++i) t[static_cast<std::size_t>(i)] = to_v3(c->vertex(i)->point());
    out.push_back(sorted(t));
  }
  std::sort(out.begin(), out.end(), tet_less);
  return out;
}

bool contains(const Tet& t, const V3& p) { return std::find(t.begin(), t.end(), p) != t.end(); }

// Keep a cell when its circumball lies in the patch ball: radius <= 3/4 and |center| <= patch_radius - 3/4.
// The ball is then empty of lattice points, so the cell is one of the lattice's Delaunay holes; and every
// hole with such a center (radius sqrt(3/8) or sqrt(1/2), both < 3/4) has all its vertices and an empty
// ball in the patch, so none is missed.
std::map<V3, std::vector<Tet>, V3Less> holes_by_center(const std::vector<Tet>& cells) {
  const Q23 center_bound = (Q23(patch_radius) - Q23::rational(3, 4)) * (Q23(patch_radius) - Q23::rational(3, 4));
  std::map<V3, std::vector<Tet>, V3Less> by_center;
  for (const auto& t : cells) {
    const V3 c = circumcenter(t);
    if (math::norm2(t[0] - c) > Q23::rational(9, 16) || math::norm2(c) > center_bound) continue;
    by_center[c].push_back(t);
  }
  return by_center;
}

// The 3 diagonals of octahedron o (A end first) and which one the 4 cells of `group` share (CGAL's split).
void find_diagonals(OctahedralHole& o, const std::vector<Tet>& group) {
  int nd = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j) {
      if (math::norm2(o.vertex[i] - o.vertex[j]) != Q23(2)) continue;
      if (nd == 3) throw std::logic_error("delaunay_holes: octahedron with more than 3 diagonals");
      V3 p = o.vertex[i], q = o.vertex[j];
      if (layer_of(p) == layer_of(q)) throw std::logic_error("delaunay_holes: diagonal between one sublattice");
      if (layer_of(p) == Layer::B) std::swap(p, q);
      o.diagonal[static_cast<std::size_t>(nd)] = {p, q};
      const bool shared = std::all_of(group.begin(), group.end(), [&](const Tet& t) { return contains(t, p) && contains(t, q); });
      if (shared) o.cgal_diagonal = nd;
      ++nd;
    }
  if (nd != 3 || o.cgal_diagonal < 0)
    throw std::logic_error("delaunay_holes: octahedron at " + vec_str(o.center) + " is not split along a diagonal");
}

// upper: the three A vertices lie below the three B vertices
bool is_upper(const OctahedralHole& o) {
  Q23 max_a = Q23(-100), min_b = Q23(100), max_b = Q23(-100), min_a = Q23(100);
  for (const auto& v : o.vertex) {
    if (layer_of(v) == Layer::A) {
      max_a = std::max(max_a, v[2]);
      min_a = std::min(min_a, v[2]);
    } else {
      max_b = std::max(max_b, v[2]);
      min_b = std::min(min_b, v[2]);
    }
  }
  if (max_a < min_b) return true;
  if (max_b < min_a) return false;
  throw std::logic_error("delaunay_holes: octahedron at " + vec_str(o.center) + " is neither upper nor lower");
}

// The octahedral hole of the 4 cells `group` around center c (radius^2 r2), checked.
OctahedralHole octahedral_hole(const V3& c, const std::vector<Tet>& group, const Q23& r2) {
  if (group.size() != 4 || r2 != Q23::rational(1, 2))
    throw std::logic_error("delaunay_holes: " + std::to_string(group.size()) + " cells share the circumcenter " + vec_str(c) +
                           " (radius^2 " + r2.str() + "); an octahedral hole has 4, radius^2 1/2");
  std::set<V3, V3Less> vs;
  for (const auto& t : group) vs.insert(t.begin(), t.end());
  if (vs.size() != 6) throw std::logic_error("delaunay_holes: octahedron at " + vec_str(c) + " has no 6 vertices");
  OctahedralHole o;
  o.center = c;
  std::copy(vs.begin(), vs.end(), o.vertex.begin());
  find_diagonals(o, group);
  o.upper = is_upper(o);
  return o;
}

// Name CGAL's choice by the octahedra around sphere 1 and check that it is one direction per class.
void name_cgal_choice(DelaunayHoles& out) {
  auto cgal_direction = [](const OctahedralHole& o) {
    const auto& d = o.diagonal[static_cast<std::size_t>(o.cgal_diagonal)];
    return d.second - d.first;
  };
  auto name_of = [](const std::array<Diagonal, 3>& list, const V3& dir) -> std::string {
    for (const auto& d : list)
      if (direction(d) == dir) return d.name;
    return "";
  };
  const auto& s = numbered();
  std::optional<V3> up_dir, low_dir;
  for (const auto& o : out.octahedra) {
    auto has = [&](int q) { return std::find(o.vertex.begin(), o.vertex.end(), s[q]) != o.vertex.end(); };
    if (o.upper && has(1) && has(2) && has(7) && has(8) && has(10) && has(14)) {
      up_dir = cgal_direction(o);
      out.cgal_upper_diagonal = name_of(upper_diagonals, *up_dir);
    }
    if (!o.upper && has(1) && has(2) && has(7) && has(11) && has(13) && has(15)) {
      low_dir = cgal_direction(o);
      out.cgal_lower_diagonal = name_of(lower_diagonals, *low_dir);
    }
  }
  if (!up_dir || !low_dir) throw std::logic_error("delaunay_holes: the octahedra around sphere 1 are missing");
  out.cgal_translation_consistent = std::all_of(out.octahedra.begin(), out.octahedra.end(),
                                                [&](const auto& o) { return cgal_direction(o) == (o.upper ? *up_dir : *low_dir); });
}

DelaunayHoles compute_holes() {
  const std::vector<V3> points = space_cell_patch();
  Delaunay dt;
  for (const auto& p : points) dt.insert(to_point(p));
  if (!dt.is_valid()) throw std::logic_error("delaunay_holes: CGAL reports an invalid triangulation");
  const std::vector<Tet> cells = finite_cells(dt);

  DelaunayHoles out;
  out.patch_points = points.size();
  out.finite_cells = cells.size();
  for (const auto& [c, group] : holes_by_center(cells)) {
    const Q23 r2 = math::norm2(group.front()[0] - c);
    if (group.size() == 1) {
      if (r2 != Q23::rational(3, 8))
        throw std::logic_error("delaunay_holes: tetrahedral hole at " + vec_str(c) + " has circumradius^2 " + r2.str() + ", expected 3/8");
      out.tetrahedral_holes.push_back(group.front());
      continue;
    }
    out.octahedra.push_back(octahedral_hole(c, group, r2));
  }
  name_cgal_choice(out);
  return out;
}

}  // namespace

std::vector<V3> space_cell_patch() {
  static const std::vector<V3> patch = [] {
    const Q23 r2 = Q23(patch_radius * patch_radius);
    auto ball = [&](int ni, int nj, int nk) {
      std::vector<V3> out;
      for (const auto& s : hcp_patch(ni, nj, nk))
        if (math::norm2(s.position) <= r2) out.push_back(s.position);
      return out;
    };
    auto pts = ball(patch_radius + 2, patch_radius + 2, patch_radius / 2 + 1);
    // The ball must hold every lattice point within patch_radius: a larger patch finds no more.
    if (ball(patch_radius + 3, patch_radius + 3, patch_radius / 2 + 2).size() != pts.size())
      throw std::logic_error("space_cell_patch: hcp_patch too small for the ball of radius patch_radius");
    return pts;
  }();
  return patch;
}

const DelaunayHoles& delaunay_holes() {
  static const DelaunayHoles holes = compute_holes();
  return holes;
}

std::vector<std::array<V3, 4>> delaunay_cells(const std::vector<V3>& points) {
  Delaunay dt;
  for (const auto& p : points) dt.insert(to_point(p));
  return finite_cells(dt);
}

}  // namespace grainproof::theory
