// The DEM engine on packings given sphere by sphere (SystemSpec::particles) and in 2D: unequal-sphere and wall
// contacts against hand computations, momentum and energy conservation (O(dt^2)) on random polydisperse
// packings in 2D and 3D, periodic and walls, checkpoint/resume, the time step of the lightest pair, and the
// refusals of bad particles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "lib/dem/engine.hpp"

namespace dem = grainproof::dem;
namespace gp = grainproof::packing;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = 3.14159265358979323846;

dem::SystemSpec particle_spec(dem::Particles p, gp::BoundaryKind boundary, int dim = 3) {
  dem::SystemSpec s;
  s.dimension = dim;
  s.packing.boundary = boundary;
  s.particles = std::move(p);
  s.material = {2000.0, 1e5, 0.0, 0.0};
  return s;
}

// A deterministic generator for the test packings (xorshift64*; the library's generator is lib/sim/random_packing).
struct Rng {
  std::uint64_t s;
  double next() {
    s ^= s >> 12, s ^= s << 25, s ^= s >> 27;
    return static_cast<double>((s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
  }
};

// A disordered polydisperse packing: a jittered cubic (square) grid of spacing h, radii uniform in [0.5, 0.6] h
// (2D: [0.45, 0.6] h; volume fraction about 0.7, area fraction 0.87: a connected, compressed network), random
// velocities of size v0.
dem::SystemSpec random_polydisperse(int dim, gp::BoundaryKind boundary, int n, double v0) {
  const double h = 1e-3;
  Rng rng{0x1234567ULL + static_cast<std::uint64_t>(dim) * 77 + (boundary == gp::BoundaryKind::walls ? 5 : 0)};
  dem::Particles p;
  const int nz = dim == 3 ? n : 1;
  std::vector<std::array<double, 3>> vel;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::array<double, 3> x{(i + 0.5) * h, (j + 0.5) * h, dim == 3 ? (k + 0.5) * h : 0.0};
        for (int c = 0; c < dim; ++c) x[static_cast<std::size_t>(c)] += 0.1 * h * (rng.next() - 0.5);
        p.position.push_back(x);
        p.radius.push_back(h * ((dim == 3 ? 0.5 : 0.45) + (dim == 3 ? 0.1 : 0.15) * rng.next()));
        std::array<double, 3> v{v0 * (rng.next() - 0.5), v0 * (rng.next() - 0.5), dim == 3 ? v0 * (rng.next() - 0.5) : 0.0};
        vel.push_back(v);
      }
  p.box_low = {0, 0, 0};
  p.box_high = {n * h, n * h, dim == 3 ? n * h : 0.0};
  auto s = particle_spec(std::move(p), boundary, dim);
  s.initial_velocity = vel;
  return s;
}

// The same packing relaxed (background damping, 20000 steps = 400 contact times) and then given random velocities of size v0 (undamped):
// a network of persistent contacts oscillating about equilibrium.
dem::SystemSpec relaxed_polydisperse(int dim, gp::BoundaryKind boundary, int n, double v0) {
  auto spec = random_polydisperse(dim, boundary, n, 0.0);
  auto damped = spec;
  const double m = dem::Engine<double>(spec).mass(0);
  damped.material.background_damping = 0.2 * std::sqrt(spec.material.stiffness * m);  // decay rate ~ 0.2 omega0
  dem::Engine<double> e(damped);
  e.advance(20000);
  Rng rng{0xABCDEFULL + static_cast<std::uint64_t>(dim)};
  for (std::size_t i = 0; i < e.size(); ++i) {
    const auto x = e.position(i);
    spec.particles->position[i] = {x[0], x[1], x[2]};
    for (int k = 0; k < dim; ++k) spec.initial_velocity[i][static_cast<std::size_t>(k)] = v0 * (rng.next() - 0.5);
  }
  return spec;
}

std::array<double, 3> momentum(const dem::Engine<double>& e) {
  std::array<double, 3> P{};
  for (std::size_t i = 0; i < e.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) P[k] += e.mass(i) * e.velocity(i)[k];
  return P;
}

}  // namespace

