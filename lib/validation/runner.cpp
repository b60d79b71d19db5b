#include "lib/validation/runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/validation/expression.hpp"
#include "theory/exact/expr.hpp"
#include "theory/output/document.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::validation {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The exact theory for the run's radius and overlap (the quantities in units of l, k/l do not depend on
// k, density or dashpot; paths under thesis_parameters/ are the thesis' SI values and are refused).
const nlohmann::json& theory_for(double radius, double overlap) {
  static std::map<std::pair<double, double>, nlohmann::json> cache;
  auto it = cache.find({radius, overlap});
  if (it != cache.end()) return it->second;
  theory::ThesisParameters p = theory::thesis_parameters();
  p.radius = mpq_class(radius);    // the scene's IEEE double, exactly
  p.overlap = mpq_class(overlap);
  return cache.emplace(std::pair{radius, overlap}, theory::theory_document(p)).first->second;
}

std::string theory_decimal(const nlohmann::json& doc, const std::string& path) {
  if (path.rfind("thesis_parameters", 0) == 0)
    throw std::invalid_argument("theory('" + path + "'): thesis_parameters/ holds the thesis' SI values; write the formula with the run variables k, delta, a, l");
  const nlohmann::json* node = theory::resolve_path(doc, path);
  if (!node) throw std::invalid_argument("theory('" + path + "'): no such quantity in the theory document (theory/CONVENTIONS.md)");
  if (node->is_number()) return nlohmann::json(*node).dump();
  if (!node->is_object() || !node->contains("exact") || !(*node)["exact"].is_string())
    throw std::invalid_argument("theory('" + path + "'): not an exact number {exact, value, decimal}");
  return exact::parse_exact_expression((*node)["exact"].get<std::string>()).decimal(60);
}

// The thesis' printed value: the last entry with this quantity printed as a plain decimal (e.g. "43.35"
// rather than the quotient "6.48e-5/1.49e-6"), else the last one that evaluates.
std::string printed_decimal(const std::string& path) {
  const auto entries = theory::thesis_printed(path);
  if (entries.empty()) throw std::invalid_argument("printed('" + path + "'): verify/thesis-printed.json has no entry with this quantity");
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string() && exact::is_decimal_literal(it->get<std::string>())) return it->get<std::string>();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->is_string()) return exact::parse_exact_expression(it->get<std::string>()).decimal(40);
  throw std::invalid_argument("printed('" + path + "'): the printed value is not a number");
}

template <class T>
std::string digits_of(const T& x) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<T>::digits10 + 2) << x;
  return os.str();
}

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
      if (value.is_string()) t.insert_or_assign(name, value.get<std::string>());
      else if (value.is_boolean()) t.insert_or_assign(name, value.get<bool>());
      else if (value.is_number_integer()) t.insert_or_assign(name, value.get<long long>());
      else t.insert_or_assign(name, value.get<double>());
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

struct Sample {
  double t;
  std::array<double, 3> L;  // box lengths
};

template <class T>
struct Measured {
  std::map<std::string, T> values;  // observables and run variables
};

// Least-squares slope of y against x.
template <class T>
T slope(const std::vector<T>& x, const std::vector<T>& y) {
  const T n(static_cast<double>(x.size()));
  T sx(0), sy(0);
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  const T mx = sx / n, my = sy / n;
  T sxy(0), sxx(0);
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxy / sxx;
}

