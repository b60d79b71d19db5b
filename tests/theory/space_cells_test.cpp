// Bagi's space cells of the exact HCP (thesis sec. 2.2.1 eqs. 14-21, sec. 5.3.1 Tables 16-18, eqs. 162-172).
// Everything here is exact (Q(sqrt2, sqrt3)): every comparison is ==, no tolerance. Expected values are
// derived by hand in the comments (or are identities), never copied from the thesis' printed tables.
#include "theory/hcp/space_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "theory/exact/q23_cgal.hpp"

namespace grainproof::theory {
namespace {

const Q23 r2 = Q23::sqrt2(), r3 = Q23::sqrt3(), r6 = Q23::sqrt6();
Q23 q(long n, long d = 1) { return Q23::rational(n, d); }

const SpaceCellSystem& system_of(const std::string& name) {
  static std::map<std::string, SpaceCellSystem> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, space_cells(name)).first;
  return it->second;
}

std::vector<std::string> all_subdivisions() {
  auto v = translation_consistent_subdivisions();
  v.push_back("thesis");
  v.push_back("cgal");
  return v;
}

const std::array<V3, 16>& sphere() {
  static const auto s = thesis_spheres(Layer::A);
  return s;
}

V3 mirror_z(const V3& v) { return {v[0], v[1], -v[2]}; }

M3 scaled_identity(const Q23& s) {
  M3 m;
  for (std::size_t i = 0; i < 3; ++i) m(i, i) = s;
  return m;
}

// ---- Q23 as a CGAL number type ----------------------------------------------------------------------------

TEST(Q23Cgal, TraitsDeclareAnExactField) {
  using AST = CGAL::Algebraic_structure_traits<Q23>;
  static_assert(std::is_same_v<AST::Algebraic_category, CGAL::Field_tag>);
  static_assert(std::is_same_v<AST::Is_exact, CGAL::Tag_true>);
  static_assert(std::is_same_v<AST::Is_numerical_sensitive, CGAL::Tag_false>);
  static_assert(std::is_same_v<CGAL::Real_embeddable_traits<Q23>::Is_real_embeddable, CGAL::Tag_true>);
  // x = sqrt2 + sqrt3 - sqrt6 - 3/4 = 1.41421 + 1.73205 - 2.44949 - 0.75 = -0.0532: negative.
  const Q23 x = r2 + r3 - r6 - q(3, 4);
  EXPECT_EQ(CGAL::sign(x), CGAL::NEGATIVE);
  EXPECT_EQ(CGAL::sign(-x), CGAL::POSITIVE);
  EXPECT_EQ(CGAL::sign(Q23(0)), CGAL::ZERO);
  EXPECT_EQ(CGAL::compare(r2 * r3, r6), CGAL::EQUAL);
  EXPECT_EQ(CGAL::compare(r2, r3), CGAL::SMALLER);
  EXPECT_TRUE(CGAL::is_zero(r2 * r2 - Q23(2)));
  EXPECT_EQ(CGAL::abs(x), -x);
  EXPECT_TRUE(CGAL::is_negative(x));
  EXPECT_EQ(CGAL::Algebraic_structure_traits<Q23>::Inverse()(r2), r2 / Q23(2));
}

TEST(Q23Cgal, ToIntervalContainsTheValue) {
  // The interval bounds are doubles, converted to rationals exactly: lo <= x <= hi must hold exactly.
  for (const Q23& x : {r2, -r3 / Q23(7), r2 + r3 - r6 - q(3, 4), q(1, 3), Q23(0), r6 * q(1000001, 1000000)}) {
    const auto [lo, hi] = CGAL::to_interval(x);
    EXPECT_LE(Q23(mpq_class(lo)), x) << x;
    EXPECT_GE(Q23(mpq_class(hi)), x) << x;
    EXPECT_LE(lo, CGAL::to_double(x));
    EXPECT_GE(hi, CGAL::to_double(x));
  }
}

// ---- the exact Delaunay triangulation -----------------------------------------------------------------------

TEST(DelaunayHoles, PatchIsTheLatticeBall) {
  const auto patch = space_cell_patch();
  // independent count from a much larger patch: every lattice point within patch_radius
  std::size_t n = 0;
  for (const auto& s : hcp_patch(8, 8, 4))
    if (math::norm2(s.position) <= Q23(patch_radius * patch_radius)) ++n;
  EXPECT_EQ(patch.size(), n);
  EXPECT_EQ(delaunay_holes().patch_points, n);
}

TEST(DelaunayHoles, HolesAreRegularTetrahedraAndOctahedra) {
  const auto& h = delaunay_holes();
  ASSERT_FALSE(h.tetrahedral_holes.empty());
  ASSERT_FALSE(h.octahedra.empty());
  for (const auto& t : h.tetrahedral_holes)
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j) EXPECT_EQ(math::norm2(t[i] - t[j]), Q23(1));  // all edges l
  int upper = 0;
  for (const auto& o : h.octahedra) {
    upper += o.upper;
    // each vertex: 4 neighbours at distance 1, 1 opposite at sqrt2 (a regular octahedron of edge l)
    for (const auto& v : o.vertex) {
      int ones = 0, twos = 0;
      for (const auto& w : o.vertex) {
        const Q23 d2 = math::norm2(v - w);
        ones += d2 == Q23(1);
        twos += d2 == Q23(2);
      }
      EXPECT_EQ(ones, 4);
      EXPECT_EQ(twos, 1);
    }
    for (const auto& [a, b] : o.diagonal) {
      EXPECT_EQ(math::norm2(b - a), Q23(2));
      EXPECT_EQ(lattice_label(a).find('B'), std::string::npos) << "A end first";
      // upper: the A end is the lower one
      EXPECT_EQ((b[2] - a[2]).sign(), o.upper ? 1 : -1);
      // the center is the diagonal's midpoint
      EXPECT_EQ((a + b) / Q23(2), o.center);
    }
  }
  EXPECT_GT(upper, 0);
  EXPECT_LT(upper, static_cast<int>(h.octahedra.size()));
}

