// Sphere-box volume (closed form), lens-box volume, volume fraction of a box, center sub-cells and the
// moving average (lib/analysis/sphere_box_volume.hpp, lib/analysis/volume_fraction.hpp).
//
// The independent route for the sphere-box volume: tanh-sinh quadrature in z (long double, float128 or
// MPFR 50 digits) of the exact area of the disk of radius sqrt(r^2 - z^2) inside the rectangle, the area
// from the elementary integral of the clipped chord length (no orthant function, no inclusion-exclusion).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include "lib/analysis/sphere_box_volume.hpp"
#include "lib/analysis/volume_fraction.hpp"
#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/hcp.hpp"

namespace {

using namespace grainproof;
using analysis::AlignedBox;
using V3 = math::Vec3<double>;
using quad = boost::multiprecision::float128;
using mpfr50 = boost::multiprecision::mpfr_float_50;

constexpr double u = std::numeric_limits<double>::epsilon() / 2;
const double pi = 3.14159265358979323846264338327950288;

// ---- independent reference --------------------------------------------------------------------------

// Area of disk(0, rho) n [x0, x1] x [y0, y1]: the integral over x of the chord part inside [y0, y1], piecewise
// between the points where the circle crosses y = y0 or y = y1, with  int sqrt(rho^2 - x^2) dx = F(x).
template <class H>
H disk_rectangle_area(const H& rho, H x0, H x1, const H& y0, const H& y1) {
  using std::abs;
  using std::asin;
  using std::sqrt;
  if (!(rho > 0)) return H(0);
  if (x0 < -rho) x0 = -rho;
  if (x1 > rho) x1 = rho;
  if (!(x1 > x0)) return H(0);
  std::vector<H> xs{x0, x1};
  for (const H& y : {y0, y1})
    if (abs(y) < rho) {
      const H x = sqrt(H((rho - abs(y)) * (rho + abs(y))));
      for (const H& c : {H(-x), x})
        if (c > x0 && c < x1) xs.push_back(c);
    }
  std::sort(xs.begin(), xs.end());
  auto s = [&](const H& x) {
    const H v = (rho - x) * (rho + x);
    return v > 0 ? H(sqrt(v)) : H(0);
  };
  auto F = [&](const H& x) {
    H t = x / rho;
    if (t > 1) t = 1;
    if (t < -1) t = -1;
    return H((x * s(x) + rho * rho * asin(t)) / 2);
  };
  H area = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const H p = xs[i], q = xs[i + 1];
    if (!(q > p)) continue;
    const H sm = s(H((p + q) / 2));
    const bool upper_is_circle = sm<y1, lower_is_circle = -sm> y0;
    const H up = upper_is_circle ? sm : y1, lo = lower_is_circle ? H(-sm) : y0;
    if (!(up > lo)) continue;
    const H chord = F(q) - F(p);
    area += (upper_is_circle ? chord : H(y1 * (q - p))) + (lower_is_circle ? chord : H(-y0 * (q - p)));
  }
  return area;
}

// The tanh-sinh rule on [-1, 1] (t = tanh(pi/2 sinh x)), step halved until two levels agree to the relative
// tolerance tol (at most 10 halvings). Written here because boost's needs numeric_limits<float128>::max(), which strict
// C++20 (no GNU extensions) cannot compile.
template <class H, class F>
H tanh_sinh(const F& f, const H& tol) {
  using std::abs;
  using std::cosh;
  using std::sinh;
  using std::tanh;
  const H half_pi = boost::math::constants::pi<H>() / 2;
  // Points with a weight below tol^2 (times the integrand's bound, pi here) are dropped.
  const H w_min = tol * tol;
  auto weight = [&](const H& x) {
    const H c = cosh(H(half_pi * sinh(x)));
    return H(half_pi * cosh(x) / (c * c));
  };
  auto term = [&](const H& x) {
    const H t = tanh(H(half_pi * sinh(x)));
    return H(weight(x) * (f(t) + f(H(-t))));
  };
  H h = 1;
  H sum = half_pi * f(H(0));
  for (H x = h; weight(x) > w_min; x += h) sum += term(x);
  H integral = h * sum;
  for (int level = 1; level <= 10; ++level) {
    h /= 2;
    for (H x = h; weight(x) > w_min; x += 2 * h) sum += term(x);
    const H next = h * sum;
    const bool done = abs(next - integral) <= tol * abs(next);
    integral = next;
    if (done && level >= 3) break;
  }
  return integral;
}

// |unit ball n [lo, hi]| by tanh-sinh in z between the heights where the circle meets a corner or an edge line.
template <class H>
H reference_unit_volume(const H lo[3], const H hi[3], const H& tol) {
  using std::sqrt;
  const H z0 = lo[2] > -1 ? lo[2] : H(-1), z1 = hi[2] < 1 ? hi[2] : H(1);
  if (!(z1 > z0)) return H(0);
  std::vector<H> zs{z0, z1}, crit;
  for (int k = 0; k < 2; ++k)
    for (const H& v : {lo[k], hi[k]}) crit.push_back(v * v);
  for (const H& a : {lo[0], hi[0]})
    for (const H& b : {lo[1], hi[1]}) crit.push_back(a * a + b * b);
  for (const H& v : crit)
    if (v < 1) {
      const H z = sqrt(H(1 - v));
      for (const H& c : {H(-z), z})
        if (c > z0 && c < z1) zs.push_back(c);
    }
  std::sort(zs.begin(), zs.end());
  H v = 0;
  for (std::size_t i = 0; i + 1 < zs.size(); ++i) {
    if (!(zs[i + 1] > zs[i])) continue;
    const H m = (zs[i] + zs[i + 1]) / 2, h = (zs[i + 1] - zs[i]) / 2;
    auto f = [&](const H& t) {
      const H z = m + h * t;
      const H rho2 = (1 - z) * (1 + z);
      return disk_rectangle_area<H>(rho2 > 0 ? H(sqrt(rho2)) : H(0), lo[0], hi[0], lo[1], hi[1]);
    };
    v += h * tanh_sinh<H>(f, tol);
  }
  return v;
}

