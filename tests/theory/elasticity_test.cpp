// Fabric and elastic modulus tensor of the HCP, affine and with internal relaxation (eqs. 68-81).
#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <random>

#include "lib/math/voigt.hpp"
#include "theory/hcp/contacts.hpp"
#include "theory/hcp/emt.hpp"

using namespace grainproof::theory;
using grainproof::exact::Q23;
namespace math = grainproof::math;
using M3 = math::Mat3<Q23>;

namespace {
// Rotation by 60 degrees about z: a symmetry of the HCP (with the A <-> B exchange).
M3 rotation60() {
  M3 R;
  R(0, 0) = Q23::rational(1, 2);
  R(0, 1) = -Q23::sqrt3() / Q23(2);
  R(1, 0) = Q23::sqrt3() / Q23(2);
  R(1, 1) = Q23::rational(1, 2);
  R(2, 2) = Q23(1);
  return R;
}

// C'_ijkl = R_ia R_jb R_kc R_ld C_abcd on the Voigt matrix (tensor components).
Voigt rotate(const Voigt& C, const M3& R) {
  auto comp = [&](std::size_t i, std::size_t j, std::size_t k, std::size_t l) {
    return C(math::voigt_index(i, j), math::voigt_index(k, l));
  };
  Voigt out;
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) {
      const auto [i, j] = math::voigt_pairs[I];
      const auto [k, l] = math::voigt_pairs[J];
      Q23 s(0);
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = 0; b < 3; ++b)
          for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t d = 0; d < 3; ++d) {
              const Q23 r = R(i, a) * R(j, b) * R(k, c) * R(l, d);
              if (!r.is_zero()) s += r * comp(a, b, c, d);
            }
      out(I, J) = s;
    }
  return out;
}

Q23 quadratic_form(const Voigt& C, const std::array<Q23, 6>& e) {
  Q23 s(0);
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) s += e[I] * C(I, J) * e[J];
  return s;
}

std::array<Q23, 6> random_strain(std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-9, 9);
  std::array<Q23, 6> e;
  for (auto& x : e) x = Q23::rational(d(rng), 7);
  return e;
}
}  // namespace

TEST(Fabric, LayersAGiveTheSameSumAsB) {  // eq. (81)
  EXPECT_EQ(fabric_sum(Layer::A), fabric_sum(Layer::B));
}

TEST(Fabric, FullContractionCountsContacts) {
  // sum_c (n.n)^2 = 12: in Voigt components F11+F22+F33 + 2(F12+F13+F23).
  const Voigt F = fabric_sum(Layer::A);
  EXPECT_EQ(F(0, 0) + F(1, 1) + F(2, 2) + Q23(2) * (F(0, 1) + F(0, 2) + F(1, 2)), Q23(12));
  // contraction with delta_kl gives sum_c n n: the fabric tensor of rank 2, 4 per axis in-plane, 4 along z
  EXPECT_EQ(F(0, 0) + F(0, 1) + F(0, 2), Q23(4));
  EXPECT_EQ(F(2, 0) + F(2, 1) + F(2, 2), Q23(4));
}

TEST(Elasticity, AffineTensorHasHexagonalSymmetryAndCauchyRelations) {
  const auto el = hcp_elasticity();
  const Voigt& C = el.affine;
  EXPECT_EQ(rotate(C, rotation60()), C);
  EXPECT_EQ(C(0, 0), C(1, 1));
  EXPECT_EQ(C(5, 5) * Q23(2), C(0, 0) - C(0, 1));  // transverse isotropy
  EXPECT_EQ(C(3, 3), C(4, 4));
  // central forces, affine, no pre-stress: Cauchy relations C12 = C66, C13 = C55
  EXPECT_EQ(C(0, 1), C(5, 5));
  EXPECT_EQ(C(0, 2), C(4, 4));
  EXPECT_EQ(C, C.transpose());
}

TEST(Elasticity, AffineIsTheFabricOverTheCellVolume) {
  const auto el = hcp_elasticity();
  EXPECT_EQ(el.affine * Q23::sqrt2(), fabric_sum(Layer::A));
}