// CGAL's symbolic perturbation splits every octahedron along the diagonal perpendicular to x; for the
// octahedra around sphere 1 that is 7-8 (7 = (1/2,-sqrt3/2,0), 8 = (1/2,sqrt3/6,sqrt6/3)) and 7-11.
TEST(DelaunayHoles, CgalPerturbationChoosesTheDiagonalPerpendicularToX) {
  const auto& h = delaunay_holes();
  EXPECT_TRUE(h.cgal_translation_consistent);
  EXPECT_EQ(h.cgal_upper_diagonal, "7-8");
  EXPECT_EQ(h.cgal_lower_diagonal, "7-11");
  for (const auto& o : h.octahedra) {
    const auto& [a, b] = o.diagonal[static_cast<std::size_t>(o.cgal_diagonal)];
    EXPECT_EQ(a[0], b[0]);
  }
  // "cgal" takes CGAL's diagonal octahedron by octahedron; it must be the named subdivision cell by cell.
  const auto& c = system_of("cgal");
  const auto& named = system_of("upper:7-8,lower:7-11");
  ASSERT_EQ(c.cells.size(), named.cells.size());
  for (std::size_t i = 0; i < c.cells.size(); ++i) EXPECT_EQ(c.cells[i].node, named.cells[i].node);
  EXPECT_EQ(c.upper_diagonal, "7-8");
  EXPECT_EQ(c.lower_diagonal, "7-11");
}

TEST(DelaunayHoles, IndependentOfInsertionOrder) {
  auto points = space_cell_patch();
  const auto reference = delaunay_cells(points);
  ASSERT_EQ(reference.size(), delaunay_holes().finite_cells);
  std::reverse(points.begin(), points.end());
  EXPECT_TRUE(delaunay_cells(points) == reference) << "reversed order";
  for (unsigned seed : {1u, 2006u, 424242u}) {
    std::mt19937 rng(seed);
    std::shuffle(points.begin(), points.end(), rng);
    EXPECT_TRUE(delaunay_cells(points) == reference) << "shuffle seed " << seed;
  }
}

// ---- cells: eqs. (15)-(16), (19), (171) ---------------------------------------------------------------------

TEST(SpaceCells, EveryCellHasVolumeSqrt2Over12) {
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    ASSERT_FALSE(sys.cells.empty()) << name;
    for (const auto& c : sys.cells) EXPECT_EQ(c.volume, r2 / Q23(12)) << name << " " << c.key();  // eq. (171)
  }
}

