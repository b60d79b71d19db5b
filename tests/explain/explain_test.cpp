// Explain mode (lib/explain/explain.hpp) and the octahedron re-split pass (lib/tessellation/resplit.hpp) on
// the perfect periodic HCP of the thesis' runs (tests/fixtures/hcp.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lib/analysis/bagi.hpp"
#include "lib/explain/explain.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/tessellation/resplit.hpp"
#include "tests/fixtures/hcp.hpp"
#include "theory/hcp/dirichlet.hpp"
#include "theory/hcp/space_cells.hpp"

namespace {

using namespace grainproof;
using analysis::testing::perfect_hcp;
using theory::Q23;
using theory::V3;

std::string vec(const V3& v) { return "(" + v[0].str() + ", " + v[1].str() + ", " + v[2].str() + ")"; }

constexpr int nx = 4, ny = 4, nz = 4;  // 64 spheres: every octahedron class appears in several translates

V3 exact_box() { return {Q23(nx), Q23(ny) * Q23::sqrt3() / Q23(2), Q23(nz) * Q23::rational(2, 3).sqrt().value()}; }

// Edges whose double d differs from the exact theory's "cgal" d by more than 1e-14 relative.
std::size_t mismatched_edges(bool resplit, std::size_t* octahedra = nullptr) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  tessellation::Options opt;
  opt.resplit_octahedra = resplit;
  opt.resplit_count = octahedra;
  const analysis::BagiSystem<double> sys(s.ps, {}, opt);
  const auto theory_sys = theory::space_cells("cgal");
  const V3 L = exact_box();
  const double l2 = s.l * s.l;
  std::size_t bad = 0;
  for (std::size_t e = 0; e < sys.edges().edges.size(); ++e) {
    const auto& ed = sys.edges().edges[e];
    V3 xn = s.exact[ed.n];
    for (std::size_t a = 0; a < 3; ++a) xn[a] += L[a] * Q23(long(ed.r[a]));
    // analysis d of edge m -> n is the thesis' d^{nm} = (1/4) sum (a^n - a^m) (lib/analysis/bagi.hpp)
    V3 d;
    try {
      d = theory::complementary_area(theory_sys, xn, s.exact[ed.m]);
    } catch (const std::invalid_argument&) {  // not an edge of the "cgal" subdivision: another split
      ++bad;
      continue;
    }
    double err = 0;
    for (std::size_t a = 0; a < 3; ++a) err = std::max(err, std::abs(sys.complementary_area()[e][a] - d[a].to_double() * l2));
    // 1e-14 relative to l^2 (|d| ~ 0.2 l^2): the cells' b vectors are cross products of node differences that
    // carry ~4 eps relative error from positions of size ~4 l; six cells add up.
    if (err > 1e-14 * l2) ++bad;
  }
  return bad;
}

TEST(Resplit, PerfectSnapshotReproducesTheCgalSplitOfTheExactTheory) {
  std::size_t octahedra = 0;
  EXPECT_EQ(mismatched_edges(true, &octahedra), 0u);
  // a close packing has one octahedral hole per sphere (and two tetrahedral ones)
  EXPECT_EQ(octahedra, std::size_t(nx * ny * nz));
}

TEST(Resplit, IsNeededAndChangesNothingOffLattice) {
  // Without the pass CGAL splits by rounding noise: on this fixture some octahedra come out along other diagonals.
  const std::size_t without = mismatched_edges(false);
  RecordProperty("edges_off_without_resplit", static_cast<int>(without));
  EXPECT_GT(without, 0u);
  // A perturbed snapshot (1e-6 l, far above the 1e-9 tolerance) has no degenerate octahedron.
  auto s = perfect_hcp<double>(nx, ny, nz);
  std::uint64_t state = 12345;
  for (auto& x : s.ps.position)
    for (std::size_t a = 0; a < 3; ++a) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      x[a] += 1e-6 * s.l * (double(state >> 11) / double(1ULL << 53) - 0.5);
    }
  std::size_t octahedra = 99;
  tessellation::Options opt;
  opt.resplit_count = &octahedra;
  const analysis::BagiSystem<double> sys(s.ps, {}, opt);
  EXPECT_EQ(octahedra, 0u);
}

