// EMT from a static snapshot (eq. 74, eq. 147) and from stress-strain slopes (sec. 5.2.4).
#include <gtest/gtest.h>

#include <boost/multiprecision/float128.hpp>
#include <cstdio>
#include <random>

#include "lib/analysis/emt.hpp"
#include "lib/analysis/emt_slopes.hpp"
#include "lib/analysis/selection.hpp"
#include "lib/analysis/stress.hpp"
#include "tests/fixtures/hcp.hpp"
#include "theory/hcp/contacts.hpp"
#include "theory/hcp/emt.hpp"

namespace ga = grainproof::analysis;
namespace gt = grainproof::theory;
using ga::testing::perfect_hcp;
using grainproof::exact::Q23;
using grainproof::math::Mat3;
using grainproof::math::Vec3;
using grainproof::math::Voigt6;
using quad = boost::multiprecision::float128;

namespace {
template <class T>
Voigt6<T> to_voigt(const Voigt6<Q23>& q, const T& scale) {
  Voigt6<T> out;
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) out(I, J) = ga::from_exact<T>(q(I, J)) * scale;
  return out;
}
template <class T>
T max_abs(const Voigt6<T>& m) {
  T s(0);
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) s = std::max<T>(s, ga::abs_of(m(I, J)));
  return s;
}
template <class T>
T max_abs_diff(const Voigt6<T>& a, const Voigt6<T>& b) {
  return max_abs<T>(a - b);
}
}  // namespace

TEST(EmtStatic, PerfectHcpEqualsTheExactAffineEmt) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const double V = hcp.ps.box_length[0] * hcp.ps.box_length[1] * hcp.ps.box_length[2];
  const auto emt = ga::emt_static(net, V, ga::EmtConvention::canonical);
  const auto exact = to_voigt(gt::hcp_elasticity().affine, hcp.k / hcp.l);  // units k/l
  // normals good to ~1e-15, branch lengths to ~1e-15, sums of 576 terms: 1e-13 relative to the largest entry
  EXPECT_LT(max_abs_diff(emt.C, exact), 1e-13 * max_abs(exact));
  EXPECT_EQ(emt.n_spheres, hcp.ps.size());
  EXPECT_DOUBLE_EQ(emt.n_contacts, 6.0 * hcp.ps.size());
  // the per-sphere fabric is eq. (79) for A and B spheres alike (eq. 81)
  const auto F = to_voigt(gt::fabric_sum(gt::Layer::A), 1.0);
  EXPECT_TRUE(gt::fabric_sum(gt::Layer::A) == gt::fabric_sum(gt::Layer::B));
  // 12 products of four normal components each ~1e-15 off: 12 * 4 * 1e-15 ~ 5e-14; 2e-13 leaves margin
  EXPECT_LT(max_abs_diff(emt.fabric_per_sphere, F), 2e-13 * max_abs(F));

  // eq. (147), the TAV convention: C* = C / (2k), and the thesis' eq. (149)/(157) C* 4V/(N l^2) gives the
  // per-sphere fabric of eq. (79) back.
  const auto tav = ga::emt_static(net, V, ga::EmtConvention::tav);
  // same sum, each term rounded differently (k l^2/2 against (l/2)^2 then 2k): a few ulps, 1e-14
  EXPECT_LT(max_abs_diff(tav.C * (2 * hcp.k), emt.C), 1e-14 * max_abs(emt.C));
  const double N = static_cast<double>(hcp.ps.size());
  EXPECT_LT(max_abs_diff(tav.C * (4 * V / (N * hcp.l * hcp.l)), F), 1e-13 * max_abs(F));
  // ... and eq. (153) applied to the canonical C needs the 1/k the thesis' formula omits: C 2V/(N k l^2) = F
  EXPECT_LT(max_abs_diff(emt.C * (2 * V / (N * hcp.k * hcp.l * hcp.l)), F), 1e-13 * max_abs(F));
}

TEST(EmtStatic, PerfectHcpInQuad) {
  const auto hcp = perfect_hcp<quad>(6, 4, 4);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const quad V = hcp.ps.box_length[0] * hcp.ps.box_length[1] * hcp.ps.box_length[2];
  const auto emt = ga::emt_static(net, V, ga::EmtConvention::canonical);
  const auto exact = to_voigt(gt::hcp_elasticity().affine, quad(hcp.k / hcp.l));
  EXPECT_LT(max_abs_diff(emt.C, exact), quad("1e-28") * max_abs(exact));  // 113-bit: ~1e-32 per term, margin
}