// The area vectors of every cell shape: the 12 unit cells of each subdivision hold one cell of every
// translation class (the others are translates, computed by the same code), the thesis' cells all of them.
TEST(SpaceCells, AreaVectorsAreOutwardFaceNormalsThatCloseUp) {
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    for (const auto& c : name == "thesis" ? sys.cells : sys.unit_cells) {
      V3 sum;
      for (std::size_t k = 0; k < 4; ++k) {
        sum += c.b[k];
        EXPECT_EQ(c.a[k], -c.b[k] / Q23(3));  // eq. (16), D = 3
        // b^k . (x_f - x_k) = area * height = 3 V for every node f of the face: normal, outward, |b| = area
        for (std::size_t f = 0; f < 4; ++f) {
          if (f == k) continue;
          EXPECT_EQ(math::dot(c.b[k], c.node[f] - c.node[k]), Q23(3) * c.volume);
        }
        // faces are equilateral (area sqrt3/4, |b|^2 = 3/16) or right isosceles with legs l (1/2, 1/4)
        const Q23 b2 = math::norm2(c.b[k]);
        EXPECT_TRUE(b2 == q(3, 16) || b2 == q(1, 4)) << b2;
      }
      EXPECT_EQ(sum, V3{}) << name << " " << c.key();
      // eq. (19) with u = x: (1/(D+1)) sum_{m<n} (x_m - x_n) (x) (a^m - a^n) = V I for each cell
      M3 g;
      for (std::size_t m = 0; m < 4; ++m)
        for (std::size_t n = m + 1; n < 4; ++n) g += math::outer(c.node[m] - c.node[n], c.a[m] - c.a[n]);
      EXPECT_EQ(g * q(1, 4), scaled_identity(c.volume)) << name << " " << c.key();
    }
  }
}

// Regular tetrahedron of edge l: the face opposite node k has area sqrt3/4 and outward normal
// (c - x_k)/|c - x_k| with c the centroid and |c - x_k| = (3/4) sqrt(2/3) = sqrt6/4, so b^k = (c - x_k)/sqrt2.
TEST(SpaceCells, TetrahedralHolesMatchTheRegularTetrahedronByHand) {
  const auto& sys = system_of("thesis");
  int regular = 0;
  for (const auto& c : sys.cells) {
    bool all_unit = true;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j) all_unit = all_unit && math::norm2(c.node[i] - c.node[j]) == Q23(1);
    if (!all_unit) continue;
    ++regular;
    const V3 centroid = (c.node[0] + c.node[1] + c.node[2] + c.node[3]) / Q23(4);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(c.b[k], (centroid - c.node[k]) * r2 / Q23(2));
  }
  EXPECT_EQ(static_cast<std::size_t>(regular), delaunay_holes().tetrahedral_holes.size());
}

// ---- the periodic unit --------------------------------------------------------------------------------------

TEST(SpaceCells, UnitHas12CellsAnd14EdgesAndEulerCharacteristicZero) {
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    EXPECT_EQ(sys.vertex_classes, 2) << name;
    EXPECT_EQ(sys.edge_classes, 14) << name;
    EXPECT_EQ(sys.face_classes, 24) << name;
    EXPECT_EQ(sys.cell_classes, 12) << name;  // eq. (172)
    // Euler characteristic of the 3-torus
    EXPECT_EQ(sys.vertex_classes - sys.edge_classes + sys.face_classes - sys.cell_classes, 0) << name;
    EXPECT_EQ(sys.unit_cells.size(), 12u);
    EXPECT_EQ(sys.unit_edges.size(), 14u);
    EXPECT_EQ(sys.unit_volume, r2) << name;  // eq. (172): 12 sqrt2/12 = the periodic cell's volume
    // every cell has 6 edges, so the ring sizes T of the 14 edge classes add up to 6 * 12
    int rings = 0;
    for (const auto& [k, e] : sys.unit_edges) rings += e.cells;
    EXPECT_EQ(rings, 72) << name;
  }
}

