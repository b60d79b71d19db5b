#include "lib/validation/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "lib/analysis/selection.hpp"
#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/math/line_fit.hpp"
#include "lib/physics/contact_time.hpp"
#include "lib/physics/sphere.hpp"
#include "lib/sim/probe.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/validation/engine_adapter.hpp"
#include "lib/validation/expression.hpp"
#include "lib/validation/run_util.hpp"
#include "lib/validation/theory_lookup.hpp"

namespace grainproof::validation {

namespace {

// The scene text with the case's overrides (and the sweep value) applied; "load.key" sets every [[load]].
std::string scene_text(const std::string& file, const nlohmann::json& overrides) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(file + ": TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& [key, value] : overrides.items()) {
    const auto dot = key.find('.');
    const std::string table = key.substr(0, dot), name = key.substr(dot + 1);
    auto set = [&](toml::table& t) {
      if (value.is_string())
        t.insert_or_assign(name, value.get<std::string>());
      else if (value.is_boolean())
        t.insert_or_assign(name, value.get<bool>());
      else if (value.is_number_integer())
        t.insert_or_assign(name, value.get<long long>());
      else
        t.insert_or_assign(name, value.get<double>());
    };
    if (table == "load") {
      toml::array* loads = root["load"].as_array();
      if (!loads) throw std::invalid_argument(file + ": override " + key + ": the scene has no [[load]]");
      for (auto& l : *loads) set(*l.as_table());
    } else {
      if (!root.contains(table)) root.insert(table, toml::table{});
      toml::table* t = root[table].as_table();
      if (!t) throw std::invalid_argument(file + ": override " + key + ": " + table + " is not a table");
      set(*t);
    }
  }
  std::ostringstream os;
  os << root;
  return os.str();
}

template <class T>
void judge(const Case& c, const std::map<std::string, T>& vars, const std::string& label, CaseResult& res,
           std::map<std::size_t, std::vector<double>>& spread) {
  const nlohmann::json* doc = nullptr;  // the exact theory of the run's radius and overlap, built when a formula reads it
  Lookup lookup = [&](const std::string& f, const std::string& path) -> std::string {
    if (f == "theory") {
      if (!doc) doc = &theory_for(static_cast<double>(vars.at("a")), static_cast<double>(vars.at("delta")));
      return theory_decimal(*doc, path);
    }
    if (f == "printed") return printed_decimal(path);
    throw std::invalid_argument("unknown function " + f + "() (theory, printed)");
  };
  for (std::size_t i = 0; i < c.checks.size(); ++i) {
    const Check& ck = c.checks[i];
    CheckResult r;
    r.run = label;
    r.run_index = res.runs.size();  // the run is appended after it is judged
    r.check = &ck;
    const T sim = Formula<T>(ck.observable, vars, lookup).evaluate();
    const T ref = Formula<T>(ck.reference, vars, lookup).evaluate();
    const T dev = ck.relative ? T((sim - ref) / abs(ref)) : T(sim - ref);
    r.simulated = static_cast<double>(sim), r.reference = static_cast<double>(ref), r.deviation = static_cast<double>(dev);
    r.simulated_decimal = digits_of(sim), r.reference_decimal = digits_of(ref);
    const double ad = std::abs(r.deviation);
    r.pass = ck.expect == "agree" ? ad <= ck.tolerance : ad > ck.tolerance;
    if (!(ad == ad)) r.pass = false;  // NaN never passes
    if (!ck.thesis.empty()) {
      r.has_thesis = true;
      r.thesis = static_cast<double>(Formula<T>(ck.thesis, vars, lookup).evaluate());
      if (ck.thesis_is_percent_deviation) {  // percentage points between the printed and our |deviation|
        r.thesis_vs_simulated = r.thesis - 100 * ad;
        r.thesis_vs_reference = r.thesis;
      } else {
        r.thesis_vs_simulated = (r.thesis - r.simulated) / std::abs(r.simulated);
        r.thesis_vs_reference = (r.thesis - r.reference) / std::abs(r.reference);
      }
    }
    if (ck.sweep_spread > 0) spread[i].push_back(r.simulated);
    res.checks.push_back(std::move(r));
  }
}

}  // namespace

// 2/omega0 of a single sphere-sphere contact (omega0 = sqrt(k/m12), m12 = m/2): too large a step for a crystal.
double two_body_stability_limit(const dem::SystemSpec& spec) {
  const double m = physics::sphere_mass(spec.material.density, spec.radius);
  // eq. 118 for equal spheres: m12 = m/2 (exactly; reduced_mass(m, m) = m m / 2m may round)
  return physics::verlet_stability_limit(physics::undamped_frequency(spec.material.stiffness, m / 2));
}

