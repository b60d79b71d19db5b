// The analysis on any 3D packing (issue 12, items 5-7): polydisperse, disordered spheres in a periodic box,
// between walls and open. Every strain definition must return an affine displacement field u = H x; one
// minimum-image convention must make a sphere stored k box lengths away the same sphere for every definition;
// stress eq. (11) and EMT eq. (74) must sum each contact with its own branch vector; inputs of meaningless
// magnitude and non-finite results must be errors.
//
// The packings are made here with a fixed seeded generator (an LCG: platform independent, unlike the
// standard distributions): a simple cubic grid of spacing 2.4 jittered by up to +-0.4 per axis, radii
// uniform in [0.5, 1.5] (so neighbours overlap or not: the contact network is irregular), or random
// non-overlapping spheres. Coordinates and radii are dyadic with 16 fraction bits, the box length is 12 and
// the periodic field's entries are 2^-7, -2^-8, 3 2^-9: the current positions (I + H) x then have 25 fraction
// bits, and x + k L is an exact double for |k| L < 2^27 (27 + 25 bits < 53), so the shifted inputs of the image
// tests are exactly the same spheres.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "lib/analysis/bagi.hpp"
#include "lib/analysis/contacts.hpp"
#include "lib/analysis/emt.hpp"
#include "lib/analysis/pipeline.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "lib/analysis/stress.hpp"
#include "lib/analysis/strain_bestfit.hpp"
#include "lib/analysis/volume_fraction.hpp"

namespace {

namespace ga = grainproof::analysis;
namespace core = grainproof::core;
using grainproof::math::Mat3;
using grainproof::math::Vec3;
using V3 = Vec3<double>;

struct Lcg {
  std::uint64_t s;
  double operator()() {  // uniform in [0, 1), 53 bits
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * 0x1p-53;
  }
};
double dyadic(double x) { return std::ldexp(std::nearbyint(std::ldexp(x, 16)), -16); }

constexpr double spacing = 2.4, box = 12.0;  // 5 x 5 x 5 grid

// Jittered grid of 125 polydisperse spheres. Periodic: box [0, 12)^3; walls: the walls 1.5 outside the grid
// cell so every sphere is inside; open: no box.
core::PointSet<double> jittered(core::Boundary boundary, std::uint64_t seed, double jitter = 0.8) {
  Lcg rng{seed};
  core::PointSet<double> ps;
  ps.boundary = boundary;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        const int g[3] = {i, j, k};
        V3 x;
        for (int a = 0; a < 3; ++a) x[a] = dyadic((g[a] + 0.5) * spacing + jitter * (rng() - 0.5));
        ps.position.push_back(x);
        ps.radius.push_back(dyadic(0.5 + rng()));
      }
  if (boundary == core::Boundary::periodic) ps.box_length = {box, box, box};
  if (boundary == core::Boundary::walls) {
    ps.box_low = {-1.5, -1.5, -1.5};
    ps.box_length = {box + 3, box + 3, box + 3};
  }
  return ps;
}

// Random non-overlapping spheres (radii 0.5..1.5) in the periodic box [0, 12)^3 (random sequential addition).
core::PointSet<double> random_periodic(std::uint64_t seed, std::size_t count) {
  Lcg rng{seed};
  core::PointSet<double> ps;
  ps.boundary = core::Boundary::periodic;
  ps.box_length = {box, box, box};
  while (ps.size() < count) {
    const V3 x{dyadic(box * rng()), dyadic(box * rng()), dyadic(box * rng())};
    const double r = dyadic(0.5 + rng());
    bool free = true;
    for (std::size_t i = 0; i < ps.size() && free; ++i) {
      const V3 d = core::minimum_image(ps, x - ps.position[i]);
      free = grainproof::math::dot(d, d) > (r + ps.radius[i]) * (r + ps.radius[i]);
    }
    if (!free) continue;
    ps.position.push_back(x);
    ps.radius.push_back(r);
  }
  return ps;
}

double rel_err(const Mat3<double>& got, const Mat3<double>& want) { return ga::frobenius(got - want) / ga::frobenius(want); }