TEST(EmtStatic, CenterSubCellsOfTable14) {
  // For a perfect lattice every sphere has the fabric of eq. (79), so the sub-cell EMT is exactly
  // (N_cell / V_cell)(k l^2 / 2) F: its error is the number density N_cell/V_cell of centers in the box,
  // which is what scatters in the thesis' Table 14 (the per-contact fabric does not).
  const auto hcp = perfect_hcp<double>(10, 6, 6);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto F = to_voigt(gt::fabric_sum(gt::Layer::A), 1.0);
  const double n_perfect = 2 / (std::sqrt(2.0) * hcp.l * hcp.l * hcp.l);
  std::printf("div  N_cell  V_cell        (N/V)/(N/V)_perfect  C11/C11_exact\n");
  for (int d = 0; d <= 8; ++d) {
    const auto cell = ga::division_cell(hcp.ps, d);
    const auto in = ga::select(hcp.ps, cell);
    const double V = *ga::selection_volume(hcp.ps, cell);
    const auto emt = ga::emt_static(net, V, ga::EmtConvention::canonical, in);
    const double n = static_cast<double>(emt.n_spheres);
    if (emt.n_spheres == 0) continue;
    const auto expect = F * (n / V * hcp.k * hcp.l * hcp.l / 2);
    EXPECT_LT(max_abs_diff(emt.C, expect), 1e-13 * max_abs(expect)) << "divisions " << d;
    EXPECT_LT(max_abs_diff(emt.fabric_per_sphere, F), 2e-13 * max_abs(F)) << "divisions " << d;  // as above
    const auto exact = to_voigt(gt::hcp_elasticity().affine, hcp.k / hcp.l);
    std::printf("%3d  %6zu  %.4e    %.4f               %.4f\n", d, emt.n_spheres, V, n / V / n_perfect, emt.C(0, 0) / exact(0, 0));
  }
}

TEST(EmtStatic, DensityCorrectionAndDeviation) {
  Voigt6<double> C;
  C(0, 0) = 2.0;
  C(1, 1) = 4.0;
  C(0, 3) = 0.25;
  const auto corr = ga::density_corrected(C, 0.6408, 0.7405);
  EXPECT_DOUBLE_EQ(corr(0, 0), 2.0 * 0.7405 / 0.6408);
  EXPECT_THROW(ga::density_corrected(C, 0.0, 0.74), std::invalid_argument);
  EXPECT_THROW(ga::density_corrected(C, 0.64, 1.5), std::invalid_argument);
  Voigt6<double> T;
  T(0, 0) = 2.5;
  T(1, 1) = 4.0;
  const auto d = ga::max_deviation(C, T);
  EXPECT_DOUBLE_EQ(d.relative, (2.0 - 2.5) / 2.5);
  EXPECT_EQ(d.I, 0u);
  EXPECT_DOUBLE_EQ(d.absolute_at_zeros, 0.25);
}

// ---- EMT from slopes ---------------------------------------------------------------------------------

TEST(EmtSlopes, SyntheticLineWithKnownResidualsGivesSlopeAndUncertaintyExactly) {
  // y = 3 + 2.5 x + c r(x), x = 0..n-1, with r = t^2 - mean(t^2), t = x - mean(x): r is orthogonal to 1 and x,
  // so OLS returns slope 2.5 and intercept 3, and the residuals are c r. Closed forms for equally spaced t:
  //   S_xx = n (n^2 - 1)/12,  sum r^2 = n (n^2-1)(3n^2-7)/240 - n (n^2-1)^2/144,
  //   s_b = sqrt( c^2 sum r^2 / (n - 2) / S_xx ).
  const int n = 11;
  const double c = 0.05;
  std::vector<double> x, y;
  const double tm = (n - 1) / 2.0, m2 = (n * n - 1) / 12.0;
  for (int k = 0; k < n; ++k) {
    const double t = k - tm;
    x.push_back(k);
    y.push_back(3 + 2.5 * k + c * (t * t - m2));
  }
  const auto f = grainproof::math::fit_line(x, y);
  const double sxx = n * (n * n - 1) / 12.0;
  const double sr2 = n * (n * n - 1.0) * (3.0 * n * n - 7) / 240 - n * (n * n - 1.0) * (n * n - 1.0) / 144;
  EXPECT_NEAR(f.slope, 2.5, 1e-14);  // round-off of sums of 11 terms of size ~30
  EXPECT_NEAR(f.intercept, 3.0, 1e-13);
  EXPECT_NEAR(f.slope_stderr, std::sqrt(c * c * sr2 / (n - 2) / sxx), 1e-14);
  EXPECT_EQ(f.n, 11u);
}