namespace {

// The scene of one run of a case: its overrides and sweep value applied; with time_scale_with_stiffness every
// time (and the dashpot) scaled to keep k t^2 / m; with dt_factor the time step set. Labels the run.
io::Scene case_scene(const Case& c, const CaseRun& run, double sweep_value, const RunnerOptions& opt, RunRecord& rec) {
  rec.scene = run.scene;
  rec.label = std::filesystem::path(run.scene).stem().string();
  nlohmann::json ov = c.overrides;
  const std::string file = (std::filesystem::path(opt.root) / run.scene).string();
  const io::Scene base = io::parse_scene(scene_text(file, ov), file);
  if (!std::isnan(sweep_value)) {
    ov[c.sweep_key] = sweep_value;
    std::ostringstream lb;
    lb << rec.label << " " << c.sweep_key << "=" << sweep_value;
    rec.label = lb.str();
  }
  io::Scene sc = io::parse_scene(scene_text(file, ov), file + " (case " + c.name + ")");
  dem::SystemSpec& spec = sc.system;
  if (c.time_scale_with_stiffness) {
    // same dynamics in scaled time: t' = t sqrt(k0/k); the dashpot keeps its damping ratio
    const double s = std::sqrt(base.system.material.stiffness / spec.material.stiffness);
    sc.duration *= s;
    for (auto& ld : spec.loads) ld.period *= s, ld.start *= s;
    spec.material.dashpot /= s;
    spec.material.background_damping /= s;
  }
  if (c.dt_factor > 0) {
    spec.dt = c.dt_factor * (c.dt_limit == "two_body" ? two_body_stability_limit(spec)
                                                      : math::to_double(dem::Engine<double>::stability_limit(sim::resolved_system(spec))));
  }
  rec.precision = math::precision_name(sc.precision);
  return sc;
}

// One run in the scene's precision, judged unless the case expects it to be refused.
void run_and_judge(const Case& c, const io::Scene& sc, const CaseRun& run, const RunnerOptions& opt, RunRecord& rec, CaseResult& res,
                   std::map<std::size_t, std::vector<double>>& spread) {
  const EngineAdapter& adapter = opt.engine ? *opt.engine : grainproof_adapter();
  auto go = [&](auto tag) {
    using T = decltype(tag);
    std::map<std::string, T> vars;
    for (const auto& [k, v] : run.vars) vars[k] = T(static_cast<double>(v));
    try {
      adapter.measure(c, sc, opt, rec, vars);
    } catch (const std::exception& e) {
      if (c.expect_error.empty()) throw;
      rec.error = e.what();
      return;
    }
    if (!c.expect_error.empty()) return;
    judge<T>(c, vars, rec.label, res, spread);
  };
  switch (sc.precision) {
    case math::Precision::double_:
      go(double{});
      break;
    case math::Precision::quad:
      go(math::quad{});
      break;
    case math::Precision::mpfr50:
      go(math::mpfr50{});
      break;
  }
  if (c.expect_error.empty()) return;
  if (rec.error.empty())
    res.failure += rec.label + ": the run completed, but it must be refused or stopped with \"" + c.expect_error + "\"; ";
  else if (rec.error.find(c.expect_error) == std::string::npos)
    res.failure += rec.label + ": the run failed with \"" + rec.error + "\", which does not contain \"" + c.expect_error + "\"; ";
}

// sweep_spread: every run of the sweep must give the same observable to this relative spread.
void judge_spread(const Case& c, const std::map<std::size_t, std::vector<double>>& spread, CaseResult& res) {
  for (const auto& [i, vals] : spread) {
    double lo = vals.front(), hi = vals.front();
    for (double v : vals) lo = std::min(lo, v), hi = std::max(hi, v);
    const double s = (hi - lo) / std::abs(vals.front());
    std::ostringstream os;
    os << "spread over the " << vals.size() << " runs " << s << " (limit " << c.checks[i].sweep_spread << ")";
    for (auto& r : res.checks)
      if (r.check == &c.checks[i]) r.note = os.str();
    if (!(s <= c.checks[i].sweep_spread)) res.failure += "check " + std::to_string(i) + ": " + os.str() + "; ";
  }
}

}  // namespace

io::Scene run_scene(const Case& c, std::size_t run, std::size_t sweep, const RunnerOptions& opt) {
  if (run >= c.runs.size())
    throw std::invalid_argument(c.path + ": run " + std::to_string(run + 1) + ": the case has " + std::to_string(c.runs.size()) + " runs");
  if (!c.sweep_values.empty() && sweep >= c.sweep_values.size())
    throw std::invalid_argument(c.path + ": sweep value " + std::to_string(sweep + 1) + ": the case has " +
                                std::to_string(c.sweep_values.size()));
  RunRecord rec;
  return case_scene(c, c.runs[run], c.sweep_values.empty() ? std::nan("") : c.sweep_values[sweep], opt, rec);
}

CaseResult run_case(const Case& c, const RunnerOptions& opt) {
  CaseResult res;
  res.name = c.name, res.title = c.title, res.where = c.where, res.report = c.report, res.labels = c.labels;
  const EngineAdapter& adapter = opt.engine ? *opt.engine : grainproof_adapter();
  res.engine = adapter.name();
  const auto t0 = Clock::now();
  std::map<std::size_t, std::vector<double>> spread;
  try {
    for (const auto& run : c.runs) {
      const std::vector<double> sweep = c.sweep_values.empty() ? std::vector<double>{std::nan("")} : c.sweep_values;
      for (const double sv : sweep) {
        RunRecord rec;
        const auto ts = Clock::now();
        const io::Scene sc = case_scene(c, run, sv, opt, rec);
        rec.stages.push_back({"scene", since(ts), 0});
        for (const auto& d : adapter.known_differences(sc))
          if (std::find(res.known_differences.begin(), res.known_differences.end(), d) == res.known_differences.end())
            res.known_differences.push_back(d);
        if (const std::string why = adapter.cannot_run(c, sc); !why.empty()) {
          res.not_run = rec.label + ": " + why;  // listed with the reason, no check judged
          res.checks.clear();
          res.runs.clear();
          res.seconds = since(t0);
          res.pass = false;
          return res;
        }
        run_and_judge(c, sc, run, opt, rec, res, spread);
        rec.seconds = since(ts);
        res.runs.push_back(std::move(rec));
      }
    }
    judge_spread(c, spread, res);
  } catch (const std::exception& e) {
    res.failure += e.what();
  }
  res.seconds = since(t0);
  res.pass = res.failure.empty();
  for (const auto& r : res.checks) res.pass = res.pass && r.pass;
  return res;
}

}  // namespace grainproof::validation