TEST(Elasticity, RelaxedTensorIsSymmetricHexagonalAndSofter) {
  const auto el = hcp_elasticity();
  EXPECT_EQ(rotate(el.relaxed, rotation60()), el.relaxed);
  EXPECT_EQ(el.relaxed(5, 5) * Q23(2), el.relaxed(0, 0) - el.relaxed(0, 1));
  EXPECT_EQ(el.relaxed, el.relaxed.transpose());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto e = random_strain(rng);
    const Q23 wa = quadratic_form(el.affine, e), wr = quadratic_form(el.relaxed, e);
    EXPECT_LE(wr, wa);        // relaxation can only lower the energy
    EXPECT_GT(wr.sign(), 0);  // and the crystal stays stable
  }
  // the entries that couple to eps11 - eps22 and gamma12 change; the rest do not
  EXPECT_NE(el.relaxed(0, 0), el.affine(0, 0));
  EXPECT_NE(el.relaxed(0, 1), el.affine(0, 1));
  EXPECT_NE(el.relaxed(5, 5), el.affine(5, 5));
  EXPECT_EQ(el.relaxed(2, 2), el.affine(2, 2));
  EXPECT_EQ(el.relaxed(0, 2), el.affine(0, 2));
  EXPECT_EQ(el.relaxed(3, 3), el.affine(3, 3));
}

TEST(Elasticity, InternalShiftIsAStationaryMinimumOfTheEnergy) {
  const auto el = hcp_elasticity();
  const auto normals = contact_normals(Layer::A);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const auto e = random_strain(rng);
    const M3 eps = math::strain_from_voigt(e);
    V3 s;
    for (std::size_t p = 0; p < 3; ++p)
      for (std::size_t J = 0; J < 6; ++J) s[p] += el.internal_shift(p, J) * e[J];
    // energy of the six A-B bonds, harmonic: (1/2) sum (n.(eps n) + n.t)^2
    auto energy = [&](const V3& t) {
      Q23 w(0);
      for (std::size_t c = 6; c < 12; ++c) {
        const Q23 stretch = math::dot(normals[c], eps * normals[c]) + math::dot(normals[c], t);
        w += stretch * stretch / Q23(2);
      }
      return w;
    };
    const Q23 w0 = energy(s);
    for (std::size_t axis = 0; axis < 3; ++axis) {
      V3 d;
      d[axis] = Q23::rational(1, 1000);
      // exact quadratic: W(s+d) + W(s-d) - 2W(s) > 0 and W(s+d) - W(s-d) = 0 (zero gradient)
      EXPECT_EQ(energy(s + d) - energy(s - d), Q23(0));
      EXPECT_GT((energy(s + d) + energy(s - d) - Q23(2) * w0).sign(), 0);
    }
  }
}

TEST(Elasticity, PrestressedReducesToHarmonicAtZeroAndIsLinearInOverlap) {
  const auto h = hcp_elasticity(Q23(0));
  const auto a = hcp_elasticity(Q23::rational(1, 100));
  const auto b = hcp_elasticity(Q23::rational(3, 100));
  EXPECT_EQ(hcp_elasticity().affine, h.affine);
  // C_affine(x) = C0 + x C1 exactly
  EXPECT_EQ((a.affine - h.affine) * Q23(3), b.affine - h.affine);
  EXPECT_NE(a.relaxed, h.relaxed);
}

TEST(Elasticity, PrestressedHessianMatchesFiniteDifferencesOfTheExactSpringEnergy) {
  // Independent route: W(eps) = sum_c (k/2) (2a - |(I+eps) l n|)^2 per cell, evaluated with 400 decimal digits (MPFR), second
  // central differences with h = 1e-40. Truncation error O(h^2) ~ 1e-80 and round-off ~ 1e-400/h^2 ~ 1e-320; the normals enter with 120
  // digits, ~1e-120/h^2 = 1e-40 relative, so 1e-30 relative is a safe bound that still catches any O(x) term error (x = 1/2139).
  using R = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<400>>;
  const Q23 x = Q23::rational(1, 2139);
  const auto el = hcp_elasticity(x);
  const auto normals = contact_normals(Layer::A);
  const R rest = R(1) + R(1) / R(2139);  // 2a in units of l: 2a = l + delta
  auto W = [&](const std::array<R, 6>& e) {
    R w = 0;
    for (const auto& n : normals) {
      R v[3];
      for (int i = 0; i < 3; ++i) v[i] = R(n[static_cast<std::size_t>(i)].decimal(120));
      R r[3];
      const R eps[3][3] = {{e[0], e[5] / 2, e[4] / 2}, {e[5] / 2, e[1], e[3] / 2}, {e[4] / 2, e[3] / 2, e[2]}};
      for (int i = 0; i < 3; ++i) r[i] = v[i] + eps[i][0] * v[0] + eps[i][1] * v[1] + eps[i][2] * v[2];
      const R len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      w += (rest - len) * (rest - len) / 2;
    }
    return w / sqrt(R(2));
  };
  const R h("1e-40");
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = I; J < 6; ++J) {
      auto at = [&](int si, int sj) {
        std::array<R, 6> e{0, 0, 0, 0, 0, 0};
        e[I] += si * h;
        e[J] += sj * h;
        return W(e);
      };
      const R fd = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
      const R exact(el.affine(I, J).decimal(60));
      EXPECT_LT(abs(fd - exact), R("1e-30")) << "C" << I << J;
    }
}

