// The velocity Verlet stability limit of a scene: dt < 2/omega_max of its contact network.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/dem/engine.hpp"
#include "lib/packing/cubic.hpp"
#include "tests/fixtures/dem.hpp"

using namespace grainproof;

namespace {
double omega0(const dem::SystemSpec& s) {  // one sphere-sphere contact, m12 = m/2
  const double m = s.material.density * 4.0 / 3.0 * std::acos(-1.0) * std::pow(s.radius, 3);
  return std::sqrt(s.material.stiffness / (m / 2));
}
}  // namespace

TEST(DemStability, HighestModeOfThePeriodicHcpIsTwiceTheSingleContactFrequency) {
  // The nearest-neighbour HCP/FCC band ends at omega_max^2 = 8 k/m = 4 omega0^2 at the zone boundary, which a
  // periodic box of even row and layer counts contains. Power iteration converges to 1e-7 relative in lambda.
  const auto spec = grainproof::testing::table15_spec(packing::hcp_periodic(4, 2, 2));
  const dem::Engine<double> e(spec);
  EXPECT_NEAR(e.highest_mode_frequency() / omega0(spec), 2.0, 1e-3);
  EXPECT_NEAR(dem::Engine<double>::stability_limit(spec) * omega0(spec), 1.0, 1e-3);
}

TEST(DemStability, ExplicitStepsAroundTheLimitRunOrAreRefused) {
  auto spec = grainproof::testing::table15_spec(packing::hcp_periodic(4, 2, 2));
  spec.material.dashpot = 0.0;
  const double limit = dem::Engine<double>::stability_limit(spec);
  spec.dt = 1.1 * limit;
  try {
    dem::Engine<double> refused(spec);
    FAIL() << "dt = 1.1 x the limit must be refused";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("2/omega_max"), std::string::npos) << err.what();
  }
  spec.dt = 0.9 * limit;
  spec.initial_velocity = grainproof::testing::random_vectors(spec.packing.size(), 1e-9, 3);
  dem::Engine<double> e(spec);
  const double e0 = e.kinetic_energy() + e.potential_energy();
  e.advance(4000);
  // bounded: velocity Verlet's shadow energy at omega dt = 1.8 differs from E by a bounded factor, never grows
  EXPECT_LT(std::abs(e.kinetic_energy() + e.potential_energy() - e0) / e0, 1e-6);
}