TEST(SpaceCells, UnitEdgesCarryTheThesisNames) {
  const std::set<std::string> table18{"1-2",   "1-3",  "1-4",  "1-8",  "1-9",  "1-10", "1-14",
                                      "10-14", "8-10", "9-10", "1-11", "1-12", "1-13", "1-15"};
  std::set<std::string> names;
  for (const auto& [k, e] : system_of("thesis").unit_edges) names.insert(k);
  EXPECT_EQ(names, table18);
  for (const auto& sub : all_subdivisions()) {
    const auto& sys = system_of(sub);
    std::set<std::string> expected = table18;
    expected.erase("1-14");
    expected.erase("1-15");
    expected.insert(sys.upper_diagonal);
    expected.insert(sys.lower_diagonal);
    std::set<std::string> got;
    for (const auto& [k, e] : sys.unit_edges) {
      got.insert(k);
      EXPECT_EQ(e.branch, e.m - e.n);
      const auto dash = k.find('-');
      EXPECT_EQ(e.m, sphere()[static_cast<std::size_t>(std::stoi(k.substr(0, dash)))]) << k;
      EXPECT_EQ(e.n, sphere()[static_cast<std::size_t>(std::stoi(k.substr(dash + 1)))]) << k;
      EXPECT_EQ(math::norm2(e.branch), k == sys.upper_diagonal || k == sys.lower_diagonal ? Q23(2) : Q23(1));
    }
    EXPECT_EQ(got, expected) << sub;
  }
}

// ---- identities that hold for every subdivision ----------------------------------------------------------------

TEST(SpaceCells, EdgeIdentityIsVolumeTimesIdentity) {
  for (const auto& name : all_subdivisions()) EXPECT_EQ(edge_identity(system_of(name)), scaled_identity(r2)) << name;
}

TEST(SpaceCells, AffineFieldGivesItsGradientExactly) {
  M3 rational, irrational, rotation;
  // a non-symmetric rational E
  const long r[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 10}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) rational(i, j) = Q23(r[i][j]);
  // a non-symmetric E with entries in the field
  irrational(0, 0) = r2;
  irrational(0, 1) = q(1, 3);
  irrational(1, 0) = -r3;
  irrational(1, 2) = r6 / Q23(5);
  irrational(2, 0) = Q23(1);
  irrational(2, 1) = Q23(-2);
  irrational(2, 2) = q(1, 7) + r2;
  // an infinitesimal rotation: e is its own antisymmetric part (Bagi: average rigid-body rotation)
  rotation(0, 1) = Q23(1);
  rotation(1, 0) = Q23(-1);
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    for (const M3& E : {rational, irrational, rotation}) EXPECT_EQ(bagi_gradient_affine(sys, E), E) << name;
  }
}

// The internal-shift field (A fixed, B moved by s) is periodic and piecewise linear on the cells, so the
// volume average of its gradient over one period is a boundary integral whose opposite faces cancel: zero.
TEST(SpaceCells, InternalShiftHasZeroBagiStrain) {
  const std::array<V3, 4> shifts{V3{Q23(1), Q23(0), Q23(0)}, V3{Q23(0), Q23(1), Q23(0)}, V3{Q23(0), Q23(0), Q23(1)},
                                 V3{r2, -q(2, 3), r3 + r6}};
  for (const auto& name : all_subdivisions())
    for (const auto& s : shifts) EXPECT_EQ(bagi_gradient_internal_shift(system_of(name), s), M3{}) << name;
}

// Around an interior node m the faces opposite m close up, so sum_n d^{mn} = -(1/3) sum_t b^{m(t)} = 0.
TEST(SpaceCells, ComplementaryAreasAroundANodeSumToZero) {
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    for (const V3& center : {sphere()[1], sphere()[8]}) {  // an A and a B sphere
      std::vector<V3> neighbours;
      for (const auto& c : sys.cells)
        if (std::find(c.node.begin(), c.node.end(), center) != c.node.end())
          for (const auto& v : c.node)
            if (!(v == center) && std::find(neighbours.begin(), neighbours.end(), v) == neighbours.end()) neighbours.push_back(v);
      // 12 contacts plus the diagonals through the node: 3 upper and 3 lower octahedra touch each sphere, and
      // in each class one of the 3 octahedra has its diagonal through the node
      EXPECT_EQ(neighbours.size(), 14u) << name;
      V3 sum;
      for (const auto& n : neighbours) sum += complementary_area(sys, center, n);
      EXPECT_EQ(sum, V3{}) << name;
    }
  }
}

