// Bad scenes, the rules scene_test.cpp does not cover: each gives an error naming the file, the key,
// the value and the rule (numbers printed to 17 significant digits, as the scene holds them). Engine-level rules (box against the cutoff,
// load amplitude, skin) are checked on the engine, which names the field the same way.
#include <gtest/gtest.h>

#include "tests/fixtures/scenes.hpp"

#include <string>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/dem.hpp"

namespace io = grainproof::io;
namespace dem = grainproof::dem;

namespace {

const std::string kBase = std::string("description = \"rules\"\n") + grainproof::testing::minimal_periodic_scene();

std::string error_of(const std::string& text) { return grainproof::testing::scene_error_of(text); }

std::string replace(std::string s, const std::string& from, const std::string& to) {
  return grainproof::testing::replace_once(std::move(s), from, to);
}

std::string engine_error(const dem::SystemSpec& spec) {
  try {
    dem::Engine<double> e(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(SceneRules, BaseSceneIsValid) { EXPECT_EQ(error_of(kBase), "no error"); }

TEST(SceneRules, PackingRules) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"p = 2", "p = 1", "bad.toml: packing.p = 1: a periodic HCP needs at least 2"},
      {"n = 3", "n = 0", "bad.toml: packing.n = 0: must be an integer in 1..100000"},
      {"q = 2", "q = 200000", "bad.toml: packing.q = 200000: must be an integer in 1..100000"},
      {"overlap = 1e-6", "overlap = -1e-6", "bad.toml: packing.overlap = -9.9999999999999995e-07: must be >= 0"},
      {"radius = 1.07e-3\n", "", "bad.toml: packing.radius: missing (required)"},
      {"lattice = \"hcp\"", "lattice = \"fcc\"\nboundary2 = 1", "packing.boundary2 = 1: unknown key; did you mean packing.boundary?"},
      {"lattice = \"hcp\"\nboundary = \"periodic\"", "lattice = \"sc\"\nboundary = \"walls\"",
       "bad.toml: packing.boundary = \"walls\": walls are implemented for lattice = \"hcp\", \"hex2d\" and \"square2d\" only"},
      {"boundary = \"periodic\"\nn = 3", "boundary = \"walls\"\nn = 1", "bad.toml: packing.n = 1"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(replace(kBase, c.from, c.to));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected: " << c.expect << "\ngot: " << msg;
  }
  EXPECT_NE(error_of(replace(kBase, "[material]\ndensity = 2000.0\nstiffness = 1e5\ndashpot = 4e-2\n", ""))
                .find("[material]: missing table (required)"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kBase, "description = \"rules\"", "description = 3")).find("bad.toml: description = 3: must be a string"),
            std::string::npos);
}

TEST(SceneRules, RunRules) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"duration = 1e-4", "duration = -1.0", "bad.toml: run.duration = -1: must be >= 0"},
      {"dt = \"auto\"", "dt = 0.0", "bad.toml: run.dt = 0: must be > 0"},
      {"dt = \"auto\"", "dt = \"auto\"\nskin = 0.0", "bad.toml: run.skin = 0: must be > 0"},
      {"dt = \"auto\"", "dt = \"auto\"\nremap = 1", "bad.toml: run.remap = 1: must be true or false"},
      {"dt = \"auto\"", "dt = \"auto\"\ngravity = [0.0, -9.81]",
       "bad.toml: run.gravity = [ 0.0, -9.8100000000000005 ]: must be an array of three numbers [x, y, z]"},
      {"dt = \"auto\"", "dt = \"auto\"\nduraton = 1.0", "run.duraton = 1: unknown key; did you mean run.duration?"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(replace(kBase, c.from, c.to));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "expected: " << c.expect << "\ngot: " << msg;
  }
}

