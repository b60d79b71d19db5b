// An engine adapter: how the validation runner gets a case's observables out of one DEM engine. The runner
// (runner.hpp) builds each run's scene (overrides, sweep, dt), asks the adapter whether its engine can run it,
// lets the adapter run it and measure, then judges the measured variables against the same references and
// tolerances for every engine. An adapter
//   1. exports the scene to its engine (or, for grainproof's own engine, builds it),
//   2. runs it (in-process, a subprocess, or: the user ran it, the adapter only reads the files),
//   3. imports the result into what the observables read: states with the read interface of dem::Engine<T>
//      (ImportedState, imported_state.hpp) replayed through the recorder in the protocol's order, then
//      measurements.hpp -- the same observables code for every engine.
// The adapters: grainproof_adapter() (the protocol in-process, the path of `grainproof verify`),
// lammps_adapter() (lammps_adapter.hpp: export, mpirun -np N lmp, import), mercury_files_adapter()
// (mercury_adapter.hpp: a MercuryDPM run's .data/.fstat/.ene read from disk). A new engine is one new class
// here; ARCHITECTURE.md "Engine adapters" says what each step must keep.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/io/scene.hpp"
#include "lib/math/scalar.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::validation {

class EngineAdapter {
 public:
  virtual ~EngineAdapter() = default;
  // "grainproof", "lammps", "mercurydpm-files": the engine column of the reports
  virtual std::string name() const = 0;
  // "" when this engine can run this run of the case, else the reason it cannot (the case is listed with it)
  virtual std::string cannot_run(const Case& c, const io::Scene& sc) const = 0;
  // Why this engine's results may differ from grainproof's on this scene (one sentence each; none for grainproof).
  virtual std::vector<std::string> known_differences(const io::Scene&) const { return {}; }
  // One run: the scene run by the engine, its result imported, the observables measured into vars (the run
  // variables of verify/cases/README.md); rec gets N, dt, steps, the stages and series. Throws what the engine
  // refused or failed with (std::invalid_argument for a case the adapter cannot map, std::runtime_error for a
  // failed run). One overload per precision; an engine that runs only double says so in cannot_run.
  virtual void measure(const Case& c, const io::Scene& sc, const RunnerOptions& opt, RunRecord& rec,
                       std::map<std::string, double>& vars) const = 0;
  virtual void measure(const Case& c, const io::Scene&, const RunnerOptions&, RunRecord&, std::map<std::string, math::quad>&) const {
    throw std::invalid_argument(c.path + ": the " + name() + " engine does not run precision quad");
  }
  virtual void measure(const Case& c, const io::Scene&, const RunnerOptions&, RunRecord&, std::map<std::string, math::mpfr50>&) const {
    throw std::invalid_argument(c.path + ": the " + name() + " engine does not run precision mpfr50");
  }
};

// grainproof's own engine: sim::Protocol<T> with the RunRecorder in the scene's precision (what `grainproof verify`
// runs; RunnerOptions::engine == nullptr means this one).
const EngineAdapter& grainproof_adapter();

}  // namespace grainproof::validation
