// The summary table (Markdown) of a verify session and the JSON of a case's results.
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "lib/validation/runner.hpp"

namespace grainproof::validation {

namespace {
std::string g(double x, int prec = 6) {
  std::ostringstream os;
  os << std::setprecision(prec) << x;
  return os.str();
}
}  // namespace

std::string summary_table(const std::vector<CaseResult>& results) {
  std::ostringstream os;
  os << "| case | run | observable | simulated | exact theory | deviation | tolerance | status | thesis | thesis vs sim | time (s) |\n";
  os << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  int passed = 0;
  double total = 0;
  for (const auto& r : results) {
    passed += r.pass;
    total += r.seconds;
    for (const auto& run : r.runs) {
      if (!run.error.empty())
        os << "| " << r.name << " | " << run.label << " | refused/stopped as expected | | | | | " << (r.pass ? "PASS" : "FAIL") << " | | | "
           << g(run.seconds, 3) << " |\n";
      if (run.saving_seconds >= 0)
        os << "| " << r.name << " | " << run.label << " | (no dynamics: saved " << g(run.saving_seconds, 3) << " s of " << run.saving_steps
           << " steps) | | | | | | | | |\n";
    }
    for (const auto& c : r.checks) {
      const Check& ck = *c.check;
      os << "| " << r.name << " | " << c.run << " | `" << ck.observable << "` | " << g(c.simulated, 10) << " | " << g(c.reference, 10)
         << " | " << g(c.deviation, 3) << (ck.relative ? " rel" : " abs") << " | " << (ck.expect == "agree" ? "<= " : "> ")
         << g(ck.tolerance, 3) << " | " << (c.pass ? "PASS" : "FAIL") << " | "
         << (c.has_thesis ? g(c.thesis, 6) + (ck.thesis_is_percent_deviation ? " %" : "") : "") << " | "
         << (c.has_thesis ? g(c.thesis_vs_simulated, 3) + (ck.thesis_is_percent_deviation ? " pp" : "") : "") << " | " << g(r.seconds, 3)
         << " |\n";
    }
    if (!r.not_run.empty()) os << "| " << r.name << " | | not run on " << r.engine << ": " << r.not_run << " | | | | | NOT RUN | | | |\n";
    if (!r.failure.empty()) os << "| " << r.name << " | | " << r.failure << " | | | | | FAIL | | | " << g(r.seconds, 3) << " |\n";
  }
  os << "\n" << passed << " of " << results.size() << " cases passed in " << g(total, 4) << " s\n";
  return os.str();
}

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["name"] = r.name, j["title"] = r.title, j["where"] = r.where, j["report"] = r.report, j["labels"] = r.labels;
  j["pass"] = r.pass, j["seconds"] = r.seconds;
  if (r.engine != "grainproof") j["engine"] = r.engine;  // grainproof's own JSON stays as it was
  if (!r.not_run.empty()) j["not_run"] = r.not_run;
  if (!r.known_differences.empty()) j["known_differences"] = r.known_differences;
  if (!r.failure.empty()) j["failure"] = r.failure;
  for (const auto& run : r.runs) {
    nlohmann::json rj{{"label", run.label}, {"scene", run.scene}, {"precision", run.precision}, {"N", run.N},
                      {"steps", run.steps}, {"dt", run.dt},       {"seconds", run.seconds}};
    for (const auto& s : run.stages) rj["stages"].push_back({{"name", s.name}, {"seconds", s.seconds}, {"steps", s.steps}});
    if (run.saving_seconds >= 0) rj["saving_seconds"] = run.saving_seconds, rj["saving_steps"] = run.saving_steps;
    if (!run.error.empty()) rj["error"] = run.error;
    for (const auto& [name, s] : run.series) rj["series"][name] = {{"columns", s.columns}, {"rows", s.rows}};
    j["runs"].push_back(rj);
  }
  for (const auto& c : r.checks) {
    const Check& ck = *c.check;
    nlohmann::json cj{{"run", c.run},
                      {"observable", ck.observable},
                      {"reference", ck.reference},
                      {"reference_kind", ck.reference_kind},
                      {"expect", ck.expect},
                      {"simulated", c.simulated_decimal},
                      {"exact_theory", c.reference_decimal},
                      {"deviation", c.deviation},
                      {"tolerance", ck.tolerance},
                      {"tolerance_kind", ck.relative ? "relative" : "absolute"},
                      {"reason", ck.reason},
                      {"pass", c.pass},
                      {"run_index", c.run_index}};
    if (c.has_thesis) {
      cj["thesis"] = c.thesis;
      cj["thesis_formula"] = ck.thesis;
      // relative differences: left out where undefined (a reference or a value of 0), never a null in the file
      if (std::isfinite(c.thesis_vs_simulated))
        cj[ck.thesis_is_percent_deviation ? "thesis_minus_simulated_pp" : "thesis_vs_simulated"] = c.thesis_vs_simulated;
      if (!ck.thesis_is_percent_deviation && std::isfinite(c.thesis_vs_reference)) cj["thesis_vs_theory"] = c.thesis_vs_reference;
    }
    if (!c.note.empty()) cj["note"] = c.note;
    j["checks"].push_back(cj);
  }
  return j;
}

}  // namespace grainproof::validation
