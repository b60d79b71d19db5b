// Exact Dirichlet (Voronoi) cells of HCP spheres, the Dirichlet centers of the Delaunay cells and Satake's
// dual branch vectors (thesis secs. 2.4, 5.3.3). Everything is exact in Q(sqrt2, sqrt3), so every comparison
// is exact equality: no tolerances anywhere in this file. Expected values are derived from the lattice by
// an independent route (another formula, another construction), never typed in from the thesis.
#include "theory/hcp/dirichlet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "theory/hcp/contacts.hpp"

namespace grainproof::theory {
namespace {

V3 rot180(const V3& v) { return {-v[0], -v[1], v[2]}; }
V3 rot120(const V3& v) {
  const Q23 c = Q23::rational(-1, 2), s = Q23::sqrt3() / Q23(2);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]};
}
V3 mirror_z(const V3& v) { return {v[0], v[1], -v[2]}; }

bool contains(const std::vector<V3>& set, const V3& v) { return std::find(set.begin(), set.end(), v) != set.end(); }
bool same_set(const std::vector<V3>& a, const std::vector<V3>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& v : a)
    if (!contains(b, v)) return false;
  return true;
}
template <class F>
std::vector<V3> mapped(const std::vector<V3>& pts, F f) {
  std::vector<V3> out;
  for (const auto& p : pts) out.push_back(f(p));
  return out;
}

// Lattice sites around the sphere of `layer` (offsets, origin excluded) with |p|^2 <= r2max, from a patch
// much larger than that ball.
std::vector<V3> lattice_sites(Layer layer, const Q23& r2max) {
  const V3 center = layer == Layer::A ? V3{} : hcp_b_offset();
  std::vector<V3> out;
  for (const auto& s : hcp_patch(7, 7, 3)) {
    const V3 p = s.position - center;
    const Q23 r2 = math::norm2(p);
    if (!r2.is_zero() && r2 <= r2max) out.push_back(p);
  }
  return out;
}

// Volume of the periodic two-sphere cell from the lattice vectors alone: |det(a1, a2, c)|.
Q23 periodic_cell_volume() { return abs(math::dot(hcp_a1(), math::cross(hcp_a2(), hcp_c()))); }

std::size_t contact_index(const std::string& label) {
  const auto& l = contact_labels();
  return static_cast<std::size_t>(std::find(l.begin(), l.end(), label) - l.begin());
}

