// Scene files: every shipped scene parses; each rule gives an error naming file, key, value and rule;
// unknown keys suggest the nearest valid key.
#include <gtest/gtest.h>

#include "tests/fixtures/scenes.hpp"

#include <filesystem>
#include <string>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"

namespace io = grainproof::io;

namespace {

const std::string kBase = grainproof::testing::minimal_periodic_scene();

std::string error_of(const std::string& text) { return grainproof::testing::scene_error_of(text); }

std::string replace(std::string s, const std::string& from, const std::string& to) {
  return grainproof::testing::replace_once(std::move(s), from, to);
}

}  // namespace

TEST(SceneFile, EveryShippedSceneParsesAndBuildsAnEngineSpec) {
  std::size_t count = 0;
  for (const auto& f : std::filesystem::recursive_directory_iterator(std::string(GRAINPROOF_SOURCE_DIR) + "/scenes")) {
    if (f.path().extension() != ".toml") continue;
    SCOPED_TRACE(f.path().string());
    const auto sc = io::parse_scene_file(f.path().string());
    EXPECT_GT(sc.system.packing.size(), 0u);
    EXPECT_FALSE(sc.description.empty());
    // The time step rule holds for each: auto = t_c / 50 below the stability limit.
    const double tc = grainproof::dem::Engine<double>::contact_time(sc.system);
    EXPECT_LT(tc / 50, grainproof::dem::Engine<double>::stability_limit(sc.system));
    ++count;
  }
  EXPECT_GE(count, 33u);  // Tables 6 (11), 8 (7), 23 (12), Figs. 29-32 and Table 10 (3)
}

TEST(SceneFile, ParsesTheIssueExample) {
  const auto sc = io::parse_scene(std::string(kBase) + R"(
[[load]]
boundary = "x+"
amplitude = 1e-5
period = 0.1

[output]
every = 0.01
observables = ["energy", "stress", "contacts", "positions"]
files = ["ene", "fstat", "data"]
)",
                                  "ok.toml");
  EXPECT_EQ(sc.system.packing.size(), 48u);
  ASSERT_EQ(sc.system.loads.size(), 1u);
  EXPECT_EQ(sc.system.loads[0].axis, 0);
  EXPECT_EQ(sc.system.loads[0].side, 1);
  EXPECT_TRUE(sc.dt_auto);
  EXPECT_TRUE(sc.output.writes("fstat"));
  EXPECT_TRUE(sc.output.wants("positions"));
  EXPECT_EQ(sc.output.digits, 17);
}

TEST(SceneFile, UnknownKeysSuggestTheNearestValidKey) {
  EXPECT_EQ(error_of(replace(kBase, "lattice =", "lattise =")),
            "bad.toml: packing.lattise = \"hcp\": unknown key; did you mean packing.lattice?");
  EXPECT_EQ(error_of(replace(kBase, "dashpot =", "dashpott =")),
            "bad.toml: material.dashpott = 0.040000000000000001: unknown key; did you mean material.dashpot?");
  EXPECT_NE(error_of(std::string(kBase) + "[outptu]\nevery = 1\n").find("outptu"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "[outptu]\nevery = 1\n").find("did you mean output?"), std::string::npos);
}

TEST(SceneFile, EachRuleHasAClearError) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"n = 3", "n = 2", "bad.toml: packing.n = 2: a periodic HCP needs at least 3 spheres a row"},
      {"q = 2", "q = 1", "packing.q = 1: a periodic HCP needs at least 2 A/B layer pairs"},
      {"n = 3", "n = 3.5", "bad.toml: packing.n = 3.5: must be an integer"},
      {"radius = 1.07e-3", "radius = -1.0", "bad.toml: packing.radius = -1: must be > 0"},
      {"overlap = 1e-6", "overlap = 2e-3", "bad.toml: packing.overlap = 0.002: must be smaller than packing.radius"},
      {"lattice = \"hcp\"", "lattice = \"hpc\"",
       "packing.lattice = \"hpc\": must be one of \"hcp\", \"fcc\", \"sc\", \"hex2d\", \"square2d\", \"random\"; did you mean \"hcp\"?"},
      {"boundary = \"periodic\"", "boundary = \"wall\"", "did you mean \"walls\"?"},
      {"stiffness = 1e5", "stiffness = 0", "bad.toml: material.stiffness = 0: must be > 0"},
      {"stiffness = 1e5", "stiffness = \"stiff\"", "bad.toml: material.stiffness = \"stiff\": must be a number"},
      {"dt = \"auto\"", "dt = \"fast\"", "run.dt = \"fast\": must be \"auto\""},
      {"duration = 1e-4\n", "", "bad.toml: run.duration: missing (required)"},
      {"dt = \"auto\"", "dt = \"auto\"\nprecision = \"float\"",
       "run.precision = \"float\": must be one of \"double\", \"quad\", \"mpfr50\""},
      {"[material]", "[material]\nbackground_damping = -1.0", "material.background_damping = -1: must be >= 0"},
      {"n = 3", "n = 3\nn2 = 3", "packing.n2 = 3: unknown key; did you mean packing.n?"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(replace(kBase, c.from, c.to));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "got: " << msg;
  }
  // Loads and outputs.
  EXPECT_NE(error_of(std::string(kBase) + "[[load]]\nboundary = \"x-\"\namplitude = 1e-5\nperiod = 0.1\n")
                .find("load.boundary = \"x-\": must be one of \"x+\", \"y+\", \"z+\""),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(kBase) + "[[load]]\nboundary = \"x+\"\namplitude = 1e-5\nperiod = 0\n").find("load.period = 0: must be > 0"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "[[load]]\nboundary = \"x+\"\namplitude = 1e-5\nperod = 0.1\n").find("did you mean load.period?"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "[output]\nobservables = [\"energie\"]\n").find("did you mean \"energy\"?"), std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "[output]\nfiles = [\"c3d\"]\n").find("output.files = \"c3d\": each entry must be one of"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kBase) + "[output]\nobservables = [\"wall_forces\"]\n").find("needs packing.boundary = \"walls\""),
            std::string::npos);
  EXPECT_NE(error_of("[packing\n").find("bad.toml:1:"), std::string::npos);  // TOML syntax errors carry line:column
  EXPECT_NE(error_of("").find("[packing]: missing table"), std::string::npos);
}

TEST(SceneFile, EditDistance) {
  EXPECT_EQ(io::edit_distance("lattice", "lattise"), 1u);
  EXPECT_EQ(io::edit_distance("", "abc"), 3u);
  EXPECT_EQ(io::edit_distance("kitten", "sitting"), 3u);
}