// A general (non-symmetric) gradient of the size of a load step, different in every entry.
Mat3<double> general_field() {
  Mat3<double> H;
  const double e[3][3] = {{4.0e-3, -1.5e-3, 2.0e-3}, {2.5e-3, -3.0e-3, 1.0e-3}, {-0.5e-3, 3.5e-3, 6.0e-3}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) H(a, b) = e[a][b];
  return H;
}
// A periodic box can only stretch along its axes (H = diag(L_cur / L_ref) - I). Dyadic entries with few bits:
// the current positions (I + H) x and box lengths are then exact doubles (the test is exact in its inputs).
Mat3<double> diagonal_field() {
  Mat3<double> H;
  H(0, 0) = 0x1p-7;
  H(1, 1) = -0x1p-8;
  H(2, 2) = 3 * 0x1p-9;
  return H;
}

// The current snapshot of x -> (I + H) x (the periodic box and the walls moved with it).
core::PointSet<double> moved(const core::PointSet<double>& ref, const Mat3<double>& H) {
  core::PointSet<double> cur = ref;
  for (auto& x : cur.position) x = core::wrapped_position(ref, x) + H * core::wrapped_position(ref, x);
  if (ref.boundary != core::Boundary::open)
    for (std::size_t k = 0; k < 3; ++k) {
      cur.box_low[k] += H(k, k) * ref.box_low[k];
      cur.box_length[k] += H(k, k) * ref.box_length[k];
    }
  return cur;
}

ga::AnalysisRequest all_strains(const core::PointSet<double>& ref, const core::PointSet<double>& cur) {
  ga::AnalysisRequest q;
  q.reference.points = ref;
  q.current.points = cur;
  q.strains = ga::strain_definitions();
  return q;
}

// Tolerance of the affine tests, 1e-12 relative (Frobenius). The displacements are exact here (diagonal_field
// on dyadic inputs) or rounded once, eps |x| = 2.7e-15 against |H x| ~ 0.05 (general_field): 5e-14 relative.
// Each definition then divides a sum of ~10^3 products by its normal matrix (best-fit A, Liao/Cambou F: cond
// < 20 on these packings) or its volume (Bagi, Satake: sums of complementary area vectors whose
// cancellation is exact in exact arithmetic): the round-off is a few hundred eps, 1e-13 at most, so 1e-12
// leaves a margin of 10 (measured: at most 2e-14 over 60 seeded packings, Liao/Cambou) and still fails on any wrong or missing term (a
// missing cell, face or contact moves the result by ~1e-3 relative on a disordered packing, as the old open-boundary Satake did).
constexpr double affine_tol = 1e-12;

void expect_every_definition_affine(const ga::AnalysisRequest& q, const Mat3<double>& H, const std::string& what) {
  const auto r = ga::run_analysis(q);
  ASSERT_EQ(r.strains.size(), ga::strain_definitions().size()) << what;
  for (const auto& s : r.strains) {
    EXPECT_LT(rel_err(s.gradient, H), affine_tol) << what << ": " << s.name;
    // contacts (liao, cambou) or edges, cells, spheres: a sanity count (a broken selection would leave few)
    EXPECT_GT(s.n_used, s.name == "liao" || s.name == "cambou" ? 40u : 100u) << what << ": " << s.name;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Affine fields: every definition returns H on polydisperse disordered packings, for every boundary.

TEST(AnyPacking, PeriodicAffineFieldFromEveryDefinition) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto ref = jittered(core::Boundary::periodic, seed);
    expect_every_definition_affine(all_strains(ref, moved(ref, diagonal_field())), diagonal_field(),
                                   "periodic seed " + std::to_string(seed));
  }
}

TEST(AnyPacking, WallsAndOpenAffineFieldFromEveryDefinition) {
  for (auto b : {core::Boundary::walls, core::Boundary::open})
    for (std::uint64_t seed : {4u, 5u}) {
      const auto ref = jittered(b, seed);
      const auto H = general_field();
      expect_every_definition_affine(all_strains(ref, moved(ref, H)), H,
                                     std::string(b == core::Boundary::walls ? "walls" : "open") + " seed " + std::to_string(seed));
    }
}

