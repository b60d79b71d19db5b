// The 2D strain definitions (strain2d_bestfit.hpp, strain2d_cells.hpp), the 2D pipeline (pipeline2d.cpp) and the
// disk-box areas (disk_box_area.hpp) on disordered polydisperse 2D packings and on the perfect hex2d lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lib/analysis/disk_box_area.hpp"
#include "lib/analysis/pipeline.hpp"
#include "lib/analysis/planar.hpp"
#include "lib/analysis/strain2d_bestfit.hpp"
#include "lib/analysis/strain2d_cells.hpp"
#include "tests/fixtures/disks2d.hpp"

namespace grainproof::analysis {
namespace {

using testing2d::deformed;
using testing2d::disordered_disks;
using testing2d::hex2d;

const double kPi = 3.141592653589793238462643383279502884;

// Largest |e_ij - H_ij| over the 2x2 block relative to max |H_ij|, and the third row and column exactly zero.
double rel_error(const math::Mat3<double>& e, const double H[2][2]) {
  double err = 0, scale = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      err = std::max(err, std::abs(e(i, j) - H[i][j]));
      scale = std::max(scale, std::abs(H[i][j]));
    }
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e(2, k), 0.0);
    EXPECT_EQ(e(k, 2), 0.0);
  }
  return err / scale;
}

AnalysisRequest request_2d(const core::PointSet<double>& ref, const core::PointSet<double>& cur) {
  AnalysisRequest q;
  q.reference.points = ref;
  q.current.points = cur;
  q.strains = strain_definitions();
  q.stiffness = 1e5;
  return q;
}

// Tolerance of the affine tests, 1e-12 relative to |H|: each definition is a sum of O(N) terms
// Delta u (x) v with Delta u = H l, exact in real arithmetic (sum l (x) d = A I, sum l (x) h = A I, the normal
// equations B = H A); in double each term rounds at a few eps of |H| |l| |v| and the cascaded sums over about
// 1500 edges of O(1) terms add at most ~200 eps; best-fit's Cramer solve multiplies by cond(A) ~ 1-3 for
// these packings. The measured errors are ~1e-15 (printed); 1e-12 leaves more than 100x margin, and a wrong
// vector (a missing 1/3, a sign, a boundary piece) gives errors of order 1.
void expect_affine(core::Boundary boundary, const double H[2][2], std::uint64_t seed) {
  const auto ref = disordered_disks(14, 12, boundary, seed);
  const auto cur = deformed(ref, H);
  const auto r = run_analysis(request_2d(ref, cur));
  EXPECT_EQ(r.dimension, 2);
  ASSERT_EQ(r.strains.size(), strain_definitions().size());
  for (const auto& s : r.strains) {
    const double err = rel_error(s.gradient, H);
    EXPECT_LT(err, 1e-12) << s.name << " boundary " << int(boundary);
    std::printf("  %-16s boundary %d: n_used %zu, relative error %.2e\n", s.name.c_str(), int(boundary), s.n_used, err);
    EXPECT_GT(s.n_used, 100u) << s.name;
  }
}

TEST(Strain2d, AffineFieldIsExactPeriodic) {
  const double H[2][2] = {{-1.3e-3, 0}, {0, 7e-4}};  // periodic: the box itself deforms by H (diagonal)
  expect_affine(core::Boundary::periodic, H, 3);
}

TEST(Strain2d, AffineFieldIsExactWalls) {
  const double H[2][2] = {{-1.3e-3, 4e-4}, {-2.5e-4, 7e-4}};
  expect_affine(core::Boundary::walls, H, 5);
}

TEST(Strain2d, AffineFieldIsExactOpen) {
  const double H[2][2] = {{2e-3, -6e-4}, {9e-4, -1.1e-3}};
  expect_affine(core::Boundary::open, H, 9);
}

