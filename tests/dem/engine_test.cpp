// The DEM engine in double against exact HCP theory: the static periodic crystal (thesis Figs. 31-32,
// eq. 114), its contact normals (eqs. 66/67), its stress (eq. 11), and energy conservation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lib/dem/engine.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/dem.hpp"
#include "theory/hcp/lattice.hpp"

namespace dem = grainproof::dem;
namespace gp = grainproof::packing;
namespace th = grainproof::theory;
using grainproof::testing::table15_spec;

namespace {
constexpr double eps = 2.220446049250313e-16;
}

// Figs. 31-32: a periodic HCP of 216 spheres (n = 6, p = 3, q = 3; the caption's q = 6 would give 432),
// at rest, with the Table 15 dashpot. Kinetic energy stays at round-off and the potential energy density
// is eq. 114, 3 sqrt2 k delta^2 / l^3, at every sampled time.
TEST(DemEngine, StaticPeriodicHcpKeepsEq114AndStaysAtRest) {
  auto spec = table15_spec(gp::hcp_periodic(6, 3, 3));
  dem::Engine<double> e(spec);
  ASSERT_EQ(e.size(), 216u);
  const double a = spec.radius, d = spec.overlap, k = spec.material.stiffness, l = 2 * a - d;
  const double u114 = 3 * std::sqrt(2.0) * k * d * d / (l * l * l);
  // The box of eqs. 127-129 in physical units: its volume is N l^3 / sqrt2 (eq. 113 per two spheres).
  EXPECT_NEAR(e.volume(), 216 * l * l * l / std::sqrt(2.0), 1e-15 * e.volume());  // a few roundings of l^3
  EXPECT_EQ(e.contact_count(), 6u * 216u);                                        // 12 contacts a sphere, each counted once
  for (int block = 0; block < 10; ++block) {
    e.advance(200);
    const double u = e.potential_energy() / e.volume();
    // 1e-12 relative (the bound for double): the overlap is exact to a few eps (engine.hpp), the
    // sum is compensated, the volume has a few roundings.
    EXPECT_NEAR(u, u114, 1e-12 * u114) << "t = " << e.time();
    // Round-off bound: each force is a sum of 12 terms k delta, so |F| <= 24 eps k delta per component;
    // starting at rest, |v| <= 24 eps k delta t / m, and E_kin <= 3 N m v^2 / 2.
    const double vmax = 24 * eps * k * d * e.time() / e.mass();
    EXPECT_LE(e.kinetic_energy(), 1.5 * 216 * e.mass() * vmax * vmax) << "t = " << e.time();
  }
  EXPECT_EQ(e.stats().rebuilds, 1);  // a static crystal is never searched for contacts again
}

// The contact network in double: every normal of sphere 445 (A) and 545 (B) of the 1000 packing is the
// exact one of eq. 66/67 to 1e-15 (Tables 11/12 print them to 12 digits).
TEST(DemEngine, ContactNormalsOfSpheres445And545MatchEqs66And67) {
  dem::Engine<double> e(table15_spec(gp::hcp_periodic(10, 5, 5)));
  for (std::size_t sphere : {445u, 545u}) {
    const auto ex = th::thesis_spheres(sphere == 445 ? th::Layer::A : th::Layer::B);
    std::set<int> matched;
    int found = 0;
    for (const auto& c : e.contacts()) {
      if (c.j < 0 || (c.i != sphere - 1 && static_cast<std::size_t>(c.j) != sphere - 1)) continue;
      ++found;
      const double sign = c.i == sphere - 1 ? 1.0 : -1.0;  // normal from the sphere to its neighbour
      bool ok = false;
      for (int m = 2; m <= 13; ++m) {
        double err = 0;
        for (std::size_t k = 0; k < 3; ++k)
          err = std::max(err, std::abs(sign * c.normal[k] - ex[static_cast<std::size_t>(m)][k].to_double()));
        if (err <= 1e-15) {  // eps-level: n = s/|b| with s exact to 1 ulp and |b| to 1 ulp
          ok = true;
          matched.insert(m);
        }
      }
      EXPECT_TRUE(ok) << "sphere " << sphere << " contact " << c.i + 1 << "-" << c.j + 1;
    }
    EXPECT_EQ(found, 12);
    EXPECT_EQ(matched.size(), 12u);
  }
}

// Eq. 11 on the static crystal: sigma = -(1/V) sum k delta l n n; with the HCP fabric sum n n = 4 I
// over a sphere's 12 normals and V = N l^3 / sqrt2: sigma = -2 sqrt2 k delta / l^2 I (tension positive).
TEST(DemEngine, StaticPeriodicStressIsIsotropicEq11) {
  auto spec = table15_spec(gp::hcp_periodic(4, 2, 2));
  dem::Engine<double> e(spec);
  const double a = spec.radius, d = spec.overlap, k = spec.material.stiffness, l = 2 * a - d;
  const double p = 2 * std::sqrt(2.0) * k * d / (l * l);
  const auto s = e.stress();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(s(i, j), i == j ? -p : 0.0, 1e-13 * p) << i << j;  // sums of 384 terms of size p/64
}

// Undamped periodic HCP with a small random velocity (displacements ~1e-2 delta: contacts never open, the
// system is harmonic). Velocity Verlet conserves a shadow energy: |E(t) - E(0)| stays bounded (no drift
// over 1e5 steps) and scales as dt^2.
TEST(DemEngine, UndampedEnergyErrorIsBoundedAndSecondOrder) {
  auto spec = table15_spec(gp::hcp_periodic(3, 2, 2));
  spec.material.dashpot = 0.0;
  spec.initial_velocity = grainproof::testing::random_vectors(48, 1.5e-3, 7);
  const double dt0 = dem::Engine<double>::contact_time(spec) / 50;
  double err[2];
  for (int r = 0; r < 2; ++r) {
    spec.dt = dt0 / (r + 1);
    dem::Engine<double> e(spec);
    const double E0 = e.kinetic_energy() + e.potential_energy();
    double max_err = 0, first_half = 0, second_half = 0;
    const int blocks = 1000, steps = 100;  // 1e5 steps
    for (int b = 0; b < blocks; ++b) {
      e.advance(steps);
      const double de = std::abs(e.kinetic_energy() + e.potential_energy() - E0);
      max_err = std::max(max_err, de);
      (b < blocks / 2 ? first_half : second_half) = std::max(b < blocks / 2 ? first_half : second_half, de);
    }
    err[r] = max_err / E0;
    // No drift: the second half of the run has no larger error than the first, within 50 %
    // (the bound oscillates; a drift would grow linearly and double it).
    EXPECT_LT(second_half, 1.5 * first_half) << "dt = " << spec.dt;
    EXPECT_GT(max_err, 0.0);
  }
  const double order = std::log2(err[0] / err[1]);
  EXPECT_NEAR(order, 2.0, 0.15) << "relative energy errors " << err[0] << " and " << err[1];
  EXPECT_LT(err[0], 1e-2);  // (omega dt)^2 / 8 with omega dt ~ 2 pi/50 * sqrt(2): a few 1e-3
}