// Degenerate cells: a simple cubic lattice (8 co-spherical centers per cube: the Delaunay split is CGAL's
// symbolic perturbation, alike in every periodic image) with polydisperse radii (the power diagram is not
// degenerate), and a selection: every definition but Satake is exact for any selection (Satake over a
// selection gives E M, M = sum l (x) h / V, satake.hpp).
TEST(AnyPacking, DegenerateLatticeWithUnequalRadiiAndSelections) {
  for (auto b : {core::Boundary::periodic, core::Boundary::open}) {
    const auto ref = jittered(b, 13, 0.0);
    const Mat3<double> H = b == core::Boundary::periodic ? diagonal_field() : general_field();
    expect_every_definition_affine(all_strains(ref, moved(ref, H)), H, b == core::Boundary::periodic ? "sc periodic" : "sc open");
  }
  const auto ref = jittered(core::Boundary::periodic, 14);
  auto q = all_strains(ref, moved(ref, diagonal_field()));
  q.selection = "box:2,10,2,10,2,10";
  const auto r = ga::run_analysis(q);
  const ga::SatakeSystem<double> satake(ref, core::Selection::parse(q.selection));
  const Mat3<double> M = satake.branch_dual_sum() * (1 / satake.volume());
  for (const auto& s : r.strains) {
    const Mat3<double> want = s.name == "satake" ? diagonal_field() * M : diagonal_field();
    EXPECT_LT(rel_err(s.gradient, want), affine_tol) << "box selection: " << s.name;
  }
  EXPECT_GT(ga::frobenius(M - Mat3<double>::identity()), 1e-3) << "the selection's boundary faces are missing";
}

// Satake's volume is the hull's (open, walls) or the box's (periodic), Bagi's too: both tile the same region.
TEST(AnyPacking, BagiAndSatakeVolumesTileTheRegion) {
  const auto per = jittered(core::Boundary::periodic, 7);
  const ga::BagiSystem<double> bagi(per);
  const ga::SatakeSystem<double> satake(per);
  // 1e-13: sums of ~800 cell volumes of ~2 each, cascaded (a few hundred eps).
  EXPECT_NEAR(bagi.volume(), box * box * box, 1e-13 * box * box * box);
  EXPECT_NEAR(satake.volume(), box * box * box, 1e-13 * box * box * box);
  const auto open = jittered(core::Boundary::open, 7);
  const ga::BagiSystem<double> bagi_open(open);
  const ga::SatakeSystem<double> satake_open(open, {}, {}, ga::SatakeHull::closed);
  EXPECT_NEAR(satake_open.volume(), bagi_open.volume(), 1e-13 * bagi_open.volume()) << "both are the volume of the convex hull";
  EXPECT_NEAR(satake_open.cell_volume(), bagi_open.volume(), 1e-13 * bagi_open.volume());
  EXPECT_FALSE(satake_open.hull_terms().empty());
  // sum over the contacts of l (x) h plus the hull terms is V I (the identity behind the affine result)
  EXPECT_LT(rel_err(satake_open.branch_dual_sum(), Mat3<double>::identity() * satake_open.volume()), 1e-13);
  // Satake as written (the default, the thesis' wall rows): the open faces dropped, sum l (x) h = V M, M != I
  // by far more than round-off on a disordered packing -- what the boundary term corrects
  const ga::SatakeSystem<double> dropped(open);
  EXPECT_TRUE(dropped.hull_terms().empty());
  EXPECT_LT(dropped.contacts_used(), satake_open.contacts_used());
  const Mat3<double> M = dropped.branch_dual_sum() * (1 / dropped.volume());
  EXPECT_GT(ga::frobenius(M - Mat3<double>::identity()), 1e-3);
  const Mat3<double> H = general_field();
  EXPECT_LT(rel_err(dropped.strain(dropped.affine(H)).gradient, H * M), 1e-12);
}