template <class Fn>
void expect_throw_mentioning(Fn fn, const std::string& needle) {
  try {
    fn();
    ADD_FAILURE() << "expected std::invalid_argument mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

class DirichletLayer : public ::testing::TestWithParam<Layer> {};
INSTANTIATE_TEST_SUITE_P(AB, DirichletLayer, ::testing::Values(Layer::A, Layer::B),
                         [](const auto& info) { return info.param == Layer::A ? "A" : "B"; });

// ---------------------------------------------------------------------------------------------------
// The cell

TEST_P(DirichletLayer, CellIsATrapezoRhombicDodecahedron) {
  const auto cell = dirichlet_cell(GetParam());
  ASSERT_EQ(cell.faces.size(), 12u);
  EXPECT_EQ(cell.vertices.size(), 14u);
  std::size_t edges2 = 0;
  for (std::size_t c = 0; c < 12; ++c) {
    const auto& f = cell.faces[c];
    ASSERT_EQ(f.polygon.size(), 4u) << contact_labels()[c];  // every bisector of the 12 is a real face
    edges2 += f.polygon.size();
    EXPECT_EQ(f.shape, c < 6 ? "trapezoid" : "rhombus") << contact_labels()[c];
  }
  // Euler: V - E + F = 2 for a closed convex polyhedron.
  EXPECT_EQ(static_cast<long>(cell.vertices.size()) - static_cast<long>(edges2 / 2) + 12, 2);
}

TEST_P(DirichletLayer, FacesAreCounterClockwiseAndConsistentlyOriented) {
  const auto cell = dirichlet_cell(GetParam());
  // Each face: area vector = +S n (counter-clockwise seen from outside).
  for (const auto& f : cell.faces) EXPECT_EQ(polygon_area_vector(f.polygon), f.normal * f.area);
  // Each directed edge appears exactly once and its reverse exactly once: a consistently oriented closed surface.
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (const auto& f : cell.faces)
    for (std::size_t i = 0; i < f.corners.size(); ++i) ++directed[{f.corners[i], f.corners[(i + 1) % f.corners.size()]}];
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
}

TEST_P(DirichletLayer, SecondShellBisectorsDoNotCutTheCell) {
  const Layer layer = GetParam();
  const auto cell = dirichlet_cell(layer);
  // (a) Every corner lies in the half-space x . p <= |p|^2/2 of every site of the ball |p|^2 <= 8.
  const auto ball = lattice_sites(layer, Q23(8));
  Q23 max_r2(0);
  for (const auto& v : cell.vertices) max_r2 = std::max(max_r2, math::norm2(v));
  std::size_t touching = 0;
  for (const auto& p : ball) {
    const Q23 half = math::norm2(p) / Q23(2);
    for (const auto& v : cell.vertices) {
      EXPECT_LE(math::dot(v, p), half);
      if (math::norm2(p) > Q23(1) && math::dot(v, p) == half) ++touching;
    }
  }
  // (b) Beyond the ball nothing can cut: v . p <= |v||p| <= |p|^2/2 whenever |p| >= 2 |v|, and the farthest
  // corner has |v|^2 = max_r2 with 4 max_r2 <= 8. The corners are the octahedral-hole centers at |v|^2 = 1/2;
  // the sites with |p|^2 = 2 (the far corners of the octahedra) touch the cell in exactly one corner each.
  EXPECT_EQ(max_r2, Q23::rational(1, 2));
  EXPECT_LE(Q23(4) * max_r2, Q23(8));
  std::size_t shell2 = 0, closer = 0;
  for (const auto& p : ball) {
    if (math::norm2(p) == Q23(2)) ++shell2;
    if (math::norm2(p) > Q23(1) && math::norm2(p) < Q23(2)) ++closer;
  }
  EXPECT_EQ(closer, 0u);  // no site between the first and the second shell
  EXPECT_EQ(shell2, 6u);
  EXPECT_EQ(touching, 6u);
  // (c) The same half-space intersection with the second and third shells added gives the same cell; their
  // planes carry fewer than 3 corners (no face).
  const auto wide_sites = lattice_sites(layer, Q23(3));
  const auto wide = voronoi_corners(wide_sites);
  EXPECT_TRUE(same_set(wide, cell.vertices));
}

TEST_P(DirichletLayer, VolumeIsHalfThePeriodicCellByTwoRoutes) {
  const auto cell = dirichlet_cell(GetParam());
  const Q23 expected = periodic_cell_volume() / Q23(2);  // two spheres per periodic cell
  EXPECT_EQ(cell_volume_pyramids(cell), expected);
  EXPECT_EQ(cell_volume_divergence(cell), expected);
  EXPECT_EQ(cell.volume, expected);
  EXPECT_EQ(expected.str(), "sqrt(2)/2");
  // Every face plane is at distance 1/2 from the center, so V = (1/3)(1/2) sum S: the areas sum to the
  // surface 6 V, checked against the corner-only divergence volume.
  EXPECT_EQ(cell_surface(cell), Q23(6) * cell_volume_divergence(cell));
  // Closed surface: sum of the face area vectors vanishes.
  V3 closure;
  for (const auto& f : cell.faces) closure += f.normal * f.area;
  EXPECT_EQ(closure, V3{});
}

TEST_P(DirichletLayer, FaceAreasByIndependentFormulas) {
  const auto cell = dirichlet_cell(GetParam());
  for (std::size_t c = 0; c < 6; ++c) {
    const auto t = trapezoid_split(cell.faces[c].polygon);
    EXPECT_EQ(t.rectangle_area + t.triangles_area, cell.faces[c].area) << contact_labels()[c];
    EXPECT_EQ((t.short_side + t.long_side) * t.height / Q23(2), cell.faces[c].area);
    EXPECT_EQ(t.triangle_bases[0], t.triangle_bases[1]);  // isosceles: the mirror plane z = 0 halves it
  }
  for (std::size_t c = 6; c < 12; ++c) {
    const auto r = rhombus_dimensions(cell.faces[c].polygon);
    EXPECT_EQ(r.area, cell.faces[c].area) << contact_labels()[c];
    EXPECT_NE(r.short_diagonal, r.long_diagonal);  // not a square
  }
  // The 3-fold axis makes 1-8, 1-9, 1-10 congruent, so Table 22's split into two 'squares' and a 'diamond'
  // of different areas cannot hold: all three have one area (and so do 1-11..1-13 by the mirror z -> -z).
  for (std::size_t c = 7; c < 12; ++c) EXPECT_EQ(cell.faces[c].area, cell.faces[6].area);
  // 6 trapezoids + 6 rhombi make the surface 6 V = 3 sqrt2; with all 12 faces at distance 1/2 that is
  // consistent with (and, given the rhombus area, forces) the trapezoid area.
  EXPECT_EQ(Q23(6) * cell.faces[0].area + Q23(6) * cell.faces[6].area, Q23(3) * periodic_cell_volume());
  EXPECT_EQ(cell.faces[0].area, cell.faces[6].area);
}

// Fig. 39 / eqs. (193)-(196): face 1-2 as a rectangle plus two right triangles. Its corners are the centers
// of the Delaunay cells through spheres 1 and 2: two tetrahedral holes (short side) and two octahedral holes
// (long side); the expected dimensions come from those centers, found by eq. (47) / eq. (192).
TEST(DirichletTeaching, Face12SplitFromDelaunayCenters) {
  const auto cell = dirichlet_cell(Layer::A);
  const auto t = trapezoid_split(cell.faces[contact_index("1-2")].polygon);
  const auto cells = delaunay_cells_around(Layer::A);
  const V3 a = cells.at("1-2-3-8").center, b = cells.at("1-2-3-11").center;
  const V3 c = cells.at("1-2-7-8-10-14").center, d = cells.at("1-2-7-11-13-15").center;
  EXPECT_EQ(t.short_side, sqrt_exact(math::norm2(a - b)));
  EXPECT_EQ(t.long_side, sqrt_exact(math::norm2(c - d)));
  EXPECT_EQ(t.height, sqrt_exact(math::norm2((a + b) / Q23(2) - (c + d) / Q23(2))));  // both sides run along z
  EXPECT_EQ(t.rectangle_area, t.short_side * t.height);
  EXPECT_EQ(t.triangles_area, (t.long_side - t.short_side) * t.height / Q23(2));
  EXPECT_EQ(t.rectangle_area, Q23(2) * t.triangles_area);  // the long side is twice the short one
  EXPECT_EQ(t.long_side, Q23(2) * t.short_side);
}

TEST(DirichletTeaching, Face18SideAndDiagonalsFromDelaunayCenters) {
  const auto cell = dirichlet_cell(Layer::A);
  const auto& f = cell.faces[contact_index("1-8")];
  const auto r = rhombus_dimensions(f.polygon);
  const auto cells = delaunay_cells_around(Layer::A);
  // corners of face 1-8: the holes whose cells contain both 1 and 8
  const V3 t1 = cells.at("1-2-3-8").center, t2 = cells.at("1-8-9-10").center;
  const V3 o1 = cells.at("1-2-7-8-10-14").center, o2 = cells.at("1-3-4-8-9-16").center;
  EXPECT_TRUE(same_set(f.polygon, {t1, t2, o1, o2}));
  EXPECT_EQ(r.side, sqrt_exact(math::norm2(t1 - o1)));
  EXPECT_EQ(r.short_diagonal, sqrt_exact(math::norm2(t1 - t2)));
  EXPECT_EQ(r.long_diagonal, sqrt_exact(math::norm2(o1 - o2)));
  EXPECT_EQ(r.area, f.area);
  // A square of that side would have area side^2; the rhombus has less (its diagonals differ).
  EXPECT_LT(r.area, r.side * r.side);
  EXPECT_EQ(classify_polygon(f.polygon), "rhombus");
}

// ---------------------------------------------------------------------------------------------------
// Symmetry

TEST(DirichletSymmetry, BCellIsACellTurned180DegreesAboutZ) {
  const auto a = dirichlet_cell(Layer::A), b = dirichlet_cell(Layer::B);
  EXPECT_TRUE(same_set(mapped(a.vertices, rot180), b.vertices));
  EXPECT_FALSE(same_set(a.vertices, b.vertices));  // the two cells do differ in orientation
  for (const auto& fa : a.faces) {
    const V3 n = rot180(fa.normal);
    auto fb = std::find_if(b.faces.begin(), b.faces.end(), [&](const auto& f) { return f.normal == n; });
    ASSERT_NE(fb, b.faces.end());
    EXPECT_TRUE(same_set(mapped(fa.polygon, rot180), fb->polygon));
    EXPECT_EQ(fa.area, fb->area);
    EXPECT_EQ(fa.shape, fb->shape);
  }
}

TEST_P(DirichletLayer, ThreeFoldAxisAndMirrorMapFacesOntoFaces) {
  const auto cell = dirichlet_cell(GetParam());
  EXPECT_TRUE(same_set(mapped(cell.vertices, rot120), cell.vertices));
  EXPECT_TRUE(same_set(mapped(cell.vertices, mirror_z), cell.vertices));
  auto face_with_normal = [&](const V3& n) -> const DirichletFace& {
    for (const auto& f : cell.faces)
      if (f.normal == n) return f;
    throw std::logic_error("no face with normal " + n[0].str());
  };
  // 1-8 -> 1-9 or 1-10 under the 120 degree turn: the three upper faces are congruent.
  std::set<std::string> images;
  const auto upper = {contact_index("1-8"), contact_index("1-9"), contact_index("1-10")};
  for (auto c : upper) {
    const auto& f = cell.faces[c];
    const auto& g = face_with_normal(rot120(f.normal));
    EXPECT_TRUE(same_set(mapped(f.polygon, rot120), g.polygon));
    images.insert(contact_labels()[static_cast<std::size_t>(&g - &cell.faces[0])]);
    const auto& h = face_with_normal(mirror_z(f.normal));  // 1-8 -> 1-11 etc.
    EXPECT_TRUE(same_set(mapped(f.polygon, mirror_z), h.polygon));
  }
  EXPECT_EQ(images, (std::set<std::string>{"1-8", "1-9", "1-10"}));
}

// ---------------------------------------------------------------------------------------------------
// Dirichlet centers

TEST_P(DirichletLayer, ExtendedNumberingCompletesTheSecondShell) {
  const auto s = delaunay_spheres(GetParam());
  const auto t = thesis_spheres(GetParam());
  for (std::size_t i = 1; i <= 15; ++i) EXPECT_EQ(s[i], t[i]);
  std::vector<V3> shell2, ours;
  for (const auto& p : lattice_sites(GetParam(), Q23(2)))
    if (math::norm2(p) == Q23(2)) shell2.push_back(p);
  for (std::size_t i = 14; i <= 19; ++i) ours.push_back(s[i]);
  EXPECT_TRUE(same_set(ours, shell2));
}

TEST(DirichletCenter, Eq47Tetrahedron1238IsTheCircumcenterForAnyEqualRadius) {
  const auto s = thesis_spheres(Layer::A);
  const std::array<V3, 4> x{s[1], s[2], s[3], s[8]};
  const Q23 r = thesis_radius_over_l();
  EXPECT_EQ(r, Q23::rational(1070, 2139));  // a / (2a - delta), a = 107/100000, delta = 1/1000000
  const auto terms = dirichlet_center_terms(x, {r, r, r, r});
  const V3 d = terms.center;
  EXPECT_EQ(d, tetrahedron_circumcenter(x));
  // Independent of the common radius: the r^2/2 part of every c^i multiplies sum_i b^i = 0.
  EXPECT_EQ(dirichlet_center(x, {0, 0, 0, 0}), d);
  EXPECT_EQ(dirichlet_center(x, {Q23(5), Q23(5), Q23(5), Q23(5)}), d);
  V3 bsum;
  for (const auto& b : terms.b) bsum += b;
  EXPECT_EQ(bsum, V3{});
  // The identity behind eq. (47): sum_i x_i (x) b^i = -3 V I.
  Mat3Q xb;
  for (std::size_t i = 0; i < 4; ++i) xb += math::outer(x[i], terms.b[i]);
  EXPECT_EQ(xb, Mat3Q::identity() * (Q23(-3) * terms.volume));
  // A regular tetrahedron of edge 1 has volume 1/(6 sqrt2).
  EXPECT_EQ(terms.volume, Q23(1) / (Q23(6) * Q23::sqrt2()));
  // Unequal radii move D onto the power center: |D - x_i|^2 - r_i^2 equal for all four (eq. 44).
  const std::array<Q23, 4> radii{Q23::rational(1, 2), Q23::rational(1, 3), Q23::rational(2, 5), Q23::rational(1, 7)};
  const V3 dp = dirichlet_center(x, radii);
  EXPECT_NE(dp, d);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(math::norm2(dp - x[i]) - radii[i] * radii[i], math::norm2(dp - x[0]) - radii[0] * radii[0]);
}

TEST_P(DirichletLayer, CellCornersAreExactlyTheDirichletCenters) {
  const Layer layer = GetParam();
  const auto cell = dirichlet_cell(layer);
  const auto cells = delaunay_cells_around(layer);
  const auto s = delaunay_spheres(layer);
  std::size_t tets = 0, octs = 0;
  std::vector<V3> centers;
  for (const auto& [key, c] : cells) {
    EXPECT_EQ(c.spheres.front(), 1) << key;
    centers.push_back(c.center);
    if (c.kind == "tetrahedron") {
      ++tets;
      const std::array<V3, 4> x{s[static_cast<std::size_t>(c.spheres[0])], s[static_cast<std::size_t>(c.spheres[1])],
                                s[static_cast<std::size_t>(c.spheres[2])], s[static_cast<std::size_t>(c.spheres[3])]};
      EXPECT_EQ(c.center, tetrahedron_circumcenter(x)) << key;
      for (int m : c.spheres) EXPECT_LE(m, 13) << key;  // tetrahedra: sphere 1 and three touching neighbours
    } else {
      ++octs;
      ASSERT_EQ(c.kind, "octahedron");
      for (const auto& [p, q] : c.diagonals)  // eq. (192): the center halves every diagonal
        EXPECT_EQ(c.center, (s[static_cast<std::size_t>(p)] + s[static_cast<std::size_t>(q)]) / Q23(2)) << key;
    }
  }
  EXPECT_EQ(tets, 8u);
  EXPECT_EQ(octs, 6u);
  EXPECT_TRUE(same_set(centers, cell.vertices));
  // The thesis' two examples (eqs. 191, 192) are among them.
  if (layer == Layer::A) {
    EXPECT_TRUE(cells.count("1-2-3-8"));
    EXPECT_TRUE(cells.count("1-2-7-8-10-14"));
    const auto& o = cells.at("1-2-7-8-10-14");
    EXPECT_EQ(o.center, diagonal_intersection(s[1], s[14], s[2], s[10]));  // "lines 1-14 and 2-10"
  }
}

// Sec. 5.3.3 claims the Dirichlet centers of the cells made by splitting an octahedron are not corners of the
// Dirichlet cells. For the HCP itself every one of the 4 tetrahedra of every split has the octahedron's center
// as its eq. (47) center -- a corner of the cell of each of the six spheres.
TEST_P(DirichletLayer, EverySplitOfEveryOctahedronKeepsTheCornerEq47) {
  const Layer layer = GetParam();
  const auto cell = dirichlet_cell(layer);
  const auto s = delaunay_spheres(layer);
  const Q23 r = thesis_radius_over_l();
  std::size_t checked = 0;
  for (const auto& [key, oct] : delaunay_cells_around(layer)) {
    if (oct.kind != "octahedron") continue;
    ASSERT_EQ(oct.diagonals.size(), 3u);
    for (const auto& [p, q] : oct.diagonals) {
      Q23 total(0);
      const auto tets = octahedron_split(oct, p, q);
      ASSERT_EQ(tets.size(), 4u);
      for (const auto& t : tets) {
        std::array<V3, 4> x;
        for (std::size_t i = 0; i < 4; ++i) x[i] = s[static_cast<std::size_t>(t[i])];
        const auto terms = dirichlet_center_terms(x, {r, r, r, r});
        EXPECT_EQ(terms.center, oct.center) << key << " split " << p << "-" << q;
        EXPECT_TRUE(contains(cell.vertices, terms.center));
        EXPECT_EQ(terms.volume, Q23::sqrt2() / Q23(12));  // eq. (171): every space cell is sqrt2/12
        total += terms.volume;
        ++checked;
      }
      EXPECT_EQ(total, Q23::sqrt2() / Q23(3));  // an octahedron of edge 1 has volume sqrt2/3
    }
  }
  EXPECT_EQ(checked, 6u * 3u * 4u);
}

// The thesis' picture of the split (sec. 5.3.1): shift sphere 3 a little to +x and sphere 9 to -x. That
// alone leaves 1, 4, 8, 16 co-circular, so two splits (along 1-16 and along 4-8) stay Delaunay; pushing
// sphere 16 a little outwards as well leaves the split along 4-8 alone. Its tetrahedra through sphere 1 then
// have eq. (47) centers that are corners of the (perturbed) cell of sphere 1 -- again contradicting the
// claim of sec. 5.3.3 that the centers of the extra cells are not Dirichlet-cell corners.
TEST(DirichletCenter, PerturbedOctahedronSplitsIntoCornersToo) {
  const auto s0 = delaunay_spheres(Layer::A);
  const auto oct = delaunay_cells_around(Layer::A).at("1-3-4-8-9-16");
  const Q23 eps = Q23::rational(1, 1000);
  const auto lattice = lattice_sites(Layer::A, Q23(8));
  auto perturbed_sites = [&](const std::array<V3, 20>& s) {
    std::vector<V3> out;
    for (const auto& p : lattice) {
      V3 q = p;
      for (std::size_t i : {3u, 9u, 16u})
        if (p == s0[i]) q = s[i];
      out.push_back(q);
    }
    return out;
  };
  auto delaunay_diagonals = [&](const std::array<V3, 20>& s) {
    const auto sites = perturbed_sites(s);
    auto empty_sphere = [&](const std::array<int, 4>& t) {
      std::array<V3, 4> x;
      for (std::size_t i = 0; i < 4; ++i) x[i] = s[static_cast<std::size_t>(t[i])];
      const V3 d = tetrahedron_circumcenter(x);
      const Q23 r2 = math::norm2(d - x[0]);
      if (math::norm2(d) < r2) return false;  // sphere 1 at the origin
      for (const auto& p : sites)
        if (math::norm2(p - d) < r2) return false;
      return true;
    };
    std::set<std::pair<int, int>> out;
    for (const auto& [p, q] : oct.diagonals) {
      bool all = true;
      for (const auto& t : octahedron_split(oct, p, q)) all = all && empty_sphere(t);
      if (all) out.emplace(std::min(p, q), std::max(p, q));
    }
    return out;
  };
  auto s = s0;
  s[3][0] += eps;
  s[9][0] -= eps;
  EXPECT_EQ(delaunay_diagonals(s), (std::set<std::pair<int, int>>{{1, 16}, {4, 8}}));
  s[16] = s[16] * (Q23(1) + eps);
  ASSERT_EQ(delaunay_diagonals(s), (std::set<std::pair<int, int>>{{4, 8}}));

  const auto sites = perturbed_sites(s);
  // Planes that can bound the cell: the first two shells (moved by at most ~2 eps in |p|^2, far below the
  // 1/100 margin and far from the next shell at |p|^2 = 8/3); the check below confirms the rest do not cut.
  std::vector<V3> near;
  for (const auto& p : sites)
    if (math::norm2(p) <= Q23(2) + Q23::rational(1, 100)) near.push_back(p);
  const auto corners = voronoi_corners(near);
  for (const auto& v : corners)  // the wider sites do not cut (checked, not assumed)
    for (const auto& p : sites) EXPECT_LE(math::dot(v, p), math::norm2(p) / Q23(2));
  const Q23 r = thesis_radius_over_l();
  std::vector<V3> split_corners;
  for (const auto& t : octahedron_split(oct, 4, 8)) {
    if (t[0] != 1) continue;
    std::array<V3, 4> x;
    for (std::size_t i = 0; i < 4; ++i) x[i] = s[static_cast<std::size_t>(t[i])];
    const V3 d = dirichlet_center(x, {r, r, r, r});
    EXPECT_TRUE(contains(corners, d));
    EXPECT_NE(d, oct.center);
    split_corners.push_back(d);
  }
  ASSERT_EQ(split_corners.size(), 2u);  // 1-3-4-8 and 1-4-8-9
  EXPECT_NE(split_corners[0], split_corners[1]);
  EXPECT_FALSE(contains(corners, oct.center));  // the 4-valent corner has split into two 3-valent ones
}

// ---------------------------------------------------------------------------------------------------
// Satake's dual branch vectors

TEST_P(DirichletLayer, DualBranchAndContactVolumes) {
  const Layer layer = GetParam();
  const auto cell = dirichlet_cell(layer);
  const auto h = dual_branch(layer);
  const auto v = contact_volumes(layer);
  const auto n = contact_normals(layer);
  V3 hsum;
  Q23 vsum(0);
  for (std::size_t c = 0; c < 12; ++c) {
    EXPECT_EQ(h[c], n[c] * cell.faces[c].area);    // eq. (49) with n_{1->j} from the contact module
    EXPECT_EQ(v[c], cell.faces[c].area / Q23(3));  // |l_c| = 1 and h_c along l_c
    hsum += h[c];
    vsum += v[c];
  }
  EXPECT_EQ(hsum, V3{});  // a closed polyhedron
  // Each contact region is two pyramids (one per sphere) over the face: sum V_c = 2 x cell volume.
  EXPECT_EQ(vsum, Q23(2) * cell_volume_divergence(cell));
}

TEST(DirichletTable22, ThesisOrientationAndBContacts) {
  const auto h22 = table22_dual_branch();
  const auto v22 = table22_contact_volumes();
  ASSERT_EQ(h22.size(), 12u);
  const auto hA = dual_branch(Layer::A), hB = dual_branch(Layer::B);
  const auto nB = contact_normals(Layer::B);
  const auto s = delaunay_spheres(Layer::A);
  for (const auto& key : table22_edges()) {
    const auto dash = key.find('-');
    const int m = std::stoi(key.substr(0, dash)), nn = std::stoi(key.substr(dash + 1));
    const V3 dir = s[static_cast<std::size_t>(m)] - s[static_cast<std::size_t>(nn)];
    if (m == 1) {
      // n^{1-j} points from j to 1: the opposite of eq. (49)'s outward normal of cell 1
      EXPECT_EQ(h22.at(key), -hA[contact_index("1-" + std::to_string(nn))]) << key;
    } else {
      // B-B contacts: the face of the B cell whose outward normal is x_m - x_n
      const auto it = std::find(nB.begin(), nB.end(), dir);
      ASSERT_NE(it, nB.end()) << key;
      EXPECT_EQ(h22.at(key), hB[static_cast<std::size_t>(it - nB.begin())]) << key;
    }
    EXPECT_EQ(v22.at(key), math::dot(dir, h22.at(key)) / Q23(3));
  }
  // All twelve contact regions have one volume (so eq. 198's 8 x 1/(6 sqrt2) + 4 x 1/8 cannot be right),
  // and they fill the periodic cell.
  Q23 total(0);
  for (const auto& [key, vol] : v22) {
    EXPECT_EQ(vol, v22.at("1-2")) << key;
    total += vol;
  }
  EXPECT_EQ(total, periodic_cell_volume());
  // Table 22's classification: 1-8 / 1-9 are congruent with 1-10 (rhombi), not squares.
  const auto cell = dirichlet_cell(Layer::A);
  for (const char* k : {"1-8", "1-9", "1-10", "1-11", "1-12", "1-13"}) EXPECT_EQ(cell.faces[contact_index(k)].shape, "rhombus") << k;
}

// ---------------------------------------------------------------------------------------------------
// Satake identities over one periodic cell

TEST(SatakePeriodic, ContactsBranchDualSumAndVolume) {
  const auto contacts = satake_periodic_contacts();
  ASSERT_EQ(contacts.size(), 12u);
  std::size_t aa = 0, ab = 0, bb = 0;
  for (const auto& c : contacts) {
    EXPECT_EQ(math::norm2(c.branch), Q23(1)) << c.key;
    if (c.from_layer == Layer::A && c.to_layer == Layer::A) ++aa;
    if (c.from_layer != c.to_layer) ++ab;
    if (c.from_layer == Layer::B && c.to_layer == Layer::B) ++bb;
  }
  EXPECT_EQ(aa, 3u);
  EXPECT_EQ(ab, 6u);
  EXPECT_EQ(bb, 3u);
  const Q23 v = periodic_cell_volume();
  EXPECT_EQ(satake_branch_dual_sum(), Mat3Q::identity() * v);
  EXPECT_EQ(satake_volume(), v);
  EXPECT_EQ(v.str(), "sqrt(2)");
}

TEST(SatakePeriodic, AffineFieldGivesItsGradient) {
  Mat3Q e;  // a general, non-symmetric gradient with irrational entries
  e(0, 0) = Q23::rational(3, 7);
  e(0, 1) = Q23::sqrt2();
  e(0, 2) = Q23::rational(-1, 5);
  e(1, 0) = Q23(2);
  e(1, 1) = Q23::sqrt3() - Q23(1);
  e(1, 2) = Q23::rational(1, 9);
  e(2, 0) = Q23::sqrt6();
  e(2, 1) = Q23::rational(-4, 3);
  e(2, 2) = Q23(5);
  const auto eps = satake_strain([&](const V3& x, Layer) { return e * x; });
  EXPECT_EQ(eps, e);
  // A rigid rotation (antisymmetric W) has zero symmetric part; eq. (56) returns W itself.
  Mat3Q w;
  w(0, 1) = Q23::rational(2, 3);
  w(1, 0) = Q23::rational(-2, 3);
  w(0, 2) = Q23::sqrt2();
  w(2, 0) = -Q23::sqrt2();
  w(1, 2) = Q23(1);
  w(2, 1) = Q23(-1);
  const auto rot = satake_strain([&](const V3& x, Layer) { return w * x; });
  EXPECT_EQ(rot, w);
  EXPECT_EQ(math::symmetric_part(rot), Mat3Q{});
  // A rigid translation gives nothing.
  EXPECT_EQ(satake_strain([](const V3&, Layer) { return V3{Q23(1), Q23(2), Q23(3)}; }), Mat3Q{});
}

TEST(SatakePeriodic, InternalShiftIsInvisible) {
  // B moved by s, A fixed: only the 6 A-B contacts see u_c = s, and their dual branch vectors sum to zero
  // (3 rhombi above, 3 mirror images below), so eq. (56) gives exactly zero for every s.
  for (const V3& shift : {V3{Q23(1), Q23(0), Q23(0)}, V3{Q23(0), Q23(1), Q23(0)}, V3{Q23(0), Q23(0), Q23(1)},
                          V3{Q23::rational(1, 3), -Q23::sqrt3(), Q23::sqrt2()}})
    EXPECT_EQ(satake_strain_of_internal_shift(shift), Mat3Q{});
  // The field does reach the sum (so the zero is not an accident of ignoring it): the A-B terms are nonzero.
  V3 hab;
  std::size_t n = 0;
  for (const auto& c : satake_periodic_contacts())
    if (c.from_layer != c.to_layer) {
      hab += c.dual_branch;
      EXPECT_NE(c.dual_branch, V3{});
      ++n;
    }
  EXPECT_EQ(n, 6u);
  EXPECT_EQ(hab, V3{});
}

// ---------------------------------------------------------------------------------------------------
// Bad input

TEST(DirichletErrors, ClearMessages) {
  expect_throw_mentioning([] { voronoi_corners({V3{Q23(1), Q23(0), Q23(0)}, V3{}}); }, "neighbours[1]");
  expect_throw_mentioning(
      [] {
        voronoi_cell({V3{Q23(1), Q23(0), Q23(0)}, V3{Q23(0), Q23(1), Q23(0)}, V3{Q23(0), Q23(0), Q23(1)}});
      },
      "bounded");
  const auto s = thesis_spheres(Layer::A);
  const Q23 r = thesis_radius_over_l();
  expect_throw_mentioning([&] { dirichlet_center({s[1], s[2], s[3], s[4]}, {r, r, r, r}); }, "coplanar");
  expect_throw_mentioning([&] { dirichlet_center({s[1], s[2], s[3], s[8]}, {r, r, -r, r}); }, "radii[2]");
  expect_throw_mentioning([&] { tetrahedron_circumcenter({s[1], s[2], s[3], s[4]}); }, "coplanar");
  expect_throw_mentioning([&] { polygon_area({s[1], s[2]}, V3{Q23(0), Q23(0), Q23(1)}); }, "at least 3");
  expect_throw_mentioning([&] { polygon_area({s[1], s[3], s[2]}, V3{Q23(0), Q23(0), Q23(1)}); }, "counter-clockwise");
  const auto cell = dirichlet_cell(Layer::A);
  expect_throw_mentioning([&] { trapezoid_split(cell.faces[contact_index("1-8")].polygon); }, "rhombus");
  expect_throw_mentioning([&] { rhombus_dimensions(cell.faces[contact_index("1-2")].polygon); }, "trapezoid");
  const auto oct = delaunay_cells_around(Layer::A).at("1-2-7-8-10-14");
  expect_throw_mentioning([&] { octahedron_split(oct, 1, 2); }, "(1, 2)");
  expect_throw_mentioning([&] { diagonal_intersection(s[1], s[2], s[8], s[8] + s[2]); }, "parallel");
  expect_throw_mentioning([&] { diagonal_intersection(s[1], s[2], s[8], s[10]); }, "skew");
}

}  // namespace
}  // namespace grainproof::theory
