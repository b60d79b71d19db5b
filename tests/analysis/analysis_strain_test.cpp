// The best-fit strain family of sec. 2.3: particle translations (eqs. 30-33), Liao (eq. 39), Cambou on contacts
// (eq. 40) and on Delaunay edges (eq. 41), the rotational part (eqs. 42-43).
#include <gtest/gtest.h>

#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <cstdio>
#include <random>

#include "lib/analysis/strain_bestfit.hpp"
#include "tests/fixtures/hcp.hpp"
#include "theory/hcp/emt.hpp"

namespace ga = grainproof::analysis;
namespace gt = grainproof::theory;
using ga::testing::perfect_hcp;
using grainproof::exact::Q23;
using grainproof::math::Mat3;
using grainproof::math::Vec3;
using quad = boost::multiprecision::float128;

namespace {
// A perturbed periodic HCP: every center moved by up to 3% of l, so the snapshot is no lattice but keeps
// the contact network (the overlap 1e-6 is smaller than the perturbation: contacts are found with radius
// a + 0.04 l so that every former neighbour pair still overlaps).
template <class T>
ga::testing::HcpSnapshot<T> perturbed_hcp(unsigned seed) {
  auto hcp = perfect_hcp<T>(6, 4, 4);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-0.03, 0.03);
  for (auto& x : hcp.ps.position)
    for (int k = 0; k < 3; ++k) x[k] += T(U(rng)) * hcp.l;
  for (auto& r : hcp.ps.radius) r = hcp.a + T(0.04) * hcp.l;
  return hcp;
}

template <class T>
Mat3<T> random_gradient(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Mat3<T> E;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E(i, j) = T(U(rng)) * T(1e-3);
  return E;
}

// The Delaunay edges of a test: the contacts plus extra nearby pairs (1.2 l .. 1.5 l apart) -- the
// definition takes the edge list as input, so any pair list must give E back for an affine field.
template <class T>
std::vector<std::pair<std::size_t, std::size_t>> test_edges(const grainproof::core::PointSet<T>& ps, const ga::ContactNetwork<T>& net,
                                                            const T& l) {
  std::vector<std::pair<std::size_t, std::size_t>> e;
  for (const auto& c : net.contacts) e.emplace_back(c.i, c.j);
  const auto cell = ga::Cell<T>::of(ps);
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const T d = ga::norm_of(cell.minimum_image(ps.position[j] - ps.position[i]));
      if (d > T(1.2) * l && d < T(1.5) * l) e.emplace_back(i, j);
    }
  return e;
}

template <class T>
T rel_err(const Mat3<T>& got, const Mat3<T>& want) {
  return ga::frobenius<T>(got - want) / ga::frobenius(want);
}

template <class T>
void affine_field_gives_E(const T& tol) {
  const auto hcp = perturbed_hcp<T>(3);
  const auto E = random_gradient<T>(11);
  std::vector<Vec3<T>> u;
  for (const auto& x : hcp.ps.position) u.push_back(E * x);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  ASSERT_GE(net.contacts.size(), 6 * hcp.ps.size());
  const auto bf = ga::bestfit_translations(hcp.ps, u);
  EXPECT_LT(rel_err(bf.gradient, E), tol);
  EXPECT_EQ(bf.n_used, hcp.ps.size());
  const auto cs = ga::contact_strains(hcp.ps, net, u, E);  // the cell moves with the field: H = E
  EXPECT_LT(rel_err(cs.cambou.gradient, E), tol);
  EXPECT_LT(rel_err(cs.liao.gradient, E), tol);
  EXPECT_FALSE(cs.rotations_given);
  EXPECT_TRUE(cs.rotational.gradient == Mat3<T>());  // no rotations: exactly zero
  const auto pairs = ga::minimum_image_pairs(hcp.ps, test_edges(hcp.ps, net, hcp.l));
  ASSERT_GT(pairs.size(), net.contacts.size());
  const auto cd = ga::cambou_pairs(hcp.ps, pairs, u, E);
  EXPECT_LT(rel_err(cd.gradient, E), tol);
  EXPECT_EQ(cd.n_used, pairs.size());
  EXPECT_LT(ga::frobenius<T>(cd.symmetric - grainproof::math::symmetric_part(E)), tol * ga::frobenius(E));
}
}  // namespace

