// Bagi's strain over all space cells of a snapshot (lib/analysis/bagi.hpp): the invariants of issue 4.
#include <gtest/gtest.h>

#include "lib/analysis/bagi.hpp"
#include "tests/fixtures/lattices.hpp"
#include "theory/hcp/space_cells.hpp"

namespace gp = grainproof;
using gp::analysis::BagiSystem;
using gp::math::Mat3;
using gp::testing::max_abs;
using gp::testing::test_gradient;

namespace {

template <class T>
std::vector<gp::core::PointSet<T>> lattices() {
  return {gp::testing::periodic_hcp<T>(4, 2, 2),        // perfect (degenerate) HCP, 64 spheres
          gp::testing::periodic_hcp<T>(4, 2, 2, 2e-2),  // randomly perturbed HCP
          gp::testing::periodic_cubic<T>(3, true),      // FCC, 108 spheres
          gp::testing::periodic_cubic<T>(4, false)};    // simple cubic, 64 (8 co-spherical points per cube)
}

// u = E x gives back E; the relative error is round-off of O(100) terms of size |E| l^3: 1e-13 in double
// (eps 1.1e-16 times a few hundred), 1e-28 in quad (eps 9.6e-35, same count).
template <class T>
void affine_recovered(const T& tol) {
  const Mat3<T> E = test_gradient<T>();
  for (const auto& ps : lattices<T>()) {
    const BagiSystem<T> b(ps);
    for (const auto& s : {b.strain(b.affine(E)), b.strain_cellwise(b.affine(E))}) {
      EXPECT_LT(max_abs<T>(s.gradient - E) / max_abs(E), tol) << ps.size() << " spheres";
      EXPECT_LT(max_abs<T>(s.symmetric - gp::math::symmetric_part(E)) / max_abs(E), tol);
    }
    const T V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
    EXPECT_LT((b.volume() - V) / V < T(0) ? (V - b.volume()) / V : (b.volume() - V) / V, tol);
    // sum_edges l (x) d = V I
    EXPECT_LT(max_abs<T>(b.edge_identity() * (T(1) / b.volume()) - Mat3<T>::identity()), tol);
  }
}

}  // namespace

TEST(Bagi, AffineFieldRecoveredDouble) { affine_recovered<double>(1e-13); }
TEST(Bagi, AffineFieldRecoveredQuad) { affine_recovered<gp::math::quad>(gp::math::quad(1e-28)); }

// An infinitesimal rigid rotation u = W x (W antisymmetric) has a zero symmetric part (round-off of the
// antisymmetric part |W| = 1e-3: 1e-13 relative, as above); a translation gives exactly zero (every
// Delta u is exactly 0).
TEST(Bagi, RotationAndTranslation) {
  for (const auto& ps : lattices<double>()) {
    const BagiSystem<double> b(ps);
    Mat3<double> W;
    W(0, 1) = 1e-3, W(1, 0) = -1e-3, W(0, 2) = -2e-3, W(2, 0) = 2e-3, W(1, 2) = 3e-3, W(2, 1) = -3e-3;
    const auto r = b.strain(b.affine(W));
    EXPECT_LT(max_abs(r.symmetric), 1e-13 * 3e-3);
    EXPECT_LT(max_abs<double>(r.gradient - W), 1e-13 * 3e-3);
    gp::tessellation::Displacement<double> t;
    t.u.assign(ps.size(), {1e-4, -2e-4, 3e-4});
    EXPECT_EQ(b.strain(t).gradient, Mat3<double>{});
  }
}

// Selections: the cells whose 4 spheres are selected; l (x) d sums to V I over them and an affine field
// still gives E exactly (each cell alone does).
TEST(Bagi, SelectionsKeepTheIdentity) {
  const auto ps = gp::testing::periodic_hcp<double>(6, 3, 3, 1e-2);
  const Mat3<double> E = test_gradient<double>();
  gp::core::Selection center;
  center.kind = gp::core::Selection::Kind::center;
  center.center_count = 60;
  gp::core::Selection box;
  box.kind = gp::core::Selection::Kind::box;
  box.box = {0.0, 0.5 * ps.box_length[0], 0.0, ps.box_length[1], 0.2 * ps.box_length[2], 0.9 * ps.box_length[2]};
  const BagiSystem<double> all(ps);
  for (const auto& sel : {center, box}) {
    const BagiSystem<double> b(ps, sel);
    EXPECT_GT(b.cells_used(), 10u);
    EXPECT_LT(b.cells_used(), all.cells_used());
    EXPECT_LT(b.volume(), all.volume());
    EXPECT_LT(max_abs<double>(b.strain(b.affine(E)).gradient - E) / max_abs(E), 1e-13);
    EXPECT_LT(max_abs<double>(b.edge_identity() * (1 / b.volume()) - Mat3<double>::identity()), 1e-13);
  }
  gp::core::Selection none = box;
  none.box = {-1, -0.5, -1, -0.5, -1, -0.5};
  EXPECT_THROW(BagiSystem<double>(ps, none), std::invalid_argument);
}