// A general (sheared) affine field on the periodic system through the library's own displacement (the box
// gradient E, as a Lees-Edwards box would carry it): Bagi and Satake give E, cellwise Bagi agrees.
TEST(Strain2d, GeneralAffineFieldPeriodicCells) {
  const auto ref = planar(disordered_disks(16, 14, core::Boundary::periodic, 21), 64.0);
  math::Mat3<double> E;
  E(0, 0) = 1e-3, E(0, 1) = 3e-4, E(1, 0) = -7e-4, E(1, 1) = -2e-4;
  const double H[2][2] = {{1e-3, 3e-4}, {-7e-4, -2e-4}};
  const Bagi2dSystem<double> bagi(ref);
  const Satake2dSystem<double> satake(ref);
  const double A = ref.box_length[0] * ref.box_length[1];
  // sum l (x) d = A I and sum l (x) h = A I (the identities behind the exactness), and the areas
  for (const auto& [M, area] : {std::pair{bagi.edge_identity(), bagi.area()}, std::pair{satake.branch_dual_sum(), satake.area()}}) {
    EXPECT_NEAR(area, A, 1e-12 * A);
    EXPECT_NEAR(M(0, 0), A, 1e-12 * A);
    EXPECT_NEAR(M(1, 1), A, 1e-12 * A);
    EXPECT_NEAR(M(0, 1), 0.0, 1e-12 * A);
    EXPECT_NEAR(M(1, 0), 0.0, 1e-12 * A);
  }
  EXPECT_LT(rel_error(bagi.strain(bagi.triangles().affine(E)).gradient, H), 1e-12);
  EXPECT_LT(rel_error(bagi.strain_cellwise(bagi.triangles().affine(E)).gradient, H), 1e-12);
  EXPECT_LT(rel_error(satake.strain(satake.triangles().affine(E)).gradient, H), 1e-12);
}

// A selection (box) on the open packing: Bagi and Satake over the triangles of the selected disks give E
// exactly (sum l (x) d = A I for any set of triangles), their area is that of those triangles.
TEST(Strain2d, AffineFieldIsExactOnASelection) {
  const auto ref0 = disordered_disks(14, 12, core::Boundary::open, 13);
  const double H[2][2] = {{5e-4, 1e-4}, {2e-4, -3e-4}};
  const auto cur0 = deformed(ref0, H);
  auto q = request_2d(ref0, cur0);
  q.selection = "box:6,20,5,15,-1,1";
  const auto r = run_analysis(q);
  for (const auto& s : r.strains) {
    EXPECT_LT(rel_error(s.gradient, H), 1e-12) << s.name;
    EXPECT_LT(s.n_used, 400u) << s.name;  // fewer than the whole packing's ~470 edges
  }
}

// On the perfect periodic hex2d lattice every Delaunay edge is a contact, and Bagi's d, Satake's h (equal radii:
// the Voronoi side) and F^-1 l of the pair fits are all the same multiple of l, while the branch vectors around
// every disk add up to zero. So bagi, satake, cambou, cambou_delaunay and liao (no rotations) agree exactly for
// ANY displacement of the disks: a random fluctuation on top of a box strain H cancels in all five (each disk's
// u enters with the sum of its vectors, zero), and they give H; best-fit, which weighs u by position, does not.
// Tolerance 1e-12 of |H|: the fluctuation terms (1e-4 each, 288 edges) cancel only to round-off, ~1e-4 x 288 x
// a few eps over |H| A ~ 1e-3 x 80: ~1e-14 (measured below 1e-13).
TEST(Strain2d, Hex2dDefinitionsAgree) {
  const auto ref = hex2d(12, 8, 0.5, 1e-3);
  const double H[2][2] = {{1e-3, 0}, {0, -4e-4}};
  auto cur = deformed(ref, H);
  testing2d::Uniform u(17);
  for (auto& x : cur.position) x[0] += u.in(-1e-4, 1e-4), x[1] += u.in(-1e-4, 1e-4);
  const auto r = run_analysis(request_2d(ref, cur));
  bool bestfit_differs = false;
  for (const auto& s : r.strains) {
    const double err = rel_error(s.gradient, H);
    if (s.name == "bestfit")
      bestfit_differs = err > 1e-6;
    else
      EXPECT_LT(err, 1e-12) << s.name;
    EXPECT_EQ(s.n_used, s.name == "bestfit" ? ref.size() : 3 * ref.size()) << s.name;  // 3 contacts and 3 edges per disk
  }
  EXPECT_TRUE(bestfit_differs);
  // an affine field: all six give H
  const auto ra = run_analysis(request_2d(ref, deformed(ref, H)));
  for (const auto& s : ra.strains) EXPECT_LT(rel_error(s.gradient, H), 1e-12) << s.name;
}