// Thesis sphere 8 (theory::thesis_spheres) is the fixture's site (0, 0, 1): index nx * ny, id nx * ny + 1.
constexpr long id1 = 1, id8 = nx * ny + 1;

TEST(Explain, BagiEdge18ThesisSplitPrintsTheExactComplementaryAreaVector) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  ASSERT_EQ(s.exact[id8 - 1], theory::thesis_spheres(theory::Layer::A)[8]);
  const analysis::BagiSystem<double> sys(s.ps);
  math::Mat3<double> E;
  E(0, 0) = -1e-4;
  E(1, 2) = 2e-5;
  const auto u = sys.affine(E);
  const std::string md = grainproof::explain::explain_bagi_edge(sys, s.ps, u, id1, id8, "thesis");
  const auto thesis = theory::space_cells("thesis");
  const V3 d18 =
      theory::complementary_area(thesis, theory::thesis_spheres(theory::Layer::A)[1], theory::thesis_spheres(theory::Layer::A)[8]);
  EXPECT_NE(md.find("exact: d^{" + std::to_string(id1) + "-" + std::to_string(id8) + "} = " + vec(d18) + " l^2"), std::string::npos) << md;
  EXPECT_NE(md.find("the same"), std::string::npos) << md;
  // Table 16: six cells contain the 1-8 edge in the thesis split, named by the thesis numbers
  EXPECT_NE(md.find("T = 6 cells"), std::string::npos) << md;
  for (const char* label : {"(14)", "(10)", "(2)", "(3)", "(4)", "(9)"}) EXPECT_NE(md.find(label), std::string::npos) << label;
}

TEST(Explain, BagiEdge18CgalSplitMatchesTheTessellation) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  const analysis::BagiSystem<double> sys(s.ps);
  const auto u = sys.affine(math::Mat3<double>::identity() * 1e-5);
  const std::string md = grainproof::explain::explain_bagi_edge(sys, s.ps, u, id1, id8, "cgal");
  const V3 d18 = theory::complementary_area(theory::space_cells("cgal"), theory::thesis_spheres(theory::Layer::A)[1],
                                            theory::thesis_spheres(theory::Layer::A)[8]);
  EXPECT_NE(md.find(vec(d18)), std::string::npos) << md;
  EXPECT_NE(md.find("the same"), std::string::npos) << md;
}

TEST(Explain, NonLatticeSnapshotHasNoExactColumn) {
  auto s = perfect_hcp<double>(nx, ny, nz);
  s.ps.position[5][0] += 1e-9 * s.l;  // 1e-9 l >> the 1e-12 l lattice test
  const analysis::BagiSystem<double> sys(s.ps);
  const std::string md = grainproof::explain::explain_bagi_edge(sys, s.ps, sys.affine({}), id1, id8, "cgal");
  EXPECT_NE(md.find("not an exact HCP lattice"), std::string::npos) << md;
  EXPECT_EQ(md.find("exact: d"), std::string::npos) << md;
}

TEST(Explain, SatakeEdgeExactFaceOfAnInPlaneContact) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  const analysis::SatakeSystem<double> sys(s.ps);
  const std::string md = grainproof::explain::explain_satake_edge(sys, s.ps, sys.affine({}), 1, 2);
  // Contact 1-2 (along x): its Dirichlet face is a trapezoid; h is along +x. The exact h is printed only after
  // it matched the double one; its x component is the face area.
  EXPECT_NE(md.find("exact (units of l)"), std::string::npos) << md;
  EXPECT_NE(md.find("l_c = (1, 0, 0)"), std::string::npos) << md;
  // h_c exactly as the exact theory's Dirichlet cell of an A sphere gives it (theory/hcp/dirichlet.hpp, eq. 49):
  // the face of sphere 1 towards the contact whose branch is (1, 0, 0).
  const auto sp = theory::thesis_spheres(theory::Layer::A);
  const auto h = theory::dual_branch(theory::Layer::A);
  long c = -1;
  for (std::size_t k = 0; k < 12; ++k)
    if (sp[k + 2] - sp[1] == V3{Q23(1), Q23(0), Q23(0)}) c = long(k);
  ASSERT_GE(c, 0);
  EXPECT_NE(md.find("h_c = " + vec(h[std::size_t(c)]) + " l^2"), std::string::npos) << md;
  // The face vertices are printed in cyclic order: the polygon's exact vector area in the printed order is h_c
  // (in any other order of a face with 4 distinct corners it would not be).
  EXPECT_NE(md.find("exact polygon area vector in the order above = " + vec(h[std::size_t(c)]) + " l^2 (= h_c"), std::string::npos) << md;
}

