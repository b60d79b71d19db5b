#include "lib/validation/imported_run.hpp"

#include <optional>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/dem/engine.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/sim/schedule.hpp"
#include "lib/validation/imported_state.hpp"
#include "lib/validation/measurements.hpp"
#include "lib/validation/run_recorder.hpp"
#include "lib/validation/run_util.hpp"

namespace grainproof::validation {

namespace {

struct Setup {
  dem::SystemSpec spec;  // with the loads from the end of the relaxation, as sim::Protocol sets them
  ImportedConstants k;
  sim::Schedule schedule;
};

ImportedState state_of(const RawState& s, const Setup& su, const std::string&) {
  return ImportedState(su.spec, su.k, s.step, static_cast<double>(s.step) * su.k.dt, s.box, s.position, s.velocity);
}

}  // namespace

std::vector<std::int64_t> sample_steps(const Case& c, const io::Scene& sc, std::int64_t rs) {
  dem::SystemSpec s0 = sc.system;
  s0.loads.clear();
  const dem::Engine<double> e0(s0);
  const sim::Schedule sch = sim::schedule(sc, e0.dt());
  std::set<std::int64_t> steps;
  if (sc.relax.enabled)
    for (std::int64_t s = 0; s < rs; s += sch.relax_check) steps.insert(s);
  steps.insert(rs);
  if (c.dynamics) {
    for (int i = 1; i < c.samples; ++i) steps.insert(rs + sch.run_steps * i / (c.samples - 1));  // run_recorder.hpp's target(i)
    steps.insert(rs + sch.run_steps);
  }
  return {steps.begin(), steps.end()};
}

void measure_imported(const Case& c, const io::Scene& sc, const ImportedRun& run, RunRecord& rec, std::map<std::string, double>& vars) {
  auto t0 = Clock::now();
  if (run.run.empty()) throw std::runtime_error(run.source + ": no state of the run phase");
  dem::SystemSpec s0 = sc.system;  // the initial state, as `grainproof run` builds it (what an export writes)
  s0.loads.clear();
  const dem::Engine<double> e0(s0);
  Setup su{sc.system, {e0.radius(), e0.branch(), e0.mass(), e0.dt(), e0.wall_positions()}, sim::schedule(sc, e0.dt())};
  rec.N = static_cast<long long>(e0.size());
  rec.dt = e0.dt();
  run_variables(e0, vars);  // of the initial state the other engine was given
  for (const auto* list : {&run.relax, &run.run})
    for (const auto& s : *list)
      if (s.position.size() != e0.size())
        throw std::runtime_error(
            fmt::format("{}: step {}: {} spheres, the scene has {}", run.source, s.step, s.position.size(), e0.size()));
  const std::int64_t rs = run.run.front().step;
  if (sc.relax.enabled && c.dynamics)
    for (auto& ld : su.spec.loads) ld.start += static_cast<double>(rs) * su.k.dt;
  const ImportedState start = state_of(run.run.front(), su, run.source);
  if (!c.dynamics) {
    static_observables(c, start, vars, rec);  // the volume fraction, static EMT of the given state
    rec.steps = start.steps();
    rec.stages.push_back({"import and measure (" + run.source + ")", since(t0), 0});
    return;
  }
  const StrainWants sw = strain_wants(c);
  StateRecorder<double, ImportedState> recorder(sc, c.samples, sw.any || wants_wall_observables(c), su.schedule.run_steps, rec, vars);
  if (sc.relax.enabled) {
    // the protocol's relaxation: the start, a check at every multiple of relax_check (and at the time limit), the
    // end at the first calm check; the other engine's run phase must start there
    if (run.relax.empty() || run.relax.front().step != 0) throw std::runtime_error(run.source + ": no state at step 0 of the relaxation");
    recorder.on_start(state_of(run.relax.front(), su, run.source));
    std::int64_t end = -1;
    bool calm = false;
    for (std::size_t n = 1; n < run.relax.size() && end < 0; ++n) {
      const ImportedState s = state_of(run.relax[n], su, run.source);
      const double ke = s.kinetic_energy();
      recorder.on_relax_check(s, ke);
      calm = ke < sc.relax.kinetic_energy_below;
      if (calm || s.steps() >= su.schedule.relax_limit) end = s.steps();
    }
    if (end < 0 && rs >= su.schedule.relax_limit) {  // the time limit, not a multiple of relax_check
      const double ke = start.kinetic_energy();
      recorder.on_relax_check(start, ke);
      calm = ke < sc.relax.kinetic_energy_below;
      end = rs;
    }
    if (end != rs)
      throw std::runtime_error(
          fmt::format("{}: the run phase starts at step {}, but the protocol's relaxation of these states ends at step {} (first check "
                      "with E_kin < {}, "
                      "or the time limit at step {})",
                      run.source, rs, end, sc.relax.kinetic_energy_below, su.schedule.relax_limit));
    recorder.on_relaxed(start, calm);
  }
  sim::Phase ph;
  ph.relax_end = rs;
  ph.relaxed_at = static_cast<double>(rs) * su.k.dt;
  recorder.on_run_start(start, ph);
  std::optional<ImportedState> last;
  std::set<std::int64_t> expected, seen;
  for (const auto s : sample_steps(c, sc, rs))
    if (s > rs) expected.insert(s);
  for (std::size_t n = 1; n < run.run.size(); ++n) {
    last.emplace(state_of(run.run[n], su, run.source));
    seen.insert(run.run[n].step);
    recorder.on_step(*last, ph);
  }
  if (seen != expected)
    throw std::runtime_error(
        fmt::format("{}: {} states after the start of the run phase (step {}), the recorder samples {} distinct steps "
                    "(rs + floor(run_steps i / (samples - 1)))",
                    run.source, seen.size(), rs, expected.size()));
  const ImportedState& fin = last ? *last : start;
  recorder.on_end(fin, ph);
  rec.steps = fin.steps();
  final_observables(c, sc, fin, recorder, sw, rec, vars);
  rec.stages.push_back({fmt::format("import and measure ({} states of {})", run.relax.size() + run.run.size(), run.source), since(t0), 0});
}

}  // namespace grainproof::validation