// Stress of the compressed hex2d lattice, eq. (11) per unit area: per disk 3 contacts of force k delta along
// the 3 directions, sum n (x) n = (3/2) I, area (sqrt3/2) l^2 per disk: sigma = -(sqrt3 k delta / l) I exactly.
// Tolerance 1e-12: the sum of 288 equal terms and the division, a few hundred eps.
TEST(Strain2d, Hex2dStress) {
  const double a = 0.5, delta = 1e-3, k = 2e5, l = 2 * a - delta;
  const auto ps = hex2d(12, 8, a, delta);
  auto q = request_2d(ps, ps);
  q.strains.clear();
  q.stress = true;
  q.contacts = true;
  q.stiffness = k;
  q.volume_fraction_box = AlignedBox<double>{{0, 0, 0}, {ps.box_length[0], ps.box_length[1], 0}};
  const auto r = run_analysis(q);
  const double s = -std::sqrt(3.0) * k * delta / l;
  ASSERT_TRUE(r.stress);
  EXPECT_NEAR((*r.stress)(0, 0), s, 1e-12 * std::abs(s));
  EXPECT_NEAR((*r.stress)(1, 1), s, 1e-12 * std::abs(s));
  EXPECT_NEAR((*r.stress)(0, 1), 0.0, 1e-12 * std::abs(s));
  EXPECT_EQ((*r.stress)(2, 2), 0.0);
  ASSERT_TRUE(r.contacts);
  EXPECT_EQ(r.contacts->count, 3 * ps.size());
  // area fraction of the whole periodic box: N pi a^2 / A (disks cut by the box edges come back as images)
  ASSERT_TRUE(r.volume_fraction);
  const double phi = kPi * a * a / (std::sqrt(3.0) / 2 * l * l);
  EXPECT_NEAR(r.volume_fraction->fraction, phi, 1e-13);
  EXPECT_GT(r.volume_fraction->cut, 0u);
}

// Disk-box areas against closed forms. Tolerances: a few eps of r^2 = 1 (the closed forms round at that
// level; 1e-14 is ~50 eps).
TEST(DiskBoxArea, ClosedForms) {
  const double r = 1.0;
  const math::Vec3<double> c{0.3, -0.2, 0};
  auto box = [&](double x0, double x1, double y0, double y1) {
    return AlignedBox<double>{{c[0] + x0, c[1] + y0, 0}, {c[0] + x1, c[1] + y1, 0}};
  };
  EXPECT_NEAR(disk_box_area(c, r, box(-2, 2, -2, 2)), kPi, 1e-14);     // whole disk
  EXPECT_NEAR(disk_box_area(c, r, box(0, 2, -2, 2)), kPi / 2, 1e-14);  // half
  EXPECT_NEAR(disk_box_area(c, r, box(0, 2, 0, 2)), kPi / 4, 1e-14);   // quadrant
  EXPECT_NEAR(disk_box_area(c, r, box(-2, 0, 0, 5)), kPi / 4, 1e-14);  // another quadrant
  for (const double d : {0.0, 0.1, 0.5, 0.9, 0.999}) {                 // circular segment x >= d
    const double seg = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
    EXPECT_NEAR(disk_box_area(c, r, box(d, 3, -3, 3)), seg, 1e-14) << d;
    EXPECT_NEAR(disk_box_area(c, r, box(-3, 3, -3, -d)), seg, 1e-14) << d;
  }
  const double s = r / std::sqrt(2.0);  // the inscribed square
  EXPECT_NEAR(disk_box_area(c, r, box(-s, s, -s, s)), 2 * r * r, 1e-14);
  for (const double t : {0.75, 0.9}) {  // a square of half-width t > r/sqrt2: the disk minus 4 segments
    const double seg = r * r * std::acos(t / r) - t * std::sqrt(r * r - t * t);
    EXPECT_NEAR(disk_box_area(c, r, box(-t, t, -t, t)), kPi * r * r - 4 * seg, 1e-14) << t;
  }
  EXPECT_EQ(disk_box_area(c, r, box(1, 2, -1, 1)), 0.0);  // touching from outside
  EXPECT_THROW(disk_box_area(c, -1.0, box(0, 1, 0, 1)), std::invalid_argument);
}

