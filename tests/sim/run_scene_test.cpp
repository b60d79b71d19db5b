// The run driver end to end: determinism, checkpoint/restart bit-identity, MercuryDPM files readable
// back, only the asked-for outputs, the dt stability error, and the moving-wall profile of eq. 119.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lib/dem/engine.hpp"
#include "lib/io/mercury.hpp"
#include "lib/sim/run_scene.hpp"
#include "lib/io/scene.hpp"

namespace io = grainproof::io;
namespace sim = grainproof::sim;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path tmpdir(const std::string& name) {
  auto p = fs::temp_directory_path() / ("grainproof_io_run_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

// A damped wall packing with a relaxation and a moving wall: every path of the driver.
const char* kScene = R"(
description = "test"
[packing]
lattice = "hcp"
boundary = "walls"
n = 4
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2
background_damping = 1e-3
[run]
duration = 2e-4
dt = "auto"
[initial]
random_velocity = 1e-3
seed = 3
[relax]
kinetic_energy_below = 1e-30
time_limit = 1e-4
check_every = 2e-5
[[load]]
boundary = "z+"
amplitude = 1e-6
period = 2e-4
[output]
every = 2e-5
observables = ["energy", "stress", "contacts", "wall_forces", "box", "positions"]
files = ["ene", "fstat", "data"]
)";

void strip_wall_seconds(std::string& json) {
  const auto pos = json.find("\"wall_seconds\"");
  ASSERT_NE(pos, std::string::npos);
  json.erase(pos, json.find('\n', pos) - pos);
}

}  // namespace

