// One protocol for `grainproof run` and `grainproof verify` (lib/sim/protocol.hpp): the same scene run through
// sim::run_scene (what `grainproof run` calls) and through the validation runner (validation::run_case, what
// `grainproof verify` calls) passes through the same states, bit for bit, at every step: positions, velocities,
// kinetic and potential energy, stress and box. A probe (lib/sim/probe.hpp) records them in each path; the
// series each path records for its own user (summary.json's series; the runner's samples, relaxation and
// stress-strain series) must agree where they name the same step. Scenes: a periodic box with a load (no
// relaxation), and a wall packing with [relax] and a moving wall, ended once by the time limit and once by calm.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "lib/io/scene.hpp"
#include "lib/sim/probe.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/sim/run_scene.hpp"
#include "lib/sim/schedule.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof {
namespace {

namespace fs = std::filesystem;

// A periodic HCP compressed along x by one load; dt fixed so that the runner's 21 samples over the 200 run
// steps (every 10 steps) fall on the output steps (output.every = 10 dt).
const char* kPeriodic = R"(
description = "protocol test: periodic box with a load"
[packing]
lattice = "hcp"
boundary = "periodic"
n = 4
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2
[run]
duration = 2e-5
dt = 1e-7
[initial]
random_velocity = 1e-4
seed = 5
[[load]]
boundary = "x+"
amplitude = 1e-7
period = 4e-5
[output]
every = 1e-6
observables = ["energy", "stress"]
)";

// A damped wall packing with [relax] (checked every 2e-5 s, the outputs at the same steps) and a moving wall.
std::string wall_scene(double kinetic_energy_below) {
  std::ostringstream os;
  os.precision(17);
  os << R"(
description = "protocol test: walls with a relaxation and a load"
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
duration = 1e-4
dt = "auto"
[initial]
random_velocity = 1e-3
seed = 3
[relax]
kinetic_energy_below = )"
     << kinetic_energy_below << R"(
time_limit = 1e-4
check_every = 2e-5
[[load]]
boundary = "z+"
amplitude = 1e-6
period = 1e-4
[output]
every = 2e-5
observables = ["energy", "stress"]
)";
  return os.str();
}

// Every number of a state with all the digits of its type (equal strings: equal bits).
template <class T>
std::string state_of(const dem::Engine<T>& e) {
  std::ostringstream os;
  os.precision(std::numeric_limits<T>::max_digits10);
  os << e.steps() << " t " << e.time() << " ke " << e.kinetic_energy() << " pe " << e.potential_energy() << " stress";
  const auto s = e.stress();
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q) os << " " << s(p, q);
  for (const auto& b : e.box_high()) os << " " << b;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const auto x = e.position(i), v = e.velocity(i);
    os << "\n" << x[0] << " " << x[1] << " " << x[2] << " " << v[0] << " " << v[1] << " " << v[2];
  }
  return os.str();
}

struct Trace {
  std::vector<std::pair<sim::Event, std::string>> events;
  sim::Probe probe() {
    return [this](sim::Event ev, sim::EngineRef ref) { std::visit([&](const auto* e) { events.emplace_back(ev, state_of(*e)); }, ref); };
  }
  std::size_t count(sim::Event ev) const {
    std::size_t n = 0;
    for (const auto& [e, s] : events) n += e == ev;
    return n;
  }
};

struct Paths {
  Trace run, verify;
  nlohmann::json summary;
  validation::CaseResult result;
};

