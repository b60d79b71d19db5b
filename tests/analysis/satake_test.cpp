// Satake's strain over all contacts of a snapshot (lib/analysis/satake.hpp): the invariants of issue 4
// and the exact Dirichlet-cell values of theory/hcp/dirichlet.hpp.
#include <gtest/gtest.h>

#include <random>

#include "lib/analysis/satake.hpp"
#include "tests/fixtures/lattices.hpp"
#include "theory/hcp/dirichlet.hpp"

namespace gp = grainproof;
using gp::analysis::SatakeSystem;
using gp::math::Mat3;
using gp::testing::max_abs;
using gp::testing::test_gradient;

namespace {

template <class T>
T abs_of(const T& x) {
  return x < T(0) ? -x : x;
}

template <class T>
std::vector<gp::core::PointSet<T>> lattices() {
  auto poly = gp::testing::periodic_hcp<T>(4, 2, 2, 5e-2, 5);  // perturbed HCP with unequal radii
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> r(0.8, 1.0);
  for (auto& x : poly.radius) x *= T(r(rng));
  return {gp::testing::periodic_hcp<T>(4, 2, 2), gp::testing::periodic_hcp<T>(4, 2, 2, 2e-2), poly, gp::testing::periodic_cubic<T>(3, true),
          gp::testing::periodic_cubic<T>(4, false)};
}

// Tolerances as for Bagi (tests/analysis/bagi_test.cpp): round-off of a few hundred terms.
template <class T>
void affine_recovered(const T& tol) {
  const Mat3<T> E = test_gradient<T>();
  for (const auto& ps : lattices<T>()) {
    const SatakeSystem<T> s(ps);
    const T V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
    EXPECT_LT(abs_of<T>(s.volume() - V) / V, tol) << "sum V_c = V";
    EXPECT_LT(abs_of<T>(s.cell_volume() - V) / V, tol);
    EXPECT_LT(max_abs<T>(s.branch_dual_sum() * (T(1) / V) - Mat3<T>::identity()), tol) << "sum l (x) h = V I";
    const auto r = s.strain(s.affine(E));
    EXPECT_LT(max_abs<T>(r.gradient - E) / max_abs(E), tol);
    EXPECT_EQ(r.n_used, s.edges().edges.size());
  }
}

}  // namespace

TEST(Satake, AffineFieldAndIdentitiesDouble) { affine_recovered<double>(1e-13); }
TEST(Satake, AffineFieldAndIdentitiesQuad) { affine_recovered<gp::math::quad>(gp::math::quad(1e-28)); }

TEST(Satake, RotationAndTranslation) {
  for (const auto& ps : lattices<double>()) {
    const SatakeSystem<double> s(ps);
    Mat3<double> W;
    W(0, 1) = 1e-3, W(1, 0) = -1e-3, W(0, 2) = -2e-3, W(2, 0) = 2e-3, W(1, 2) = 3e-3, W(2, 1) = -3e-3;
    EXPECT_LT(max_abs(s.strain(s.affine(W)).symmetric), 1e-13 * 3e-3);
    gp::tessellation::Displacement<double> t;
    t.u.assign(ps.size(), {1e-4, -2e-4, 3e-4});
    EXPECT_EQ(s.strain(t).gradient, Mat3<double>{});
  }
}

