// The random packing generator (lib/sim/random_packing.hpp) and its place in the protocol: the same bytes on
// every run, the target volume (area) fraction reached, the discrete radius distribution, 2D and 3D, periodic
// and walls, the .data file that reads back bit for bit, the protocol resolving lattice = "random"; and the
// engine on a generated polydisperse packing: momentum to round-off, energy to O(dt^2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/dem/engine.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/scene.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/sim/random_packing.hpp"
#include "lib/sim/run_scene.hpp"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace dem = grainproof::dem;
namespace gp = grainproof::packing;
namespace io = grainproof::io;
namespace sim = grainproof::sim;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

dem::SystemSpec random_spec(int dim, gp::BoundaryKind boundary, std::size_t count, double phi, std::uint64_t seed = 7) {
  dem::SystemSpec s;
  s.dimension = dim;
  s.packing.boundary = boundary;
  dem::RandomPacking r;
  r.count = count;
  r.radius_min = 0.8e-3;
  r.radius_max = 1.2e-3;
  r.volume_fraction = phi;
  r.seed = seed;
  s.random = r;
  s.material = {2000.0, 1e5, 0.0, 0.0};
  return s;
}

std::string bytes(const dem::Particles& p, int dim) {
  std::ostringstream os;
  io::write_data(os, sim::packing_snapshot(p, dim), 17);
  return os.str();
}

double fraction(const dem::Particles& p, int dim) {
  double solid = 0, box = 1;
  for (double r : p.radius) solid += dim == 3 ? grainproof::physics::sphere_volume(r) : grainproof::physics::disk_area(r);
  for (int k = 0; k < dim; ++k) box *= p.box_high[static_cast<std::size_t>(k)] - p.box_low[static_cast<std::size_t>(k)];
  return solid / box;
}

}  // namespace

// Same spec, same bytes; another seed, another packing. The fraction is the target to the rounding of the box
// edge (d roundings of L^d, the cube root to 1 ulp: 1e-14 relative); every center lies in the box.
TEST(SimRandomPacking, DeterministicAndReachesTheTargetFraction) {
  for (int dim : {2, 3})
    for (auto boundary : {gp::BoundaryKind::periodic, gp::BoundaryKind::walls}) {
      SCOPED_TRACE(testing::Message() << "dim " << dim << (boundary == gp::BoundaryKind::walls ? " walls" : " periodic"));
      const double phi = dim == 3 ? 0.6 : 0.8;
      const auto spec = random_spec(dim, boundary, dim == 3 ? 150 : 120, phi);
      const auto a = sim::make_random_packing(spec), b = sim::make_random_packing(spec);
      EXPECT_EQ(bytes(a, dim), bytes(b, dim));
      EXPECT_NE(bytes(a, dim), bytes(sim::make_random_packing(random_spec(dim, boundary, dim == 3 ? 150 : 120, phi, 8)), dim));
      EXPECT_NEAR(fraction(a, dim), phi, 1e-14 * phi);
      ASSERT_EQ(a.position.size(), spec.random->count);
      for (std::size_t i = 0; i < a.position.size(); ++i) {
        EXPECT_GE(a.radius[i], 0.8e-3);
        EXPECT_LE(a.radius[i], 1.2e-3);
        EXPECT_EQ(a.id[i], static_cast<std::int64_t>(i) + 1);
        for (int k = 0; k < 3; ++k) {
          const auto u = static_cast<std::size_t>(k);
          if (k == 2 && dim == 2) {
            EXPECT_EQ(a.position[i][u], 0.0);
            continue;
          }
          EXPECT_GE(a.position[i][u], a.box_low[u]);
          EXPECT_LE(a.position[i][u], a.box_high[u]);
        }
      }
      // relaxed: near equilibrium, so that from rest and without damping it barely moves: after 200 steps the kinetic
      // energy is below 1e-4 of the elastic energy (a packing released far from equilibrium turns a good part of it
      // into motion), and below 1e-14 J for a loose one (the relaxation stops at E_kin < 1e-12 N k r^2 = 1.5e-11 J)
      auto s = spec;
      s.random.reset();
      s.particles = a;
      dem::Engine<double> e(s);
      const double pe = e.potential_energy();
      e.advance(200);
      EXPECT_LE(e.kinetic_energy(), 1e-4 * pe + 1e-14);
    }
}