// |B(c, r) n box| by the reference route in H, from the double inputs (exact in H).
template <class H>
H reference_volume(const V3& c, double r, const AlignedBox<double>& box, const H& tol) {
  H lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = (H(box.low[k]) - H(c[k])) / H(r);
    hi[k] = (H(box.high[k]) - H(c[k])) / H(r);
  }
  return reference_unit_volume<H>(lo, hi, tol) * H(r) * H(r) * H(r);
}

// Deterministic uniform numbers in [0, 1) (splitmix64).
struct Rng {
  std::uint64_t s;
  double operator()() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

AlignedBox<double> make_box(double x0, double x1, double y0, double y1, double z0, double z1) { return {{x0, y0, z0}, {x1, y1, z1}}; }

// ---- the orthant function and its closed form ----------------------------------------------------------

TEST(OrthantVolume, MatchesTheIndependentQuadrature) {
  // Q(a,b,c) is |unit ball n [a,2] x [b,2] x [c,2]|; the reference in long double (u = 5e-20) is good to ~1e-18,
  // far below the 1e-15 absolute agreement asked (a few double round-offs of O(1) terms).
  Rng rng{7};
  for (int it = 0; it < 400; ++it) {
    const double a = rng() * 0.8, b = rng() * 0.8, c = rng() * 0.8;
    bool cap = false;
    const double q = analysis::detail::orthant_volume(a, b, c, cap);
    const long double lo[3] = {a, b, c}, hi[3] = {2, 2, 2};
    const long double ref = reference_unit_volume<long double>(lo, hi, 1e-17L);
    EXPECT_NEAR(q, static_cast<double>(ref), 1e-15) << "a=" << a << " b=" << b << " c=" << c;
  }
  bool cap = false;
  // Symmetric in its arguments and zero outside the ball (exactly).
  EXPECT_NEAR(analysis::detail::orthant_volume(0.1, 0.3, 0.5, cap), analysis::detail::orthant_volume(0.5, 0.1, 0.3, cap), 4 * u);
  EXPECT_EQ(analysis::detail::orthant_volume(0.6, 0.6, 0.6, cap), 0.0);
  // Q(0,0,0) = pi/6 (the octant), Q(0,0,c) a quarter cap.
  EXPECT_NEAR(analysis::detail::orthant_volume(0.0, 0.0, 0.0, cap), pi / 6, 2 * u);
  EXPECT_TRUE(cap);
}

TEST(OrthantVolume, RoundingErrorIsFarBelowTheStatedConstant) {
  // The header's E_Q = 64 u (absolute, unit ball) must exceed 8 times the largest rounding error observed, and
  // its cap constant 16 u (relative) twice the largest cap error:
  // double against the same closed form in float128 (u = 1e-34, so the float128 value is exact at this scale),
  // on random corners and on adversarial ones: on the sphere's surface to 1e-16, and next to the planes.
  Rng rng{11};
  double worst = 0, worst_cap = 0;  // absolute (units of u), relative for cap terms (units of u)
  for (int it = 0; it < 100000; ++it) {
    double a = rng(), b = rng(), c = rng();
    switch (it % 5) {
      case 1: {
        const double n = std::sqrt(a * a + b * b + c * c), s = 1 - std::pow(10.0, -16 * rng());
        a *= s / n;
        b *= s / n;
        c *= s / n;
        break;
      }
      case 2:
        a *= std::pow(10.0, -16 * rng());
        break;
      case 3:
        a *= std::pow(10.0, -16 * rng());
        b *= std::pow(10.0, -16 * rng());
        break;
      case 4:
        a = b = 0;
        break;
      default:
        break;
    }
    bool cap = false;
    const double qd = analysis::detail::orthant_volume(a, b, c, cap);
    const quad qq = analysis::detail::orthant_volume(quad(a), quad(b), quad(c), cap);
    const double err = std::abs(static_cast<double>(qq - quad(qd))) / u;
    if (cap)
      worst_cap = std::max(worst_cap, err / static_cast<double>(qq));
    else
      worst = std::max(worst, err);
  }
  std::printf("largest rounding error of Q: %.3g u (absolute), of a cap term %.3g u (relative)\n", worst, worst_cap);
  EXPECT_LT(8 * worst, analysis::detail::orthant_error_constant) << "worst observed error " << worst << " u";
  EXPECT_LT(2 * worst_cap, analysis::detail::cap_error_constant) << "worst cap error " << worst_cap << " u relative";
}

// ---- sphere and box: closed-form special cases -----------------------------------------------------------

TEST(SphereBoxVolume, SpecialCasesWithKnownClosedForms) {
  const V3 c{0.3, -1.1, 2.5};
  const double r = 1.7, ball = 4.0 / 3.0 * pi * r * r * r;
  auto V = [&](const AlignedBox<double>& b) { return analysis::sphere_box_volume(c, r, b).volume; };
  const double big = 10;
  // Tolerance 8 u V: the cap/octant formula and the r^3 scaling round a handful of times each.
  EXPECT_NEAR(V(make_box(-big, big, -big, big, -big, big)), ball, 8 * u * ball);       // whole sphere
  EXPECT_NEAR(V(make_box(c[0], big, -big, big, -big, big)), ball / 2, 8 * u * ball);   // half
  EXPECT_NEAR(V(make_box(-big, c[0], c[1], big, -big, big)), ball / 4, 8 * u * ball);  // quarter
  EXPECT_NEAR(V(make_box(c[0], big, -big, c[1], c[2], big)), ball / 8, 8 * u * ball);  // octant
  // Box inside the sphere: its own volume, exactly as computed from its widths.
  const AlignedBox<double> inner = make_box(0.1, 0.9, -1.5, -0.7, 2.0, 3.1);
  EXPECT_EQ(V(inner), inner.volume());
  // Caps pi h^2 (3r - h)/3, from a face beyond the center, down to h = 1e-9 r (certified to 1e-13 relative).
  for (double h : {1.0, 0.5, 0.1, 1e-3, 1e-6, 1e-9}) {
    const double hr = h * r;
    const double cap = pi * hr * hr * (3 * r - hr) / 3;
    const double face = c[2] + r - hr;
    // The face coordinate is rounded: the cap height is (c + r) - face in exact arithmetic, taken from the inputs.
    const double h_exact = static_cast<double>((quad(c[2]) + quad(r)) - quad(face));
    const double cap_exact = pi * h_exact * h_exact * (3 * r - h_exact) / 3;
    EXPECT_NEAR(V(make_box(-big, big, -big, big, face, big)), cap_exact, 1e-13 * cap_exact + 4 * u * cap) << "h/r=" << h;
    // and the complement: the sphere minus the cap (absolute round-off of the sphere volume)
    EXPECT_NEAR(V(make_box(-big, big, -big, big, -big, face)), ball - cap_exact, 8 * u * ball) << "h/r=" << h;
  }
  // Tangent faces, disjoint boxes and zero widths give exactly 0.
  EXPECT_EQ(V(make_box(c[0] + r, big, -big, big, -big, big)), 0.0);
  EXPECT_EQ(V(make_box(-big, c[0] - r, -big, big, -big, big)), 0.0);
  EXPECT_EQ(V(make_box(5, 6, 5, 6, 5, 6)), 0.0);
  EXPECT_EQ(V(make_box(0.3, 0.3, -big, big, -big, big)), 0.0);
  EXPECT_EQ(V(make_box(-1, 1, c[1], c[1], 2, 3)), 0.0);
  // A box corner region outside the ball although the bounding cubes overlap: exactly 0.
  EXPECT_EQ(V(make_box(c[0] + 0.9 * r, big, c[1] + 0.9 * r, big, c[2] + 0.9 * r, big)), 0.0);
}

TEST(SphereBoxVolume, RejectsBadInputNamingTheField) {
  const V3 c{0, 0, 0};
  const auto box = make_box(0, 1, 0, 1, 0, 1);
  auto message = [&](double r, const AlignedBox<double>& b) {
    try {
      analysis::sphere_box_volume(c, r, b);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(0.0, box).find("radius"), std::string::npos);
  EXPECT_NE(message(-1.0, box).find("must be positive"), std::string::npos);
  EXPECT_NE(message(std::nan(""), box).find("radius"), std::string::npos);
  EXPECT_NE(message(1.0, make_box(1, 0, 0, 1, 0, 1)).find("low x = 1.000000 > high x = 0.000000"), std::string::npos);
  EXPECT_NE(message(1.0, make_box(0, 1, 0, 1, 0, std::nan(""))).find("z bounds"), std::string::npos);
}

// ---- sphere and box against the independent quadrature ------------------------------------------------

// Checks one case: the certified value to 1e-13 relative, and the bare closed form within its own bound.
template <class H>
void check_against_reference(const V3& c, double r, const AlignedBox<double>& box, const H& tol, const char* what) {
  const H ref_h = reference_volume<H>(c, r, box, tol);
  const double ref = static_cast<double>(ref_h);
  const auto certified = analysis::sphere_box_volume(c, r, box);
  const auto bare = analysis::sphere_box_volume_in(c, r, box);
  // The reference converges to the relative tolerance tol (1e-17 in long double, 1e-20 in float128: far below
  // the 1e-13 asked), down to its own rounding: a few u_H of the O(r^3) terms of the chord integral, allowed
  // as ref_err; 1e-13 is the certified relative accuracy of the header.
  const double ref_err = 10 * static_cast<double>(tol) * ref + 8 * static_cast<double>(std::numeric_limits<H>::epsilon()) * r * r * r;
  EXPECT_NEAR(certified.volume, ref, 1e-13 * ref + ref_err) << what;
  EXPECT_LE(std::abs(certified.volume - ref), certified.error_bound + ref_err + u * ref) << what;
  EXPECT_LE(std::abs(bare.volume - ref), bare.error_bound + ref_err) << what;
  EXPECT_LE(certified.volume, box.volume()) << what;
  EXPECT_GE(certified.volume, 0.0) << what;
}

TEST(SphereBoxVolume, AgreesWithIndependentQuadratureOnRandomBoxes) {
  // Boxes of every size relative to the sphere, faces anywhere; intersections above 1e-6 r^3 (long double
  // reference converged to 1e-17 relative; smaller ones are in the float128 test below).
  Rng rng{3};
  const V3 c{0.25, -0.5, 1.0};
  const double r = 0.8;
  for (int it = 0; it < 300; ++it) {
    AlignedBox<double> box;
    const double scale = std::pow(10.0, -2 * rng());  // widths from r down to r/100
    for (int k = 0; k < 3; ++k) {
      const double mid = c[k] + r * (2.4 * rng() - 1.2), w = r * scale * 2.4 * rng();
      box.low[k] = mid - w / 2;
      box.high[k] = mid + w / 2;
    }
    if (reference_volume<long double>(c, r, box, 1e-17L) < 1e-6L) continue;  // small ones: float128 test below
    check_against_reference<long double>(c, r, box, 1e-17L, ("random box " + std::to_string(it)).c_str());
  }
}

TEST(SphereBoxVolume, AgreesWithIndependentQuadratureOnAdversarialBoxes) {
  // Faces within 1e-12 r of tangency or of the center planes, corners on the sphere, tiny boxes (1e-4 .. 1e-8 r)
  // straddling the surface, thin caps and wedges: intersections down to ~1e-24 r^3, where the bare closed form's
  // absolute bound is useless and the certified value comes from float128 or MPFR. Reference in float128.
  const V3 c{0, 0, 0};
  const double r = 1;
  std::vector<std::pair<AlignedBox<double>, std::string>> cases;
  const double t = 1 - 1e-12;
  cases.push_back({make_box(t, 2, -2, 2, -2, 2), "cap of height 1e-12"});
  cases.push_back({make_box(0.6, 2, 0.6, 2, -2, 2), "two-plane wedge"});
  cases.push_back({make_box(0.7, 2, 0.7, 2, -2, 2), "thin two-plane wedge"});
  cases.push_back({make_box(0.57, 2, 0.57, 2, 0.57, 2), "corner near the surface"});
  cases.push_back({make_box(1e-12, 2, -1e-12, 2, 0, 2), "faces next to the center planes"});
  cases.push_back({make_box(-0.3, 0.4, 0.5, 0.5 + 1e-8, -0.2, 0.9), "slab 1e-8 thick"});
  const double s3 = 1 / std::sqrt(3.0);
  for (double w : {1e-4, 1e-6, 1e-8}) {
    cases.push_back({make_box(s3 - w / 2, s3 + w / 2, s3 - w / 2, s3 + w / 2, s3 - w / 2, s3 + w / 2),
                     "tiny cube on the surface, w=" + std::to_string(w)});
    cases.push_back({make_box(1 - w / 2, 1 + w / 2, -w / 2, w / 2, 0.0, w), "tiny box at the equator, w=" + std::to_string(w)});
    cases.push_back({make_box(0.6, 0.6 + w, 0.0, w, 0.8 - w / 3, 0.8 + w), "tiny box on the x-z circle, w=" + std::to_string(w)});
  }
  for (const auto& [box, what] : cases) check_against_reference<quad>(c, r, box, quad(1e-20), what.c_str());
}

TEST(SphereBoxVolume, TinyBoxesNeverFailAndNeverExceedTheirVolume) {
  // 2000 boxes of 1e-15 .. 1e-3 r anywhere near the surface: never NaN, never negative, never above the box
  // volume; a tiny box wholly inside gives its volume exactly.
  Rng rng{5};
  const V3 c{1.0, 2.0, 3.0};
  const double r = 0.5;
  for (int it = 0; it < 2000; ++it) {
    const double w = r * std::pow(10.0, -3 - 12 * rng());
    const double th = 2 * pi * rng(), ph = std::acos(2 * rng() - 1), rad = r * (1 + (rng() - 0.5) * 4 * w / r);
    const V3 p{c[0] + rad * std::sin(ph) * std::cos(th), c[1] + rad * std::sin(ph) * std::sin(th), c[2] + rad * std::cos(ph)};
    const auto box = make_box(p[0], p[0] + w, p[1], p[1] + w * rng(), p[2], p[2] + w);
    const auto v = analysis::sphere_box_volume(c, r, box);
    ASSERT_TRUE(std::isfinite(v.volume));
    ASSERT_GE(v.volume, 0.0);
    ASSERT_LE(v.volume, box.volume());
  }
  const auto deep = make_box(1.0, 1.0 + 1e-12, 2.0, 2.0 + 3e-13, 3.0, 3.0 + 1e-14);
  EXPECT_EQ(analysis::sphere_box_volume(c, r, deep).volume, deep.volume());
}

TEST(SphereBoxVolume, GenericOverTheScalarType) {
  // The same closed form in float128 and MPFR 50 digits agrees with the float128 reference to 1e-28 relative (the
  // reference, converged to 1e-32 in float128, limits the comparison); MPFR's own bound is below 1e-45.
  const auto box = make_box(-0.3, 0.45, 0.2, 1.3, -0.9, 0.35);
  const V3 c{0.1, 0.3, -0.2};
  const double r = 0.9;
  const quad ref = reference_volume<quad>(c, r, box, quad(1e-32));
  const math::Vec3<quad> cq{quad(c[0]), quad(c[1]), quad(c[2])};
  const AlignedBox<quad> bq{{quad(box.low[0]), quad(box.low[1]), quad(box.low[2])},
                            {quad(box.high[0]), quad(box.high[1]), quad(box.high[2])}};
  const auto vq = analysis::sphere_box_volume<quad>(cq, quad(r), bq, quad(1e-30));
  EXPECT_LT(static_cast<double>(abs(vq.volume - ref) / ref), 1e-28);
  const math::Vec3<mpfr50> cm{mpfr50(c[0]), mpfr50(c[1]), mpfr50(c[2])};
  const AlignedBox<mpfr50> bm{{mpfr50(box.low[0]), mpfr50(box.low[1]), mpfr50(box.low[2])},
                              {mpfr50(box.high[0]), mpfr50(box.high[1]), mpfr50(box.high[2])}};
  const auto vm = analysis::sphere_box_volume<mpfr50>(cm, mpfr50(r), bm, mpfr50(1e-45));
  EXPECT_LT(static_cast<double>(abs(vm.volume - mpfr50(ref.str(40).c_str())) / vm.volume), 1e-28);
  EXPECT_LT(static_cast<double>(vm.error_bound / vm.volume), 1e-45);
}

// ---- lens and box ---------------------------------------------------------------------------------------

TEST(LensBoxVolume, WholeLensAndTwoCapsClosedForm) {
  const double a = 1.0, delta = 1e-3;
  const V3 ci{0.2, 0.1, -0.3};
  const V3 n{0.48, 0.6, 0.64};  // unit
  const V3 cj = ci + (2 * a - delta) * n;
  // Equal spheres: two caps of height delta/2: 2 pi (delta/2)^2 (3a - delta/2) / 3, with delta = 2a - d of the
  // centers as rounded (2a - d is exact in double here; d itself is the rounded 1.999).
  const double d = std::sqrt(math::dot(cj - ci, cj - ci)), dl = 2 * a - d;
  const double lens = 2 * pi * (dl / 2) * (dl / 2) * (3 * a - dl / 2) / 3;
  EXPECT_NEAR(analysis::lens_volume(a, a, d), lens, 8 * u * lens);  // a few roundings of the cap formula
  const auto all = analysis::lens_box_volume(ci, a, cj, a, make_box(-5, 5, -5, 5, -5, 5));
  EXPECT_NEAR(all.volume, lens, 8 * u * lens);
  EXPECT_EQ(analysis::lens_box_volume(ci, a, cj, a, make_box(3, 5, -5, 5, -5, 5)).volume, 0.0);
  EXPECT_EQ(analysis::lens_volume(1.0, 1.0, 2.0), 0.0);
  // One sphere inside the other: the smaller sphere.
  EXPECT_NEAR(analysis::lens_volume(1.0, 0.25, 0.5), 4.0 / 3 * pi / 64, 4 * u);
}

TEST(LensBoxVolume, AxisAlignedLensEqualsTwoClosedFormSphereBoxVolumes) {
  // For a contact normal along z the two caps are B_i n box n {z >= zp} and B_j n box n {z <= zp}: two boxes,
  // so the lens part in any box has an independent closed form from the sphere-box volume. The quadrature
  // is asked for 1e-10 of the lens volume; 1e-9 of it is allowed (the Gauss-Kronrod error is an estimate).
  const double ri = 1.0, rj = 0.7, d = 1.69;  // unequal radii, overlap 0.01
  const V3 ci{0.0, 0.0, 0.0}, cj{0.0, 0.0, d};
  const double xp = (d * d + ri * ri - rj * rj) / (2 * d);  // radical plane z = xp
  const double lens = analysis::lens_volume(ri, rj, d);
  const double rho = std::sqrt(ri * ri - xp * xp);
  Rng rng{9};
  int cut = 0;
  for (int it = 0; it < 200; ++it) {
    AlignedBox<double> box;
    for (int k = 0; k < 3; ++k) {
      const double mid = k < 2 ? rho * (2.4 * rng() - 1.2) : xp + 0.02 * (rng() - 0.5);
      const double w = (k < 2 ? rho : 0.02) * 2 * rng();
      box.low[k] = mid - w / 2;
      box.high[k] = mid + w / 2;
    }
    const auto v = analysis::lens_box_volume(ci, ri, cj, rj, box);
    AlignedBox<double> up = box, down = box;
    up.low[2] = std::max(box.low[2], xp);
    down.high[2] = std::min(box.high[2], xp);
    double expect = 0;
    if (up.high[2] > up.low[2]) expect += analysis::sphere_box_volume(ci, ri, up).volume;
    if (down.high[2] > down.low[2]) expect += analysis::sphere_box_volume(cj, rj, down).volume;
    EXPECT_NEAR(v.volume, expect, 1e-9 * lens + 1e-15) << "box " << it;
    if (v.volume > 0 && v.volume < lens * (1 - 1e-6)) ++cut;
  }
  EXPECT_GT(cut, 50);  // most boxes really cut the lens
}

TEST(LensBoxVolume, TiltedLensIsAdditiveOverAPartitionOfItsBoundingBox) {
  // Any 2 x 2 x 2 partition of a box holding the lens: the eight parts sum to the closed-form lens volume.
  const double a = 1.0, delta = 2e-3;
  const V3 n{2.0 / 7, 3.0 / 7, 6.0 / 7};
  const V3 ci{0.0, 0.0, 0.0}, cj = (2 * a - delta) * n;
  const double lens = analysis::lens_volume(a, a, 2 * a - delta);
  const V3 p = (a - delta / 2) * n;  // contact point
  Rng rng{13};
  for (int it = 0; it < 20; ++it) {
    std::array<std::array<double, 3>, 3> cuts;
    for (int k = 0; k < 3; ++k) cuts[k] = {p[k] - 0.1, p[k] + 0.06 * (rng() - 0.5), p[k] + 0.1};
    double sum = 0;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        for (int k = 0; k < 2; ++k)
          sum += analysis::lens_box_volume(ci, a, cj, a,
                                           make_box(cuts[0][i], cuts[0][i + 1], cuts[1][j], cuts[1][j + 1], cuts[2][k], cuts[2][k + 1]))
                     .volume;
    EXPECT_NEAR(sum, lens, 1e-9 * lens) << "partition " << it;
  }
}

// ---- volume fraction ------------------------------------------------------------------------------------

TEST(VolumeFraction, BoxWithWholeSpheresOnlyGivesTheirVolume) {
  // Random non-overlapping spheres; the box keeps those wholly inside and those wholly outside, drops the rest:
  // the fraction is sum (4/3) pi r^3 / V. Tolerance 1e-15: each term rounds a few u, the sum is compensated.
  Rng rng{17};
  core::PointSet<double> ps;
  const auto box = make_box(0.0, 10.0, -1.0, 7.0, 2.0, 9.5);
  long double expect = 0;
  while (ps.size() < 150) {
    const double r = 0.2 + 0.3 * rng();
    const V3 x{-2 + 14 * rng(), -3 + 12 * rng(), 0 + 12 * rng()};
    bool ok = true;
    for (std::size_t i = 0; i < ps.size() && ok; ++i) {
      const V3 d = x - ps.position[i];
      ok = math::dot(d, d) > (r + ps.radius[i]) * (r + ps.radius[i]);
    }
    bool in = true, out = false;
    for (int k = 0; k < 3; ++k) {
      in = in && x[k] - r >= box.low[k] && x[k] + r <= box.high[k];
      out = out || x[k] + r <= box.low[k] || x[k] - r >= box.high[k];
    }
    if (!ok || !(in || out)) continue;
    ps.position.push_back(x);
    ps.radius.push_back(r);
    if (in) expect += 4.0L / 3.0L * 3.14159265358979323846264338327950288L * r * r * r;
  }
  const auto vf = analysis::volume_fraction(ps, box);
  const double phi = static_cast<double>(expect / box.volume());
  EXPECT_NEAR(vf.fraction, phi, 1e-15 * phi);
  EXPECT_EQ(vf.cut, 0u);
  EXPECT_GT(vf.whole, 20u);
  EXPECT_NEAR(vf.spheres, static_cast<double>(vf.whole), 1e-12);
}

// The exact solid fraction of the HCP with branch l: pi / (3 sqrt2) (2a/l)^3 (long double).
long double hcp_fraction(double a, double l) {
  const long double x = 2.0L * a / l;
  return 3.14159265358979323846264338327950288L / (3.0L * std::sqrt(2.0L)) * x * x * x;
}

TEST(VolumeFraction, PeriodicHcpBoxOfWholeCellsIsExact) {
  // The periodic box (6 x 4 rows x 4 layers = 96 spheres), and boxes of whole orthorhombic cells (l, sqrt3 l,
  // 2 sqrt(2/3) l) at random offsets, also larger than the periodic box: the fraction is exactly the lattice's,
  // because a periodic function integrates to its mean over any whole number of periods. Tolerance: the
  // certified bound (< 1e-13) plus the rounding of the box lengths into double (3 u).
  auto s = analysis::testing::perfect_hcp<double>(6, 4, 4);
  const double a = s.a, l = s.l;
  const double phi = static_cast<double>(hcp_fraction(a, l));
  const auto whole = analysis::packing_box(s.ps);
  const auto vf = analysis::volume_fraction(s.ps, whole);
  EXPECT_LT(vf.error_bound, 1e-13);
  EXPECT_NEAR(vf.fraction, phi, vf.error_bound + 3 * u);
  EXPECT_NEAR(vf.spheres, 96.0, 1e-11);
  const V3 cell{l, std::sqrt(3.0) * l, 2 * std::sqrt(2.0 / 3.0) * l};
  Rng rng{19};
  for (int it = 0; it < 12; ++it) {
    const int nx = 1 + it % 3, ny = 1 + (it / 3) % 3, nz = 1 + it % 2 + (it > 8 ? 4 : 0);
    const V3 o{20 * l * (rng() - 0.5), 20 * l * (rng() - 0.5), 20 * l * (rng() - 0.5)};
    const auto box = make_box(o[0], o[0] + nx * cell[0], o[1], o[1] + ny * cell[1], o[2], o[2] + nz * cell[2]);
    const auto v = analysis::volume_fraction(s.ps, box);
    EXPECT_LT(v.error_bound, 1e-13);
    EXPECT_NEAR(v.fraction, phi, v.error_bound + 3 * u) << "cells " << nx << " " << ny << " " << nz;
    EXPECT_NEAR(v.spheres, 4.0 * nx * ny * nz, 1e-11 * nx * ny * nz);
  }
}

TEST(VolumeFraction, PeriodicHcpBoxIsExactInFloat128) {
  // The same invariant in float128: the periodic box gives pi / (3 sqrt2) (2a/l)^3 to the float128 bound (the
  // closed form's 64 u per term, u = 1e-34) plus the box lengths' rounding (3 u).
  auto s = analysis::testing::perfect_hcp<quad>(6, 4, 4);
  const quad x = quad(2) * s.a / s.l;
  const quad phi = boost::math::constants::pi<quad>() / (quad(3) * sqrt(quad(2))) * x * x * x;
  const auto vf = analysis::volume_fraction(s.ps, analysis::packing_box(s.ps));
  const quad uq = std::numeric_limits<quad>::epsilon() / 2;
  EXPECT_LT(static_cast<double>(vf.error_bound), 1e-30);
  EXPECT_LE(static_cast<double>(abs(vf.fraction - phi)), static_cast<double>(vf.error_bound + 3 * uq));
}

TEST(VolumeFraction, BoxThroughHcpConvergesToTheLatticeFraction) {
  // A box of edges s_k = n_k P_k + f_k (P the cell, 0 <= f_k < P_k) is n_k whole cells plus a remainder R:
  // |phi(box) - phi| <= |R| / |box| = 1 - prod(n_k P_k / s_k)  (the remainder's own fraction lies in [0, 1]
  // up to the lens overlaps, 2e-6 here), which goes to 0 as the box grows.
  auto s = analysis::testing::perfect_hcp<double>(6, 4, 4);
  const double l = s.l;
  const double phi = static_cast<double>(hcp_fraction(s.a, l));
  const V3 cell{l, std::sqrt(3.0) * l, 2 * std::sqrt(2.0 / 3.0) * l};
  Rng rng{23};
  for (int n : {1, 2, 4, 8, 16}) {
    double worst = 0, bound_max = 0;
    for (int it = 0; it < 4; ++it) {
      AlignedBox<double> box;
      double inner = 1;
      for (int k = 0; k < 3; ++k) {
        const double f = rng(), len = (n + f) * cell[k];
        box.low[k] = 30 * l * (rng() - 0.5);
        box.high[k] = box.low[k] + len;
        inner *= n * cell[k] / len;
      }
      const double bound = 1 - inner + 3e-6;
      const auto v = analysis::volume_fraction(s.ps, box);
      EXPECT_LE(std::abs(v.fraction - phi), bound) << "n=" << n;
      worst = std::max(worst, std::abs(v.fraction - phi));
      bound_max = std::max(bound_max, bound);
    }
    if (n == 16) {
      EXPECT_LT(bound_max, 1 - std::pow(16.0 / 17.0, 3) + 3e-6);  // -> 0 as the box grows
    }
    std::printf("box of %2d+ cells: largest |phi - phi_hcp| %.3g, bound %.3g\n", n, worst, bound_max);
  }
}

TEST(VolumeFraction, LensCorrectionGivesTheUnionVolume) {
  // Periodic HCP: 6 contacts per sphere, no point in three spheres (delta/a = 1e-3 < 2 - sqrt3), so the union's
  // fraction is phi - 6 N lens / V exactly. Lenses cut by the box faces go through the Gauss-Kronrod rule,
  // each to 1e-13 |box| / (2 n_lenses), within the reported bound.
  auto s = analysis::testing::perfect_hcp<double>(6, 4, 4);
  const double a = s.a, l = s.l;
  const double phi = static_cast<double>(hcp_fraction(a, l));
  const double lens = analysis::lens_volume(a, a, l);
  const auto whole = analysis::packing_box(s.ps);
  analysis::VolumeFractionOptions opt;
  opt.subtract_lenses = true;
  const auto vf = analysis::volume_fraction(s.ps, whole, opt);
  const double expect = phi - 6.0 * 96 * lens / whole.volume();
  EXPECT_NEAR(vf.fraction, expect, vf.error_bound + 4 * u);
  EXPECT_GT(vf.lenses, 6u * 96u);  // lenses cut by the periodic faces count once per image piece
  EXPECT_NEAR(vf.lens_volume, 6.0 * 96 * lens, 1e-9 * 6 * 96 * lens);
  // A shifted box of whole cells: the same union fraction.
  const V3 cell{l, std::sqrt(3.0) * l, 2 * std::sqrt(2.0 / 3.0) * l};
  const auto box = make_box(0.123 * l, 0.123 * l + 2 * cell[0], -0.4 * l, -0.4 * l + cell[1], 0.31 * l, 0.31 * l + 2 * cell[2]);
  const auto v2 = analysis::volume_fraction(s.ps, box, opt);
  EXPECT_NEAR(v2.fraction, expect, 1e-9 * (phi - expect) + v2.error_bound);
}

TEST(VolumeFraction, TinyBoxesStayWithinOneOrTwoSpheres) {
  // Boxes of 1e-9 .. 1e-5 a anywhere in the HCP, many in the overlap lenses: never NaN; without the lens
  // correction the fraction is the number of covering spheres (<= 2 here) and exceeds 1 only inside a lens;
  // with it, never above 1.
  auto s = analysis::testing::perfect_hcp<double>(6, 4, 4);
  const double a = s.a, l = s.l;
  analysis::VolumeFractionOptions with_lens;
  with_lens.subtract_lenses = true;
  Rng rng{29};
  int in_lens = 0;
  for (int it = 0; it < 400; ++it) {
    V3 p;
    if (it % 2 == 0) {  // near a contact point of sphere 0 with a random neighbour
      const V3 c0 = s.ps.position[0];
      const V3 c1 = s.ps.position[1 + static_cast<std::size_t>(rng() * 5)];
      V3 d = core::minimum_image(s.ps, c1 - c0);
      if (math::dot(d, d) > 1.01 * l * l) d = V3{l, 0, 0};
      p = c0 + 0.5 * d + V3{(rng() - 0.5) * 2e-3 * a, (rng() - 0.5) * 2e-3 * a, (rng() - 0.5) * 2e-3 * a};
    } else {
      p = s.ps.box_low + V3{rng() * s.ps.box_length[0], rng() * s.ps.box_length[1], rng() * s.ps.box_length[2]};
    }
    const double w = a * std::pow(10.0, -5 - 4 * rng());
    const auto box = make_box(p[0], p[0] + w, p[1], p[1] + w, p[2], p[2] + w);
    const auto v = analysis::volume_fraction(s.ps, box);
    const auto vl = analysis::volume_fraction(s.ps, box, with_lens);
    ASSERT_TRUE(std::isfinite(v.fraction) && std::isfinite(vl.fraction));
    ASSERT_GE(vl.fraction, 0.0);
    ASSERT_LE(vl.fraction, 1.0);
    ASSERT_LE(v.fraction, 2.0 + 1e-12);
    int covering = 0;  // spheres (images) containing the box center
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      const V3 d = core::minimum_image(s.ps, p + V3{w / 2, w / 2, w / 2} - s.ps.position[i]);
      covering += math::dot(d, d) < a * a ? 1 : 0;
    }
    if (v.fraction > 1 + 1e-9) {
      EXPECT_EQ(covering, 2) << "fraction above 1 outside a lens";
      ++in_lens;
    }
    if (covering == 2 && v.fraction > 2 - 1e-9) {
      EXPECT_NEAR(vl.fraction, 1.0, 1e-12);
    }
  }
  EXPECT_GT(in_lens, 10);
}

TEST(VolumeFraction, RejectsBadBoxesAndOptions) {
  auto s = analysis::testing::perfect_hcp<double>(6, 4, 4);
  auto message = [&](const AlignedBox<double>& b, analysis::VolumeFractionOptions o = {}) {
    try {
      analysis::volume_fraction(s.ps, b, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(make_box(0, 1, 0, 0, 0, 1)).find("width along y = 0"), std::string::npos);
  EXPECT_NE(message(make_box(0, 1, 2, 1, 0, 1)).find("low y"), std::string::npos);
  analysis::VolumeFractionOptions bad;
  bad.rel_tol = 0;
  EXPECT_NE(message(make_box(0, 1, 0, 1, 0, 1), bad).find("rel_tol"), std::string::npos);
  core::PointSet<double> open;
  open.position.push_back({0, 0, 0});
  open.radius.push_back(1);
  EXPECT_THROW(analysis::packing_box(open), std::invalid_argument);
  EXPECT_THROW(analysis::parse_shift_direction("sideways"), std::invalid_argument);
}

// ---- sub-cells and the moving average ---------------------------------------------------------------------

TEST(SubCells, CenterCellOfEveryDivision) {
  const auto whole = make_box(0.0, 3.0, -1.0, 5.0, 2.0, 4.4);
  // d = 0: the box itself; d = 2: the middle of 3 x 3 x 3; even cell counts: centered or the upper grid cell.
  const auto c0 = analysis::center_cell(whole, 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c0.low[k], whole.low[k]);
    EXPECT_EQ(c0.high[k], whole.high[k]);
  }
  for (int d = 0; d <= 8; ++d) {
    const int m = d + 1;
    const auto c = analysis::center_cell(whole, d);
    const auto up = analysis::center_cell(whole, d, analysis::EvenCenter::upper);
    for (int k = 0; k < 3; ++k) {
      const double L = whole.width(k), tol = 4 * u * std::abs(whole.high[k]);
      EXPECT_NEAR(c.width(k), L / m, tol);
      EXPECT_NEAR(c.low[k] + c.high[k], whole.low[k] + whole.high[k], 2 * tol);  // centered
      if (m % 2 == 1) {
        EXPECT_NEAR(c.low[k], whole.low[k] + L * (m - 1) / 2 / m, tol);  // the middle grid cell
        EXPECT_EQ(up.low[k], c.low[k]);
      } else {
        EXPECT_NEAR(up.low[k], whole.low[k] + L / 2, tol);  // the grid cell just above the center
        EXPECT_NEAR(up.width(k), L / m, tol);
      }
    }
  }
  EXPECT_THROW(analysis::center_cell(whole, -1), std::invalid_argument);
}

TEST(SubCells, PeriodicHcpCenterCellsOfWholeCellsAreExact) {
  // 6 x 6 rows x 6 layers: the box is 6 l x 3 sqrt3 l x 6 sqrt(2/3) l, its third 2 l x sqrt3 l x 2 sqrt(2/3) l is
  // a whole number of orthorhombic cells, so the center of 3 x 3 x 3 and every moving-average sample (a third
  // of the box at any offset) in each direction give the lattice fraction.
  auto s = analysis::testing::perfect_hcp<double>(6, 6, 6);
  const double phi = static_cast<double>(hcp_fraction(s.a, s.l));
  const auto whole = analysis::packing_box(s.ps);
  const auto c2 = analysis::volume_fraction(s.ps, analysis::center_cell(whole, 2));
  EXPECT_NEAR(c2.fraction, phi, c2.error_bound + 8 * u);
  EXPECT_NEAR(c2.spheres, 216.0 / 27, 1e-11);
  for (auto dir :
       {analysis::ShiftDirection::x, analysis::ShiftDirection::y, analysis::ShiftDirection::z, analysis::ShiftDirection::diagonal}) {
    analysis::MovingAverageOptions opt;
    opt.direction = dir;
    const auto ma = analysis::moving_average(s.ps, opt);
    ASSERT_EQ(ma.samples.size(), 11u);
    for (const auto& smp : ma.samples) EXPECT_NEAR(smp.fraction, phi, smp.error_bound + 8 * u) << analysis::shift_direction_name(dir);
    EXPECT_NEAR(ma.average, phi, ma.error_bound + 8 * u);
  }
}

TEST(SubCells, MovingAverageCellsFollowFig25) {
  const auto whole = make_box(0.0, 3.0, -1.0, 5.0, 2.0, 4.4);
  analysis::MovingAverageOptions opt;  // diagonal, K = 11, 3 x 3 x 3
  const auto first = analysis::moving_average_cell(whole, opt, 0);
  const auto last = analysis::moving_average_cell(whole, opt, 10);
  const auto mid = analysis::moving_average_cell(whole, opt, 5);
  const auto center = analysis::center_cell(whole, 2);
  for (int k = 0; k < 3; ++k) {
    const double L = whole.width(k), tol = 4 * u * std::abs(whole.high[k]);
    EXPECT_NEAR(first.low[k], whole.low[k], tol);  // bottom-left-front grid cell
    EXPECT_NEAR(first.high[k], whole.low[k] + L / 3, tol);
    EXPECT_NEAR(last.high[k], whole.high[k], tol);  // top-right-back grid cell
    EXPECT_NEAR(mid.low[k], center.low[k], tol);    // the middle sample is the center cell
    EXPECT_NEAR(mid.high[k], center.high[k], tol);
    for (int smp = 1; smp < 11; ++smp)  // ten equal steps of 2L/30
      EXPECT_NEAR(analysis::moving_average_cell(whole, opt, smp).low[k] - analysis::moving_average_cell(whole, opt, smp - 1).low[k], L / 15,
                  tol);
  }
  opt.direction = analysis::ShiftDirection::y;
  const auto y0 = analysis::moving_average_cell(whole, opt, 0);
  EXPECT_NEAR(y0.low[0], center.low[0], 1e-15);  // x and z stay at the center cell
  EXPECT_NEAR(y0.low[2], center.low[2], 1e-15);
  EXPECT_NEAR(y0.low[1], whole.low[1], 1e-15);
  // An explicit reach of 1 cell edge is the same path as the default for 3 x 3 x 3; 0.5 stops half-way.
  opt.direction = analysis::ShiftDirection::diagonal;
  opt.reach = 1.0;
  const auto first1 = analysis::moving_average_cell(whole, opt, 0);
  opt.reach = 0.5;
  const auto first_half = analysis::moving_average_cell(whole, opt, 0);
  for (int k = 0; k < 3; ++k) {
    const double L = whole.width(k), tol = 4 * u * std::abs(whole.high[k]);
    EXPECT_NEAR(first1.low[k], first.low[k], tol);
    EXPECT_NEAR(first_half.low[k], whole.low[k] + L / 6, tol);
  }
  opt.samples = 0;
  EXPECT_THROW(analysis::moving_average_cell(whole, opt, 0), std::invalid_argument);
}

// The thesis' wall HCP (n, p, q) of Table 15's material, as a point set (walls = the box).
core::PointSet<double> wall_hcp(int n, int p, int q) {
  dem::SystemSpec spec;
  spec.packing = packing::hcp_walls(n, p, q);
  spec.radius = 1.07e-3;
  spec.overlap = 1e-6;
  dem::Engine<double> e(spec);
  core::PointSet<double> ps;
  for (std::size_t i = 0; i < e.size(); ++i) {
    ps.position.push_back(e.position(i));
    ps.radius.push_back(e.radius());
  }
  ps.boundary = core::Boundary::walls;
  const auto lo = e.box_low(), hi = e.box_high();
  ps.box_low = {lo[0], lo[1], lo[2]};
  ps.box_length = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  return ps;
}

TEST(SubCells, WallHcpInteriorSamplesObeyTheLatticeBound) {
  // Table 7's packing (n = p = q = 12, 6, 6: 1584 spheres). Away from the walls it is the perfect lattice, so a
  // moving-average cell whose spheres are all lattice spheres obeys the bound of the convergence test
  // (1 - prod(n_k P_k / s_k)); the end samples touch the walls and are not bounded by it.
  const auto ps = wall_hcp(12, 6, 6);
  ASSERT_EQ(ps.size(), 1584u);
  const double a = ps.radius[0], l = 2 * a - 1e-6;
  const double phi = static_cast<double>(hcp_fraction(a, l));
  const V3 cell{l, std::sqrt(3.0) * l, 2 * std::sqrt(2.0 / 3.0) * l};
  const auto whole = analysis::packing_box(ps);
  for (auto dir : {analysis::ShiftDirection::x, analysis::ShiftDirection::diagonal}) {
    analysis::MovingAverageOptions opt;
    opt.direction = dir;
    const auto ma = analysis::moving_average(ps, opt);
    for (int smp = 2; smp <= 8; ++smp) {
      const auto& v = ma.samples[static_cast<std::size_t>(smp)];
      double inner = 1;
      for (int k = 0; k < 3; ++k) inner *= std::floor(v.box.width(k) / cell[k]) * cell[k] / v.box.width(k);
      EXPECT_LE(std::abs(v.fraction - phi), 1 - inner + 3e-6) << analysis::shift_direction_name(dir) << " sample " << smp;
    }
  }
  // Division 0 is the box between the walls; the spheres next to a wall poke through it by a cap (height
  // a - distance to the wall), which the box excludes: N(div 0) = sum_i (1 - sum_walls cap / (4/3 pi a^3)).
  // (Caps beyond two walls never overlap: a sphere touching two walls has its center sqrt2 (a - delta) > a from
  // the edge.) Tolerance: the certified solid volume, rel_tol |box| / 2 = 2.4e-10 sphere volumes.
  const auto d0 = analysis::volume_fraction(ps, whole);
  double expect = 0;
  const double ball = 4.0 / 3.0 * pi * a * a * a;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    double part = 1;
    for (int k = 0; k < 3; ++k)
      for (double dist : {ps.position[i][k] - whole.low[k], whole.high[k] - ps.position[i][k]})
        if (dist < a) part -= pi * (a - dist) * (a - dist) * (3 * a - (a - dist)) / 3 / ball;
    expect += part;
  }
  EXPECT_NEAR(d0.spheres, expect, 1e-9);
  EXPECT_LT(expect, 1584.0 - 1e-4);  // the walls do cut caps
  std::printf("wall HCP 12x6x6: N(div 0) = %.12g, fraction between the walls %.6f\n", d0.spheres, d0.fraction);
}

}  // namespace