TEST(Elasticity, CauchyTangentMatchesFiniteDifferencesOfTheEq11Stress) {
  // sigma(eps) = (1/V(eps)) sum_c U'(|l_c|) l_c (x) l_c / |l_c| over the bonds of a cell strained by (I + eps),
  // with the B sublattice shifted by s(eps) = internal_shift eps for the relaxed tangent; 300 digits, central
  // differences with h = 1e-30: truncation ~h^2, round-off ~1e-300/h; the normals enter with 120 digits
  // (1e-120/h = 1e-90). 1e-25 absolute in units k/l catches any O(x) = O(1/2139) error.
  using R = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<300>>;
  const Q23 x = Q23::rational(1, 2139);
  const auto el = hcp_elasticity(x);
  const auto normals = contact_normals(Layer::A);
  const R rest = R(1) + R(1) / R(2139);
  auto stress = [&](const std::array<R, 6>& e, bool relax) {
    const R eps[3][3] = {{e[0], e[5] / 2, e[4] / 2}, {e[5] / 2, e[1], e[3] / 2}, {e[4] / 2, e[3] / 2, e[2]}};
    R s[3] = {0, 0, 0};
    if (relax)
      for (int p = 0; p < 3; ++p)
        for (int J = 0; J < 6; ++J)
          s[p] +=
              R(el.internal_shift(static_cast<std::size_t>(p), static_cast<std::size_t>(J)).decimal(120)) * e[static_cast<std::size_t>(J)];
    std::array<std::array<R, 3>, 3> sig{};
    for (std::size_t c = 0; c < 12; ++c) {
      R v[3], r[3];
      for (int i = 0; i < 3; ++i) v[i] = R(normals[c][static_cast<std::size_t>(i)].decimal(120));
      for (int i = 0; i < 3; ++i)
        r[i] = v[i] + eps[i][0] * v[0] + eps[i][1] * v[1] + eps[i][2] * v[2] + (is_interlayer_contact(c) ? s[i] : R(0));
      const R len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      const R force = -(rest - len);  // U'(|l|), units k l
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) sig[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] += force * r[i] * r[j] / len;
    }
    const R det = (1 + eps[0][0]) * ((1 + eps[1][1]) * (1 + eps[2][2]) - eps[1][2] * eps[2][1]) -
                  eps[0][1] * (eps[1][0] * (1 + eps[2][2]) - eps[1][2] * eps[2][0]) +
                  eps[0][2] * (eps[1][0] * eps[2][1] - (1 + eps[1][1]) * eps[2][0]);
    for (auto& row : sig)
      for (auto& v : row) v /= sqrt(R(2)) * det;
    return sig;
  };
  const R h("1e-30");
  for (bool relax : {false, true})
    for (std::size_t J = 0; J < 6; ++J) {
      std::array<R, 6> ep{0, 0, 0, 0, 0, 0}, em{0, 0, 0, 0, 0, 0};
      ep[J] = h;
      em[J] = -h;
      const auto sp = stress(ep, relax), sm = stress(em, relax);
      for (std::size_t I = 0; I < 6; ++I) {
        const auto [i, j] = math::voigt_pairs[I];
        const R fd = (sp[i][j] - sm[i][j]) / (2 * h);
        const R exact((relax ? el.relaxed_cauchy : el.affine_cauchy)(I, J).decimal(60));
        EXPECT_LT(abs(fd - exact), R("1e-25")) << (relax ? "relaxed " : "affine ") << I << J;
      }
    }
  // and the reference stress: sigma0 = -2 sqrt2 x I (units k/l) from sum n n = 4 I
  EXPECT_EQ(el.prestress(0, 0), -Q23(2) * Q23::sqrt2() * x);
  EXPECT_EQ(el.prestress(0, 1), Q23(0));
  // without pre-stress the tangents are the elastic constants
  const auto h0 = hcp_elasticity();
  EXPECT_EQ(h0.affine_cauchy, h0.affine);
  EXPECT_EQ(h0.relaxed_cauchy, h0.relaxed);
}
