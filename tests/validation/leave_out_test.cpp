// Leave out what a scene does not need (issue 5): the runner's stage log shows that a volume-fraction case
// takes no time step and builds no tessellation, and that a best-fit case builds no Delaunay and no power
// diagram; the time saved is measured (setup.measure_saving, setup.measure_tessellation_saving).
#include <gtest/gtest.h>

#include <string>

#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"

namespace gv = grainproof::validation;

namespace {

bool has(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }
bool timed_only(const std::string& s) { return has(s, "timed for the saving only"); }

const gv::RunRecord& only_run(const gv::CaseResult& r) {
  EXPECT_TRUE(r.pass) << r.failure;
  EXPECT_EQ(r.runs.size(), 1u);
  return r.runs.at(0);
}

}  // namespace

TEST(LeaveOut, VolumeFractionRunsNoDynamicsAndNoTessellation) {
  const std::string root = GRAINPROOF_SOURCE_DIR;
  auto c = gv::load_case(root + "/verify/cases/leave_out_volume_fraction.toml");
  const auto result = gv::run_case(c, {root, {}});
  const auto& run = only_run(result);
  EXPECT_EQ(run.steps, 0);  // the observables come from no time step
  bool timed = false;
  for (const auto& s : run.stages) {
    if (timed_only(s.name)) {  // the scene's own dynamics, timed for the report only
      timed = true;
      EXPECT_TRUE(has(s.name, "dynamics")) << s.name;
      continue;
    }
    EXPECT_FALSE(has(s.name, "dynamics")) << s.name;
    EXPECT_FALSE(has(s.name, "strain")) << s.name;
    EXPECT_FALSE(has(s.name, "Delaunay") || has(s.name, "power diagram") || has(s.name, "tessellation")) << s.name;
    EXPECT_FALSE(has(s.name, "contact network")) << s.name;
  }
  EXPECT_TRUE(timed);
  EXPECT_GT(run.saving_steps, 0);
  EXPECT_GT(run.saving_seconds, 0.0);
}

TEST(LeaveOut, BestFitBuildsNoTessellation) {
  const std::string root = GRAINPROOF_SOURCE_DIR;
  auto c = gv::load_case(root + "/verify/cases/leave_out_bestfit.toml");
  const auto result = gv::run_case(c, {root, {}});
  const auto& run = only_run(result);
  bool bestfit = false, bagi_timed = false, satake_timed = false;
  for (const auto& s : run.stages) {
    bestfit = bestfit || has(s.name, "strain bestfit");
    EXPECT_FALSE(has(s.name, "strain bagi") || has(s.name, "strain satake")) << s.name;
    if (has(s.name, "Delaunay") || has(s.name, "power diagram")) {
      EXPECT_TRUE(timed_only(s.name)) << "a tessellation that an observable used: " << s.name;
      bagi_timed = bagi_timed || has(s.name, "Bagi");
      satake_timed = satake_timed || has(s.name, "Satake");
      EXPECT_GT(s.seconds, 0.0);
    }
  }
  EXPECT_TRUE(bestfit);
  EXPECT_TRUE(bagi_timed && satake_timed);
}

// The control: the same case asking also for Bagi runs the Delaunay as a real stage, so the stage names the
// tests above look for are the ones the runner writes (the assertions can fail).
TEST(LeaveOut, AskingForBagiBuildsTheDelaunay) {
  const std::string root = GRAINPROOF_SOURCE_DIR;
  auto c = gv::load_case(root + "/verify/cases/leave_out_bestfit.toml");
  c.measure_tessellation_saving = false;
  c.runs[0].vars.clear();
  auto ck = c.checks[0];
  ck.observable = "strain_bagi_11", ck.reference = "strain_imposed", ck.tolerance = 1e-9;
  c.checks.push_back(ck);
  const auto result = gv::run_case(c, {root, {}});
  const auto& run = only_run(result);
  bool delaunay = false;
  for (const auto& s : run.stages) delaunay = delaunay || (has(s.name, "strain bagi") && has(s.name, "Delaunay") && !timed_only(s.name));
  EXPECT_TRUE(delaunay);
  // measure_tessellation_saving with a Bagi observable is refused: nothing is left out
  c.measure_tessellation_saving = true;
  const auto refused = gv::run_case(c, {root, {}});
  EXPECT_FALSE(refused.pass);
  EXPECT_NE(refused.failure.find("measure_tessellation_saving"), std::string::npos) << refused.failure;
}
