// Per-particle strain (lib/analysis/particle_strain.hpp): affine fields at every sphere for both definitions
// (periodic and walled packings, double and mpfr50), the exact relation of the per-particle Bagi strain to the
// global one (eq. 21), rigid rotations, locality, and the spheres where the best-fit is not computable.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "lib/analysis/particle_strain.hpp"
#include "tests/fixtures/lattices.hpp"

namespace gp = grainproof;
using gp::analysis::ParticleStrains;
using gp::analysis::ParticleStrainSystem;
using gp::math::Mat3;
using gp::math::Vec3;
using gp::testing::max_abs;
using gp::testing::test_gradient;

namespace {

template <class T>
std::vector<gp::core::PointSet<T>> packings() {
  auto walls = gp::testing::periodic_hcp<T>(5, 3, 2, 1e-2, 7);
  walls.boundary = gp::core::Boundary::walls;           // all finite cells of the hull: surface spheres included
  return {gp::testing::periodic_hcp<T>(4, 2, 2),        // perfect (degenerate) periodic HCP, 64 spheres
          gp::testing::periodic_hcp<T>(4, 2, 2, 2e-2),  // perturbed periodic HCP
          walls};
}

// Largest |e_p - E| / |E| over the valid spheres; all spheres must be valid.
template <class T>
T worst_affine_error(const ParticleStrains<T>& s, const Mat3<T>& E) {
  T worst(0);
  EXPECT_EQ(s.valid_count(), s.valid.size()) << s.name;
  for (std::size_t p = 0; p < s.gradient.size(); ++p) {
    worst = std::max(worst, max_abs<T>(s.gradient[p] - E) / max_abs(E));
    worst = std::max(worst, max_abs<T>(s.symmetric[p] - gp::math::symmetric_part(E)) / max_abs(E));
  }
  return worst;
}

// u = E x gives E at every sphere, for both definitions. Round-off: a sphere's value comes from ~20-70 cell
// or edge terms formed from differences of positions ~1e-2 m over branches ~2e-3 m (a factor ~5 lost), so
// up to a few hundred eps: 1e-13 in double (eps 1.1e-16; measured worst 4.5e-15, walls, bagi), 1e-47 in
// mpfr50 (eps ~1e-50; measured 6.6e-50).
template <class T>
void affine_everywhere(const T& tol) {
  const Mat3<T> E = test_gradient<T>();
  for (const auto& ps : packings<T>()) {
    const ParticleStrainSystem<T> sys(ps);
    const auto u = sys.affine(E);
    EXPECT_LT(worst_affine_error(sys.bagi_strain(u), E), tol) << ps.size() << " spheres";
    EXPECT_LT(worst_affine_error(sys.bestfit_strain(u), E), tol) << ps.size() << " spheres";
  }
}

// A random (non-affine) displacement of amplitude `amp` in the box's units.
template <class T>
gp::tessellation::Displacement<T> random_field(std::size_t n, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amp, amp);
  gp::tessellation::Displacement<T> u;
  u.u.resize(n);
  for (auto& v : u.u)
    for (std::size_t a = 0; a < 3; ++a) v[a] = T(d(rng));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) u.box_gradient(i, j) = T(d(rng)) * T(0.1);  // the box deforms too
  return u;
}

template <class T>
T abs_t(const T& x) {
  return x < T(0) ? -x : x;
}

// sum_p V_p e_p = V e_Bagi (eq. 21) and sum_p V_p = V for a random field. Both sides are sums of the same
// cell terms V^c e^c (per sphere, then over spheres; against eq. 21's complementary areas), so they agree
// to round-off of a sum whose absolute size is S = sum_p V_p |e_p|_max: `rel` S with rel = 1e-14 in double
// (~100 eps for cascaded sums of ~2000 terms, each itself a few roundings; measured 8e-17) and 1e-48 in
// mpfr50 (measured 5e-51).
template <class T>
void identity_with_global_bagi(const T& rel) {
  for (const auto& ps : packings<T>()) {
    const ParticleStrainSystem<T> sys(ps);
    const auto u = random_field<T>(ps.size(), 1e-5, 3);
    const auto loc = sys.bagi_strain(u);
    const auto glob = sys.bagi().strain(u);
    Mat3<T> lhs;
    T S(0), Vsum(0);
    for (std::size_t p = 0; p < ps.size(); ++p) {
      lhs += loc.gradient[p] * sys.tributary_volume()[p];
      S += sys.tributary_volume()[p] * max_abs(loc.gradient[p]);
      Vsum += sys.tributary_volume()[p];
    }
    const Mat3<T> rhs = glob.gradient * sys.bagi().volume();
    EXPECT_LT(max_abs<T>(lhs - rhs), rel * S) << ps.size();
    EXPECT_LT(abs_t<T>(Vsum - sys.bagi().volume()), rel * sys.bagi().volume());
    // not a trivial identity: the field is far from affine (the per-sphere gradients differ from the global
    // one by much more than the tolerance)
    T spread(0);
    for (std::size_t p = 0; p < ps.size(); ++p) spread = std::max(spread, max_abs<T>(loc.gradient[p] - glob.gradient));
    EXPECT_GT(spread, T(1e-3) * S / sys.bagi().volume());
  }
}

}  // namespace