// Round-off: sums of ~600 (spheres) or ~3000 (pairs) products, normal matrix condition ~10: the fit of an
// exact affine field errs by ~1e-15 in double and ~1e-32 in quad; 1e-13 and 1e-28 are the issue's bounds.
TEST(BestFit, AffineFieldGivesEBackInDouble) { affine_field_gives_E<double>(1e-13); }
TEST(BestFit, AffineFieldGivesEBackInQuad) { affine_field_gives_E<quad>(quad("1e-28")); }
// mpfr_float_50 (eps ~1e-50): the same code path; 1e-45 leaves the same margin as in double and quad.
TEST(BestFit, AffineFieldGivesEBackInMpfr50) {
  using mp50 = boost::multiprecision::mpfr_float_50;
  affine_field_gives_E<mp50>(mp50("1e-45"));
}

TEST(BestFit, RigidRotationHasNoSymmetricPart) {
  // An infinitesimal rigid rotation u = W x, W = -W^T (the periodic cell turns with it: H = W). With the
  // spheres turning by the same phi (W v = phi x v), the contact points do not move relative to each other:
  // Liao gives zero, Cambou gives W, and the rotational part eq. (42) is -W.
  const auto hcp = perturbed_hcp<double>(5);
  const Vec3<double> phi{2e-4, -1e-4, 3e-4};
  Mat3<double> W;
  W(0, 1) = -phi[2];
  W(1, 0) = phi[2];
  W(0, 2) = phi[1];
  W(2, 0) = -phi[1];
  W(1, 2) = -phi[0];
  W(2, 1) = phi[0];
  std::vector<Vec3<double>> u;
  for (const auto& x : hcp.ps.position) u.push_back(W * x);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const double w = ga::frobenius(W);
  const auto bf = ga::bestfit_translations(hcp.ps, u);
  EXPECT_LT(ga::frobenius(bf.symmetric), 1e-14 * w);  // round-off of the fit, as above
  EXPECT_LT(rel_err(bf.gradient, W), 1e-13);
  const std::vector<Mat3<double>> spin(hcp.ps.size(), ga::small_rotation(phi));  // eq. (43)'s phi x
  const auto cs = ga::contact_strains(hcp.ps, net, u, W, spin);
  EXPECT_TRUE(cs.rotations_given);
  EXPECT_LT(ga::frobenius(cs.cambou.symmetric), 1e-14 * w);
  EXPECT_LT(rel_err(cs.cambou.gradient, W), 1e-13);
  EXPECT_LT(ga::frobenius(cs.liao.gradient), 1e-13 * w);
  EXPECT_LT(rel_err(cs.rotational.gradient, W * -1.0), 1e-13);
  const auto cd = ga::cambou_pairs(hcp.ps, ga::minimum_image_pairs(hcp.ps, test_edges(hcp.ps, net, hcp.l)), u, W);
  EXPECT_LT(ga::frobenius(cd.symmetric), 1e-14 * w);
}

// A finite rigid rotation Q (about an oblique axis, 0.3 rad) of the whole packing, the cell turning with it
// (H = Q - I) and every sphere turning by Q too: u = (Q - I) x. Then every contact point is carried along:
// Delta^c = (Q - I) l + (Q - I)(x_c - x_j) - (Q - I)(x_c - x_i) = (Q - I)(l - l) = 0, since
// (x_c - x_i) - (x_c - x_j) = l. Liao (eq. 39) is zero -- gradient and symmetric part, at any angle --, Cambou
// (eq. 40) is Q - I, and the rotational part (eq. 42) is I - Q.
TEST(BestFit, FiniteRigidRotationWithSpheresGivesZeroLiao) {
  const auto hcp = perturbed_hcp<double>(13);
  const double th = 0.3;
  const Vec3<double> axis = Vec3<double>{1.0, -2.0, 2.0} * (1.0 / 3.0);  // unit
  Mat3<double> K;                                                        // [axis]x
  K(0, 1) = -axis[2], K(1, 0) = axis[2], K(0, 2) = axis[1], K(2, 0) = -axis[1], K(1, 2) = -axis[0], K(2, 1) = axis[0];
  const Mat3<double> Q = Mat3<double>::identity() + K * std::sin(th) + (K * K) * (1 - std::cos(th));  // Rodrigues
  const Mat3<double> QmI = Q - Mat3<double>::identity();
  std::vector<Vec3<double>> u;
  for (const auto& x : hcp.ps.position) u.push_back(QmI * x);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto cs = ga::contact_strains(hcp.ps, net, u, QmI, std::vector<Mat3<double>>(hcp.ps.size(), Q));
  ASSERT_TRUE(cs.rotations_given);
  const double q = ga::frobenius(QmI);
  // Round-off: Delta^c is a difference of O(|Q - I| l) terms, ~1e-16 relative each, summed over ~3000
  // contacts with a normal matrix of condition ~10: 1e-13 leaves a margin of ~100.
  EXPECT_LT(ga::frobenius(cs.liao.gradient), 1e-13 * q);
  EXPECT_LT(ga::frobenius(cs.liao.symmetric), 1e-13 * q);
  EXPECT_LT(rel_err(cs.cambou.gradient, QmI), 1e-13);
  EXPECT_LT(rel_err(cs.rotational.gradient, QmI * -1.0), 1e-13);
  // Cambou's symmetric part is (Q + Q^T)/2 - I = (1 - cos th)(K K): second order, not zero, unlike Liao's.
  EXPECT_LT(rel_err(cs.cambou.symmetric, (K * K) * (1 - std::cos(th))), 1e-12);
}