TEST(SpaceCells, ComplementaryAreaIsTranslationInvariant) {
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    for (const auto& [k, e] : sys.unit_edges)
      for (const V3& t : {hcp_a1(), hcp_a2(), hcp_c(), hcp_a1() * Q23(-1) + hcp_a2()})
        EXPECT_EQ(complementary_area(sys, e.m + t, e.n + t), e.d) << name << " " << k;
    EXPECT_EQ(complementary_area(sys, sys.unit_edges.at("1-2").n, sys.unit_edges.at("1-2").m), -sys.unit_edges.at("1-2").d);
  }
  // the thesis' remark after eq. (170): d^{6-10} = d^{1-8} (6 - 1 = 10 - 8 = -a1 ... both edges translates)
  const auto& th = system_of("thesis");
  EXPECT_EQ(complementary_area(th, sphere()[6], sphere()[10]), th.unit_edges.at("1-8").d);
}

// ---- what depends on the subdivision -------------------------------------------------------------------------

// The mirror z -> -z through sphere 1's A layer maps the HCP onto itself and upper octahedra onto lower ones
// (1-14 <-> 1-15, 2-10 <-> 2-13, 7-8 <-> 7-11; spheres 8, 9, 10, 14 <-> 11, 12, 13, 15). So subdivision
// (upper u, lower l) mirrors into (upper mirror(l), lower mirror(u)) and d transforms as a vector.
TEST(SpaceCells, MirrorSymmetryMapsSubdivisionsOntoEachOther) {
  const std::map<std::string, std::string> mirror_name{{"1-14", "1-15"}, {"2-10", "2-13"}, {"7-8", "7-11"},
                                                       {"1-15", "1-14"}, {"2-13", "2-10"}, {"7-11", "7-8"}};
  std::array<std::size_t, 16> image{};
  for (std::size_t j = 0; j < 16; ++j) image[j] = j;
  image[8] = 11, image[9] = 12, image[10] = 13, image[14] = 15;
  image[11] = 8, image[12] = 9, image[13] = 10, image[15] = 14;
  for (std::size_t j = 1; j < 16; ++j) ASSERT_EQ(mirror_z(sphere()[j]), sphere()[image[j]]);
  for (const auto& name : translation_consistent_subdivisions()) {
    const auto& sys = system_of(name);
    const auto& mir = system_of("upper:" + mirror_name.at(sys.lower_diagonal) + ",lower:" + mirror_name.at(sys.upper_diagonal));
    for (const auto& [k, e] : sys.unit_edges) {
      const auto dash = k.find('-');
      const std::size_t m = image[std::stoul(k.substr(0, dash))], n = image[std::stoul(k.substr(dash + 1))];
      EXPECT_EQ(complementary_area(mir, sphere()[m], sphere()[n]), mirror_z(e.d)) << name << " " << k;
    }
  }
  // the three mirror-symmetric subdivisions (thesis among them): in-plane contacts keep d_z = 0
  for (const std::string name : {"thesis", "upper:2-10,lower:2-13", "cgal"})
    for (const std::string k : {"1-2", "1-3", "1-4", "10-14", "8-10", "9-10"})
      EXPECT_TRUE(system_of(name).unit_edges.at(k).d[2].is_zero()) << name << " " << k;
}

TEST(SpaceCells, IndividualComplementaryAreasDependOnTheSubdivision) {
  // The contact 1-2 lies on octahedra of both classes, so its ring of cells changes with the diagonals.
  const auto& th = system_of("thesis").unit_edges.at("1-2");
  const auto& cg = system_of("cgal").unit_edges.at("1-2");
  EXPECT_EQ(th.branch, cg.branch);
  EXPECT_NE(th.d, cg.d);
  // T by hand: 1-2 lies in the tetrahedral holes 1-2-3-8 and 1-2-3-11, and in the octahedra 1,2,7,8,10,14 and
  // 1,2,7,11,13,15; of an octahedron's 4 cells, 2 contain 1-2 if the diagonal ends at 1 or 2 (thesis: 1-14,
  // 1-15) and 1 if 1-2 is an equator edge (cgal: 7-8, 7-11). So T = 2 + 2 + 2 = 6 and 2 + 1 + 1 = 4.
  EXPECT_EQ(th.cells, 6);
  EXPECT_EQ(cg.cells, 4);
  // Count, over the 12 contacts, how many d differ between the thesis and every other subdivision.
  for (const auto& name : translation_consistent_subdivisions()) {
    if (name == "upper:1-14,lower:1-15") continue;
    int differ = 0;
    for (const auto& [k, e] : system_of(name).unit_edges)
      if (system_of("thesis").unit_edges.count(k) && system_of("thesis").unit_edges.at(k).d != e.d) ++differ;
    EXPECT_GT(differ, 0) << name;
  }
}