// The perfect HCP snapshot reproduces the exact Dirichlet cell: every contact's h_c and V_c equal the
// theory's dual_branch / contact_volumes (units l^2, l^3) of the contact with the same branch direction,
// to 1e-14 relative (a handful of roundings of the positions and of ~10 cross products); the octahedron
// diagonals that the triangulation adds have a zero face (|h| round-off only).
TEST(Satake, PerfectHcpMatchesTheDirichletCell) {
  const int ni = 4, nr = 2;
  const auto ps = gp::testing::periodic_hcp<double>(ni, nr, 2);
  const SatakeSystem<double> s(ps);
  const double l = gp::testing::thesis_branch<double>();
  std::size_t contacts = 0, diagonals = 0;
  for (const gp::theory::Layer layer : {gp::theory::Layer::A, gp::theory::Layer::B}) {
    const auto cell = gp::theory::dirichlet_cell(layer);
    const auto h = gp::theory::dual_branch(layer);
    const auto vc = gp::theory::contact_volumes(layer);
    for (std::size_t e = 0; e < s.edges().edges.size(); ++e) {
      const auto& edge = s.edges().edges[e];
      if (gp::testing::hcp_is_b(edge.m, ni, nr) != (layer == gp::theory::Layer::B)) continue;
      const auto lb = s.branch()[e] / l;
      if (gp::math::norm2(lb) > 1.5) {  // octahedron diagonal, |l| = sqrt2
        ++diagonals;
        EXPECT_LT(std::sqrt(gp::math::norm2(s.dual_branch()[e])) / (l * l), 1e-14);
        continue;
      }
      int match = -1;
      for (std::size_t k = 0; k < 12; ++k) {
        const auto& p = cell.faces[k].neighbour;
        const double dist = std::hypot(lb[0] - p[0].to_double(), lb[1] - p[1].to_double(), lb[2] - p[2].to_double());
        if (dist < 1e-9) match = int(k);
      }
      ASSERT_GE(match, 0) << "edge " << e << " is no HCP contact";
      ++contacts;
      for (std::size_t a = 0; a < 3; ++a) EXPECT_NEAR(s.dual_branch()[e][a] / (l * l), h[match][a].to_double(), 1e-14) << "face " << match;
      EXPECT_NEAR(s.contact_volume()[e] / (l * l * l), vc[match].to_double(), 1e-14 * vc[match].to_double());
    }
  }
  EXPECT_EQ(contacts, 6 * ps.size());  // 12 contacts per sphere, each edge once
  EXPECT_EQ(diagonals, ps.size());     // one octahedron per sphere, one diagonal each
}

// The internal shift of the B sublattice: theory's satake_strain_of_internal_shift (exact) and the
// snapshot's value agree to round-off.
TEST(Satake, InternalShiftOfTheBSublattice) {
  const int ni = 4, nr = 2;
  const auto ps = gp::testing::periodic_hcp<double>(ni, nr, 2);
  const SatakeSystem<double> s(ps);
  const double l = gp::testing::thesis_branch<double>();
  const gp::math::Vec3<double> shift{1e-3 * l, -2e-3 * l, 5e-4 * l};
  gp::tessellation::Displacement<double> u;
  for (std::size_t i = 0; i < ps.size(); ++i) u.u.push_back(gp::testing::hcp_is_b(i, ni, nr) ? shift : gp::math::Vec3<double>{});
  const gp::theory::V3 sq{gp::exact::Q23::rational(1, 1000), gp::exact::Q23::rational(-2, 1000), gp::exact::Q23::rational(5, 10000)};
  const auto theory = gp::theory::satake_strain_of_internal_shift(sq);
  Mat3<double> expected;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) expected(i, j) = theory(i, j).to_double();
  EXPECT_LT(max_abs<double>(s.strain(u).gradient - expected), 1e-13 * 2e-3);
}

// Selection: contacts with both spheres selected, their full faces, V = sum V_c. The identity holds only
// up to the selection's boundary, so an affine field gives E (sum l (x) h) / V exactly -- checked -- and
// that factor tends to I as the selection grows.
TEST(Satake, SelectionUsesWholeFaces) {
  const auto ps = gp::testing::periodic_hcp<double>(6, 3, 3, 1e-2);
  const Mat3<double> E = test_gradient<double>();
  double previous = 1e9;
  for (const std::size_t n : {30u, 100u, 216u}) {
    gp::core::Selection center;
    center.kind = gp::core::Selection::Kind::center;
    center.center_count = n;
    const SatakeSystem<double> s(ps, center);
    const Mat3<double> M = s.branch_dual_sum() * (1 / s.volume());
    EXPECT_LT(max_abs<double>(s.strain(s.affine(E)).gradient - E * M) / max_abs(E), 1e-13);
    const double dev = max_abs<double>(M - Mat3<double>::identity());
    EXPECT_LT(dev, previous) << n;
    previous = dev;
  }
  EXPECT_LT(previous, 1e-12);  // 216 = all spheres of this box: the whole periodic system, exact
}

// Open packing: contacts on the convex hull are left out (their faces are unbounded).
TEST(Satake, OpenPackingSkipsHullContacts) {
  auto ps = gp::testing::periodic_hcp<double>(5, 3, 2, 1e-2);
  ps.boundary = gp::core::Boundary::open;
  const SatakeSystem<double> s(ps);
  std::size_t hull = 0;
  for (const auto h : s.edges().on_hull) hull += h;
  EXPECT_GT(hull, 0u);
  EXPECT_EQ(s.contacts_used() + hull, s.edges().edges.size());
  EXPECT_GT(s.volume(), 0.0);
}
