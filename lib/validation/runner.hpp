// Runs validation cases: each run of a case goes through the simulation protocol of `grainproof run`
// (lib/sim/protocol.hpp) in the scene's precision, the
// stages that ran are logged (so a case can show what it left out), the observables are measured and
// every check is judged against its exact reference. The thesis' printed value is reported beside,
// never judged.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/io/scene.hpp"
#include "lib/sim/probe.hpp"
#include "lib/validation/case.hpp"

namespace grainproof::validation {

struct Stage {
  std::string name;  // "scene", "engine setup", "dynamics", "dynamics (timed for the saving only)"
  double seconds = 0;
  long long steps = 0;
};

struct CheckResult {
  std::string run;  // the run's label: scene stem and sweep value
  const Check* check = nullptr;
  double simulated = 0, reference = 0, deviation = 0;  // deviation evaluated in the run's precision
  std::string simulated_decimal, reference_decimal;    // all digits of the run's precision
  bool pass = false;
  bool has_thesis = false;
  double thesis = 0, thesis_vs_simulated = 0, thesis_vs_reference = 0;  // relative (or percentage points)
  std::string note;
  std::size_t run_index = 0;  // the run (CaseResult::runs) it was measured in
};

// A small table of samples of one run (the reports plot it): columns and rows, thinned to <= 201 rows.
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct RunRecord {
  std::string label, scene, precision;
  long long N = 0, steps = 0;
  double dt = 0, seconds = 0, saving_seconds = -1;
  long long saving_steps = 0;  // saving: time of the dynamics left out (measure_saving)
  std::vector<Stage> stages;
  std::string error;  // the engine's message when the run was refused or stopped
  // "relaxation" (t, E_kin, E_pot at each relax check), "samples" (t, E_kin, E_pot when samples > 1),
  // "stress_strain" (imposed strain, sigma_11, sigma_22, sigma_33 over the loading half period)
  std::vector<std::pair<std::string, Series>> series;
};

struct CaseResult {
  std::string name, title, where, report;
  std::string engine = "grainproof";           // the adapter's name (engine_adapter.hpp)
  std::string not_run;                         // non-empty: the engine cannot run the case, and why (no check was judged)
  std::vector<std::string> known_differences;  // the adapter's known causes of differences from grainproof's engine
  std::vector<std::string> labels;
  bool pass = false;
  double seconds = 0;
  std::vector<RunRecord> runs;
  std::vector<CheckResult> checks;
  std::string failure;  // why the case failed outside a check (unexpected error, sweep spread)
};

class EngineAdapter;  // engine_adapter.hpp

struct RunnerOptions {
  std::string root;                       // repository root: scene paths in cases are relative to it
  sim::Probe probe;                       // testing: sees every event and step of each run's protocol (lib/sim/probe.hpp); empty = none
  const EngineAdapter* engine = nullptr;  // the engine the case runs on (engine_adapter.hpp); nullptr: grainproof's own
};

CaseResult run_case(const Case& c, const RunnerOptions& options);

// The scene of one run of a case as run_case builds it (overrides, sweep value `sweep` when the case sweeps, dt):
// what another engine must run for the file-only adapters (engine_adapter.hpp).
io::Scene run_scene(const Case& c, std::size_t run, std::size_t sweep, const RunnerOptions& options);

// The Markdown summary table of a verify session and its JSON form.
std::string summary_table(const std::vector<CaseResult>& results);
nlohmann::json to_json(const CaseResult& r);

// Velocity Verlet stability of a crystal: the periodic HCP with nearest-neighbour springs k has its
// highest normal mode at omega_max^2 = 8 k / m (every contact stretched at 1 - cos = 2; the 12 normals
// give sum n n = 4 I), twice omega0 = sqrt(k / m12) of a single contact, so dt < 2 / omega_max =
// 1 / omega0 = half of Engine::stability_limit.

}  // namespace grainproof::validation