TEST(EmtSlopes, UncertaintyIsTheSpreadOfSlopesUnderNoise) {
  // Monte Carlo, fixed seed: 4000 fits of 20 points with Gaussian noise sd 0.1. The mean of s_b^2 and the
  // variance of the slopes both estimate sd^2/S_xx; with 4000 samples their relative sampling error is ~3%.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 0.1);
  std::vector<double> x(20);
  for (int k = 0; k < 20; ++k) x[k] = 1e-6 * k;
  double sxx = 0, xm = 9.5e-6;
  for (double v : x) sxx += (v - xm) * (v - xm);
  const double var_expect = 0.01 / sxx;
  double mean_s2 = 0, m = 0, m2 = 0;
  const int R = 4000;
  for (int r = 0; r < R; ++r) {
    std::vector<double> y;
    for (double v : x) y.push_back(7e5 * v + g(rng));
    const auto f = grainproof::math::fit_line(x, y);
    mean_s2 += f.slope_stderr * f.slope_stderr / R;
    m += f.slope / R;
    m2 += f.slope * f.slope / R;
  }
  EXPECT_NEAR(mean_s2 / var_expect, 1.0, 0.1);
  EXPECT_NEAR((m2 - m * m) / var_expect, 1.0, 0.1);
  EXPECT_NEAR(m, 7e5, 5 * std::sqrt(var_expect / R));
}