TEST(ParticleStrain, AffineFieldAtEverySphereDouble) { affine_everywhere<double>(1e-13); }
TEST(ParticleStrain, AffineFieldAtEverySphereMpfr50) { affine_everywhere<gp::math::mpfr50>(gp::math::mpfr50("1e-47")); }

TEST(ParticleStrain, TributaryVolumesSumToTheBagiVolumeDouble) { identity_with_global_bagi<double>(1e-14); }
TEST(ParticleStrain, TributaryVolumesSumToTheBagiVolumeMpfr50) { identity_with_global_bagi<gp::math::mpfr50>(gp::math::mpfr50("1e-48")); }

// A translation gives exactly zero at every sphere (every Delta u is exactly 0); an infinitesimal rigid
// rotation u = W x (W antisymmetric) gives W with a zero symmetric part, to the round-off of the affine test
// (1e-13 relative to |W| = 3e-3).
TEST(ParticleStrain, TranslationAndRigidRotation) {
  Mat3<double> W;
  W(0, 1) = 1e-3, W(1, 0) = -1e-3, W(0, 2) = -2e-3, W(2, 0) = 2e-3, W(1, 2) = 3e-3, W(2, 1) = -3e-3;
  for (const auto& ps : packings<double>()) {
    const ParticleStrainSystem<double> sys(ps);
    gp::tessellation::Displacement<double> t;
    t.u.assign(ps.size(), {1e-4, -2e-4, 3e-4});
    for (const auto& s : {sys.bagi_strain(t), sys.bestfit_strain(t)})
      for (std::size_t p = 0; p < ps.size(); ++p) {
        ASSERT_TRUE(s.valid[p]);
        EXPECT_EQ(s.gradient[p], Mat3<double>{}) << s.name << " " << p;
      }
    const auto r = sys.affine(W);
    for (const auto& s : {sys.bagi_strain(r), sys.bestfit_strain(r)})
      for (std::size_t p = 0; p < ps.size(); ++p) {
        EXPECT_LT(max_abs(s.symmetric[p]), 1e-13 * 3e-3) << s.name << " " << p;
        EXPECT_LT(max_abs<double>(s.gradient[p] - W), 1e-13 * 3e-3) << s.name << " " << p;
      }
  }
}

// One displaced sphere changes exactly the spheres that share a Delaunay cell with it (for bestfit: its
// Delaunay neighbours, the same set, since any two nodes of a tetrahedron share an edge) and itself; every
// other sphere gets exactly zero (its Delta u are all exactly 0).
TEST(ParticleStrain, ADisplacedSphereChangesOnlyItsCellNeighbours) {
  for (const auto& ps : packings<double>()) {
    const ParticleStrainSystem<double> sys(ps);
    for (const std::size_t s : {std::size_t(0), ps.size() / 2, ps.size() - 1}) {
      std::set<std::size_t> expected;
      for (const auto& cell : sys.bagi().tessellation().cells) {
        bool has = false;
        for (const auto& n : cell) has = has || n.sphere == s;
        if (has)
          for (const auto& n : cell) expected.insert(n.sphere);
      }
      ASSERT_GT(expected.size(), 4u);
      ASSERT_LT(expected.size(), ps.size()) << "the packing must be larger than one neighbourhood";
      gp::tessellation::Displacement<double> u;
      u.u.assign(ps.size(), {});
      u.u[s] = {1e-5, -2e-5, 3e-5};
      for (const auto& st : {sys.bagi_strain(u), sys.bestfit_strain(u)}) {
        std::set<std::size_t> changed;
        for (std::size_t p = 0; p < ps.size(); ++p)
          if (st.gradient[p] != Mat3<double>{}) changed.insert(p);
        EXPECT_EQ(changed, expected) << st.name << " sphere " << s << " of " << ps.size();
      }
    }
  }
}