// Spins without translation: u = 0 and every sphere turned by the same Q = Rz(th). For each contact
// Delta^c = (Q - I)(x_c - x_j) - (Q - I)(x_c - x_i) = -(Q - I) l, so eq. (39) gives e = -(Q - I) F F^-1 = I - Q:
// e = [[1 - cos th, sin th, 0], [-sin th, 1 - cos th, 0], [0, 0, 0]]; Cambou (eq. 40) is zero and the
// rotational part (eq. 42) equals Liao. Through the Euler-angle reader path as well (e3 = th).
TEST(BestFit, SpinsWithoutTranslationGiveLiaoOfEq42) {
  const auto hcp = perturbed_hcp<double>(17);
  const double th = 0.05;
  const auto ref = std::vector<Mat3<double>>(hcp.ps.size(), ga::euler_xyz_orientation(0.2, -0.1, 0.4));
  std::vector<Mat3<double>> cur;
  for (const auto& R : ref) cur.push_back(ga::euler_xyz_orientation(0, 0, th) * R);  // turned about z after R
  const auto Q = ga::relative_rotations(ref, cur);
  const std::vector<Vec3<double>> u(hcp.ps.size());
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto cs = ga::contact_strains(hcp.ps, net, u, {}, Q);
  Mat3<double> want;
  want(0, 0) = want(1, 1) = 1 - std::cos(th);
  want(0, 1) = std::sin(th);
  want(1, 0) = -std::sin(th);
  // Round-off: Q comes from products of cosines and sines (~1e-16 each, relative to |Q - I| ~ th: 1e-15),
  // then the fit as above.
  EXPECT_LT(rel_err(cs.liao.gradient, want), 1e-12);
  EXPECT_LT(rel_err(cs.rotational.gradient, want), 1e-12);
  EXPECT_TRUE(cs.cambou.gradient == Mat3<double>());  // u = 0: exactly zero
  EXPECT_LT(std::abs(cs.liao.symmetric(0, 0) - (1 - std::cos(th))), 1e-12 * th);
  EXPECT_LT(std::abs(cs.liao.symmetric(0, 1)), 1e-12 * th);  // the spin part is antisymmetric
}

TEST(Rotation, EulerAnglesAreRollPitchYaw) {
  // Rz(e3) Ry(e2) Rx(e1): each angle alone is the plain rotation about its axis.
  const double t = 0.7, c = std::cos(t), s = std::sin(t);
  const auto Rx = ga::euler_xyz_orientation(t, 0, 0), Ry = ga::euler_xyz_orientation(0, t, 0), Rz = ga::euler_xyz_orientation(0, 0, t);
  EXPECT_EQ(Rx(1, 1), c);
  EXPECT_EQ(Rx(2, 1), s);
  EXPECT_EQ(Ry(0, 2), s);
  EXPECT_EQ(Ry(2, 0), -s);
  EXPECT_EQ(Rz(1, 0), s);
  EXPECT_EQ(Rz(0, 1), -s);
  const auto R = ga::euler_xyz_orientation(0.3, -0.2, 1.1);
  const auto P = ga::euler_xyz_orientation(0, 0, 1.1) * ga::euler_xyz_orientation(0, -0.2, 0) * ga::euler_xyz_orientation(0.3, 0, 0);
  EXPECT_LT(ga::frobenius<double>(R - P), 1e-15);  // the same products in another order: round-off only
}