// ---- the worked example: edge 1-8 (Tables 16-17, eqs. 162-170) --------------------------------------------------

TEST(SpaceCells, WorkedExampleEdge1To8) {
  const auto& sys = system_of("thesis");
  const auto cells = cells_around_edge(sys, 1, 8);
  // The cells around 1-8: the tetrahedral holes 1-2-3-8 (below 8, A triangle 1-2-3) and 1-8-9-10 (B triangle
  // 8-9-10 over 1); in the upper octahedron 1,2,7,8,10,14 split along 1-14, the two of its 4 cells with 8
  // (1-14-2-8, 1-14-8-10); in the upper octahedron 1,3,4,8,9,(0,2/sqrt3,sqrt(2/3)) split along the parallel
  // diagonal 4-8, the two with 1 (4-8-1-3, 4-8-1-9).
  std::set<std::string> keys;
  for (const auto& [k, c] : cells) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"1-2-3-8", "1-8-9-10", "1-2-8-14", "1-8-10-14", "1-4-8-9", "1-3-4-8"}));

  // Cell 1-8-10-14 by hand (eqs. 162-168): 8, 10, 14 lie in z = sqrt(2/3) above 1, an equilateral face:
  // b^1 = (sqrt3/4) (0,0,1). Face 1-10-14: (1/2) (x10 - x1) x (x14 - x1) = (1/2)(0, sqrt6/3, sqrt3/3), 8 on its
  // + side, so b^8 = (0, -sqrt6/6, -sqrt3/6). Face 1-8-14: (1/2)(x8 - x1) x (x14 - x1) = (sqrt2/4, sqrt6/12,
  // -sqrt3/6), 10 on its - side: b^10 = that. Face 1-8-10: (1/2)(x8 - x1) x (x10 - x1) = (sqrt2/4, -sqrt6/12,
  // -sqrt3/12), 14 on its + side: b^14 = (-sqrt2/4, sqrt6/12, sqrt3/12).
  const SpaceCell& c4 = cells.at("1-8-10-14");
  EXPECT_EQ(c4.b_of("1"), (V3{Q23(0), Q23(0), r3 / Q23(4)}));
  EXPECT_EQ(c4.b_of("8"), (V3{Q23(0), -r6 / Q23(6), -r3 / Q23(6)}));
  EXPECT_EQ(c4.b_of("10"), (V3{r2 / Q23(4), r6 / Q23(12), -r3 / Q23(6)}));
  EXPECT_EQ(c4.b_of("14"), (V3{-r2 / Q23(4), r6 / Q23(12), r3 / Q23(12)}));
  for (const char* k : {"1", "8", "10", "14"}) EXPECT_EQ(c4.a_of(k), -c4.b_of(k) / Q23(3));  // eq. (16)
  // Cell 1-2-3-8: face 1-2-3 in z = 0 with 8 above: b^8 = (sqrt3/4)(0,0,-1).
  EXPECT_EQ(cells.at("1-2-3-8").b_of("8"), (V3{Q23(0), Q23(0), -r3 / Q23(4)}));
  // Cell 1-8-9-10: face 8-9-10 above 1: b^1 = (sqrt3/4)(0,0,1).
  EXPECT_EQ(cells.at("1-8-9-10").b_of("1"), (V3{Q23(0), Q23(0), r3 / Q23(4)}));

  // eq. (169): d^{1-8} = (1/4) sum over the 6 cells of (a^1 - a^8), and it is what the unit edge carries.
  V3 d;
  for (const auto& [k, c] : cells) d += (c.a_of("1") - c.a_of("8")) / Q23(4);
  EXPECT_EQ(d, sys.unit_edges.at("1-8").d);
  EXPECT_EQ(sys.unit_edges.at("1-8").cells, 6);
  EXPECT_EQ(complementary_area(sys, sphere()[1], sphere()[8]), d);
}