// radii + fractions: the counts are N f_k / sum f rounded by the largest remainders (3 : 1 of 10 -> 8 and 2... here
// 0.75 / 0.25 of 10: 7.5 and 2.5, the tie to the lower k: 8 and 2).
TEST(SimRandomPacking, DiscreteRadiiTakeTheirNumberFractions) {
  auto spec = random_spec(2, gp::BoundaryKind::periodic, 10, 0.5);
  spec.random->radii = {1e-3, 2e-3};
  spec.random->fractions = {0.75, 0.25};
  const auto p = sim::make_random_packing(spec);
  std::map<double, int> count;
  for (double r : p.radius) ++count[r];
  EXPECT_EQ(count[1e-3], 8);
  EXPECT_EQ(count[2e-3], 2);
}

// The .data file (17 digits) reads back bit for bit: positions, radii, box.
TEST(SimRandomPacking, DataFileReadsBackBitForBit) {
  for (int dim : {2, 3}) {
    const auto p = sim::make_random_packing(random_spec(dim, gp::BoundaryKind::periodic, 100, 0.5));
    std::istringstream in(bytes(p, dim));
    const auto snaps = io::read_data(in, "random.data");
    ASSERT_EQ(snaps.size(), 1u);
    ASSERT_EQ(snaps[0].particles.size(), p.position.size());
    for (std::size_t i = 0; i < p.position.size(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(snaps[0].particles[i][k], p.position[i][k]);
      EXPECT_EQ(snaps[0].particles[i][6], p.radius[i]);
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
      EXPECT_EQ(snaps[0].box[k], p.box_low[k]);
      EXPECT_EQ(snaps[0].box[3 + k], p.box_high[k]);
    }
  }
}

// Bad parameters name the field.
TEST(SimRandomPacking, RefusesBadParameters) {
  auto expect = [](dem::SystemSpec s, const std::string& what) {
    try {
      sim::make_random_packing(s);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto s = random_spec(3, gp::BoundaryKind::periodic, 100, 0.5);
  s.random->volume_fraction = 1.2;
  expect(s, "packing.volume_fraction = 1.2");
  s = random_spec(3, gp::BoundaryKind::periodic, 0, 0.5);
  expect(s, "packing.count = 0");
  s = random_spec(3, gp::BoundaryKind::periodic, 100, 0.5);
  s.random->radius_min = -1;
  expect(s, "packing.radius = [-1, 0.0012]");
  s = random_spec(3, gp::BoundaryKind::periodic, 3, 0.5);
  expect(s, "packing.count = 3: the periodic box edge");
  s = random_spec(3, gp::BoundaryKind::periodic, 100, 0.5);
  s.random->radii = {1e-3};
  s.random->fractions = {0.5, 0.5};
  expect(s, "packing.fractions: 2 fractions for 1 radii");
}

// The protocol makes the packing before the engine: run, verify and the validation runner share it.
TEST(SimRandomPacking, ProtocolResolvesTheRandomPacking) {
  io::Scene sc;
  sc.system = random_spec(3, gp::BoundaryKind::periodic, 120, 0.55);
  sc.duration = 1e-4;
  sim::Protocol<double> protocol(sc);
  const auto& e = protocol.engine();
  EXPECT_TRUE(e.sphere_by_sphere());
  EXPECT_EQ(e.size(), 120u);
  EXPECT_EQ(bytes(*e.spec().particles, 3), bytes(sim::make_random_packing(sc.system), 3));
}

// The engine on a generated polydisperse packing, compressed to 0.7 (3D) / 0.86 (2D) so that the network is
// connected, with random velocities, no damping: periodic momentum to round-off, energy error O(dt^2).
TEST(SimRandomPacking, GeneratedPackingConservesMomentumAndEnergy) {
  for (int dim : {2, 3})
    for (auto boundary : {gp::BoundaryKind::periodic, gp::BoundaryKind::walls}) {
      SCOPED_TRACE(testing::Message() << "dim " << dim << (boundary == gp::BoundaryKind::walls ? " walls" : " periodic"));
      auto spec = random_spec(dim, boundary, dim == 3 ? 120 : 100, dim == 3 ? 0.7 : 0.86);
      spec.particles = sim::make_random_packing(spec);
      spec.random.reset();
      std::uint64_t st = 99;
      for (std::size_t i = 0; i < spec.particles->position.size(); ++i) {
        std::array<double, 3> v{};
        for (int k = 0; k < dim; ++k) {
          st = st * 6364136223846793005ULL + 1442695040888963407ULL;
          v[static_cast<std::size_t>(k)] = 1e-2 * (static_cast<double>(st >> 11) * 0x1.0p-53 - 0.5);
        }
        spec.initial_velocity.push_back(v);
      }
      double err[2];
      for (int h = 0; h < 2; ++h) {
        auto s = spec;
        s.dt = dem::Engine<double>::contact_time(spec) / (h == 0 ? 40 : 80);
        dem::Engine<double> e(s);
        const double E0 = e.kinetic_energy() + e.potential_energy();
        std::array<double, 3> P0{};
        double pscale = 0;
        for (std::size_t i = 0; i < e.size(); ++i)
          for (std::size_t k = 0; k < 3; ++k) P0[k] += e.mass(i) * e.velocity(i)[k], pscale += e.mass(i) * std::abs(e.velocity(i)[k]);
        err[h] = 0;
        const int steps = h == 0 ? 2000 : 4000, every = h == 0 ? 10 : 20;
        for (int t = 0; t < steps; t += every) {
          e.advance(every);
          err[h] = std::max(err[h], std::abs(e.kinetic_energy() + e.potential_energy() - E0));
        }
        if (boundary == gp::BoundaryKind::periodic) {
          std::array<double, 3> P{};
          for (std::size_t i = 0; i < e.size(); ++i)
            for (std::size_t k = 0; k < 3; ++k) P[k] += e.mass(i) * e.velocity(i)[k];
          // the same number added to j and subtracted from i: only the rounding of the force sums, eps per step
          for (std::size_t k = 0; k < 3; ++k) EXPECT_LE(std::abs(P[k] - P0[k]), 10 * steps * eps * pscale);
        }
      }
      EXPECT_GT(err[0] / err[1], 3.5);
      EXPECT_LT(err[0] / err[1], 4.5);
    }
}

// `grainproof run` on a 2D random packing between walls: DIR/<name>.packing.data is the generated packing (it reads
// back bit for bit), the .data snapshots carry each sphere's radius, the .fstat the ids, the summary the area and
// the area fraction (the target), the 2x2 stress and four walls; nothing of a z axis.
TEST(SimRandomPacking, RunWritesThePackingAndPerSphereOutputs) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grainproof_random_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  io::Scene sc;
  sc.path = "random2d.toml";
  sc.system = random_spec(2, gp::BoundaryKind::walls, 60, 0.8);
  sc.duration = 2e-3;
  sc.output.files = {"data", "fstat"};
  sc.output.observables = {"stress", "wall_forces"};
  sc.output.name = "r";
  sim::RunOptions opt;
  opt.out_dir = dir.string();
  const auto res = sim::run_scene(sc, opt);
  ASSERT_TRUE(res.completed);
  const auto packing = sim::make_random_packing(sc.system);
  std::ifstream pin(dir / "r.packing.data");
  const auto written = io::read_data(pin, "r.packing.data");
  ASSERT_EQ(written.size(), 1u);
  for (std::size_t i = 0; i < packing.position.size(); ++i) {
    EXPECT_EQ(written[0].particles[i][0], packing.position[i][0]);
    EXPECT_EQ(written[0].particles[i][1], packing.position[i][1]);
    EXPECT_EQ(written[0].particles[i][6], packing.radius[i]);
  }
  std::ifstream din(dir / "r.data");
  const auto snaps = io::read_data(din, "r.data");
  ASSERT_GE(snaps.size(), 2u);
  for (std::size_t i = 0; i < packing.radius.size(); ++i) EXPECT_EQ(snaps.back().particles[i][6], packing.radius[i]);
  const auto& j = res.summary;
  EXPECT_EQ(j["dimension"], 2);
  EXPECT_FALSE(j.contains("volume"));
  EXPECT_NEAR(j["area_fraction"].get<double>(), 0.8, 1e-14);
  EXPECT_EQ(j["stress"].size(), 2u);
  EXPECT_EQ(j["stress"][0].size(), 2u);
  EXPECT_EQ(j["walls"].size(), 4u);
  EXPECT_EQ(j["series"]["wall_forces"][0].size(), 4u);
  EXPECT_EQ(j["series"]["wall_forces"][0][0].size(), 2u);
  fs::remove_all(dir);
}

namespace {

// The largest sphere-sphere overlap over the smaller radius and sphere-wall overlap over the radius (walls: the
// box faces), by all pairs.
std::array<double, 2> largest_overlaps(const dem::Particles& p, int dim) {
  double ss = 0, sw = 0;
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
      sw = std::max(sw, (p.radius[i] - (p.position[i][k] - p.box_low[k])) / p.radius[i]);
      sw = std::max(sw, (p.radius[i] - (p.box_high[k] - p.position[i][k])) / p.radius[i]);
    }
    for (std::size_t j = i + 1; j < p.position.size(); ++j) {
      double d2 = 0;
      for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k)
        d2 += (p.position[i][k] - p.position[j][k]) * (p.position[i][k] - p.position[j][k]);
      ss = std::max(ss, (p.radius[i] + p.radius[j] - std::sqrt(d2)) / std::min(p.radius[i], p.radius[j]));
    }
  }
  return {ss, sw};
}

}  // namespace