// Two unequal spheres, r = 0.5 and 0.25 m, centers 0.625 m apart along (0.6, 0.8, 0) (a 3-4-5 triangle: every
// number below is exact in binary): overlap 0.75 - 0.625 = 0.125 exactly, force k 0.125, energy k 0.125^2 / 2,
// branch 0.625, contact point x_1 + (r_1 - delta/2) n; eq. 11 stress sigma = -(1/V) l F n n.
TEST(DemParticles, UnequalSphereContactIsTheHandComputation) {
  dem::Particles p;
  p.position = {{1.0, 1.0, 1.0}, {1.375, 1.5, 1.0}};
  p.radius = {0.5, 0.25};
  p.box_low = {0, 0, 0};
  p.box_high = {4, 4, 4};
  auto spec = particle_spec(p, gp::BoundaryKind::periodic);
  dem::Engine<double> e(spec);
  ASSERT_TRUE(e.sphere_by_sphere());
  EXPECT_EQ(e.radius(0), 0.5);
  EXPECT_EQ(e.radius(1), 0.25);
  EXPECT_EQ(e.mass(1), 2000.0 * 4 / 3 * pi * 0.25 * 0.25 * 0.25);  // m = rho 4/3 pi r^3 (physics::sphere_mass order)
  EXPECT_EQ(e.id(1), 2);
  const auto c = e.contacts();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].overlap, 0.125);  // exact: no rounding in 0.375^2 + 0.5^2, its sqrt, or the subtraction
  EXPECT_EQ(c[0].force, 1e5 * 0.125);
  EXPECT_EQ(c[0].branch_length, 0.625);
  EXPECT_DOUBLE_EQ(c[0].normal[0], 0.6);  // b / |b|: the rounding of 1/0.625 and of the product
  EXPECT_DOUBLE_EQ(c[0].normal[1], 0.8);
  EXPECT_EQ(c[0].normal[2], 0.0);
  EXPECT_DOUBLE_EQ(c[0].point[0], 1.0 + 0.6 * (0.5 - 0.0625));  // 1 + 0.6 * 0.4375, to the rounding of 0.6
  EXPECT_EQ(e.potential_energy(), 1e5 * 0.125 * 0.125 / 2);
  const auto sig = e.stress();
  const double lf = 0.625 * 1e5 * 0.125 / 64.0;      // l F / V
  EXPECT_NEAR(sig(0, 0), -lf * 0.36, 4 * eps * lf);  // n_x^2 = 0.36 up to the rounding of 0.6
  EXPECT_NEAR(sig(1, 1), -lf * 0.64, 4 * eps * lf);
  EXPECT_NEAR(sig(0, 1), -lf * 0.48, 4 * eps * lf);
  EXPECT_EQ(sig(2, 2), 0.0);
  // Through the periodic face: the same pair with sphere 2 one box edge away along x (unwrapped) is the same contact.
  p.position[1][0] += 4.0;
  dem::Engine<double> shifted(particle_spec(p, gp::BoundaryKind::periodic));
  const auto cs = shifted.contacts();
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].overlap, 0.125);  // 5.375 - 1 - 4 is exact as well
}

// Walls at the box faces touch spheres of any radius: r = 0.25 at x = 0.125 overlaps the x- wall by 0.125, r =
// 0.125 at y = 0.9375 the y+ wall (at 1) by 0.0625. Forces k delta on the sphere, the opposite on the wall;
// eq. 11 with l = (r - delta/2) n.
TEST(DemParticles, WallContactsOfUnequalSpheres) {
  dem::Particles p;
  p.position = {{0.125, 0.5, 0.5}, {0.5, 0.9375, 0.5}};
  p.radius = {0.25, 0.125};
  p.box_low = {0, 0, 0};
  p.box_high = {1, 1, 1};
  dem::Engine<double> e(particle_spec(p, gp::BoundaryKind::walls));
  const auto c = e.contacts();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].i, 0u);
  EXPECT_EQ(c[0].j, -1);  // x-
  EXPECT_EQ(c[0].overlap, 0.125);
  EXPECT_EQ(c[0].branch_length, 0.125);  // center to wall
  EXPECT_EQ(c[0].normal[0], -1.0);
  EXPECT_EQ(c[1].i, 1u);
  EXPECT_EQ(c[1].j, -4);  // y+
  EXPECT_EQ(c[1].overlap, 0.0625);
  EXPECT_EQ(c[1].point[1], 0.9375 + (0.125 - 0.03125));
  const auto fw = e.wall_forces();
  EXPECT_EQ(fw[0][0], -1e5 * 0.125);  // the sphere pushes the x- wall outward
  EXPECT_EQ(fw[3][1], 1e5 * 0.0625);
  EXPECT_EQ(e.potential_energy(), 1e5 * (0.125 * 0.125 + 0.0625 * 0.0625) / 2);
  const auto sig = e.stress();
  EXPECT_EQ(sig(0, 0), -(0.25 - 0.0625) * 1e5 * 0.125);  // V = 1
  EXPECT_EQ(sig(1, 1), -(0.125 - 0.03125) * 1e5 * 0.0625);
  EXPECT_EQ(e.wall_positions()[3], 1.0);
  EXPECT_EQ(e.volume(), 1.0);
}