// Two snapshots: the current box scaled per axis and every sphere moved with it (a strain-controlled
// compression, some spheres wrapped across the periodic boundary): every sphere gets the box strain. Each
// displacement (~1e-7 m) is a difference of positions ~1e-2 m, so it carries an absolute error ~eps 1e-2 m =
// 1.1e-18 m; over a branch l ~ 2e-3 m that is ~6e-16 in a gradient entry. One sphere averages few terms
// (the global strain averages thousands), so the bound is 2e-15 absolute (2e-10 relative to 1e-5).
TEST(ParticleStrain, SnapshotPairWithScaledBox) {
  const auto ref = gp::testing::periodic_hcp<double>(4, 2, 2, 1e-2);
  auto cur = ref;
  const std::array<double, 3> e{-1e-5, 2e-6, 3e-6};
  for (std::size_t a = 0; a < 3; ++a) cur.box_length[a] *= 1 + e[a];
  for (auto& p : cur.position) {
    for (std::size_t a = 0; a < 3; ++a) p[a] *= 1 + e[a];
    p[0] -= p[0] > 0.5 * cur.box_length[0] ? cur.box_length[0] : 0.0;
  }
  const ParticleStrainSystem<double> sys(ref);
  const auto u = sys.displacement_to(cur);
  Mat3<double> E;
  for (std::size_t a = 0; a < 3; ++a) E(a, a) = e[a];
  for (const auto& s : {sys.bagi_strain(u), sys.bestfit_strain(u)})
    for (std::size_t p = 0; p < ref.size(); ++p) {
      ASSERT_TRUE(s.valid[p]);
      EXPECT_LT(max_abs<double>(s.gradient[p] - E), 2e-15) << s.name << " " << p;
    }
}

// Surface spheres. In a walled packing every hull sphere belongs to a cell and its Delaunay neighbours span
// 3D (the affine test above covers them). With a box selection, the spheres of no used cell are not
// computable for either definition (valid = 0, gradient exactly zero: nothing a writer could mistake for a
// strain), and every computable one still gives E to round-off (1e-13, as above).
TEST(ParticleStrain, SpheresOutsideTheSelectionAreNotComputable) {
  auto ps = gp::testing::periodic_hcp<double>(5, 3, 2, 1e-2, 7);
  ps.boundary = gp::core::Boundary::walls;
  gp::core::Selection box;
  box.kind = gp::core::Selection::Kind::box;
  box.box = {0.0, 0.6 * ps.box_length[0], 0.0, ps.box_length[1], 0.0, ps.box_length[2]};
  const ParticleStrainSystem<double> sys(ps, box);
  const Mat3<double> E = test_gradient<double>();
  std::vector<char> in_cell(ps.size(), 0);
  for (std::size_t c = 0; c < sys.bagi().tessellation().cells.size(); ++c)
    if (sys.bagi().cell_used()[c])
      for (const auto& n : sys.bagi().tessellation().cells[c]) in_cell[n.sphere] = 1;
  for (const auto& s : {sys.bagi_strain(sys.affine(E)), sys.bestfit_strain(sys.affine(E))}) {
    EXPECT_GT(s.valid_count(), 10u) << s.name;
    EXPECT_LT(s.valid_count(), ps.size()) << s.name;
    for (std::size_t p = 0; p < ps.size(); ++p) {
      EXPECT_EQ(bool(s.valid[p]), bool(in_cell[p])) << s.name << " " << p;
      if (s.valid[p])
        EXPECT_LT(max_abs<double>(s.gradient[p] - E) / max_abs(E), 1e-13) << s.name << " " << p;
      else
        EXPECT_EQ(s.gradient[p], Mat3<double>{}) << s.name << " " << p;
    }
  }
}

