#include "lib/validation/runner.hpp"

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
#include "lib/sim/engine_points.hpp"
#include "lib/sim/probe.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/validation/expression.hpp"
#include "lib/validation/observables_contacts.hpp"
#include "lib/validation/observables_extreme.hpp"
#include "lib/validation/observables_static.hpp"
#include "lib/validation/observables_strain.hpp"
#include "lib/validation/observables_walls.hpp"
#include "lib/validation/run_recorder.hpp"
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

// The run variables every formula may use (verify/cases/README.md), from the engine before its first step.
template <class T>
void run_variables(const dem::Engine<T>& engine, std::map<std::string, T>& vars) {
  const T a = engine.radius(), V0 = engine.volume();
  vars["k"] = T(engine.spec().material.stiffness), vars["delta"] = T(engine.spec().overlap), vars["a"] = a, vars["l"] = engine.branch();
  vars["m"] = engine.mass();
  vars["N"] = T(static_cast<double>(engine.size())), vars["V0"] = V0, vars["dt"] = engine.dt();
  // sphere volume over box volume, as summary.json and the thesis' ene files (overlaps not subtracted)
  vars["volume_fraction"] = physics::solid_fraction_of_equal_spheres(engine.size(), a, V0);  // eqs. 131/142
}

// setup.dynamics = false: the observables of the initial state; measure_saving: the run phase timed only.
template <class T>
void static_run(const Case& c, sim::Protocol<T>& protocol, RunRecord& rec, std::map<std::string, T>& vars) {
  auto& engine = protocol.engine();
  static_observables(c, engine, vars, rec);  // the initial state (volume fraction, static EMT)
  if (!c.measure_saving) return;
  const long long steps = protocol.schedule().run_steps;
  auto t1 = Clock::now();
  engine.advance(steps);
  rec.saving_seconds = since(t1);
  rec.saving_steps = steps;
  rec.stages.push_back({"dynamics (timed for the saving only; no observable uses it)", rec.saving_seconds, steps});
}

// The strain observables (Table 23) between the start of the run phase and the final state.
template <class T>
void strain_measurements(const Case& c, const io::Scene& sc, const dem::Engine<T>& engine, const RunRecorder<T>& r, const StrainWants& sw,
                         RunRecord& rec, std::map<std::string, T>& vars) {
  const int axis = r.load_axis();
  if (axis < 0) throw std::invalid_argument(c.path + ": strain observables need a scene with exactly one [[load]] (the imposed strain)");
  // the imposed strain of eq. 119 after its half period, from the boundary's actual final position (the last
  // step may fall up to dt/2 short of the half period: -amplitude/L0 would then be off by (pi dt/period)^2)
  vars["strain_imposed"] = (T(engine.box_high()[axis] - engine.box_low()[axis]) - r.L0()) / r.L0();
  if (r.run_start_time() + sc.duration < r.load_end() * (1 - 1e-12))
    throw std::invalid_argument(c.path + ": strain observables: run.duration = " + digits_of(sc.duration) +
                                " ends before the load's half period (" + digits_of(r.load_end() - r.run_start_time()) +
                                " s): the imposed strain is not reached");
  const core::PointSet<T> cur = sim::engine_points(engine);
  const T l = engine.branch();
  strain_observables(sw, *r.reference(), cur, core::Selection{}, "", l, vars, rec);
  const auto center = vars.find("center");  // run variable center = N: also the N spheres nearest the box center
  if (center == vars.end()) return;
  core::Selection sel;
  sel.kind = core::Selection::Kind::center;
  const double n = static_cast<double>(center->second);
  if (!(n >= 4) || n != std::floor(n))
    throw std::invalid_argument(c.path + ": run variable center = " + digits_of(n) +
                                ": must be an integer >= 4 (spheres of the center selection)");
  sel.center_count = static_cast<std::size_t>(n);
  strain_observables(sw, *r.reference(), cur, sel, "_center", l, vars, rec);
}