// A general (sheared) field on the periodic systems directly, with the cell's own gradient H: the boxes of a
// PointSet only stretch, the definitions take any H.
TEST(AnyPacking, PeriodicGeneralFieldThroughTheCellGradient) {
  for (const auto& ps : {jittered(core::Boundary::periodic, 11), random_periodic(12, 60)}) {
    const Mat3<double> H = general_field();
    const ga::BagiSystem<double> bagi(ps);
    EXPECT_LT(rel_err(bagi.strain(bagi.affine(H)).gradient, H), affine_tol) << "bagi";
    const ga::SatakeSystem<double> satake(ps);
    EXPECT_LT(rel_err(satake.strain(satake.affine(H)).gradient, H), affine_tol) << "satake";
    std::vector<V3> u;
    for (const auto& x : ps.position) u.push_back(H * core::wrapped_position(ps, x));
    EXPECT_LT(rel_err(ga::bestfit_translations(ps, u).gradient, H), affine_tol) << "bestfit";
    std::vector<ga::Pair> pairs;
    for (const auto& e : bagi.edges().edges) pairs.push_back({e.m, e.n, {e.r[0], e.r[1], e.r[2]}});
    EXPECT_LT(rel_err(ga::cambou_pairs(ps, pairs, u, H).gradient, H), affine_tol) << "cambou_delaunay";
    if (ps.size() == 125) {  // the jittered packing has contacts; random sequential addition has none
      const auto net = ga::find_contacts(ps, 1.0);
      ASSERT_GT(net.contacts.size(), 40u);
      const auto cs = ga::contact_strains(ps, net, u, H);
      EXPECT_LT(rel_err(cs.cambou.gradient, H), affine_tol) << "cambou";
      EXPECT_LT(rel_err(cs.liao.gradient, H), affine_tol) << "liao";
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// One minimum-image convention: spheres stored k box lengths away are the same spheres for every definition.

TEST(AnyPacking, SpheresShiftedByWholeBoxLengthsGiveIdenticalStrains) {
  const auto ref = jittered(core::Boundary::periodic, 21);
  const auto cur = moved(ref, diagonal_field());
  const auto base = ga::run_analysis(all_strains(ref, cur));
  for (double k : {1.0, 7.0, 1e6}) {
    auto R = ref, C = cur;
    // reference and current spheres moved by whole (own) box lengths along every axis, both signs; exact
    // doubles (dyadic coordinates, see the file comment), so the wrapped inputs are the unshifted ones
    R.position[3][0] += k * R.box_length[0];
    R.position[8][1] -= k * R.box_length[1];
    R.position[40][2] += 2 * k * R.box_length[2];
    C.position[3][1] -= k * C.box_length[1];
    C.position[60][0] += k * C.box_length[0];
    C.position[99][2] -= 3 * k * C.box_length[2];
    const auto shifted = ga::run_analysis(all_strains(R, C));
    ASSERT_EQ(shifted.strains.size(), base.strains.size());
    for (std::size_t d = 0; d < base.strains.size(); ++d)
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = 0; b < 3; ++b)
          EXPECT_EQ(shifted.strains[d].gradient(a, b), base.strains[d].gradient(a, b))
              << base.strains[d].name << " k = " << k << " entry " << a << b << " (bit for bit: the same spheres)";
  }
}

// ---------------------------------------------------------------------------------------------------------
// Contacts of unequal spheres through the periodic boundary, against a brute force over the 27 images.

TEST(AnyPacking, PolydisperseContactsMatchABruteForceOverImages) {
  for (const auto b : {core::Boundary::periodic, core::Boundary::walls, core::Boundary::open}) {
    const auto ps = jittered(b, 31);
    const auto net = ga::find_contacts(ps, 2.0);
    std::map<std::tuple<std::size_t, std::size_t, int, int, int>, double> want;
    const int m = b == core::Boundary::periodic ? 1 : 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      for (std::size_t j = i + 1; j < ps.size(); ++j)
        for (int x = -m; x <= m; ++x)
          for (int y = -m; y <= m; ++y)
            for (int z = -m; z <= m; ++z) {
              const V3 d = ps.position[j] + V3{x * box, y * box, z * box} - ps.position[i];
              const long double dist = std::sqrt((long double)d[0] * d[0] + (long double)d[1] * d[1] + (long double)d[2] * d[2]);
              const long double delta = (long double)ps.radius[i] + ps.radius[j] - dist;
              if (delta > 0) want[{i, j, x, y, z}] = double(delta);
            }
    ASSERT_EQ(net.contacts.size(), want.size());
    for (const auto& c : net.contacts) {
      const auto it = want.find({c.i, c.j, c.image[0], c.image[1], c.image[2]});
      ASSERT_NE(it, want.end()) << c.i << "-" << c.j;
      // overlap without cancellation (overlap.hpp) against long double: a few ulps of the radii
      EXPECT_NEAR(c.overlap, it->second, 4e-16 * 3.0);
      EXPECT_EQ(c.force, 2.0 * c.overlap);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Stress eq. (11) and EMT eq. (74) with each contact's own branch vector, against hand sums.

namespace {
// The Voigt pairs 11,22,33,23,13,12.
constexpr int vp[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
}  // namespace

TEST(AnyPacking, StressAndEmtOfUnequalSpheresEqualHandSums) {
  // Six spheres of different radii between walls: 8 overlapping pairs of different lengths and directions.
  core::PointSet<double> ps;
  ps.boundary = core::Boundary::walls;
  ps.box_low = {-3, -3, -3};
  ps.box_length = {8, 7, 9};
  ps.position = {{0, 0, 0}, {1.3, 0.2, -0.1}, {0.4, 1.5, 0.3}, {1.6, 1.4, 0.9}, {0.2, 0.3, 1.9}, {2.6, 0.1, 0.4}};
  ps.radius = {0.9, 0.8, 0.9, 0.85, 1.15, 0.65};
  const double k = 3.0e4, V = 8.0 * 7.0 * 9.0;
  Mat3<double> sigma;
  double C[3][3][3][3] = {};
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const V3 l = ps.position[j] - ps.position[i];
      const double len = std::sqrt(grainproof::math::dot(l, l));
      const double delta = ps.radius[i] + ps.radius[j] - len;
      if (!(delta > 0)) continue;
      ++n;
      const V3 nn = l / len;
      // eq. (11) sphere by sphere: (x_c - x_p) (x) f_p, x_c - x_p = (r_p - delta/2) n_{p->q}, f_p = -k delta n_{p->q}
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          sigma(a, b) += ((ps.radius[i] - delta / 2) + (ps.radius[j] - delta / 2)) * nn[a] * (-k * delta * nn[b]) / V;
      // eq. (74): each sphere's contacts with weight l^2/2, so each contact k l^2 n n n n
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d) C[a][b][c][d] += k * len * len * nn[a] * nn[b] * nn[c] * nn[d] / V;
    }
  ASSERT_EQ(n, 8u);
  ga::AnalysisRequest q;
  q.reference.points = ps;
  q.current.points = ps;
  q.stress = true;
  q.emt = ga::EmtConvention::canonical;
  q.stiffness = k;
  const auto r = ga::run_analysis(q);
  ASSERT_TRUE(r.stress && r.emt);
  // 1e-14 relative: 7 terms, each a handful of roundings, in a different order than the hand sum
  EXPECT_LT(rel_err(*r.stress, sigma), 1e-14);
  double scale = 0;
  for (int I = 0; I < 6; ++I) scale = std::max(scale, std::abs(C[vp[I][0]][vp[I][1]][vp[I][0]][vp[I][1]]));
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) EXPECT_NEAR(r.emt->emt.C(I, J), C[vp[I][0]][vp[I][1]][vp[J][0]][vp[J][1]], 1e-14 * scale) << I << J;
  // Over a selection (a box with spheres 1 and 3 of the six): each selected sphere brings its branch to the
  // contact point, r_p - delta/2, and half of eq. (74)'s weight.
  q.selection = "box:-1,1,-1,2,-1,1";
  const auto rs = ga::run_analysis(q);
  const double Vs = 2.0 * 3.0 * 2.0;
  Mat3<double> sig_sel;
  double C00 = 0;
  const std::vector<char> in{1, 0, 1, 0, 0, 0};  // centers (0,0,0) and (0.4,1.5,0.3)
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = 0; j < ps.size(); ++j) {
      if (i == j || !in[i]) continue;
      const V3 l = ps.position[j] - ps.position[i];  // from the selected sphere i
      const double len = std::sqrt(grainproof::math::dot(l, l));
      const double delta = ps.radius[i] + ps.radius[j] - len;
      if (!(delta > 0)) continue;
      const V3 nn = l / len;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) sig_sel(a, b) += (ps.radius[i] - delta / 2) * nn[a] * (-k * delta * nn[b]) / Vs;
      C00 += k * len * len / 2 * std::pow(nn[0], 4) / Vs;
    }
  ASSERT_TRUE(rs.stress && rs.emt);
  EXPECT_LT(rel_err(*rs.stress, sig_sel), 1e-14);
  EXPECT_NEAR(rs.emt->emt.C(0, 0), C00, 1e-14 * C00);
}

// ---------------------------------------------------------------------------------------------------------
// Volume fraction with per-sphere radii: exact sphere-box parts against closed forms.

TEST(AnyPacking, VolumeFractionOfCutPolydisperseSpheresEqualsClosedForms) {
  const double pi = std::acos(-1.0);
  auto ball = [&](double r) { return 4.0 / 3.0 * pi * r * r * r; };
  auto cap = [&](double r, double h) { return pi * h * h * (3 * r - h) / 3; };  // height h
  // Box [0, 10]^3; each sphere in a configuration with a closed form (dyadic inputs: the heights are exact).
  struct Case {
    V3 c;
    double r, inside;
  };
  const std::vector<Case> cases{
      {{5, 5, 5}, 1.25, ball(1.25)},                                   // whole
      {{5, 5, 0.5}, 0.75, ball(0.75) - cap(0.75, 0.25)},               // one face, center inside
      {{5, 2, -0.25}, 1.5, cap(1.5, 1.25)},                            // one face, center outside
      {{0, 5, 5}, 0.625, ball(0.625) / 2},                             // center on a face
      {{0, 5, 9.5}, 1.0, (ball(1.0) - cap(1.0, 0.5)) / 2},             // on a face, a second face cuts
      {{10, 0, 5}, 1.375, ball(1.375) / 4},                            // on an edge
      {{10, 10, 0.25}, 0.875, (ball(0.875) - cap(0.875, 0.625)) / 4},  // on an edge, a third face cuts
      {{0, 10, 10}, 1.125, ball(1.125) / 8},                           // on a corner
  };
  core::PointSet<double> ps;
  ps.boundary = core::Boundary::open;
  long double want = 0;
  for (const auto& c : cases) {
    ps.position.push_back(c.c);
    ps.radius.push_back(c.r);
    want += c.inside;
    // one sphere alone: its part against its closed form (8 eps: the cap and octant formulas round a few times)
    core::PointSet<double> one = ps;
    one.position = {c.c};
    one.radius = {c.r};
    ga::AlignedBox<double> b{{0, 0, 0}, {10, 10, 10}};
    EXPECT_NEAR(ga::volume_fraction(one, b).solid_volume, c.inside, 8 * 2.3e-16 * ball(c.r)) << c.c[0] << " " << c.c[1] << " " << c.c[2];
  }
  const auto vf = ga::volume_fraction(ps, ga::AlignedBox<double>{{0, 0, 0}, {10, 10, 10}});
  EXPECT_NEAR(vf.solid_volume, double(want), 1e-15 * 40);
  EXPECT_EQ(vf.cut, 7u);
  EXPECT_EQ(vf.whole, 1u);
}

// A periodic box covers each sphere exactly once over its images: the whole-box fraction is sum (4/3) pi r^3 / V,
// however the faces cut the spheres and however many periods away a sphere is stored.
TEST(AnyPacking, PeriodicWholeBoxVolumeFractionIsTheSumOfTheSpheres) {
  auto ps = random_periodic(41, 80);
  const double pi = std::acos(-1.0);
  long double want = 0;
  for (double r : ps.radius) want += 4.0L / 3.0L * (long double)pi * r * r * r;
  const ga::AlignedBox<double> whole{{0, 0, 0}, {box, box, box}};
  const auto vf = ga::volume_fraction(ps, whole);
  EXPECT_GT(vf.cut, 20u) << "spheres cut by the faces, their images entering from the other side";
  // 1e-14: ~80 cut spheres of certified parts (1e-13 of the box shared among them) and sums
  EXPECT_NEAR(vf.fraction, double(want / (box * box * box)), 1e-14);
  ps.position[5][0] += 1e6 * box;
  ps.position[6][2] -= 7 * box;
  EXPECT_EQ(ga::volume_fraction(ps, whole).fraction, vf.fraction);
}

// ---------------------------------------------------------------------------------------------------------
// Bad input and non-finite results.

TEST(AnyPacking, MeaninglessMagnitudesAreRefusedNamingSphereCoordinateAndRule) {
  const auto ref = jittered(core::Boundary::periodic, 51);
  auto expect_refused = [&](core::PointSet<double> bad, bool in_current, const std::vector<std::string>& words) {
    auto q = all_strains(ref, moved(ref, diagonal_field()));
    (in_current ? q.current.points : q.reference.points) = bad;
    (in_current ? q.reference.points : q.current.points).id = bad.id;  // the snapshots share ids
    try {
      ga::run_analysis(q);
      ADD_FAILURE() << "accepted: " << words[0];
    } catch (const std::invalid_argument& e) {
      for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << " lacks \"" << w << "\"";
    }
  };
  auto bad = ref;
  bad.position[4][1] = 1e308;  // a LAMMPS dump coordinate of 1e308
  expect_refused(bad, false, {"reference snapshot", "sphere 5", "coordinate y = 1e+308", "1e+75"});
  bad = moved(ref, diagonal_field());
  bad.position[9][2] = std::numeric_limits<double>::quiet_NaN();
  expect_refused(bad, true, {"current snapshot", "sphere 10", "coordinate z = nan", "finite"});
  bad = ref;
  bad.position[0][0] = 0x1p27 * box;  // 2^27 box lengths: the wrapped position keeps 25 bits
  expect_refused(bad, false, {"sphere 1", "box lengths", "2^26"});
  bad = ref;
  bad.radius[2] = 1e308;
  expect_refused(bad, false, {"sphere 3", "radius = 1e+308", "1e+75"});
  bad = ref;
  bad.id.assign(ref.size(), 0);
  for (std::size_t i = 0; i < ref.size(); ++i) bad.id[i] = long(100 + i);
  bad.position[7][0] = -std::numeric_limits<double>::infinity();
  expect_refused(bad, false, {"sphere 8 (id 107)", "coordinate x = -inf"});
}

TEST(AnyPacking, ANonFiniteResultIsAnErrorNamingTheStage) {
  const auto ps = jittered(core::Boundary::periodic, 61);
  ga::AnalysisRequest q;
  q.reference.points = ps;
  q.current.points = ps;
  q.stress = true;
  q.stiffness = 1e308;  // finite and > 0, but k delta l overflows: the stress would be inf
  try {
    ga::run_analysis(q);
    ADD_FAILURE() << "an infinite stress was returned";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("analysis stage stress"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  // every quantity of a result is checked: a NaN strain names its definition's stage
  ga::AnalysisResult r;
  ga::StrainResult<double> s;
  s.name = "bagi";
  s.gradient(1, 2) = std::numeric_limits<double>::quiet_NaN();
  r.strains.push_back(s);
  try {
    ga::check_finite(r);
    ADD_FAILURE() << "a NaN strain passed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("analysis stage bagi: strain.bagi.gradient[1][2] = nan"), std::string::npos) << e.what();
  }
  r.strains.clear();
  r.volume_fraction = ga::VolumeFraction<double>{};
  r.volume_fraction->fraction = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ga::check_finite(r), std::runtime_error);
}