// A walled (non-periodic) packing: all finite cells of the convex hull; affine exact.
TEST(Bagi, WalledPacking) {
  auto ps = gp::testing::periodic_hcp<double>(5, 3, 2, 1e-2);
  ps.boundary = gp::core::Boundary::walls;
  const BagiSystem<double> b(ps);
  const Mat3<double> E = test_gradient<double>();
  EXPECT_LT(max_abs<double>(b.strain(b.affine(E)).gradient - E) / max_abs(E), 1e-13);
  EXPECT_LT(b.volume(), ps.box_length[0] * ps.box_length[1] * ps.box_length[2]);
}

// Two snapshots: the current box scaled per axis (a strain-controlled compression) and spheres wrapped
// across the periodic boundary; the strain is the box strain, to round-off.
TEST(Bagi, SnapshotPairWithScaledBoxAndWrapping) {
  const auto ref = gp::testing::periodic_hcp<double>(4, 2, 2, 1e-2);
  auto cur = ref;
  const double ex = -1e-5, ey = 2e-6, ez = 3e-6;
  const std::array<double, 3> e{ex, ey, ez};
  for (std::size_t a = 0; a < 3; ++a) cur.box_length[a] *= 1 + e[a];
  for (auto& p : cur.position) {
    for (std::size_t a = 0; a < 3; ++a) p[a] *= 1 + e[a];
    p[0] -= p[0] > 0.5 * cur.box_length[0] ? cur.box_length[0] : 0.0;  // some spheres wrapped to x < 0
  }
  const auto s = gp::analysis::bagi_strain(ref, cur);
  Mat3<double> expected;
  for (std::size_t a = 0; a < 3; ++a) expected(a, a) = e[a];
  // Positions of ~1e-2 m scaled by 1 + 1e-5: differences lose ~4 digits against |x|/|Delta u| -> 1e-11.
  EXPECT_LT(max_abs<double>(s.gradient - expected), 1e-11 * 1e-5);
}

// The perfect and a 1e-15-perturbed HCP (different splits of the octahedra, by round-off) give the same
// strain for affine fields, and the split never matters for an affine field: compare the exact theory's
// 9 translation-consistent splits, which all give E exactly.
TEST(Bagi, SplitIndependenceForAffineFields) {
  const Mat3<double> E = test_gradient<double>();
  for (const double perturb : {0.0, 1e-15, 1e-12}) {
    const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2, perturb, 11);
    const BagiSystem<double> b(ps);
    EXPECT_LT(max_abs<double>(b.strain(b.affine(E)).gradient - E) / max_abs(E), 1e-13) << perturb;
  }
  gp::theory::M3 Eq;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) Eq(i, j) = gp::exact::Q23::rational(long(std::lround(E(i, j) * 10000)), 10000);
  for (const auto& name : gp::theory::translation_consistent_subdivisions())
    EXPECT_EQ(gp::theory::bagi_gradient_affine(gp::theory::space_cells(name), Eq), Eq) << name;
}

// The internal shift of the B sublattice (u = s on B, 0 on A): the theory (bagi_gradient_internal_shift)
// says what a translation-consistent split gives; on the periodic snapshot the same to round-off.
TEST(Bagi, InternalShiftOfTheBSublattice) {
  const int ni = 4, nr = 2;
  const auto ps = gp::testing::periodic_hcp<double>(ni, nr, 2);
  const BagiSystem<double> b(ps);
  const double l = gp::testing::thesis_branch<double>();
  const gp::math::Vec3<double> s{1e-3 * l, -2e-3 * l, 5e-4 * l};
  gp::tessellation::Displacement<double> u;
  for (std::size_t i = 0; i < ps.size(); ++i) u.u.push_back(gp::testing::hcp_is_b(i, ni, nr) ? s : gp::math::Vec3<double>{});
  const auto r = b.strain(u);
  const gp::theory::V3 sq{gp::exact::Q23::rational(1, 1000), gp::exact::Q23::rational(-2, 1000), gp::exact::Q23::rational(5, 10000)};
  const auto theory = gp::theory::bagi_gradient_internal_shift(gp::theory::space_cells("cgal"), sq);
  Mat3<double> expected;  // theory in units of l: gradient is dimensionless, s in units of l
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) expected(i, j) = theory(i, j).to_double();
  // |s|/l = 2e-3; round-off of ~450 edge terms: 1e-13 of that.
  EXPECT_LT(max_abs<double>(r.gradient - expected), 1e-13 * 2e-3);
}