TEST(SceneRules, InitialRelaxLoadOutputRules) {
  const std::string b(kBase);
  const std::pair<std::string, std::string> cases[] = {
      {"[initial]\nrandom_velocity = -1e-3\n", "bad.toml: initial.random_velocity = -0.001: must be >= 0"},
      {"[initial]\nseed = 1.5\n", "bad.toml: initial.seed = 1.5: must be an integer"},
      {"[relax]\ntime_limit = 0.1\n", "bad.toml: relax.kinetic_energy_below: missing (required)"},
      {"[relax]\nkinetic_energy_below = 1e-20\ntime_limit = 0.0\n", "bad.toml: relax.time_limit = 0: must be > 0"},
      {"[relax]\nkinetic_energy_below = 1e-20\ntime_limit = 0.1\ncheck_evry = 1e-3\n", "did you mean relax.check_every?"},
      {"[[load]]\namplitude = 1e-5\nperiod = 0.1\n", "bad.toml: load.boundary: missing (required)"},
      {"[[load]]\nboundary = \"x+\"\nperiod = 0.1\n", "bad.toml: load.amplitude: missing (required)"},
      {"[[load]]\nboundary = \"x+\"\namplitude = 1e-5\nperiod = 0.1\nstart = -1.0\n", "bad.toml: load.start = -1: must be >= 0"},
      {"[[load]]\nboundary = \"x+\"\namplitude = 1e-5\nperiod = 0.1\n[[load]]\nboundary = \"x+\"\namplitude = 1e-5\nperiod = 0.1\n",
       "bad.toml: load.boundary = \"x+\": two loads move the same boundary"},
      {"[output]\nevery = -1.0\n", "bad.toml: output.every = -1: must be >= 0"},
      {"[output]\ndigits = 3\n", "bad.toml: output.digits = 3: must be in 6..40"},
      {"[output]\nname = \"a/b\"\n", "bad.toml: output.name = \"a/b\": must be a plain file stem"},
      {"[output]\nfiles = [\"ene\", \"ene\"]\n", "bad.toml: output.files = \"ene\": listed twice"},
  };
  for (const auto& [extra, expect] : cases) {
    const std::string msg = error_of(b + extra);
    EXPECT_NE(msg.find(expect), std::string::npos) << "expected: " << expect << "\ngot: " << msg;
  }
  // A wall scene accepts x- (and a periodic one refuses it: scene_test.cpp).
  EXPECT_EQ(error_of(replace(b, "boundary = \"periodic\"", "boundary = \"walls\"") +
                     "[[load]]\nboundary = \"x-\"\namplitude = 1e-5\nperiod = 0.1\n"),
            "no error");
  EXPECT_NE(error_of(replace(b, "boundary = \"periodic\"", "boundary = \"walls\"") +
                     "[[load]]\nboundary = \"w+\"\namplitude = 1e-5\nperiod = 0.1\n")
                .find("load.boundary = \"w+\": must be one of \"x-\", \"x+\""),
            std::string::npos);
}

// Rules the engine checks (the scene's values arrive unchanged): each names the field, value and rule.
TEST(SceneRules, EngineRules) {
  auto spec = grainproof::testing::table15_spec(grainproof::packing::hcp_periodic(3, 2, 2));
  EXPECT_EQ(engine_error(spec), "no error");
  {
    auto s = spec;
    s.skin = 2e-3;  // cutoff 2a + skin = 4.14e-3 m > half the smallest box edge (about 3.5e-3 m)
    EXPECT_NE(engine_error(s).find("must exceed twice the neighbour cutoff 2a + skin"), std::string::npos) << engine_error(s);
  }
  {
    auto s = spec;
    s.loads.push_back({0, +1, 5e-3, 0.1, 0.0});  // x edge 3 l = 6.4e-3 m: half of it is 3.2e-3 m
    EXPECT_NE(engine_error(s).find("load.amplitude = 0.005: must be smaller than half the box edge"), std::string::npos) << engine_error(s);
  }
  {
    auto s = spec;
    s.loads.push_back({0, -1, 1e-5, 0.1, 0.0});
    EXPECT_NE(engine_error(s).find("load.boundary = \"x-\": a periodic box is deformed through its high faces"), std::string::npos);
  }
  {
    auto s = spec;
    // eq. 117: eta0 = gamma0 / (2 m12) = gamma0 / m exceeds omega0 = sqrt(k / m12) = 1.4e5 1/s for
    // gamma0 > 1.43 kg/s (m = 1.03e-5 kg)
    s.material.dashpot = 10.0;
    EXPECT_NE(engine_error(s).find("material.dashpot = 10: the contact is overdamped"), std::string::npos) << engine_error(s);
  }
  {
    auto s = spec;
    s.initial_velocity.resize(3);
    EXPECT_NE(engine_error(s).find("initial velocity: 3 vectors for 48 spheres"), std::string::npos);
  }
}