// Walls, 400 spheres (disks) below the jamming fraction of a box between walls (3D 0.55, 2D 0.78; measured
// 2026-12-21 for these radii: 3D relaxed at 0.55, jammed at 0.58 with 2.7e-2 r overlaps; 2D relaxed at 0.78,
// 1.1e-3 r at 0.82): the packing is as relaxed as a periodic one. Bound: the relaxation stops at
// E_kin < 1e-12 N k r_mean^2; a residual overlap whose elastic energy k delta^2 / 2 stayed of that order is
// delta / r <= sqrt(2e-12 N) = 2.8e-5 (measured 2e-8 .. 7e-8). The written .packing.data is read back through
// [packing] file = (default max_initial_overlap = 0.1) bit for bit: positions, radii, box.
TEST(SimRandomPacking, WallsPackingIsRelaxedAndReadsBackThroughPackingFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("grainproof_random_walls_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (int dim : {3, 2}) {
    SCOPED_TRACE(testing::Message() << "dim " << dim);
    const std::size_t n = 400;
    const auto spec = random_spec(dim, gp::BoundaryKind::walls, n, dim == 3 ? 0.55 : 0.78);
    const auto p = sim::make_random_packing(spec);
    const auto ov = largest_overlaps(p, dim);
    const double bound = std::sqrt(2e-12 * static_cast<double>(n));
    EXPECT_LT(ov[0], bound);
    EXPECT_LT(ov[1], bound);
    const fs::path file = dir / ("walls" + std::to_string(dim) + ".packing.data");
    std::ofstream(file, std::ios::binary) << bytes(p, dim);
    const std::string text = "[packing]\nfile = \"" + file.string() + "\"\nboundary = \"walls\"\n" + "dimension = " + std::to_string(dim) +
                             "\n\n[material]\ndensity = 2000.0\nstiffness = 1e5\n\n[run]\nduration = 1e-4\ndt = \"auto\"\n";
    const io::Scene sc = io::parse_scene(text, (dir / "scene.toml").string());
    ASSERT_TRUE(sc.system.particles.has_value());
    const auto& q = *sc.system.particles;
    ASSERT_EQ(q.position.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(q.position[i][k], p.position[i][k]);
      EXPECT_EQ(q.radius[i], p.radius[i]);
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {  // 2D: the reader's z slab is its own
      EXPECT_EQ(q.box_low[k], p.box_low[k]);
      EXPECT_EQ(q.box_high[k], p.box_high[k]);
    }
  }
  fs::remove_all(dir);
}
