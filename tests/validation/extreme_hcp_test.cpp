// Stiff and extreme cases (issue 5) that are not scene runs: a perfect and a 1e-15-perturbed periodic HCP
// through Bagi (eq. 21) and Satake (eq. 56). The perfect HCP is degenerate (co-spherical octahedra and
// Voronoi vertices shared by more than four cells), so CGAL's symbolic perturbation and a perturbation by
// round-off may split it differently; neither may crash, and an affine field must give the same strain.
// (tests/analysis/bagi_test.cpp SplitIndependenceForAffineFields covers Bagi at 64 spheres in double; this
// adds Satake, quad, a larger box and a non-affine field: the internal shift of the B sublattice, which
// both see as 0 over the whole periodic box.)
#include <gtest/gtest.h>

#include "lib/analysis/bagi.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/math/scalar.hpp"
#include "tests/fixtures/lattices.hpp"

namespace gp = grainproof;
using gp::analysis::BagiSystem;
using gp::analysis::SatakeSystem;
using gp::math::Mat3;

namespace {

template <class T>
T max_diff(const Mat3<T>& a, const Mat3<T>& b) {
  using std::abs;
  T m(0);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      if (abs(a(i, j) - b(i, j)) > m) m = abs(a(i, j) - b(i, j));
  return m;
}

// The B layers of periodic_hcp moved by s (units of l), the box unchanged: u = s [p in B], a non-affine field.
template <class T>
gp::core::PointSet<T> shifted_b(const gp::core::PointSet<T>& ps, int ni, int nrow_pairs, const gp::math::Vec3<T>& s) {
  auto cur = ps;
  const T l = gp::testing::thesis_branch<T>();
  for (std::size_t i = 0; i < cur.size(); ++i)
    if (gp::testing::hcp_is_b(i, ni, nrow_pairs)) cur.position[i] += s * l;
  return cur;
}

// tol_affine: the relative round-off of E x over the box (a few eps of T times the cell count's log);
// tol_same: perfect vs 1e-15 perturbed, the same bound (the perturbation itself moves an affine strain by
// nothing: an affine field is reproduced exactly by every split).
template <class T>
void perfect_and_perturbed(const T& tol_affine) {
  const int ni = 6, nr = 3, nl = 3;  // 216 spheres
  const auto perfect = gp::testing::periodic_hcp<T>(ni, nr, nl);
  const auto perturbed = gp::testing::periodic_hcp<T>(ni, nr, nl, 1e-15, 7);
  const Mat3<T> E = gp::testing::test_gradient<T>();
  const T scale = gp::testing::max_abs(E);

  const BagiSystem<T> b0(perfect), b1(perturbed);
  const SatakeSystem<T> s0(perfect), s1(perturbed);
  const auto gb0 = b0.strain(b0.affine(E)).gradient, gb1 = b1.strain(b1.affine(E)).gradient;
  const auto gs0 = s0.strain(s0.affine(E)).gradient, gs1 = s1.strain(s1.affine(E)).gradient;
  EXPECT_LT(max_diff(gb0, E) / scale, tol_affine);
  EXPECT_LT(max_diff(gb1, E) / scale, tol_affine);
  EXPECT_LT(max_diff(gs0, E) / scale, tol_affine);
  EXPECT_LT(max_diff(gs1, E) / scale, tol_affine);
  EXPECT_LT(max_diff(gb0, gb1) / scale, tol_affine);
  EXPECT_LT(max_diff(gs0, gs1) / scale, tol_affine);

  // The internal shift (non-affine): over the whole periodic box Bagi's sum of du (x) d (eq. 21) and Satake's
  // sum of du (x) h (eq. 56, sum l (x) h = V I) telescope to the box gradient, 0 here, whatever the split of the
  // degenerate cells: perfect and perturbed both give 0 to the round-off of 1e-3 l displacements from
  // positions of ~10 l (~1e4 eps relative to the shift).
  const gp::math::Vec3<T> s{T(0), T(1) / T(1000), T(0)};  // s = 1e-3 l along y
  for (const auto* ps : {&perfect, &perturbed}) {
    const BagiSystem<T> b(*ps);
    const SatakeSystem<T> sa(*ps);
    const auto cur = shifted_b(*ps, ni, nr, s);
    EXPECT_LT(gp::testing::max_abs(b.strain(b.displacement_to(cur)).gradient) / T(1e-3), tol_affine * T(1000));
    EXPECT_LT(gp::testing::max_abs(sa.strain(sa.displacement_to(cur)).gradient) / T(1e-3), tol_affine * T(1000));
  }
}

}  // namespace

// double: E x with |E| ~ 1e-3 over positions ~ 10 l: relative round-off ~ eps x (cell sums) < 1e-13.
TEST(ExtremeHcp, PerfectAndPerturbedGiveTheSameStrainDouble) { perfect_and_perturbed<double>(1e-13); }
// quad: the same bound scaled by eps_quad / eps_double ~ 1e-18: 1e-28 leaves a factor ~100.
TEST(ExtremeHcp, PerfectAndPerturbedGiveTheSameStrainQuad) { perfect_and_perturbed<gp::math::quad>(gp::math::quad(1e-28)); }
