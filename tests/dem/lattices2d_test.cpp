// The 2D lattices hex2d and square2d (lib/packing/lattice2d.hpp) in the engine: with the 3D lattices' exact site
// representation every overlap is delta to a few ulp even at delta = 1e-12 a, so the static energy is
// k/2 delta^2 per contact times the contact count; z stays 0; the 2D stress and area.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lib/dem/engine.hpp"
#include "lib/packing/lattice2d.hpp"

namespace dem = grainproof::dem;
namespace gp = grainproof::packing;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

dem::SystemSpec spec2d(gp::Packing pk, double overlap) {
  dem::SystemSpec s;
  s.dimension = 2;
  s.packing = std::move(pk);
  s.radius = 1e-3;
  s.overlap = overlap;
  s.material = {2000.0, 1e5, 0.0, 0.0};
  return s;
}

// Every contact's overlap is delta within 4 ulp (as the 3D lattices: engine.hpp), the count is the lattice's,
// the energy k/2 delta^2 per contact (the compensated sum: a few eps relative).
void expect_static_lattice(const dem::Engine<double>& e, std::size_t contacts, double delta, double a) {
  EXPECT_EQ(e.contact_count(), contacts);
  for (const auto& c : e.contacts()) {
    EXPECT_LE(std::abs(c.overlap - delta), 4 * eps * delta) << "contact " << c.i << " " << c.j;
    EXPECT_EQ(c.normal[2], 0.0);
  }
  const double k = e.spec().material.stiffness;
  EXPECT_NEAR(e.potential_energy(), double(contacts) * k * delta * delta / 2, 8 * eps * double(contacts) * k * delta * delta / 2);
  (void)a;
}

}  // namespace

// hex2d periodic: 6 contacts a disk, 3N in all; the box n l by p sqrt3/2 l; the stress of eq. 11 in 2D is
// isotropic, sigma_xx = sigma_yy = -(1/A) 3N l k delta / 2 (each contact l F n n, sum of n n over the 3 directions
// = 3/2 I), z row and column 0.
TEST(DemLattices2d, Hex2dPeriodicStaticEnergyAndStress) {
  for (double rel : {1e-12, 1e-3}) {
    const double a = 1e-3, delta = rel * a, l = 2 * a - delta;
    dem::Engine<double> e(spec2d(gp::hex2d_periodic(5, 4), delta));
    ASSERT_EQ(e.size(), 20u);
    expect_static_lattice(e, 60, delta, a);
    const double A = 5 * l * 4 * std::sqrt(3.0) / 2 * l;
    EXPECT_NEAR(e.volume(), A, 4 * eps * A);
    const auto sig = e.stress();
    const double sxx = -3.0 * 20 * l * 1e5 * delta / 2 / A;
    EXPECT_NEAR(sig(0, 0), sxx, 1e-13 * std::abs(sxx));
    EXPECT_NEAR(sig(1, 1), sxx, 1e-13 * std::abs(sxx));
    EXPECT_NEAR(sig(0, 1), 0.0, 1e-13 * std::abs(sxx));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(sig(2, k), 0.0);
      EXPECT_EQ(sig(k, 2), 0.0);
    }
    e.advance(200);
    for (std::size_t i = 0; i < e.size(); ++i) ASSERT_EQ(e.position(i)[2], 0.0);
    EXPECT_EQ(e.box_high()[2], 0.0);
  }
}

// hex2d between walls, n = 4, p = 4: (n - 1) p in-row pairs, (2n - 1)(p - 1) between rows; wall contacts: x- the
// first disks of the 2 even rows, x+ the last of the 2 odd rows, y- and y+ a full row each. Every one overlaps by delta.
TEST(DemLattices2d, Hex2dWallsStaticEnergy) {
  const double a = 1e-3, delta = 1e-12 * a;
  dem::Engine<double> e(spec2d(gp::hex2d_walls(4, 4), delta));
  expect_static_lattice(e, 3 * 4 + 7 * 3 + 2 + 2 + 4 + 4, delta, a);
  for (const auto& c : e.contacts()) EXPECT_GE(c.j, -4);  // four walls
  const auto w = e.wall_positions();
  EXPECT_EQ(w[4], 0.0);
  EXPECT_EQ(w[5], 0.0);
}

// square2d: 4 contacts a disk periodic (2N), and between walls (n-1) p + n (p-1) pairs plus 2p + 2n wall contacts.
TEST(DemLattices2d, Square2dStaticEnergy) {
  const double a = 1e-3, delta = 1e-12 * a;
  dem::Engine<double> p(spec2d(gp::square2d_periodic(4, 3), delta));
  expect_static_lattice(p, 24, delta, a);
  dem::Engine<double> w(spec2d(gp::square2d_walls(4, 3), delta));
  expect_static_lattice(w, 3 * 3 + 4 * 2 + 2 * 3 + 2 * 4, delta, a);
  EXPECT_EQ(w.mass(), 2000.0 * 3.14159265358979323846 * a * a);  // 2D: m = rho pi a^2
}

// A 2D lattice needs dimension = 2 and a 3D lattice dimension = 3; a 2D scene has no z load.
TEST(DemLattices2d, DimensionMustMatchTheLattice) {
  auto s = spec2d(gp::hex2d_periodic(4, 4), 0.0);
  s.dimension = 3;
  EXPECT_THROW(dem::Engine<double>{s}, std::invalid_argument);
  s = spec2d(gp::square2d_walls(3, 3), 0.0);
  s.loads.push_back({2, +1, 1e-5, 1e-3, 0.0});
  EXPECT_THROW(dem::Engine<double>{s}, std::invalid_argument);
  EXPECT_THROW(gp::hex2d_periodic(4, 5), std::invalid_argument);  // odd rows do not repeat
}
