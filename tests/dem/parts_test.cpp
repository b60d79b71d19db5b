// The engine's parts with interfaces of their own: the stability limit (lib/dem/stability.hpp) against the
// analytic 2/omega of a two-sphere system, the eq. 119 loads (boundaries.hpp), the energy blow-up check, and
// the contact law as the engine's template parameter: a Hertzian law run through the same loops.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/engine_impl.hpp"
#include "lib/dem/stability.hpp"
#include "lib/packing/packing.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/physics/stress.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;
namespace gp = grainproof::packing;

namespace {

// Two spheres on sites 0 and 1 of a cubic frame, l = 2a - delta: one contact of overlap delta.
dem::SystemSpec two_spheres(double overlap) {
  dem::SystemSpec s;
  s.packing = gp::open_packing(gp::cubic_frame(), {{0, 0, 0}, {1, 0, 0}});
  s.radius = 1e-3;
  s.overlap = overlap;
  s.material = {2000.0, 1e5, 0.0, 0.0};
  return s;
}

double sphere_mass(const dem::SystemSpec& s) { return s.material.density * 4.0 / 3.0 * std::acos(-1.0) * std::pow(s.radius, 3); }

}  // namespace

TEST(DemParts, StabilityLimitOfTwoSpheresIsTwoOverTheirModeFrequency) {
  // Two masses m on one spring k: the only non-zero mode is the breathing one, omega^2 = 2k/m = k/m12. The
  // stiffness matrix has rank one, so the power iteration is exact after one step: round-off only (1e-12).
  const auto s = two_spheres(1e-6);
  const double omega = std::sqrt(2 * s.material.stiffness / sphere_mass(s));
  const dem::Engine<double> e(s);
  ASSERT_EQ(e.contact_count(), 1u);
  EXPECT_NEAR(e.highest_mode_frequency() / omega, 1.0, 1e-12);
  EXPECT_NEAR(dem::Engine<double>::stability_limit(s) * omega / 2, 1.0, 1e-12);
  // Apart (no contact), the limit is that of a contact that forms later: the same omega0 = sqrt(k/m12).
  auto apart = two_spheres(0.0);
  apart.initial_displacement = {{-1e-5, 0, 0}, {1e-5, 0, 0}};
  EXPECT_EQ(dem::Engine<double>(apart).contact_count(), 0u);
  EXPECT_NEAR(dem::Engine<double>::stability_limit(apart) * omega / 2, 1.0, 1e-15);
}

TEST(DemParts, StabilityLimitTakesTheHigherOfNetworkAndSingleContact) {
  const auto low = dem::stability_limit(1e5, 2e-5, 10.0);  // network slower than one contact: omega0 wins
  EXPECT_DOUBLE_EQ(low.omega0, std::sqrt(1e5 / 1e-5));
  EXPECT_DOUBLE_EQ(low.omega_max, low.omega0);
  EXPECT_DOUBLE_EQ(low.dt_max, 2 / low.omega0);
  const auto high = dem::stability_limit(1e5, 2e-5, 2 * low.omega0);  // an HCP crystal: twice omega0
  EXPECT_DOUBLE_EQ(high.dt_max, 1 / low.omega0);
  try {
    dem::check_time_step(1.01 / low.omega0, 1.01 / low.omega0, high);
    FAIL() << "dt above the limit must be refused";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("run.dt = "), std::string::npos) << err.what();
  }
  EXPECT_NO_THROW(dem::check_time_step(0.99 / low.omega0, 0.99 / low.omega0, high));
}

TEST(DemParts, EnergyGuardStopsAboveTheBoundAndOnNonFinite) {
  const dem::EnergyGuard g{1.0};
  EXPECT_TRUE(g.plausible(1.0));
  EXPECT_FALSE(g.plausible(1.0 + 1e-15));
  EXPECT_NO_THROW(g.check(7, 1e-3, 0.5));
  EXPECT_THROW(g.check(7, 1e-3, 2.0), std::runtime_error);
  EXPECT_THROW(g.check(7, 1e-3, std::nan("")), std::runtime_error);
  try {
    g.check(7, 1e-3, 2.0);
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("energy blow-up at step 7, t = 0.001 s"), std::string::npos) << err.what();
  }
}

TEST(DemParts, LoadFollowsEq119) {
  // s(t) = A sin^2(pi (t - start) / period) for t - start in [0, period/2], A afterwards; v = ds/dt.
  const dem::Load ld{0, +1, 2e-5, 0.1, 0.01};
  const double pi = std::acos(-1.0);
  EXPECT_EQ(dem::load_displacement(ld, 0.005), 0.0);
  EXPECT_NEAR(dem::load_displacement(ld, 0.01 + 0.025), 1e-5, 1e-20);  // quarter period: A/2
  EXPECT_EQ(dem::load_displacement(ld, 0.01 + 0.05), 2e-5);            // half period: A, and stays
  EXPECT_EQ(dem::load_displacement(ld, 1.0), 2e-5);
  EXPECT_NEAR(dem::load_velocity(ld, 0.01 + 0.025), 2e-5 / 2 * (2 * pi / 0.1), 1e-18);  // the peak A omega / 2
  EXPECT_EQ(dem::load_velocity(ld, 1.0), 0.0);
}