fs::path tmpdir(const std::string& name) {
  auto p = fs::temp_directory_path() / ("grainproof_protocol_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// The scene text through both paths, each with a probe; overrides (the case's setup.override) change the
// runner's scene only (the negative control).
Paths run_both(const std::string& name, const std::string& text, int samples, const nlohmann::json& overrides = nlohmann::json::object()) {
  const fs::path dir = tmpdir(name);
  { std::ofstream(dir / "scene.toml") << text; }
  Paths p;
  sim::RunOptions ro;
  ro.out_dir = (dir / "out").string();
  ro.probe = p.run.probe();
  const auto rr = sim::run_scene(io::parse_scene_file((dir / "scene.toml").string()), ro);
  EXPECT_TRUE(rr.completed);
  p.summary = rr.summary;
  validation::Case c;
  c.path = (dir / "case.toml").string();
  c.name = name;
  c.runs = {{"scene.toml", {}}};
  c.samples = samples;
  c.overrides = overrides;
  validation::RunnerOptions vo;
  vo.root = dir.string();
  vo.probe = p.verify.probe();
  p.result = validation::run_case(c, vo);
  EXPECT_TRUE(p.result.pass) << p.result.failure;
  fs::remove_all(dir);
  return p;
}

// The first event at which the two paths' states differ (none: the same trajectory, event for event).
std::optional<std::size_t> first_divergence(const Paths& p) {
  const std::size_t n = std::min(p.run.events.size(), p.verify.events.size());
  for (std::size_t k = 0; k < n; ++k)
    if (p.run.events[k] != p.verify.events[k]) return k;
  if (p.run.events.size() != p.verify.events.size()) return n;
  return std::nullopt;
}

void expect_same_trajectory(const Paths& p) {
  ASSERT_GT(p.run.events.size(), 10u);
  const auto k = first_divergence(p);
  EXPECT_FALSE(k) << "the paths diverge at event " << *k << ":\n" << p.run.events[*k].second << "\n" << p.verify.events[*k].second;
}

const validation::Series* series(const validation::RunRecord& r, const std::string& name) {
  for (const auto& [n, s] : r.series)
    if (n == name) return &s;
  return nullptr;
}

// The rows of a runner series (t, E_kin, E_pot) at the times summary.json's series has: the same numbers.
std::size_t expect_energies_agree(const nlohmann::json& summary, const validation::Series& s) {
  const auto& js = summary.at("series");
  std::map<double, std::size_t> at;
  for (std::size_t k = 0; k < js.at("time").size(); ++k) at[js["time"][k].get<double>()] = k;
  std::size_t matched = 0;
  for (const auto& row : s.rows) {
    const auto it = at.find(row[0]);
    if (it == at.end()) continue;
    ++matched;
    EXPECT_EQ(row[1], js["kinetic_energy"][it->second].get<double>()) << "t = " << row[0];
    EXPECT_EQ(row[2], js["potential_energy"][it->second].get<double>()) << "t = " << row[0];
  }
  return matched;
}

TEST(Protocol, ScheduleIsTheStepCountsOfTheScene) {
  const auto sc = io::parse_scene(wall_scene(1e-30), "walls.toml");
  const sim::Schedule s = sim::schedule(sc, 1e-7);
  EXPECT_TRUE(s.relax);
  EXPECT_EQ(s.relax_check, 200);
  EXPECT_EQ(s.relax_limit, 1000);
  EXPECT_EQ(s.run_steps, 1000);
  EXPECT_EQ(s.output_every, 200);
  EXPECT_EQ(sim::interval_steps(0.0, 1e-7), 0);
  EXPECT_EQ(sim::interval_steps(1e-9, 1e-7), 1);  // at least one step
}

TEST(Protocol, PeriodicLoadRunAndVerifyAreBitIdentical) {
  const Paths p = run_both("periodic", kPeriodic, 21);
  expect_same_trajectory(p);
  EXPECT_EQ(p.run.count(sim::Event::step), 200u);
  EXPECT_EQ(p.run.count(sim::Event::relaxed), 0u);
  ASSERT_EQ(p.result.runs.size(), 1u);
  const auto& rec = p.result.runs[0];
  // the runner's 21 samples are summary.json's 21 outputs (every 10 steps from step 0)
  const auto* samples = series(rec, "samples");
  ASSERT_NE(samples, nullptr);
  EXPECT_EQ(samples->rows.size(), 21u);
  EXPECT_EQ(expect_energies_agree(p.summary, *samples), 21u);
  // the stress-strain series: the stress diagonal of summary.json's series at the same steps
  const auto* ss = series(rec, "stress_strain");
  ASSERT_NE(ss, nullptr);
  const auto& stress = p.summary["series"]["stress"];
  ASSERT_EQ(ss->rows.size(), stress.size());  // the load starts at 0 and its half period is the run
  for (std::size_t k = 0; k < ss->rows.size(); ++k)
    for (std::size_t q = 0; q < 3; ++q) EXPECT_EQ(ss->rows[k][1 + q], stress[k][q][q].get<double>()) << k;
  EXPECT_EQ(rec.steps, p.summary["steps"].get<long long>());
}

// The negative control: the runner's scene with dt one ulp larger (a case override) is another trajectory, and
// the comparison finds it at the first step.
TEST(Protocol, TheComparisonSeesAOneUlpDifferenceInDt) {
  const Paths p = run_both("periodic_ulp", kPeriodic, 21, {{"run.dt", std::nextafter(1e-7, 1.0)}});
  const auto k = first_divergence(p);
  ASSERT_TRUE(k);
  EXPECT_EQ(*k, 2u);  // events 0 and 1 (start, run start) are the state at t = 0, the same packing; 2 is the first step
}

TEST(Protocol, WallRelaxationToTheTimeLimitRunAndVerifyAreBitIdentical) {
  const Paths p = run_both("walls_limit", wall_scene(1e-30), 11);
  expect_same_trajectory(p);
  EXPECT_EQ(p.run.count(sim::Event::relaxed), 1u);
  const auto& rec = p.result.runs[0];
  const auto* relax = series(rec, "relaxation");
  ASSERT_NE(relax, nullptr);
  // E at t = 0, at each check (output times of the run: output.every = relax.check_every) and at the limit (not
  // a multiple of the check interval here: no output there)
  ASSERT_GE(relax->rows.size(), 3u);
  EXPECT_EQ(expect_energies_agree(p.summary, *relax), relax->rows.size() - 1);
  // the relaxation ended at the limit, where the run phase starts: summary.json's relaxed_at
  EXPECT_EQ(relax->rows.back()[0], p.summary["relaxed_at"].get<double>());
  const auto* samples = series(rec, "samples");
  ASSERT_NE(samples, nullptr);
  EXPECT_EQ(samples->rows.back()[1], p.summary["kinetic_energy"].get<double>());  // the final state
  EXPECT_EQ(samples->rows.back()[2], p.summary["potential_energy"].get<double>());
  EXPECT_EQ(rec.steps, p.summary["steps"].get<long long>());
}

TEST(Protocol, WallRelaxationEndedByCalmRunAndVerifyAreBitIdentical) {
  // A threshold just above E_kin at the second check: the relaxation ends calm there (before the limit).
  const Paths first = run_both("walls_probe", wall_scene(1e-30), 11);
  const auto& rows = series(first.result.runs[0], "relaxation")->rows;
  ASSERT_GE(rows.size(), 4u);
  const double below = rows[2][1] * (1 + 1e-9);
  const Paths p = run_both("walls_calm", wall_scene(below), 11);
  expect_same_trajectory(p);
  const auto& relax = series(p.result.runs[0], "relaxation")->rows;
  EXPECT_LE(relax.size(), 3u);  // t = 0 and at most the first two checks
  EXPECT_LT(p.summary["relaxed_at"].get<double>(), first.summary["relaxed_at"].get<double>());
  EXPECT_EQ(relax.back()[0], p.summary["relaxed_at"].get<double>());
  EXPECT_EQ(expect_energies_agree(p.summary, series(p.result.runs[0], "relaxation")[0]), relax.size());
}

}  // namespace
}  // namespace grainproof