// The time step "auto" is t_c/50 of eq. 117 with the smallest reduced mass of eq. 118: given masses 3, 1, 2 kg,
// the two lightest give m12 = 2/3 kg.
TEST(DemParticles, AutoTimeStepUsesTheLightestPair) {
  dem::Particles p;
  p.position = {{0.5, 0.5, 0.5}, {2.5, 0.5, 0.5}, {0.5, 2.5, 0.5}};
  p.radius = {0.25, 0.25, 0.25};
  p.mass = {3.0, 1.0, 2.0};
  p.box_low = {0, 0, 0};
  p.box_high = {4, 4, 4};
  dem::Engine<double> e(particle_spec(p, gp::BoundaryKind::periodic));
  const double m12 = 1.0 * 2.0 / 3.0;
  EXPECT_EQ(e.dt(), pi / std::sqrt(1e5 / m12) / 50);
  EXPECT_EQ(dem::Engine<double>::contact_time(e.spec()), pi / std::sqrt(1e5 / m12));
  EXPECT_EQ(e.total_mass(), 6.0);
}

// Momentum is conserved to round-off and energy to O(dt^2) without damping, on random polydisperse packings in
// 2D and 3D, periodic (momentum and energy) and between walls (energy). The energy error is the largest
// |E(t) - E(0)| over the same simulated time; halving dt divides it by 4 (3.5 .. 4.5: the oscillating O(dt^2)
// term dominates; contacts that open or close add O(dt^3) each).
TEST(DemParticles, MomentumAndEnergyConservationWithDtSquaredScaling) {
  for (int dim : {2, 3})
    for (auto boundary : {gp::BoundaryKind::periodic, gp::BoundaryKind::walls}) {
      SCOPED_TRACE(testing::Message() << "dim " << dim << (boundary == gp::BoundaryKind::walls ? " walls" : " periodic"));
      const int n = dim == 3 ? 5 : 8;
      auto spec = relaxed_polydisperse(dim, boundary, n, 1e-3);
      double err[2] = {0, 0};
      for (int h = 0; h < 2; ++h) {
        auto s = spec;
        s.dt = dem::Engine<double>::contact_time(spec) / (h == 0 ? 40 : 80);
        dem::Engine<double> e(s);
        const double E0 = e.kinetic_energy() + e.potential_energy();
        const auto P0 = momentum(e);
        double pscale = 0;
        for (std::size_t i = 0; i < e.size(); ++i)
          for (std::size_t k = 0; k < 3; ++k) pscale += e.mass(i) * std::abs(e.velocity(i)[k]);
        const int steps = h == 0 ? 2000 : 4000, every = h == 0 ? 10 : 20;
        for (int t = 0; t < steps; t += every) {
          e.advance(every);
          err[h] = std::max(err[h], std::abs(e.kinetic_energy() + e.potential_energy() - E0));
          if (boundary == gp::BoundaryKind::periodic) {
            // Each pair force is added to j and subtracted from i as the same number; a component's sum of ~12
            // forces rounds to eps |F| per step: |P - P0| <= steps eps sum m|v| (with a safety factor 10).
            const auto P = momentum(e);
            for (std::size_t k = 0; k < 3; ++k) EXPECT_LE(std::abs(P[k] - P0[k]), 10 * steps * eps * pscale);
          }
          if (dim == 2)
            for (std::size_t i = 0; i < e.size(); ++i) {
              ASSERT_EQ(e.position(i)[2], 0.0);
              ASSERT_EQ(e.velocity(i)[2], 0.0);
            }
        }
        EXPECT_GT(e.contact_count(), e.size());  // a connected network of persistent contacts
        EXPECT_LT(err[h], 1e-3 * E0);
      }
      EXPECT_GT(err[0] / err[1], 3.5);
      EXPECT_LT(err[0] / err[1], 4.5);
    }
}

// A checkpoint of a particle packing (damped, under a load moving the x+ face, 2D and 3D) resumes bit for bit.
TEST(DemParticles, CheckpointResumesBitForBit) {
  for (int dim : {2, 3}) {
    auto spec = random_polydisperse(dim, gp::BoundaryKind::periodic, dim == 3 ? 4 : 6, 1e-2);
    spec.material.dashpot = 1e-2;
    spec.material.background_damping = 1e-3;
    spec.loads.push_back({0, +1, 2e-4, 1e-2, 0.0});
    dem::Engine<double> a(spec);
    a.advance(300);
    std::stringstream ck;
    a.save(ck);
    a.advance(400);
    dem::Engine<double> b(spec);
    b.load(ck);
    b.advance(400);
    ASSERT_EQ(a.steps(), b.steps());
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        ASSERT_EQ(a.position(i)[k], b.position(i)[k]) << "dim " << dim << " sphere " << i;
        ASSERT_EQ(a.velocity(i)[k], b.velocity(i)[k]);
      }
    EXPECT_EQ(a.potential_energy(), b.potential_energy());
    EXPECT_EQ(a.stats().rebuilds, b.stats().rebuilds);
  }
}