template <class T>
void run_in(const Case& c, const io::Scene& sc, const dem::SystemSpec& spec, RunRecord& rec, std::map<std::string, T>& vars) {
  using std::sqrt;
  auto t0 = Clock::now();
  dem::Engine<T> engine(spec);
  rec.stages.push_back({"engine setup (packing, neighbour list, initial forces)", since(t0), 0});
  rec.N = static_cast<long long>(engine.size());
  rec.dt = dem::to_double(engine.dt());
  const T a = engine.radius(), l = engine.branch(), delta = T(spec.overlap), k = T(spec.material.stiffness);
  const T V0 = engine.volume();
  vars["k"] = k, vars["delta"] = delta, vars["a"] = a, vars["l"] = l, vars["m"] = engine.mass();
  vars["N"] = T(static_cast<double>(engine.size())), vars["V0"] = V0, vars["dt"] = engine.dt();
  // sphere volume over box volume, as summary.json and the thesis' ene files (overlaps not subtracted)
  vars["volume_fraction"] = T(static_cast<double>(engine.size())) * T(4) / T(3) * dem::pi<T>() * a * a * a / V0;
  const long long steps = std::llround(sc.duration / rec.dt);
  if (!c.dynamics) {
    if (c.measure_saving) {
      auto t1 = Clock::now();
      engine.advance(steps);
      rec.saving_seconds = since(t1);
      rec.saving_steps = steps;
      rec.stages.push_back({"dynamics (timed for the saving only; no observable uses it)", rec.saving_seconds, steps});
    }
    return;
  }
  const int ns = c.samples;
  std::vector<T> eps, sxx, syy, szz;
  T ke_over_pe(0);
  int load_axis = spec.loads.size() == 1 ? spec.loads[0].axis : -1;
  const T L0 = load_axis >= 0 ? V0 * T(0) + T(engine.box_high()[load_axis] - engine.box_low()[load_axis]) : T(0);
  const double load_end = load_axis >= 0 ? spec.loads[0].start + spec.loads[0].period / 2 : 0.0;
  auto sample = [&] {
    const T ep = engine.potential_energy(), ek = engine.kinetic_energy();
    if (ep > T(0) && ek / ep > ke_over_pe) ke_over_pe = ek / ep;
    if (load_axis >= 0) {
      const double t = dem::to_double(engine.time());
      if (t >= spec.loads[0].start - 1e-15 && t <= load_end * (1 + 1e-12)) {
        const T L = engine.box_high()[load_axis] - engine.box_low()[load_axis];
        const auto s = engine.stress();
        eps.push_back((L - L0) / L0);  // imposed strain: -(amplitude displacement)/L, tension positive
        sxx.push_back(s(0, 0)), syy.push_back(s(1, 1)), szz.push_back(s(2, 2));
      }
    }
  };
  auto t1 = Clock::now();
  sample();
  long long done = 0;
  for (int i = 1; i < ns; ++i) {
    const long long target = steps * i / (ns - 1);
    engine.advance(target - done);
    done = target;
    sample();
  }
  rec.stages.push_back({"dynamics", since(t1), steps});
  rec.steps = steps;
  const T V = engine.volume();
  vars["potential_energy"] = engine.potential_energy();
  vars["kinetic_energy"] = engine.kinetic_energy();
  vars["energy_density"] = engine.potential_energy() / V;
  vars["kinetic_over_potential"] = ke_over_pe;
  if (load_axis >= 0) {
    if (eps.size() < 3) throw std::invalid_argument(c.path + ": setup.samples: fewer than 3 samples during the loading half period");
    vars["L0"] = L0;
    vars["slope_11"] = slope(eps, sxx), vars["slope_22"] = slope(eps, syy), vars["slope_33"] = slope(eps, szz);
  }
}