// The whole periodic box of a disordered polydisperse packing: the parts of the disks cut by the box edges
// and their images add up to the disks: sum pi r_i^2 / A (round-off: ~200 terms of O(1) within 1e-13).
TEST(DiskBoxArea, PeriodicBoxHoldsEveryDisk) {
  const auto ps = disordered_disks(10, 8, core::Boundary::periodic, 31);
  double total = 0;
  for (const double r : ps.radius) total += kPi * r * r;
  const AlignedBox<double> box{{0, 0, 0}, {ps.box_length[0], ps.box_length[1], 0}};
  const auto f = area_fraction(ps, box);
  EXPECT_NEAR(f.fraction, total / (ps.box_length[0] * ps.box_length[1]), 1e-13);
  EXPECT_NEAR(f.spheres, double(ps.size()), 1e-11);
  EXPECT_GT(f.cut, 10u);
  EXPECT_LT(f.error_bound, 1e-12);
  // a shifted window of the same size holds the same
  const AlignedBox<double> shifted{{3.7, -2.1, 0}, {3.7 + ps.box_length[0], -2.1 + ps.box_length[1], 0}};
  EXPECT_NEAR(area_fraction(ps, shifted).fraction, f.fraction, 1e-13);
}

// The same code in quad precision (the definitions are templates on the scalar): Bagi and Satake in 2D return an
// affine field to 1e-28 relative (quad eps 1.9e-34, the same error budget as the double tests' 1e-12).
TEST(Strain2d, QuadPrecisionAffine) {
  using Q = math::quad;
  const auto d = planar(disordered_disks(10, 8, core::Boundary::walls, 51), 64.0);
  core::PointSet<Q> ps;
  ps.dimension = 2;
  ps.boundary = d.boundary;
  for (std::size_t i = 0; i < d.size(); ++i) {
    ps.position.push_back({Q(d.position[i][0]), Q(d.position[i][1]), Q(0)});
    ps.radius.push_back(Q(d.radius[i]));
  }
  for (int a = 0; a < 3; ++a) ps.box_low[a] = Q(d.box_low[a]), ps.box_length[a] = Q(d.box_length[a]);
  math::Mat3<Q> E;
  E(0, 0) = Q(1) / Q(1000), E(0, 1) = Q(3) / Q(10000), E(1, 0) = Q(-7) / Q(10000), E(1, 1) = Q(-1) / Q(5000);
  const Bagi2dSystem<Q> bagi(ps);
  const Satake2dSystem<Q> satake(ps);
  for (const auto& e : {bagi.strain(bagi.triangles().affine(E)).gradient, satake.strain(satake.triangles().affine(E)).gradient}) {
    Q err(0);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) err = std::max<Q>(err, abs(e(i, j) - E(i, j)));
    EXPECT_LT(static_cast<double>(err / E(0, 0)), 1e-28);
  }
}