// The observables of the final state, each family in its own file (lib/validation/observables_*.hpp), one call each.
template <class T>
void final_observables(const Case& c, const io::Scene& sc, const dem::Engine<T>& engine, const RunRecorder<T>& r, const StrainWants& sw,
                       RunRecord& rec, std::map<std::string, T>& vars) {
  const T V = engine.volume();
  vars["potential_energy"] = engine.potential_energy();
  vars["kinetic_energy"] = engine.kinetic_energy();
  vars["energy_density"] = engine.potential_energy() / V;
  vars["kinetic_over_potential"] = r.kinetic_over_potential();
  if (wants_contacts(c)) contact_observables(c, engine, vars, rec);
  wall_observables(c, r.reference(), engine, vars, rec);
  static_observables(c, engine, vars, rec);  // Table 7, Table 14, eqs. 148-151, 156-158, Tables 9-12 rows
  if (r.load_axis() >= 0) {
    if (r.strains().size() < 3)
      throw std::invalid_argument(c.path + ": setup.samples: fewer than 3 samples during the loading half period");
    vars["L0"] = r.L0();
    const auto s = r.stresses();
    for (std::size_t k = 0; k < 3; ++k)
      vars["slope_" + std::string(k == 0 ? "11" : k == 1 ? "22" : "33")] = math::fit_line(r.strains(), *s[k]).slope;
  }
  if (sw.any) strain_measurements(c, sc, engine, r, sw, rec, vars);
  // last (peak RSS after every measurement; tessellation saving): observables_extreme.hpp
  extreme_observables(
      c, r.reference(), [&] { return sim::engine_points(engine); }, vars, rec);
}

// One run of a case: the protocol (lib/sim/protocol.hpp, as `grainproof run`) with the recorder, then the
// observables of the final state.
template <class T>
void run_in(const Case& c, const io::Scene& sc, const sim::Probe& probe, RunRecord& rec, std::map<std::string, T>& vars) {
  auto t0 = Clock::now();
  sim::Protocol<T> protocol(sc);  // a [relax] phase runs without the loads; they start after it
  const auto& engine = protocol.engine();
  rec.stages.push_back({"engine setup (packing, neighbour list, initial forces)", since(t0), 0});
  rec.N = static_cast<long long>(engine.size());
  rec.dt = math::to_double(engine.dt());
  run_variables(engine, vars);
  if (!c.dynamics) return static_run(c, protocol, rec, vars);
  const StrainWants sw = strain_wants(c);
  RunRecorder<T> recorder(sc, c.samples, sw.any || wants_wall_observables(c), protocol.schedule().run_steps, rec, vars);
  sim::ProbeObserver<T> probe_observer(probe);
  std::vector<sim::Observer<T>*> observers{&recorder};
  if (probe) observers.push_back(&probe_observer);
  protocol.run(observers);
  rec.steps = static_cast<long long>(engine.steps());  // the relaxation included
  final_observables(c, sc, engine, recorder, sw, rec, vars);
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
    spec.dt = c.dt_factor *
              (c.dt_limit == "two_body" ? two_body_stability_limit(spec) : math::to_double(dem::Engine<double>::stability_limit(spec)));
  }
  rec.precision = math::precision_name(sc.precision);
  return sc;
}

// One run in the scene's precision, judged unless the case expects it to be refused.
void run_and_judge(const Case& c, const io::Scene& sc, const CaseRun& run, const RunnerOptions& opt, RunRecord& rec, CaseResult& res,
                   std::map<std::size_t, std::vector<double>>& spread) {
  auto go = [&](auto tag) {
    using T = decltype(tag);
    std::map<std::string, T> vars;
    for (const auto& [k, v] : run.vars) vars[k] = T(static_cast<double>(v));
    try {
      run_in<T>(c, sc, opt.probe, rec, vars);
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

CaseResult run_case(const Case& c, const RunnerOptions& opt) {
  CaseResult res;
  res.name = c.name, res.title = c.title, res.where = c.where, res.report = c.report, res.labels = c.labels;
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