template <class T>
void judge(const Case& c, const std::map<std::string, T>& vars, const std::string& label, CaseResult& res,
           std::map<std::size_t, std::vector<double>>& spread) {
  const nlohmann::json& doc = theory_for(static_cast<double>(vars.at("a")), static_cast<double>(vars.at("delta")));
  Lookup lookup = [&](const std::string& f, const std::string& path) -> std::string {
    if (f == "theory") return theory_decimal(doc, path);
    if (f == "printed") return printed_decimal(path);
    throw std::invalid_argument("unknown function " + f + "() (theory, printed)");
  };
  for (std::size_t i = 0; i < c.checks.size(); ++i) {
    const Check& ck = c.checks[i];
    CheckResult r;
    r.run = label;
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
  const double m = spec.material.density * 4.0 / 3.0 * std::acos(-1.0) * std::pow(spec.radius, 3);
  return 2.0 / std::sqrt(spec.material.stiffness / (m / 2));
}

CaseResult run_case(const Case& c, const RunnerOptions& opt) {
  CaseResult res;
  res.name = c.name, res.title = c.title, res.where = c.where, res.labels = c.labels;
  const auto t0 = Clock::now();
  std::map<std::size_t, std::vector<double>> spread;
  try {
    for (const auto& run : c.runs) {
      const std::vector<double> sweep = c.sweep_values.empty() ? std::vector<double>{std::nan("")} : c.sweep_values;
      for (const double sv : sweep) {
        RunRecord rec;
        rec.scene = run.scene;
        rec.label = std::filesystem::path(run.scene).stem().string();
        const auto ts = Clock::now();
        nlohmann::json ov = c.overrides;
        const std::string file = (std::filesystem::path(opt.root) / run.scene).string();
        io::Scene base = io::parse_scene(scene_text(file, ov), file);
        if (!std::isnan(sv)) {
          ov[c.sweep_key] = sv;
          std::ostringstream lb;
          lb << rec.label << " " << c.sweep_key << "=" << sv;
          rec.label = lb.str();
        }
        io::Scene sc = io::parse_scene(scene_text(file, ov), file + " (case " + c.name + ")");
        if (sc.relax.enabled) throw std::invalid_argument(file + ": [relax]: the validation runner runs scenes without a relaxation phase");
        dem::SystemSpec spec = sc.system;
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
                                                            : dem::to_double(dem::Engine<double>::stability_limit(spec)));
        }
        rec.precision = dem::precision_name(sc.precision);
        rec.stages.push_back({"scene", since(ts), 0});
        std::vector<std::pair<std::string, long long>> rv = run.vars;
        auto go = [&](auto tag) {
          using T = decltype(tag);
          std::map<std::string, T> vars;
          for (const auto& [k, v] : rv) vars[k] = T(static_cast<double>(v));
          try {
            run_in<T>(c, sc, spec, rec, vars);
          } catch (const std::exception& e) {
            if (c.expect_error.empty()) throw;
            rec.error = e.what();
            return;
          }
          if (!c.expect_error.empty()) return;
          judge<T>(c, vars, rec.label, res, spread);
        };
        switch (sc.precision) {
          case dem::Precision::double_: go(double{}); break;
          case dem::Precision::quad: go(dem::quad{}); break;
          case dem::Precision::mpfr50: go(dem::mpfr50{}); break;
        }
        rec.seconds = since(ts);
        if (!c.expect_error.empty()) {
          if (rec.error.empty()) res.failure += rec.label + ": the run completed, but it must be refused or stopped with \"" + c.expect_error + "\"; ";
          else if (rec.error.find(c.expect_error) == std::string::npos)
            res.failure += rec.label + ": the run failed with \"" + rec.error + "\", which does not contain \"" + c.expect_error + "\"; ";
        }
        res.runs.push_back(std::move(rec));
      }
    }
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
  } catch (const std::exception& e) {
    res.failure += e.what();
  }
  res.seconds = since(t0);
  res.pass = res.failure.empty();
  for (const auto& r : res.checks) res.pass = res.pass && r.pass;
  return res;
}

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
      os << "| " << r.name << " | " << c.run << " | `" << ck.observable << "` | " << g(c.simulated, 10) << " | " << g(c.reference, 10) << " | "
         << g(c.deviation, 3) << (ck.relative ? " rel" : " abs") << " | " << (ck.expect == "agree" ? "<= " : "> ") << g(ck.tolerance, 3) << " | "
         << (c.pass ? "PASS" : "FAIL") << " | " << (c.has_thesis ? g(c.thesis, 6) + (ck.thesis_is_percent_deviation ? " %" : "") : "")
         << " | " << (c.has_thesis ? g(c.thesis_vs_simulated, 3) + (ck.thesis_is_percent_deviation ? " pp" : "") : "") << " | "
         << g(r.seconds, 3) << " |\n";
    }
    if (!r.failure.empty()) os << "| " << r.name << " | | " << r.failure << " | | | | | FAIL | | | " << g(r.seconds, 3) << " |\n";
  }
  os << "\n" << passed << " of " << results.size() << " cases passed in " << g(total, 4) << " s\n";
  return os.str();
}

nlohmann::json to_json(const CaseResult& r) {
  nlohmann::json j;
  j["name"] = r.name, j["title"] = r.title, j["where"] = r.where, j["labels"] = r.labels;
  j["pass"] = r.pass, j["seconds"] = r.seconds;
  if (!r.failure.empty()) j["failure"] = r.failure;
  for (const auto& run : r.runs) {
    nlohmann::json rj{{"label", run.label}, {"scene", run.scene}, {"precision", run.precision}, {"N", run.N},
                      {"steps", run.steps}, {"dt", run.dt}, {"seconds", run.seconds}};
    for (const auto& s : run.stages) rj["stages"].push_back({{"name", s.name}, {"seconds", s.seconds}, {"steps", s.steps}});
    if (run.saving_seconds >= 0) rj["saving_seconds"] = run.saving_seconds, rj["saving_steps"] = run.saving_steps;
    if (!run.error.empty()) rj["error"] = run.error;
    j["runs"].push_back(rj);
  }
  for (const auto& c : r.checks) {
    const Check& ck = *c.check;
    nlohmann::json cj{{"run", c.run}, {"observable", ck.observable}, {"reference", ck.reference}, {"expect", ck.expect},
                      {"simulated", c.simulated_decimal}, {"exact_theory", c.reference_decimal}, {"deviation", c.deviation},
                      {"tolerance", ck.tolerance}, {"tolerance_kind", ck.relative ? "relative" : "absolute"},
                      {"reason", ck.reason}, {"pass", c.pass}};
    if (c.has_thesis) {
      cj["thesis"] = c.thesis;
      cj["thesis_formula"] = ck.thesis;
      cj[ck.thesis_is_percent_deviation ? "thesis_minus_simulated_pp" : "thesis_vs_simulated"] = c.thesis_vs_simulated;
      if (!ck.thesis_is_percent_deviation) cj["thesis_vs_theory"] = c.thesis_vs_reference;
    }
    if (!c.note.empty()) cj["note"] = c.note;
    j["checks"].push_back(cj);
  }
  return j;
}

}  // namespace grainproof::validation