// The rank test of the local fit: coplanar branch vectors (a surface sphere whose neighbours lie in one
// plane) are not computable; three orthogonal unit branches give L = D exactly (F = I); branches tilted out
// of the plane by 1e-9 are not computable in double (det F / (tr F / 3)^3 ~ 1e-18 < sqrt(eps) = 1.5e-8) but
// are in mpfr50 (sqrt(eps) ~ 1e-25).
template <class T>
void accumulate(Mat3<T>& F, Mat3<T>& D, const Vec3<T>& l, const Vec3<T>& du) {
  F += gp::math::outer(l, l);
  D += gp::math::outer(du, l);
}
TEST(ParticleStrain, LocalFitNeedsNeighboursSpanning3D) {
  const Mat3<double> E = test_gradient<double>();
  Mat3<double> F, D, L;
  for (const Vec3<double>& l : {Vec3<double>{1, 0, 0}, Vec3<double>{0, 1, 0}, Vec3<double>{-1, -1, 0}, Vec3<double>{0.5, -2, 0}})
    accumulate(F, D, l, E * l);
  EXPECT_FALSE(gp::analysis::local_bestfit(F, D, L));
  EXPECT_FALSE(gp::analysis::local_bestfit(Mat3<double>{}, Mat3<double>{}, L));  // no neighbour
  Mat3<double> F3, D3;
  for (const Vec3<double>& l : {Vec3<double>{1, 0, 0}, Vec3<double>{0, 1, 0}, Vec3<double>{0, 0, 1}}) accumulate(F3, D3, l, E * l);
  ASSERT_TRUE(gp::analysis::local_bestfit(F3, D3, L));
  EXPECT_EQ(L, E);
  using M = gp::math::mpfr50;
  auto tilted = [](auto one, auto tilt) {
    using S = decltype(one);
    Mat3<S> Ft, Dt;
    for (const Vec3<S>& l : {Vec3<S>{one, S(0), tilt}, Vec3<S>{S(0), one, -tilt}, Vec3<S>{-one, -one, tilt}})
      accumulate(Ft, Dt, l, l * S(2));
    Mat3<S> Lt;
    return gp::analysis::local_bestfit(Ft, Dt, Lt);
  };
  EXPECT_FALSE(tilted(1.0, 1e-9));
  EXPECT_TRUE(tilted(M(1), M("1e-9")));
}

// A shift sigma of the B sublattice against A (the internal relaxation of an HCP under uniaxial load: the
// non-affine part of tests/io/vtk_strain_test.cpp's compression) in the perfect periodic HCP with its
// re-split octahedra. Observed (not derived here): the per-sphere Bagi mean does not see it, in any direction,
// to round-off (1e-14 sigma/l, ~100 eps; measured 3e-16) -- nor does the global eq. (21) (there it follows from the
// closed star of every sphere, sum_c a^q_c = 0). The local best fit does see it (~0.3 sigma/l measured): the
// Delaunay neighbours of a sphere are not balanced between the sublattices once the octahedra are split.
TEST(ParticleStrain, SublatticeShiftIsInvisibleToThePerSphereBagiMean) {
  const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2);
  const ParticleStrainSystem<double> sys(ps);
  const double sigma = 1e-8, l = gp::testing::thesis_branch<double>();
  for (std::size_t a = 0; a < 3; ++a) {
    gp::tessellation::Displacement<double> u;
    u.u.assign(ps.size(), {});
    for (std::size_t p = 0; p < ps.size(); ++p)
      if (gp::testing::hcp_is_b(p, 4, 2)) u.u[p][a] = sigma;
    const auto b = sys.bagi_strain(u), f = sys.bestfit_strain(u);
    double wb = 0, wf = 0;
    for (std::size_t p = 0; p < ps.size(); ++p) wb = std::max(wb, max_abs(b.gradient[p])), wf = std::max(wf, max_abs(f.gradient[p]));
    EXPECT_LT(wb, 1e-14 * sigma / l) << "axis " << a;
    EXPECT_GT(wf, 1e-2 * sigma / l) << "axis " << a;
  }
}

TEST(ParticleStrain, WrongDisplacementCountIsRejected) {
  const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2);
  const ParticleStrainSystem<double> sys(ps);
  gp::tessellation::Displacement<double> u;
  u.u.resize(ps.size() - 1);
  try {
    sys.bagi_strain(u);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("63 displacements for 64 spheres"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sys.bestfit_strain(u), std::invalid_argument);
}