// Satake's geometry itself, not only its identity: between two used triangles h_c is the power-diagram side,
// normal to the power line and so parallel to l_c (eq. 50: h = s_c n_c, n_c along l_c) and its length is the
// distance of the two power centers; on the boundary of an equal-radius packing the closing piece vanishes (power
// point = midpoint), so there too h || l. Parallel to 1e-12 |l||h|: a cross product of O(1) rounded vectors.
TEST(Strain2d, SatakeDualVectorsAreThePowerSides) {
  for (const bool equal : {false, true}) {
    auto ps = disordered_disks(10, 9, core::Boundary::open, 61);
    if (equal) std::fill(ps.radius.begin(), ps.radius.end(), 1.1);
    const Satake2dSystem<double> s(planar(ps, 64.0));
    const auto& et = s.triangles().edges();
    std::size_t inner = 0, outer = 0;
    for (std::size_t e = 0; e < et.edges.size(); ++e) {
      const auto& l = s.triangles().branch()[e];
      const auto& h = s.dual_branch()[e];
      const double par = std::abs(cross_z(l, h)) / (std::sqrt(math::norm2(l)) * std::sqrt(math::norm2(h)) + 1e-300);
      if (et.triangles_around[e] == 2 || equal) {
        EXPECT_LT(par, 1e-12) << "edge " << e << " equal radii " << equal;
      }
      (et.triangles_around[e] == 2 ? inner : outer)++;
    }
    EXPECT_GT(inner, 100u);
    EXPECT_GT(outer, 5u);  // the hull edges (a jittered lattice: about a third of the boundary disks are on the hull)
    // unequal radii: some boundary h is not parallel to l (the closing piece is there and is normal to l)
    if (!equal) {
      double worst = 0;
      for (std::size_t e = 0; e < et.edges.size(); ++e)
        if (et.triangles_around[e] == 1) {
          const auto& l = s.triangles().branch()[e];
          const auto& h = s.dual_branch()[e];
          worst = std::max(worst, std::abs(cross_z(l, h)) / (std::sqrt(math::norm2(l)) * std::sqrt(math::norm2(h))));
        }
      EXPECT_GT(worst, 1e-3);
    }
  }
}

// Widely spread radii (0.2 to 2.4): the power diagram hides some small disks (no cell: not a vertex of the regular
// triangulation). Satake then uses the others, Bagi every disk, and both still return an affine field exactly.
TEST(Strain2d, HiddenDisksInThePowerDiagram) {
  auto ps = disordered_disks(14, 12, core::Boundary::periodic, 71);
  testing2d::Uniform u(72);
  for (auto& r : ps.radius) r = u() < 0.3 ? 0.2 : 2.4;
  const auto P = planar(ps, 64.0);
  const Satake2dSystem<double> satake(P);
  const Bagi2dSystem<double> bagi(P);
  EXPECT_GT(satake.triangles().tessellation().hidden, 0u);
  EXPECT_EQ(bagi.triangles().tessellation().hidden, 0u);
  math::Mat3<double> E;
  E(0, 0) = 1e-3, E(0, 1) = 3e-4, E(1, 0) = -7e-4, E(1, 1) = -2e-4;
  const double H[2][2] = {{1e-3, 3e-4}, {-7e-4, -2e-4}};
  EXPECT_LT(rel_error(satake.strain(satake.triangles().affine(E)).gradient, H), 1e-12);
  EXPECT_LT(rel_error(bagi.strain(bagi.triangles().affine(E)).gradient, H), 1e-12);
  const double A = ps.box_length[0] * ps.box_length[1];
  EXPECT_NEAR(satake.area(), A, 1e-12 * A);
}

