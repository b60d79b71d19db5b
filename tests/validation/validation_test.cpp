// The validation framework itself: formulas, the case loader's errors, and the stage log that shows a
// volume-fraction case runs no dynamics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lib/math/scalar.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/expression.hpp"
#include "lib/validation/runner.hpp"

namespace gv = grainproof::validation;

namespace {
std::string write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "grainproof_validation_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / (name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}
}  // namespace

TEST(Formula, EvaluatesWithVariablesAndLookups) {
  std::map<std::string, double> vars{{"k", 1e5}, {"delta", 1e-6}, {"l", 2.139e-3}, {"row", 3}};
  std::string seen;
  gv::Lookup lk = [&](const std::string& f, const std::string& p) {
    seen = f + ":" + p;
    return std::string("0.5");
  };
  // exact in binary: 0.5 * 2^3 = 4
  EXPECT_EQ(gv::Formula<double>("theory('x/{row}') * 2^3", vars, lk).evaluate(), 4.0);
  EXPECT_EQ(seen, "theory:x/3");
  EXPECT_EQ(gv::Formula<double>("-(1 - 3) / 4", vars, lk).evaluate(), 0.5);
  EXPECT_THROW(gv::Formula<double>("k * kk", vars, lk).evaluate(), std::invalid_argument);
  EXPECT_THROW(gv::Formula<double>("k^0.5", vars, lk).evaluate(), std::invalid_argument);
  EXPECT_THROW(gv::Formula<double>("(k", vars, lk).evaluate(), std::invalid_argument);
}

TEST(Formula, QuadLiteralsAreReadInQuad) {
  std::map<std::string, grainproof::math::quad> vars;
  gv::Lookup lk = [](const std::string&, const std::string&) { return std::string("0.1"); };
  // 0.1 read in quad differs from the double 0.1 by ~5.5e-18: a double detour would show here
  const auto q = gv::Formula<grainproof::math::quad>("theory('x') - 0.1", vars, lk).evaluate();
  EXPECT_EQ(q, 0);
  const auto d = gv::Formula<grainproof::math::quad>("theory('x')", vars, lk).evaluate() - grainproof::math::quad(0.1);
  EXPECT_GT(abs(d), 1e-18);
}

TEST(CaseLoader, RejectsBadCasesWithTheFieldAndRule) {
  const std::string good_head = "name = \"c1\"\ntitle = \"t\"\nwhere = \"w\"\nlabels = [\"quick\"]\n[[run]]\nscene = \"s.toml\"\n";
  auto msg = [](const std::string& path) {
    try {
      gv::load_case(path);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg(write_case("c1", good_head)).find("check: is required"), std::string::npos);
  EXPECT_NE(msg(write_case("c2", good_head)).find("name = \"c1\": must equal the file name"), std::string::npos);
  const std::string chk = "[[check]]\nobservable = \"x\"\nreference = \"1\"\ntolerance = 1e-3\nreason = \"round-off of x\"\n";
  EXPECT_NO_THROW(gv::load_case(write_case("c1", good_head + chk)));
  EXPECT_NE(msg(write_case("c1", good_head + chk + "tolerence = 1\n")).find("check[0].tolerence = 1: unknown key"), std::string::npos);
  EXPECT_NE(
      msg(write_case("c1", good_head + "[[check]]\nobservable = \"x\"\nreference = \"1\"\ntolerance = -1\nreason = \"round-off of x\"\n"))
          .find("check[0].tolerance = -1: must be > 0"),
      std::string::npos);
  std::string bad_label = good_head;
  bad_label.replace(bad_label.find("quick"), 5, "slow");
  EXPECT_NE(msg(write_case("c1", bad_label + chk)).find("labels = \"slow\": each label must be"), std::string::npos);
}

// A case that asks only for the volume fraction builds the packing and the engine and takes no time
// step; with measure_saving the scene's dynamics is timed separately and reported as the saving.
TEST(Runner, VolumeFractionCaseRunsNoDynamics) {
  const std::string root = GRAINPROOF_SOURCE_DIR;
  auto c = gv::load_case(root + "/verify/cases/table8_volume_fraction.toml");
  c.runs.resize(1);
  c.measure_saving = false;
  const auto r = gv::run_case(c, {root, {}});
  ASSERT_TRUE(r.pass) << r.failure;
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].steps, 0);
  for (const auto& s : r.runs[0].stages) EXPECT_EQ(s.name.find("dynamics"), std::string::npos) << s.name;
  c.measure_saving = true;
  const auto m = gv::run_case(c, {root, {}});
  ASSERT_TRUE(m.pass) << m.failure;
  EXPECT_EQ(m.runs[0].steps, 0);         // the observables still come from no time step
  EXPECT_GT(m.runs[0].saving_steps, 0);  // the scene's own run phase, timed only
  EXPECT_GE(m.runs[0].saving_seconds, 0.0);
}

// The judge can fail: the same volume-fraction run against a wrong reference fails.
TEST(Runner, DisagreementFails) {
  const std::string root = GRAINPROOF_SOURCE_DIR;
  auto c = gv::load_case(root + "/verify/cases/table8_volume_fraction.toml");
  c.runs.resize(1);
  c.measure_saving = false;
  c.checks[0].reference = "theory('volume_fraction')";  // pi/(3 sqrt2), overlap neglected: 0.14 % off
  const auto r = gv::run_case(c, {root, {}});
  EXPECT_FALSE(r.pass);
  ASSERT_EQ(r.checks.size(), 1u);
  EXPECT_GT(std::abs(r.checks[0].deviation), 1e-3);
}