// 2D: disks in the plane; z rows and columns of the stress are exactly 0, the volume is the area, four walls,
// the 2D mass rho pi r^2.
TEST(DemParticles, TwoDimensionalScene) {
  auto spec = random_polydisperse(2, gp::BoundaryKind::walls, 6, 1e-2);
  spec.gravity = {0.0, -9.81, 0.0};
  dem::Engine<double> e(spec);
  EXPECT_EQ(e.dimension(), 2);
  EXPECT_EQ(e.mass(0), 2000.0 * pi * e.radius(0) * e.radius(0));
  e.advance(500);
  const auto sig = e.stress();
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(sig(2, k), 0.0);
    EXPECT_EQ(sig(k, 2), 0.0);
  }
  EXPECT_NE(sig(0, 0), 0.0);
  EXPECT_EQ(e.volume(), 6e-3 * 6e-3);
  for (const auto& c : e.contacts()) EXPECT_GE(c.j, -4);  // no z walls
  EXPECT_EQ(e.box_low()[2], 0.0);
  EXPECT_EQ(e.box_high()[2], 0.0);
  for (std::size_t i = 0; i < e.size(); ++i) EXPECT_EQ(e.position(i)[2], 0.0);
}

// Bad particles are refused naming the sphere, the value and the rule.
TEST(DemParticles, RefusesBadParticles) {
  auto base = [] {
    dem::Particles p;
    p.position = {{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}};
    p.radius = {0.25, 0.25};
    p.id = {7, 9};
    p.box_low = {0, 0, 0};
    p.box_high = {4, 4, 4};
    return p;
  };
  auto refuses = [](dem::Particles p, gp::BoundaryKind b, int dim, const std::string& what) {
    try {
      dem::Engine<double> e(particle_spec(std::move(p), b, dim));
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find(what), std::string::npos) << ex.what();
    }
  };
  auto p = base();
  p.radius[1] = std::nan("");
  refuses(p, gp::BoundaryKind::periodic, 3, "packing particle id 9 radius = nan: must be finite and > 0");
  p = base();
  p.radius[0] = -1;
  refuses(p, gp::BoundaryKind::periodic, 3, "id 7 radius = -1");
  p = base();
  p.radius[0] = 1e308;
  refuses(p, gp::BoundaryKind::periodic, 3, "its diameter must be smaller than the box edge");
  p = base();
  p.id[1] = 7;
  refuses(p, gp::BoundaryKind::periodic, 3, "id 7 appears twice");
  p = base();
  for (auto& x : p.position) x[2] = 0;
  p.box_high[2] = 0;
  p.position[1][2] = 1e-3;
  refuses(p, gp::BoundaryKind::periodic, 2, "id 9 z = 0.001: must be 0 in 2D");
  p = base();
  p.position[0][0] = 4.5;
  refuses(p, gp::BoundaryKind::walls, 3, "id 7 x = 4.5: lies outside the walls [0, 4]");
  p = base();
  p.radius.pop_back();
  refuses(p, gp::BoundaryKind::periodic, 3, "1 radii for 2 positions");
  p = base();
  p.position[0][1] = std::numeric_limits<double>::infinity();
  refuses(p, gp::BoundaryKind::periodic, 3, "id 7 y = inf: must be finite");
}

// The particle path in the other precisions: the exact hand-computed contact of the first test in quad and
// mpfr50, and a short run agreeing with double to double round-off (positions of 1e-3 m: 1e-15 m after 200 steps).
TEST(DemParticles, QuadAndMpfrRunTheSameParticlePath) {
  using grainproof::math::mpfr50;
  using grainproof::math::quad;
  dem::Particles p;
  p.position = {{1.0, 1.0, 1.0}, {1.375, 1.5, 1.0}};
  p.radius = {0.5, 0.25};
  p.box_low = {0, 0, 0};
  p.box_high = {4, 4, 4};
  const auto spec = particle_spec(p, gp::BoundaryKind::periodic);
  dem::Engine<quad> q(spec);
  dem::Engine<mpfr50> m(spec);
  ASSERT_EQ(q.contacts().size(), 1u);
  ASSERT_EQ(m.contacts().size(), 1u);
  EXPECT_TRUE(q.contacts()[0].overlap == quad(0.125));
  EXPECT_TRUE(m.contacts()[0].overlap == mpfr50(0.125));
  auto s = relaxed_polydisperse(2, gp::BoundaryKind::walls, 4, 1e-3);
  dem::Engine<double> d2(s);
  dem::Engine<quad> q2(s);
  d2.advance(200);
  q2.advance(200);
  for (std::size_t i = 0; i < d2.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(d2.position(i)[k], grainproof::math::to_double(q2.position(i)[k]), 1e-15);
}