TEST(RunScene, DeterministicAndRestartIsBitIdentical) {
  const auto sc = io::parse_scene(kScene, "test.toml");
  const auto a = tmpdir("a"), b = tmpdir("b"), c = tmpdir("c");
  sim::RunOptions oa;
  oa.out_dir = a.string();
  const auto ra = sim::run_scene(sc, oa);
  ASSERT_TRUE(ra.completed);
  sim::RunOptions ob = oa;
  ob.out_dir = b.string();
  sim::run_scene(sc, ob);
  // Interrupted run: checkpoints every 3e-5 s (67 steps), killed at step 301 (after the relaxation, which
  // ends at its time limit, step 222), then resumed from the checkpoint of step 268.
  sim::RunOptions oc = oa;
  oc.out_dir = c.string();
  oc.checkpoint_every = 3e-5;
  oc.stop_after_steps = 301;
  const auto stopped = sim::run_scene(sc, oc);
  EXPECT_FALSE(stopped.completed);
  EXPECT_FALSE(fs::exists(c / "summary.json"));      // nothing looks complete
  EXPECT_FALSE(fs::exists(c / "grainproof.fstat"));  // only grainproof.fstat.part
  EXPECT_TRUE(fs::exists(c / "grainproof.fstat.part"));
  oc.stop_after_steps = -1;
  oc.resume = true;
  const auto resumed = sim::run_scene(sc, oc);
  ASSERT_TRUE(resumed.completed);
  EXPECT_EQ(resumed.resumed_from_step, 268);  // the last checkpoint: 4 x round(3e-5 s / dt) = 4 x 67 steps
  for (const char* f : {"grainproof.ene", "grainproof.fstat", "grainproof.data"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs between two runs";
    EXPECT_EQ(slurp(a / f), slurp(c / f)) << f << " differs after restart";
  }
  std::string ja = slurp(a / "summary.json"), jb = slurp(b / "summary.json"), jc = slurp(c / "summary.json");
  strip_wall_seconds(ja);
  strip_wall_seconds(jb);
  strip_wall_seconds(jc);
  EXPECT_EQ(ja, jb);
  EXPECT_EQ(ja, jc);
  EXPECT_FALSE(fs::exists(c / "checkpoint.bin"));  // removed once the run is complete
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(RunScene, MercuryFilesReadBackAndMatchTheSummary) {
  const auto sc = io::parse_scene(kScene, "test.toml");
  const auto dir = tmpdir("files");
  sim::RunOptions o;
  o.out_dir = dir.string();
  const auto r = sim::run_scene(sc, o);
  const auto ene = io::read_ene_file((dir / "grainproof.ene").string());
  const auto data = io::read_data_file((dir / "grainproof.data").string());
  const auto fstat = io::read_fstat_file((dir / "grainproof.fstat").string());
  ASSERT_FALSE(ene.empty());
  ASSERT_EQ(ene.size(), data.size());
  ASSERT_EQ(ene.size(), fstat.size());
  // 17 significant digits: the final energies round-trip exactly through the text.
  EXPECT_EQ(ene.back().elastic, r.summary["potential_energy"].get<double>());
  EXPECT_EQ(ene.back().kinetic, r.summary["kinetic_energy"].get<double>());
  EXPECT_EQ(data.back().particles.size(), 48u);
  // Each sphere pair appears twice with opposite normals; walls once with j < 0.
  std::size_t pairs = 0, walls = 0;
  for (const auto& c : fstat.back().contacts) (c.j >= 0 ? pairs : walls)++;
  EXPECT_EQ(pairs % 2, 0u);
  EXPECT_EQ(pairs / 2 + walls, r.summary["contact_count"].get<std::size_t>());
  EXPECT_GT(walls, 0u);
  fs::remove_all(dir);
}

TEST(RunScene, OnlyWhatTheSceneAsksForIsWritten) {
  std::string text = kScene;
  text = text.substr(0, text.find("[output]")) + "[output]\nevery = 5e-5\nobservables = [\"energy\"]\n";
  const auto sc = io::parse_scene(text, "energy_only.toml");
  const auto dir = tmpdir("energy");
  sim::RunOptions o;
  o.out_dir = dir.string();
  const auto r = sim::run_scene(sc, o);
  EXPECT_FALSE(fs::exists(dir / "grainproof.fstat"));
  EXPECT_FALSE(fs::exists(dir / "grainproof.ene"));
  EXPECT_TRUE(r.summary["series"].contains("kinetic_energy"));
  EXPECT_FALSE(r.summary["series"].contains("stress"));
  EXPECT_FALSE(r.summary["series"].contains("contact_count"));
  EXPECT_FALSE(r.summary.contains("positions"));
  for (const char* key : {"N", "walls", "volume", "volume_fraction", "kinetic_energy", "potential_energy", "stress", "time", "steps", "dt",
                          "wall_seconds", "precision"})
    EXPECT_TRUE(r.summary.contains(key)) << key;
  fs::remove_all(dir);
}

TEST(RunScene, ExplicitDtAboveTheStabilityLimitIsRefusedWithTheLimit) {
  std::string text = kScene;
  text.replace(text.find("dt = \"auto\""), 11, "dt = 2e-5");  // the limit 2/omega_max is ~7.8e-6 s here
  const auto sc = io::parse_scene(text, "fast.toml");
  const double limit = grainproof::dem::Engine<double>::stability_limit(sc.system);
  sim::RunOptions o;
  o.out_dir = tmpdir("dt").string();
  try {
    sim::run_scene(sc, o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("fast.toml: run.dt = 2e-05 s: exceeds the velocity Verlet stability limit dt < 2/omega_max = "), std::string::npos)
        << msg;
    std::ostringstream l;
    l.precision(6);
    l << limit;
    EXPECT_NE(msg.find(l.str() + " s (omega_max = "), std::string::npos) << msg;
  }
  fs::remove_all(o.out_dir);
}

// Below the single-contact limit but above the crystal's: the packing's highest mode is unstable and the
// run must stop with an error naming step and time (not write NaN).
TEST(RunScene, EnergyBlowUpStopsWithStepAndTime) {
  std::string text = kScene;
  auto sc = io::parse_scene(text, "blowup.toml");
  sc.system.dt = 0.95 * grainproof::dem::Engine<double>::stability_limit(sc.system);
  sc.system.material.dashpot = 0;
  sc.system.material.background_damping = 0;
  sc.relax.enabled = false;
  sc.duration = 1.0;
  sim::RunOptions o;
  o.out_dir = tmpdir("blowup").string();
  try {
    sim::run_scene(sc, o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("energy blow-up at step "), std::string::npos) << msg;
    EXPECT_NE(msg.find(", t = "), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "summary.json"));
  fs::remove_all(o.out_dir);
}

// Eq. 119 at sampled times: the z+ wall of the engine against z(t) = z_f + (z_0 - z_f)/2 (1 + cos omega t)
// evaluated independently in mpfr50 from the scene's numbers.
TEST(RunScene, MovingWallFollowsEq119) {
  auto sc = io::parse_scene(kScene, "wall.toml");
  sc.system.initial_velocity.clear();
  grainproof::dem::Engine<double> e(sc.system);
  using M = grainproof::math::mpfr50;
  const auto ld = sc.system.loads.at(0);
  const double z0 = e.wall_positions()[5];
  const M omega = M(2) * grainproof::math::pi<M>() / M(ld.period);
  const M zf = M(z0) - M(ld.amplitude);
  for (int block = 0; block < 30; ++block) {
    e.advance(10);
    const M t = M(e.steps()) * M(e.dt());
    M expected = omega * t >= grainproof::math::pi<M>() ? zf : zf + (M(z0) - zf) / M(2) * (M(1) + cos(omega * t));
    // double evaluation of z0 - A sin^2(omega t/2): a few ulps of z0 (8e-3 m): 1e-17 m
    EXPECT_NEAR(e.wall_positions()[5], static_cast<double>(expected), 4 * 2.2e-16 * z0) << "t = " << static_cast<double>(t);
  }
  // The wall has come to rest at z_f after half a period and the spheres push on it (force along +z).
  EXPECT_GT(e.wall_forces()[5][2], 0.0);
}

// A damaged checkpoint (truncated, or its JSON block spoilt by hand) is refused with the file named before any
// output file is touched: the .part files keep their bytes, and a resume from the good checkpoint still gives the
// uninterrupted run's files (SIGKILL cannot make such a file: the checkpoint is written atomically).
TEST(RunScene, DamagedCheckpointIsRefusedAndChangesNoOutput) {
  const auto sc = io::parse_scene(kScene, "test.toml");
  const auto a = tmpdir("damaged_a"), c = tmpdir("damaged_c");
  sim::RunOptions oa;
  oa.out_dir = a.string();
  ASSERT_TRUE(sim::run_scene(sc, oa).completed);
  sim::RunOptions oc = oa;
  oc.out_dir = c.string();
  oc.checkpoint_every = 3e-5;
  oc.stop_after_steps = 301;
  EXPECT_FALSE(sim::run_scene(sc, oc).completed);
  const std::string good = slurp(c / "checkpoint.bin");
  std::map<std::string, std::string> parts;
  for (const char* f : {"grainproof.ene.part", "grainproof.fstat.part", "grainproof.data.part"}) parts[f] = slurp(c / f);
  auto write = [&](const std::string& bytes) { std::ofstream(c / "checkpoint.bin", std::ios::binary) << bytes; };
  oc.stop_after_steps = -1;
  oc.resume = true;
  std::string spoilt = good;
  const auto brace = spoilt.find('{');  // the time-series JSON block
  ASSERT_NE(brace, std::string::npos);
  spoilt[brace] = '#';
  for (const std::string& bad : {good.substr(0, good.size() / 2), good.substr(0, 40), spoilt}) {
    write(bad);
    try {
      sim::run_scene(sc, oc);
      ADD_FAILURE() << "a damaged checkpoint of " << bad.size() << " bytes was accepted";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("checkpoint.bin"), std::string::npos) << bad.size() << " bytes: " << what;
      EXPECT_NE(what.find("no output file was changed"), std::string::npos) << what;
    }
    for (const auto& [f, bytes] : parts) EXPECT_EQ(slurp(c / f), bytes) << f << " changed by a refused resume";
  }
  write(good);
  ASSERT_TRUE(sim::run_scene(sc, oc).completed);
  for (const char* f : {"grainproof.ene", "grainproof.fstat", "grainproof.data"}) EXPECT_EQ(slurp(a / f), slurp(c / f)) << f;
  for (const auto& d : {a, c}) fs::remove_all(d);
}
