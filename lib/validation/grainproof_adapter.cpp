// grainproof's own engine as an adapter (engine_adapter.hpp): the simulation protocol of `grainproof run`
// (lib/sim/protocol.hpp) in the scene's precision with the validation recorder, then the observables of the
// final state (measurements.hpp). This is the code path of `grainproof verify`.
#include <map>
#include <string>
#include <vector>

#include "lib/dem/engine.hpp"
#include "lib/sim/probe.hpp"
#include "lib/sim/protocol.hpp"
#include "lib/validation/engine_adapter.hpp"
#include "lib/validation/measurements.hpp"
#include "lib/validation/run_recorder.hpp"
#include "lib/validation/run_util.hpp"

namespace grainproof::validation {

namespace {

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

class GrainproofAdapter final : public EngineAdapter {
 public:
  std::string name() const override { return "grainproof"; }
  std::string cannot_run(const Case&, const io::Scene&) const override { return ""; }
  void measure(const Case& c, const io::Scene& sc, const RunnerOptions& opt, RunRecord& rec,
               std::map<std::string, double>& vars) const override {
    run_in<double>(c, sc, opt.probe, rec, vars);
  }
  void measure(const Case& c, const io::Scene& sc, const RunnerOptions& opt, RunRecord& rec,
               std::map<std::string, math::quad>& vars) const override {
    run_in<math::quad>(c, sc, opt.probe, rec, vars);
  }
  void measure(const Case& c, const io::Scene& sc, const RunnerOptions& opt, RunRecord& rec,
               std::map<std::string, math::mpfr50>& vars) const override {
    run_in<math::mpfr50>(c, sc, opt.probe, rec, vars);
  }
};

}  // namespace

const EngineAdapter& grainproof_adapter() {
  static const GrainproofAdapter adapter;
  return adapter;
}

}  // namespace grainproof::validation