TEST(EmtSlopes, BadRunsAreRejected) {
  EXPECT_THROW(grainproof::math::fit_line<double>({1, 2}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(grainproof::math::fit_line<double>({1, 1, 1}, {1, 2, 3}), std::invalid_argument);
  std::vector<ga::StressStrainSample<double>> run(4);
  for (int k = 0; k < 4; ++k) {
    run[k].strain[0] = 1e-5 * k;
    run[k].strain[1] = 1e-6 * k;  // a second strain moving too: not one column
  }
  EXPECT_THROW(ga::emt_column(0, run), std::invalid_argument);
  EXPECT_THROW(ga::emt_column(6, run), std::invalid_argument);
}

namespace {
// The exact slope d sigma / d eps_J of the periodic HCP, derived by hand, in units of k/l.
// Every bond of a two-sphere cell (V = sqrt2 l^3; the 12 contacts of an A sphere) is l n with overlap
// x l (x = delta/l); under x -> (I + eps E) x with the B sublattice shifted by eps s l it becomes
// l (n + eps w), w = E n (+ s for the A->B bonds). The bond force term g = k (2a - |l'|) l' l'^T/|l'|, and
// sigma = -(1/V') sum g with V' = V det(I + eps E), give
//   d sigma/d eps = (1/sqrt2) sum_c [ (n.w) n n^T - x (w n^T + n w^T - (n.w) n n^T) + x tr(E) n n^T ].
// With x = 0 and s = 0 this is the affine EMT of eq. (79); with s the internal shift the relaxed one.
Voigt6<Q23> exact_slopes(const Q23& x, bool relaxed) {
  const auto el = gt::hcp_elasticity(x);
  const auto normals = gt::contact_normals(gt::Layer::A);
  Voigt6<Q23> out;
  const Q23 inv_v = Q23(1) / Q23::sqrt2();
  for (std::size_t J = 0; J < 6; ++J) {
    const auto E = grainproof::math::unit_voigt_strain<Q23>(J);
    const Q23 tr = E(0, 0) + E(1, 1) + E(2, 2);
    Mat3<Q23> M;
    for (std::size_t c = 0; c < 12; ++c) {
      const auto& n = normals[c];
      Vec3<Q23> w = E * n;
      if (relaxed && gt::is_interlayer_contact(c))
        for (int p = 0; p < 3; ++p) w[p] += el.internal_shift(p, J);
      const Q23 nw = grainproof::math::dot(n, w);
      const auto nn = grainproof::math::outer(n, n);
      M += nn * nw - (grainproof::math::outer(w, n) + grainproof::math::outer(n, w) - nn * nw) * x + nn * (x * tr);
    }
    for (std::size_t I = 0; I < 6; ++I) {
      const auto [i, j] = grainproof::math::voigt_pairs[I];
      out(I, J) = M(i, j) * inv_v;
    }
  }
  return out;
}

// Stress-strain runs on the perfect HCP: eps_J in {-2, -1, 0, 1, 2} x 1e-5 (symmetric, so the quadratic
// term of sigma(eps) does not bias the slope), B spheres shifted by eps s l when relaxed.
Voigt6<double> measured_slopes(const ga::testing::HcpSnapshot<double>& hcp, bool relaxed, Voigt6<double>* uncertainty) {
  const auto el = gt::hcp_elasticity(Q23(1) / Q23(2139));  // x = delta/l = 1e-6 / 2.139e-3 exactly
  std::vector<ga::EmtColumn<double>> cols;
  for (std::size_t J = 0; J < 6; ++J) {
    std::vector<ga::StressStrainSample<double>> run;
    for (int step = -2; step <= 2; ++step) {
      const double eps = 1e-5 * step;
      const Mat3<double> E = grainproof::math::unit_voigt_strain<double>(J) * eps;
      Vec3<double> s;
      for (int p = 0; p < 3; ++p) s[p] = relaxed ? el.internal_shift(p, J).to_double() * eps * hcp.l : 0.0;
      auto cur = hcp.ps;
      for (std::size_t q = 0; q < cur.size(); ++q) {
        cur.position[q] = cur.position[q] + E * cur.position[q];
        if (hcp.layer[q] == gt::Layer::B) cur.position[q] += s;
      }
      const auto cell = ga::Cell<double>::deformed(hcp.ps, E);
      const auto net = ga::find_contacts(cur, hcp.k, cell);
      EXPECT_EQ(net.contacts.size(), 6 * cur.size());
      ga::StressStrainSample<double> sample;
      sample.strain[J] = eps;
      sample.stress = ga::stress(net, cell.volume());
      run.push_back(sample);
    }
    cols.push_back(ga::emt_column(J, run));
  }
  const auto emt = ga::assemble_emt(cols);
  if (uncertainty) *uncertainty = emt.uncertainty;
  return emt.C;
}
}  // namespace

TEST(EmtSlopes, TheDerivedSlopeReducesToTheTheoryWithoutPrestress) {
  // The hand derivation above, at x = 0, is the theory's affine and relaxed EMT exactly (this checks the
  // derivation and the meaning of the theory's internal shift: B relative to A, units of l, per Voigt strain).
  EXPECT_TRUE(exact_slopes(Q23(0), false) == gt::hcp_elasticity().affine);
  EXPECT_TRUE(exact_slopes(Q23(0), true) == gt::hcp_elasticity().relaxed);
}

TEST(EmtSlopes, AffineRunsRecoverTheAffineColumns) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  Voigt6<double> unc;
  const auto C = measured_slopes(hcp, false, &unc);
  const auto expect = to_voigt(exact_slopes(Q23(1) / Q23(2139), false), hcp.k / hcp.l);
  // cubic term of sigma(eps): ~eps^2 = 4e-10 relative; position rounding ~1e-10 of the stress step: 1e-7
  EXPECT_LT(max_abs_diff(C, expect), 1e-7 * max_abs(expect));
  // the residuals are the quadratic term of sigma(eps), of relative size eps ~ 2e-5: s_b < 1e-4 max|C|
  EXPECT_LT(max_abs(unc), 1e-4 * max_abs(expect));
  EXPECT_GT(max_abs(unc), 0.0);
  // The pre-stress (delta/l = 4.7e-4) moves the slopes off the unstressed eq. (79) by O(delta/l):
  const auto affine0 = to_voigt(gt::hcp_elasticity().affine, hcp.k / hcp.l);
  const double off = max_abs_diff(C, affine0) / max_abs(affine0);
  EXPECT_GT(off, 1e-4);
  EXPECT_LT(off, 3e-3);
  std::printf("affine slopes vs eq. (79) without pre-stress: max deviation %.3e of max|C|\n", off);
  std::printf("C11 = %.10e  C12 = %.10e  C13 = %.10e  C33 = %.10e  C44 = %.10e  C66 = %.10e (k/l units: %.10f)\n", C(0, 0), C(0, 1),
              C(0, 2), C(2, 2), C(3, 3), C(5, 5), C(0, 0) / (hcp.k / hcp.l));
}

TEST(EmtSlopes, RelaxedRunsRecoverTheRelaxedColumns) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto C = measured_slopes(hcp, true, nullptr);
  const auto expect = to_voigt(exact_slopes(Q23(1) / Q23(2139), true), hcp.k / hcp.l);
  EXPECT_LT(max_abs_diff(C, expect), 1e-7 * max_abs(expect));
  // and the relaxation is visible: C11 drops by much more than the tolerance
  const auto affine = to_voigt(exact_slopes(Q23(1) / Q23(2139), false), hcp.k / hcp.l);
  EXPECT_GT(affine(0, 0) - C(0, 0), 1e-3 * affine(0, 0));
  std::printf("relaxed C11/affine C11 = %.10f, C12 ratio %.10f, C66 ratio %.10f\n", C(0, 0) / affine(0, 0), C(0, 1) / affine(0, 1),
              C(5, 5) / affine(5, 5));
}