// The inversion P(x) = x8 - x through the midpoint of contact 1-8 maps the HCP onto itself with A <-> B; it
// maps upper octahedra onto upper ones (and lower onto lower) and keeps the A -> B direction of every
// diagonal, so it preserves every translation-consistent subdivision. Area vectors of a point-inverted cell
// are the negated ones, so d^{P(m)P(n)} = -d^{mn}. Since P maps contact 1-4 onto 8-14, a translate of 9-10
// (x8 - x14 = x9 - x10 = -(x1 - x4)), d^{9-10} = -d^{1-4}; likewise d^{8-10} = -d^{1-3}, d^{10-14} = d^{1-2}.
TEST(SpaceCells, InversionThroughAContactMidpointNegatesComplementaryAreas) {
  const auto inv = [](const V3& x) { return sphere()[8] - x; };
  for (const auto& name : all_subdivisions()) {
    const auto& sys = system_of(name);
    for (const auto& [k, e] : sys.unit_edges) EXPECT_EQ(complementary_area(sys, inv(e.m), inv(e.n)), -e.d) << name << " " << k;
    EXPECT_EQ(sys.unit_edges.at("9-10").d, -sys.unit_edges.at("1-4").d) << name;
    EXPECT_EQ(sys.unit_edges.at("8-10").d, -sys.unit_edges.at("1-3").d) << name;
    EXPECT_EQ(sys.unit_edges.at("10-14").d, sys.unit_edges.at("1-2").d) << name;
  }
}

// d^{9-10} again, from the identity alone: with the 13 other unit edges, sqrt2 I - sum_others = branch (x) d
// must be the rank-one matrix of branch = x9 - x10 = (-1/2, sqrt3/2, 0); its rows give d^{9-10}.
TEST(SpaceCells, EdgeNineTenIsForcedByTheIdentity) {
  const auto& sys = system_of("thesis");
  M3 rest = scaled_identity(r2);
  for (const auto& [k, e] : sys.unit_edges)
    if (k != "9-10") rest -= math::outer(e.branch, e.d);
  const auto& e = sys.unit_edges.at("9-10");
  ASSERT_EQ(e.branch, (V3{-q(1, 2), r3 / Q23(2), Q23(0)}));
  const V3 forced{rest(1, 0) * Q23(2) / r3, rest(1, 1) * Q23(2) / r3, rest(1, 2) * Q23(2) / r3};
  EXPECT_EQ(math::outer(e.branch, forced), rest);  // consistent: really rank one along the branch
  EXPECT_EQ(forced, e.d);
  EXPECT_TRUE(forced[2].is_zero());  // an in-plane contact of the mirror-symmetric thesis subdivision
}

// ---- bad input ----------------------------------------------------------------------------------------------

TEST(SpaceCells, BadSubdivisionNamesAreRejectedWithTheRule) {
  try {
    space_cells("delaunay");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'delaunay'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("upper:<u>,lower:<l>"), std::string::npos) << e.what();
  }
  try {
    space_cells("upper:1-13,lower:1-15");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("upper diagonal '1-13'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1-14, 2-10, 7-8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(space_cells("upper:1-14,lower:1-14"), std::invalid_argument);
  EXPECT_THROW(space_cells("upper:1-14"), std::invalid_argument);
}

TEST(SpaceCells, BadEdgesAreRejected) {
  const auto& sys = system_of("thesis");
  try {
    cells_around_edge(sys, 0, 8);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("m = 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cells_around_edge(sys, 1, 16), std::invalid_argument);
  // 2-10 is a diagonal the thesis did not choose: no edge
  EXPECT_THROW(cells_around_edge(sys, 2, 10), std::invalid_argument);
  EXPECT_NO_THROW(cells_around_edge(system_of("upper:2-10,lower:1-15"), 2, 10));
  EXPECT_THROW(complementary_area(sys, sphere()[1], sphere()[1] + hcp_c()), std::invalid_argument);
  EXPECT_THROW(lattice_label(V3{q(1, 3), Q23(0), Q23(0)}), std::invalid_argument);
  EXPECT_THROW(sys.cells.front().b_of("99"), std::invalid_argument);
}

TEST(SpaceCells, LatticeLabels) {
  EXPECT_EQ(lattice_label(V3{}), "1");
  EXPECT_EQ(lattice_label(hcp_b_offset()), "8");
  EXPECT_EQ(lattice_label(hcp_c()), "A(0,0,1)");
  EXPECT_EQ(lattice_label(hcp_b_offset() + hcp_c()), "B(0,0,1)");
  EXPECT_EQ(lattice_label(hcp_a1() * Q23(3) - hcp_a2()), "A(3,-1,0)");
  for (std::size_t j = 1; j < 16; ++j) EXPECT_EQ(lattice_label(sphere()[j]), std::to_string(j));
}

}  // namespace
}  // namespace grainproof::theory