TEST(Rotation, QuaternionsAreTheRotationTheyEncode) {
  // (cos t/2, 0, 0, sin t/2) is Rz(t); 1 - 2 sin^2(t/2) = cos t and 2 sin(t/2) cos(t/2) = sin t up to round-off
  const double t = 0.7;
  const auto Q = ga::quaternion_orientation(std::cos(t / 2), 0, 0, std::sin(t / 2));
  EXPECT_LT(ga::frobenius<double>(Q - ga::euler_xyz_orientation(0, 0, t)), 4e-16);
  // a general (unnormalised) quaternion: orthonormal, det +1, fixes its axis, turns by 2 atan2(|v|, w)
  const double w = 0.9, i = -0.3, j = 0.5, k = 0.2;
  const auto R = ga::quaternion_orientation(2 * w, 2 * i, 2 * j, 2 * k);
  EXPECT_LT(ga::frobenius<double>(R * R.transpose() - Mat3<double>::identity()), 1e-15);
  EXPECT_NEAR(grainproof::math::determinant(R), 1.0, 1e-15);
  const Vec3<double> axis{i, j, k};
  EXPECT_LT(ga::norm_of(R * axis - axis), 1e-15);
  const double angle = 2 * std::atan2(std::sqrt(i * i + j * j + k * k), w);
  EXPECT_NEAR((R(0, 0) + R(1, 1) + R(2, 2) - 1) / 2, std::cos(angle), 1e-15);  // trace = 1 + 2 cos(angle)
  EXPECT_THROW(ga::quaternion_orientation(0, 0, 0, 0), std::invalid_argument);
}

TEST(BestFit, TranslationGivesZero) {
  const auto hcp = perturbed_hcp<double>(9);
  const Vec3<double> t{1e-5, -3e-5, 2e-5};
  const std::vector<Vec3<double>> u(hcp.ps.size(), t);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  // the mean displacement is t up to one rounding: u - mean is ~ulp(t) = 3e-21, over positions ~l
  EXPECT_LT(ga::frobenius(ga::bestfit_translations(hcp.ps, u).gradient), 1e-15 * ga::norm_of(t) / hcp.l);
  const auto cs = ga::contact_strains(hcp.ps, net, u);
  EXPECT_TRUE(cs.cambou.gradient == Mat3<double>());  // u_j - u_i is exactly zero
  EXPECT_TRUE(cs.liao.gradient == Mat3<double>());
}

TEST(BestFit, DisplacementsFromTwoSnapshots) {
  // Minimum image of x_cur - x_ref (a sphere that left through +x re-enters at -x) and the cell's own
  // gradient H = diag(L_cur/L_ref) - 1: a uniform compression along x read back from two snapshots.
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  auto cur = hcp.ps;
  const double ex = -2e-4;
  cur.box_length[0] *= 1 + ex;
  for (auto& x : cur.position) x[0] = hcp.ps.box_low[0] + (x[0] - hcp.ps.box_low[0]) * (1 + ex);
  cur.position[0][0] += cur.box_length[0];  // stored one period away: still the same sphere
  const auto f = ga::displacements(hcp.ps, cur);
  EXPECT_NEAR(f.cell_gradient(0, 0), ex, 1e-15);
  EXPECT_LT(ga::norm_of(f.u[0] - Vec3<double>{(hcp.ps.position[0][0] - hcp.ps.box_low[0]) * ex, 0, 0}), 1e-17);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto cs = ga::contact_strains(hcp.ps, net, f.u, f.cell_gradient);
  Mat3<double> want;
  want(0, 0) = ex;
  EXPECT_LT(ga::frobenius<double>(cs.cambou.gradient - want), 1e-12 * std::abs(ex));  // u from differences of ~1e-2 coordinates: 1e-18/2e-7
  cur.position.pop_back();
  EXPECT_THROW(ga::displacements(hcp.ps, cur), std::invalid_argument);
}

