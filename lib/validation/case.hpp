// A validation case (verify/cases/NAME.toml, format in verify/cases/README.md): which scene(s) to run, what to
// measure, the reference it must agree with (a formula over the exact theory), the thesis' printed
// value to report beside it, and the tolerance with its reason. Loading checks every key; an error
// names the file, the key, the value and the rule.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace grainproof::validation {

// One run: a scene (path relative to the repository root) and integer variables for the formulas
// (e.g. row = 3 for the Table 6 row of that scene).
struct CaseRun {
  std::string scene;
  std::vector<std::pair<std::string, long long>> vars;
};

// One comparison, evaluated for every run of the case.
struct Check {
  std::string observable;  // a formula over the observables and run variables (verify/cases/README.md)
  std::string reference;   // a formula over theory('path') and the run variables
  // What the reference is (the results' "reference_kind", the pages' column): "exact" (exact theory: the
  // value the observable must have), "prediction" (a formula that predicts it exactly from quantities of
  // the same run, e.g. a selection's lever on the reference lattice), "bound" (a bound the value must stay
  // within, not its value).
  std::string reference_kind = "exact";
  std::string expect = "agree";  // "agree": |deviation| <= tolerance; "differ": |deviation| > tolerance
  double tolerance = 0.0;
  bool relative = true;                      // deviation = (sim - ref)/ref, or sim - ref when "absolute"
  std::string reason;                        // why the tolerance is what it is
  std::string thesis;                        // optional formula over printed('path'): reported, never judged
  bool thesis_is_percent_deviation = false;  // the printed value is |sim/ref - 1| in % (not a value)
  double sweep_spread = -1.0;                // > 0: all runs must give the same observable to this relative spread
};

struct Case {
  std::string path, name, title, where;
  std::string report = "other";     // the reports/ page this case's results go to (e.g. "table23")
  std::vector<std::string> labels;  // "quick", "full"
  std::vector<CaseRun> runs;
  nlohmann::json overrides = nlohmann::json::object();  // "table.key" -> value, applied to every scene
  std::string sweep_key;                                // e.g. "material.stiffness": one run per value, per scene
  std::vector<double> sweep_values;
  bool time_scale_with_stiffness = false;    // sweep: scale every time (and the dashpot) to keep k t^2/m
  bool dynamics = true;                      // false: build the packing and the engine only (no time step)
  bool measure_saving = false;               // with dynamics = false: also time the scene's dynamics
  bool measure_tessellation_saving = false;  // strain without Bagi/Satake: also time their tessellations
  double dt_factor = 0.0;                    // > 0: dt = dt_factor * the limit named by dt_limit
  std::string dt_limit = "engine";           // "engine" (Engine::stability_limit) | "two_body" (2/omega0 of one contact)
  int samples = 101;                         // state samples over the run (stress-strain slopes, energies)
  std::string expect_error;                  // non-empty: the run must be refused/stopped with this in its message
  std::vector<Check> checks;
};

Case load_case(const std::string& path);
// Every *.toml under dir, sorted by name.
std::vector<Case> load_cases(const std::string& dir);

}  // namespace grainproof::validation