// EMT of the compressed hex2d lattice, eq. (74) per unit area: per disk 3 contacts (0, 60, 120 deg) of length l,
// area (sqrt3/2) l^2 per disk, C_ijkl = (2/sqrt3) k sum_3 n_i n_j n_k n_l: C11 = C22 = 3 sqrt3/4 k,
// C12 = C66 = sqrt3/4 k, C16 = C26 = 0, every z row and column exactly 0. Tolerance 1e-12 relative: 288
// terms of equal size and one division, a few hundred eps; a missing 1/2, a 3D volume or a wrong k is O(1).
TEST(Emt2d, Hex2dEq74) {
  const double a = 0.5, delta = 1e-3, k = 2e5;
  const auto ps = hex2d(12, 8, a, delta);
  auto q = request_2d(ps, ps);
  q.strains.clear();
  q.emt = EmtConvention::canonical;
  q.stiffness = k;
  const auto r = run_analysis(q);
  ASSERT_TRUE(r.emt);
  const auto& C = r.emt->emt.C;
  const double c11 = 3 * std::sqrt(3.0) / 4 * k, c12 = std::sqrt(3.0) / 4 * k, tol = 1e-12 * c11;
  EXPECT_NEAR(C(0, 0), c11, tol);
  EXPECT_NEAR(C(1, 1), c11, tol);
  EXPECT_NEAR(C(0, 1), c12, tol);
  EXPECT_NEAR(C(1, 0), c12, tol);
  EXPECT_NEAR(C(5, 5), c12, tol);
  EXPECT_NEAR(C(0, 5), 0.0, tol);
  EXPECT_NEAR(C(1, 5), 0.0, tol);
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J : {2, 3, 4}) EXPECT_EQ(C(I, J), 0.0) << I << "," << J;
  EXPECT_DOUBLE_EQ(r.emt->emt.volume, ps.box_length[0] * ps.box_length[1]);
  EXPECT_EQ(r.emt->emt.n_contacts, 3.0 * double(ps.size()));
  EXPECT_EQ(r.emt->emt.n_spheres, ps.size());
}

// eq. (74) per unit area on disordered polydisperse disks (periodic and walls) against a direct sum over all
// overlapping pairs (minimum image when periodic): C_ijkl = (1/A) sum k |l|^2 n_i n_j n_k n_l, A = the box's
// x-y area. Tolerance 1e-12 relative to C11: the two sums add the same ~300 terms in different orders
// (different rounding of n, about 1e-16 each), far below; a lost or doubled contact changes C by ~1/300.
TEST(Emt2d, DisorderedEq74AgainstADirectSum) {
  for (const auto boundary : {core::Boundary::periodic, core::Boundary::walls}) {
    const double k = 3.5e4;
    const auto ps = disordered_disks(14, 12, boundary, 11);
    auto q = request_2d(ps, ps);
    q.strains.clear();
    q.emt = EmtConvention::canonical;
    q.stiffness = k;
    const auto r = run_analysis(q);
    ASSERT_TRUE(r.emt);
    const double A = ps.box_length[0] * ps.box_length[1];
    double C[3][3][3][3] = {};
    std::size_t count = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j) {
        double l[2];
        for (int d = 0; d < 2; ++d) {
          l[d] = ps.position[j][d] - ps.position[i][d];
          if (boundary == core::Boundary::periodic) l[d] -= ps.box_length[d] * std::round(l[d] / ps.box_length[d]);
        }
        const double len = std::hypot(l[0], l[1]);
        if (!(len < ps.radius[i] + ps.radius[j])) continue;
        ++count;
        const double n[3] = {l[0] / len, l[1] / len, 0.0};
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c)
              for (int d = 0; d < 3; ++d) C[a][b][c][d] += k * len * len * n[a] * n[b] * n[c] * n[d] / A;
      }
    EXPECT_GT(count, 250u);  // 334 periodic, 297 walls
    EXPECT_EQ(r.emt->emt.n_contacts, double(count));
    EXPECT_DOUBLE_EQ(r.emt->emt.volume, A);
    const int vi[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};  // Voigt 11,22,33,23,13,12
    const auto& E = r.emt->emt.C;
    for (int I = 0; I < 6; ++I)
      for (int J = 0; J < 6; ++J)
        EXPECT_NEAR(E(I, J), C[vi[I][0]][vi[I][1]][vi[J][0]][vi[J][1]], 1e-12 * C[0][0][0][0])
            << I << "," << J << " boundary " << int(boundary);
    std::printf("  boundary %d: %zu contacts, C11 %.6e C22 %.6e C12 %.6e C66 %.6e\n", int(boundary), count, E(0, 0), E(1, 1), E(0, 1),
                E(5, 5));
  }
}