TEST(BestFit, BadInputNamesTheRule) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  std::vector<Vec3<double>> u(hcp.ps.size());
  EXPECT_THROW(ga::bestfit_translations(hcp.ps, std::vector<Vec3<double>>(3)), std::invalid_argument);
  std::vector<char> few(hcp.ps.size(), 0);
  few[0] = few[1] = 1;
  EXPECT_THROW(ga::bestfit_translations(hcp.ps, u, few), std::invalid_argument);
  std::vector<char> row(hcp.ps.size(), 0);  // one row of spheres: the positions span one dimension
  for (int i = 0; i < 6; ++i) row[i] = 1;
  EXPECT_THROW(ga::bestfit_translations(hcp.ps, u, row), std::domain_error);
  EXPECT_THROW(ga::cambou_pairs(hcp.ps, {ga::Pair{0, 1000, {0, 0, 0}}}, u), std::invalid_argument);
}

// ---- the internal shift of the B sublattice --------------------------------------------------------------

namespace {
// Index of the sphere nearest (minimum image) to the point x.
std::size_t nearest(const grainproof::core::PointSet<double>& ps, const Vec3<double>& x) {
  const auto cell = ga::Cell<double>::of(ps);
  std::size_t best = 0;
  double bd = 1e300;
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const double d = grainproof::math::norm2(cell.minimum_image(ps.position[p] - x));
    if (d < bd) {
      bd = d;
      best = p;
    }
  }
  return best;
}
}  // namespace

