// What each precision achieves (engine.hpp): the overlap of a lattice contact is computed from the exact
// site distance, so delta/a = 1e-12 survives in double; the static periodic energy density is eq. 114
// to 1e-12 in double and 1e-25 in quad.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/dem.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;
namespace gp = grainproof::packing;
using grainproof::testing::table15_spec;

namespace {

template <class T>
T rel(const T& a, const T& b) {
  using std::abs;
  return abs(a - b) / abs(b);
}

template <class T>
T eq114(const dem::SystemSpec& s) {
  using std::sqrt;
  const T a(s.radius), d(s.overlap), k(s.material.stiffness), l = T(2) * a - d;
  return T(3) * sqrt(T(2)) * k * d * d / (l * l * l);
}

}  // namespace

TEST(DemPrecision, StaticEnergyDensityIsEq114In1e25InQuadAnd1e45InMpfr50) {
  auto spec = table15_spec(gp::hcp_periodic(3, 2, 2));
  {
    dem::Engine<math::quad> e(spec);
    e.advance(100);
    // quad eps 1.9e-34: compensated sum of 288 terms, the volume and eq. 114 a few roundings each.
    EXPECT_LT(rel(e.potential_energy() / e.volume(), eq114<math::quad>(spec)), math::quad(1e-25));
    EXPECT_LT(rel(e.potential_energy() / e.volume(), eq114<math::quad>(spec)), math::quad(1e-31));  // what it achieves
  }
  {
    dem::Engine<math::mpfr50> e(spec);
    e.advance(10);
    EXPECT_LT(rel(math::mpfr50(e.potential_energy() / e.volume()), eq114<math::mpfr50>(spec)), math::mpfr50(1e-45));
  }
}

// a = 1e-3 m, delta/a = 1e-12: every overlap of the crystal is delta to a few eps in double.
TEST(DemPrecision, OverlapOf1em12RadiusSurvivesInDouble) {
  auto spec = table15_spec(gp::hcp_periodic(3, 2, 2));
  spec.radius = 1e-3;
  spec.overlap = 1e-15;
  dem::Engine<double> e(spec);
  const double eps = 2.220446049250313e-16;
  double worst = 0, naive_worst = 0;
  for (const auto& c : e.contacts()) {
    worst = std::max(worst, std::abs(c.overlap - spec.overlap) / spec.overlap);
    // The same overlap from absolute positions in double, 2a - |x_j - x_i|: cancellation of 1e-12.
    const auto xi = e.position(c.i), xj = e.position(static_cast<std::size_t>(c.j));
    double r2 = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      double dk = xj[k] - xi[k];
      const double L = e.box_high()[k];
      dk -= std::nearbyint(dk / L) * L;
      r2 += dk * dk;
    }
    naive_worst = std::max(naive_worst, std::abs(2 * spec.radius - std::sqrt(r2) - spec.overlap) / spec.overlap);
  }
  EXPECT_LE(worst, 4 * eps);     // c0 = delta (4a - delta) and one division: 3 roundings
  EXPECT_GT(naive_worst, 1e-4);  // absolute positions lose ~eps l / delta = 4.4e-4 (measured 8e-4)
  EXPECT_NEAR(e.potential_energy() / e.volume(), eq114<double>(spec), 1e-12 * eq114<double>(spec));
}

// Displaced spheres: the double overlap against quad for the same state. The absolute error is about
// eps |dd| l / a (engine.hpp); with |dd| ~ 1e-3 delta the relative error stays within ~10 eps.
TEST(DemPrecision, DisplacedOverlapErrorIsEpsTimesDisplacementOverOverlap) {
  auto spec = table15_spec(gp::hcp_periodic(3, 2, 2));
  spec.radius = 1e-3;
  spec.overlap = 1e-12;
  for (double frac : {1e-3, 1e-1}) {
    spec.initial_displacement = grainproof::testing::random_vectors(48, frac * spec.overlap, 11);
    dem::Engine<double> ed(spec);
    dem::Engine<math::quad> eq(spec);
    const auto cd = ed.contacts();
    const auto cq = eq.contacts();
    ASSERT_EQ(cd.size(), cq.size());
    double worst = 0;
    for (std::size_t c = 0; c < cd.size(); ++c) {
      ASSERT_EQ(cd[c].i, cq[c].i);
      worst = std::max(worst, std::abs(cd[c].overlap - math::to_double(cq[c].overlap)) / math::to_double(cq[c].overlap));
    }
    const double eps = 2.220446049250313e-16;
    // bound: eps (1 + 2 |dd| l / (a delta)) with |dd| <= 2 sqrt3 frac delta and l ~ 2a, times 4 roundings
    EXPECT_LE(worst, 4 * eps * (1 + 2 * 2 * std::sqrt(3.0) * frac * 2)) << "frac " << frac;
    RecordProperty("worst_relative_overlap_error_frac_" + std::to_string(frac), std::to_string(worst));
  }
}