// Bad input and what 2D does not do: clear errors naming the option or field.
TEST(Strain2d, ClearErrors) {
  const auto ref = disordered_disks(6, 6, core::Boundary::periodic, 1);
  auto q = request_2d(ref, ref);
  q.emt = EmtConvention::tav;  // eq. (147) is 3D only (eq. 74 is not: Emt2d)
  try {
    run_analysis(q);
    FAIL() << "--emt tav accepted in 2D";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--emt tav"), std::string::npos) << e.what();
  }
  q.emt = EmtConvention::canonical;
  q.density_reference = 0.9;
  try {
    run_analysis(q);
    FAIL() << "--density-correction accepted in 2D";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--density-correction"), std::string::npos) << e.what();
  }
  q.density_reference.reset();
  auto qo = request_2d(disordered_disks(6, 6, core::Boundary::open, 1), disordered_disks(6, 6, core::Boundary::open, 1));
  qo.strains.clear();
  qo.emt = EmtConvention::canonical;  // an open packing has no area
  try {
    run_analysis(qo);
    FAIL() << "--emt on an open 2D packing accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("area"), std::string::npos) << e.what();
  }
  auto q2 = request_2d(ref, ref);
  q2.current.points.dimension = 3;
  EXPECT_THROW(run_analysis(q2), std::invalid_argument);  // the two snapshots disagree
  q2.dimension = 2;                                       // ... unless forced
  EXPECT_NO_THROW(run_analysis(q2));
  auto q3 = request_2d(ref, ref);
  q3.dimension = 4;
  EXPECT_THROW(run_analysis(q3), std::invalid_argument);
  // all disks on one line: best fit is singular, a clear domain_error (not NaN)
  core::PointSet<double> line;
  line.dimension = 2;
  for (int i = 0; i < 5; ++i) line.position.push_back({double(i), 0, 0}), line.radius.push_back(0.6);
  auto q4 = request_2d(line, line);
  q4.strains = {"bestfit"};
  EXPECT_THROW(run_analysis(q4), std::domain_error);
  q4.strains = {"bagi"};
  EXPECT_THROW(run_analysis(q4), std::invalid_argument);
  // a coordinate of 1e308 (open boundaries): an error, not a NaN (best-fit's sums overflow: singular; the cells'
  // areas overflow: not finite)
  auto far = disordered_disks(6, 6, core::Boundary::open, 2);
  far.position[7][0] = 1e308;
  for (const char* name : {"bestfit", "bagi", "satake", "cambou_delaunay"}) {
    auto q5 = request_2d(far, far);
    q5.strains = {name};
    EXPECT_THROW(run_analysis(q5), std::exception) << name;
  }
}

// Forced 2D: a 3D point set whose z is garbage, analysed with dimension = 2, ignores z.
TEST(Strain2d, ForcedDimensionIgnoresZ) {
  const auto ref = disordered_disks(10, 10, core::Boundary::open, 41);
  const double H[2][2] = {{1e-3, 2e-4}, {0, -5e-4}};
  auto cur = deformed(ref, H);
  auto r3 = ref;
  r3.dimension = 3;
  cur.dimension = 3;
  testing2d::Uniform u(3);
  for (auto& x : r3.position) x[2] = u.in(-5, 5);
  for (auto& x : cur.position) x[2] = u.in(-5, 5);
  auto q = request_2d(r3, cur);
  q.dimension = 2;
  const auto r = run_analysis(q);
  for (const auto& s : r.strains) EXPECT_LT(rel_error(s.gradient, H), 1e-12) << s.name;
}

}  // namespace
}  // namespace grainproof::analysis