TEST(InternalShift, WhatEachDefinitionReturns) {
  // Theory: under a homogeneous strain the B sublattice shifts by s = internal_shift * eps relative to A
  // (theory/hcp/emt.hpp). A pure shift u_A = 0, u_B = s is no macroscopic strain; what do the definitions say?
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto el = gt::hcp_elasticity();
  Vec3<double> s;  // the shift of a unit eps_11 = 1e-4, in metres
  for (int p = 0; p < 3; ++p) s[p] = el.internal_shift(p, 0).to_double() * 1e-4 * hcp.l;
  s[2] = 0.3e-4 * hcp.l;  // plus a z part, so that every component of the closed forms is exercised
  std::vector<Vec3<double>> u(hcp.ps.size());
  for (std::size_t p = 0; p < u.size(); ++p)
    if (hcp.layer[p] == gt::Layer::B) u[p] = s;
  const double sl = ga::norm_of(s) / hcp.l;

  // (1) best fit on translations over the whole periodic box. With x, u relative to their means,
  //   sum u x^T = (s/2)(N/2)(xbar_B - xbar_A)^T and e = (1/4) s (Ahat^-1 Delta)^T, Ahat = (1/N) sum x x^T.
  // For the fixture's cut of the box (site (i, j, t), x = i + o, o = [(j + t) odd]/2, y = j sqrt3/2 +
  // [t odd]/(2 sqrt3), z = t h, h = sqrt(2/3)): Delta = xbar_B - xbar_A = (0, 1/(2 sqrt3), h) l, and
  //   Ahat_xx = (nx^2-1)/12 + 1/16, Ahat_yy = (ny^2-1)/16 + 1/48, Ahat_zz = h^2 (nz^2-1)/12,
  //   Ahat_yz = h/(8 sqrt3), Ahat_xy = Ahat_xz = 0   (units l^2; all parities independent for even ny, nz).
  // So e_iy, e_iz = s_i w_y/4, s_i w_z/4 with [[Ayy, Ayz], [Ayz, Azz]] w = (1/(2 sqrt3), h) (units 1/l):
  // a slope of order 1/n^2 that vanishes only as the box grows -- a finite-size artefact of the definition.
  const Q23 h = Q23::rational(2, 3).sqrt().value(), r3 = Q23::sqrt3();
  const Q23 nx(hcp.nx), ny(hcp.ny), nz(hcp.nz);
  const Q23 Ayy = (ny * ny - Q23(1)) / Q23(16) + Q23::rational(1, 48);
  const Q23 Azz = h * h * (nz * nz - Q23(1)) / Q23(12);
  const Q23 Ayz = h / (Q23(8) * r3);
  const Q23 dy = Q23(1) / (Q23(2) * r3), dz = h;
  const Q23 det = Ayy * Azz - Ayz * Ayz;
  const Q23 wy = (Azz * dy - Ayz * dz) / det, wz = (Ayy * dz - Ayz * dy) / det;
  Mat3<double> bf_expect;
  for (int i = 0; i < 3; ++i) {
    bf_expect(i, 1) = s[i] / hcp.l * (wy / Q23(4)).to_double();
    bf_expect(i, 2) = s[i] / hcp.l * (wz / Q23(4)).to_double();
  }
  const auto bf = ga::bestfit_translations(hcp.ps, u);
  EXPECT_LT(ga::frobenius<double>(bf.gradient - bf_expect), 1e-12 * sl) << "w_y/4 = " << (wy / Q23(4)).str();
  std::printf("bestfit: e = s (x) (0, %s, %s)/l = s (x) (0, %.6f, %.6f)/l for %dx%dx%d (N = %zu)\n", (wy / Q23(4)).str().c_str(),
              (wz / Q23(4)).str().c_str(), (wy / Q23(4)).to_double(), (wz / Q23(4)).to_double(), hcp.nx, hcp.ny, hcp.nz, hcp.ps.size());

  // (2) Liao and Cambou on contacts: sum_c Delta u l^T = s l sum_{A->B bonds} n^T = 0, since the six A->B
  // normals of every A sphere sum to zero. Exactly zero in theory; round-off ~1e-16 of s/l here.
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto cs = ga::contact_strains(hcp.ps, net, u);
  EXPECT_LT(ga::frobenius(cs.cambou.gradient), 1e-14 * sl);
  EXPECT_LT(ga::frobenius(cs.liao.gradient), 1e-14 * sl);

  // (3) Cambou on Delaunay edges: the contacts plus one diagonal (length sqrt2 l, A-B) per octahedron. With
  // every octahedron split along the same diagonal type -- A -> B vector (0, 2/sqrt3, h) l in the A-below
  // interlayers and (0, 2/sqrt3, -h) l in the B-below ones -- sum Delta u l^T = s (N/2)(0, 4/sqrt3, 0) l and
  // F = sum l l^T = N diag(2, 10/3, 8/3) l^2, so e = s (x) (0, sqrt3/5, 0) / l: split dependent, not zero.
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& c : net.contacts) edges.emplace_back(c.i, c.j);
  const double rr3 = std::sqrt(3.0), hh = std::sqrt(2.0 / 3.0);
  for (std::size_t p = 0; p < hcp.ps.size(); ++p) {
    const bool A = hcp.layer[p] == gt::Layer::A;
    const Vec3<double> d = Vec3<double>{0, (A ? 2 : -2) / rr3, hh} * hcp.l;  // from p to the opposite vertex
    const std::size_t q = nearest(hcp.ps, hcp.ps.position[p] + d);
    ASSERT_NE(hcp.layer[q], hcp.layer[p]);
    edges.emplace_back(p, q);
  }
  const auto cd = ga::cambou_pairs(hcp.ps, ga::minimum_image_pairs(hcp.ps, edges), u);
  Mat3<double> cd_expect;
  for (int i = 0; i < 3; ++i) cd_expect(i, 1) = s[i] / hcp.l * rr3 / 5;
  EXPECT_LT(ga::frobenius<double>(cd.gradient - cd_expect), 1e-13 * sl);
  std::printf("cambou_delaunay (one split): e = s (x) (0, sqrt3/5, 0)/l; cambou/liao: 0 (|e| = %.1e |s|/l)\n",
              ga::frobenius(cs.cambou.gradient) / sl);
}

#include "lib/explain/analysis_json.hpp"

TEST(Json, StrainHasTheIssueFields) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  Mat3<double> E;
  E(0, 1) = 1e-3;
  std::vector<Vec3<double>> u;
  for (const auto& x : hcp.ps.position) u.push_back(E * x);
  const auto j = grainproof::explain::strain_json(ga::bestfit_translations(hcp.ps, u));
  EXPECT_NEAR(j["gradient"][0][1].get<double>(), 1e-3, 1e-16);
  EXPECT_NEAR(j["symmetric"][1][0].get<double>(), 5e-4, 1e-16);
  EXPECT_FALSE(j.contains("volume"));  // best-fit over all spheres of a snapshot without a volume: left out, never null
  EXPECT_EQ(j["n_used"].get<std::size_t>(), hcp.ps.size());
}
