#include "lib/validation/engine_compare.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace grainproof::validation {

namespace {
std::string g(double x, int prec = 6) {
  std::ostringstream os;
  os << std::setprecision(prec) << x;
  return os.str();
}
double relative_difference(double ours, double other) { return ours != 0 ? (other - ours) / std::abs(ours) : other - ours; }
}  // namespace

Parting where_they_part(const CaseResult& ours, const CaseResult& other) {
  Parting p;
  p.causes = other.known_differences;
  if (!other.not_run.empty()) return p;
  const std::size_t n = std::min(ours.checks.size(), other.checks.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double d = relative_difference(ours.checks[i].simulated, other.checks[i].simulated);
    if (std::abs(d) > std::abs(p.largest_difference) || !(d == d))
      p.largest_difference = d, p.largest_at = other.checks[i].check->observable;
  }
  p.parts = ours.pass && !other.pass;
  if (!p.parts) return p;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &a = ours.checks[i], &b = other.checks[i];
    if (a.pass == b.pass) continue;
    p.check_index = i;
    p.run = b.run;
    p.observable = b.check->observable;
    p.grainproof = a.simulated, p.other = b.simulated;
    p.difference = relative_difference(a.simulated, b.simulated);
    std::ostringstream os;
    os << "they part at check " << i + 1 << " (" << b.run << ", `" << p.observable << "`): grainproof " << g(a.simulated, 10) << " (PASS), "
       << other.engine << " " << g(b.simulated, 10) << " (FAIL, deviation " << g(b.deviation, 3) << " against tolerance "
       << g(b.check->tolerance, 3) << "), difference " << g(p.difference, 3) << (a.simulated != 0 ? " relative" : " absolute");
    p.text = os.str();
    return p;
  }
  p.text = "every check has the same verdict on both engines; " + other.engine + " fails outside a check: " + other.failure;
  return p;
}

EngineComparison compare_engines(const Case& c, const RunnerOptions& options, const EngineAdapter& other) {
  EngineComparison r;
  RunnerOptions o = options;
  o.engine = &other;
  r.other = run_case(c, o);
  o.engine = nullptr;
  r.grainproof = run_case(c, o);  // also where the other cannot run: the report pages show grainproof's result
  r.parting = where_they_part(r.grainproof, r.other);
  return r;
}

std::string comparison_table(const std::vector<EngineComparison>& results) {
  std::ostringstream os;
  const std::string eng = results.empty() ? "other" : results.front().other.engine;
  os << "| case | run | observable | exact theory | grainproof | " << eng << " | " << eng << " vs grainproof | tolerance | grainproof | "
     << eng << " |\n|---|---|---|---|---|---|---|---|---|---|\n";
  int run = 0, both = 0, other_pass = 0, parted = 0;
  std::ostringstream notes;
  for (const auto& r : results) {
    if (!r.other.not_run.empty()) {
      os << "| " << r.other.name << " | | not run on " << eng << ": " << r.other.not_run << " | | | | | | | NOT RUN |\n";
      continue;
    }
    ++run;
    other_pass += r.other.pass;
    both += r.other.pass && r.grainproof.pass;
    for (std::size_t i = 0; i < r.other.checks.size(); ++i) {
      const auto& b = r.other.checks[i];
      const CheckResult* a = i < r.grainproof.checks.size() ? &r.grainproof.checks[i] : nullptr;
      const Check& ck = *b.check;
      os << "| " << r.other.name << " | " << b.run << " | `" << ck.observable << "` | " << g(b.reference, 10) << " | "
         << (a ? g(a->simulated, 10) : "") << " | " << g(b.simulated, 10) << " | "
         << (a ? g(relative_difference(a->simulated, b.simulated), 3) : "") << " | " << (ck.expect == "agree" ? "<= " : "> ")
         << g(ck.tolerance, 3) << (ck.relative ? " rel" : " abs") << " | " << (a ? (a->pass ? "PASS" : "FAIL") : "") << " | "
         << (b.pass ? "PASS" : "FAIL") << " |\n";
    }
    if (!r.other.failure.empty()) os << "| " << r.other.name << " | | " << eng << ": " << r.other.failure << " | | | | | | | FAIL |\n";
    if (r.parting.parts) {
      ++parted;
      notes << "- **" << r.other.name << "**: " << r.parting.text << ". Known causes:";
      for (const auto& cause : r.parting.causes) notes << " " << cause << ";";
      notes << "\n";
    }
  }
  os << "\n"
     << other_pass << " of " << run << " cases pass on " << eng << " (" << both << " on both engines); "
     << results.size() - static_cast<std::size_t>(run) << " not run on " << eng << "; " << parted << " where " << eng
     << " fails a case grainproof passes\n";
  if (parted) os << "\nWhere they part:\n\n" << notes.str();
  return os.str();
}

nlohmann::json to_json(const EngineComparison& r) {
  nlohmann::json j = to_json(r.other);
  j["grainproof"] = to_json(r.grainproof);
  const Parting& p = r.parting;
  nlohmann::json pj{
      {"parts", p.parts}, {"largest_difference", p.largest_difference}, {"largest_at", p.largest_at}, {"known_causes", p.causes}};
  if (p.parts) {
    pj["check"] = p.check_index + 1;
    pj["run"] = p.run, pj["observable"] = p.observable;
    pj["grainproof"] = p.grainproof, pj["other"] = p.other, pj["difference"] = p.difference;
    pj["text"] = p.text;
  }
  j["parting"] = pj;
  return j;
}

}  // namespace grainproof::validation
