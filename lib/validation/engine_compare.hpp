// A case judged on two engines: grainproof's own and another (an EngineAdapter), each by the same observables,
// references and tolerances; and where they part when the other engine fails a case that grainproof passes:
// the first check (in the case file's order, over every run) whose verdicts differ, both simulated values, their
// relative difference, and the known causes the other engine's adapter lists for the scene.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/validation/case.hpp"
#include "lib/validation/engine_adapter.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::validation {

struct Parting {
  bool parts = false;  // the other engine fails a case grainproof passes
  std::string run;     // the run and the check's observable where they part first
  std::string observable;
  std::size_t check_index = 0;       // into CaseResult::checks
  double grainproof = 0, other = 0;  // the two simulated values
  double difference = 0;             // (other - grainproof) / |grainproof| (absolute when grainproof's is 0)
  double largest_difference = 0;     // the largest such difference over all checks (also when they do not part)
  std::string largest_at;            // its observable
  std::vector<std::string> causes;   // the adapter's known differences for the scene
  std::string text;                  // one sentence for the table
};

struct EngineComparison {
  CaseResult grainproof, other;
  Parting parting;
};

// Runs the case on `other` and on grainproof's engine (also when the other cannot run it: the pages show grainproof's).
EngineComparison compare_engines(const Case& c, const RunnerOptions& options, const EngineAdapter& other);
Parting where_they_part(const CaseResult& grainproof, const CaseResult& other);

// The Markdown table of a session on another engine: per check grainproof's and the other's value, verdicts, the
// exact theory; cases the other engine cannot run with the reason; where they part.
std::string comparison_table(const std::vector<EngineComparison>& results);
// The JSON of one case: the other engine's result (to_json) with "engine", "grainproof" (grainproof's to_json)
// and "parting".
nlohmann::json to_json(const EngineComparison& r);

}  // namespace grainproof::validation