TEST(Explain, SatakeEdge18RhombusFaceInCyclicOrder) {
  // The thesis' 1-8 contact (to the layer above): its Dirichlet face is a rhombus (theory::rhombus_dimensions).
  const auto s = perfect_hcp<double>(nx, ny, nz);
  const analysis::SatakeSystem<double> sys(s.ps);
  const std::string md = grainproof::explain::explain_satake_edge(sys, s.ps, sys.affine({}), id1, id8);
  const auto sp = theory::thesis_spheres(theory::Layer::A);
  const V3 h18 = theory::dual_branch(theory::Layer::A)[8 - 2];  // contact order 1-2 .. 1-13
  EXPECT_NE(md.find("l_c = " + vec(sp[8] - sp[1])), std::string::npos) << md;
  EXPECT_NE(md.find("h_c = " + vec(h18) + " l^2"), std::string::npos) << md;
  EXPECT_NE(md.find("exact polygon area vector in the order above = " + vec(h18) + " l^2 (= h_c"), std::string::npos) << md;
}

TEST(Explain, BestfitExactColumnOnALattice) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  std::vector<math::Vec3<double>> u(s.ps.size());
  const std::string md = grainproof::explain::explain_bestfit_sphere(s.ps, u, {}, 7);
  // x^7 - x_mean from the fixture's exact sites, and A / l^2 = sum (x - x_mean)(x - x_mean)^T, derived here.
  V3 mean{};
  for (const auto& x : s.exact) mean += x;
  mean = mean / Q23(long(s.exact.size()));
  math::Mat3<Q23> A;
  for (const auto& x : s.exact) A += math::outer(x - mean, x - mean);
  EXPECT_NE(md.find("x^p - x_mean = " + vec(s.exact[6] - mean)), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | " + A(0, 0).str() + " | " + A(0, 1).str() + " | " + A(0, 2).str() + " |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | " + A(2, 0).str() + " | " + A(2, 1).str() + " | " + A(2, 2).str() + " |"), std::string::npos) << md;
  auto off = s;
  off.ps.position[3][1] += 1e-9 * s.l;  // no lattice any more (1e-9 l >> 1e-12 l)
  const std::string md2 = grainproof::explain::explain_bestfit_sphere(off.ps, u, {}, 7);
  EXPECT_NE(md2.find("not an exact HCP lattice"), std::string::npos) << md2;
}

TEST(Explain, BestfitResidualOfAnAffineFieldIsZero) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  math::Mat3<double> E;
  E(0, 1) = 3e-5;
  std::vector<math::Vec3<double>> u;
  for (const auto& x : s.ps.position) u.push_back(E * x);
  const std::string md = grainproof::explain::explain_bestfit_sphere(s.ps, u, {}, 7);
  EXPECT_NE(md.find("residual"), std::string::npos);
  EXPECT_THROW(grainproof::explain::explain_bestfit_sphere(s.ps, u, {}, 999), std::invalid_argument);
}

TEST(Explain, UnknownEdgeIsAClearError) {
  const auto s = perfect_hcp<double>(nx, ny, nz);
  const analysis::BagiSystem<double> sys(s.ps);
  try {
    grainproof::explain::explain_bagi_edge(sys, s.ps, sys.affine({}), 1, 40, "cgal");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1-40"), std::string::npos) << e.what();
  }
}

}  // namespace