// The engine's formulas come from lib/physics, evaluated in the order the engine always used (bit-identical runs):
// the mass is rho 4/3 pi a^3 to within the rounding of its 6 operations, and a contact's eq. 11 term is exactly
// math::outer(n, n) * (|l| f), also in MPFR (whose expression templates could otherwise fuse it into an fma).
TEST(DemParts, PhysicsFormulasKeepTheEngineRoundings) {
  const double rho = 2000.0, a = 1.07e-3;
  EXPECT_NEAR(grainproof::physics::sphere_mass(rho, a) / (rho * grainproof::physics::sphere_volume(a)), 1.0, 8 * 1.1e-16);
  const grainproof::math::Vec3<math::mpfr50> n{math::mpfr50(0.6), math::mpfr50(0.0), math::mpfr50(0.8)};
  const math::mpfr50 len("2.139e-3"), f("0.1234567");
  grainproof::math::Mat3<math::mpfr50> sum, expected;
  grainproof::physics::add_normal_contact_stress(sum, len, n, f);
  expected -= grainproof::math::outer(n, n) * math::mpfr50(len * f);
  EXPECT_TRUE(sum == expected);
}

namespace dem_parts_test {  // named (not anonymous): the explicit instantiation below needs external linkage

// A law that is not the engine's default: Hertzian normal force f = K delta^{3/2} (no damping), as a second
// stateless evaluator for the same loops. Material.stiffness is read as K (N/m^{3/2}).
struct Hertz {
  double K;
  double delta_ref;  // overlap at which linear_stiffness is taken (the collision's largest)
  static Hertz from_material(const dem::Material& m) { return {m.stiffness, 1e-6}; }
  bool velocity_dependent() const { return false; }
  double force(double overlap, double) const { return elastic_force(overlap); }
  double elastic_force(double overlap) const { return K * overlap * std::sqrt(overlap); }
  double energy(double overlap) const { return 0.4 * K * overlap * overlap * std::sqrt(overlap); }
  double linear_stiffness() const { return 1.5 * K * std::sqrt(delta_ref); }
  double contact_time(double) const { throw std::logic_error("the test sets dt"); }
};

}  // namespace dem_parts_test

using dem_parts_test::Hertz;
template class grainproof::dem::Engine<double, Hertz>;

TEST(DemParts, HertzianLawRunsThroughTheSameLoopsAndMatchesItsContactTime) {
  // Head-on collision at v0: m12 delta'' = -K delta^{3/2} ends after t_c = 2 (delta_max / v0) I with
  // delta_max = (5 m12 v0^2 / (4 K))^{2/5} and I = int_0^1 (1 - x^{5/2})^{-1/2} dx = (2/5) B(2/5, 1/2).
  auto s = two_spheres(0.0);
  s.material.stiffness = 1e9;  // K, N/m^{3/2}
  const double v0 = 0.1, m12 = sphere_mass(s) / 2;
  s.initial_velocity = {{v0 / 2, 0, 0}, {-v0 / 2, 0, 0}};
  const double dmax = std::pow(5 * m12 * v0 * v0 / (4 * s.material.stiffness), 0.4);
  const double I = 0.4 * std::exp(std::lgamma(0.4) + std::lgamma(0.5) - std::lgamma(0.9));
  const double tc = 2 * dmax / v0 * I;
  s.dt = tc / 2000;
  dem::Engine<double, Hertz> e(s);
  const double E0 = e.kinetic_energy();
  double peak = 0, prev = 0, t_end = 0;
  for (int n = 0; n < 4000; ++n) {
    e.step();
    const double overlap = e.displacement(0)[0] - e.displacement(1)[0];
    if (overlap < 0 && prev >= 0 && n > 0) {  // linear interpolation of the zero crossing
      t_end = e.time() - e.dt() * (-overlap) / (prev - overlap);
      break;
    }
    peak = std::max(peak, overlap);
    prev = overlap;
  }
  // 2000 steps a contact: the second-order scheme errs by ~(omega dt)^2 ~ 1e-6, the crossing's interpolation
  // by dt^2 delta''/delta' ~ 1e-7 relative; 1e-5 leaves room for the crossing's half-step bookkeeping.
  EXPECT_NEAR(t_end / tc, 1.0, 1e-5);
  EXPECT_NEAR(peak / dmax, 1.0, 1e-5);
  EXPECT_NEAR(e.kinetic_energy() / E0, 1.0, 1e-5);  // elastic: all energy back after contact
}
