// Another engine's run as the validation runner measures it: the states it wrote (a LAMMPS dump, a MercuryDPM
// .data file), replayed in the protocol's order through the recorder (run_recorder.hpp) and measured by the same
// code as grainproof's engine (measurements.hpp). The adapters of engine_adapter.hpp read their files into an
// ImportedRun; measure_imported does the rest.
//
// What the states must be (the adapters' decks or the user's run write them):
//   relax: with [relax], the state at step 0 and at every relaxation check (multiples of the schedule's
//          relax_check) up to the end of the relaxation; measure_imported applies the protocol's rule itself (the
//          relaxation ends at the first check with E_kin below relax.kinetic_energy_below, or at the time limit)
//          and refuses a run whose run phase does not start there;
//   run:   the state at the start of the run phase (step rs; step 0 without [relax]), then the state at every
//          distinct sample step rs + floor(run_steps i / (samples - 1)), i = 1..samples-1, and at rs + run_steps.
// Steps are the engine's time over dt (the scene's dt, as the deck gave it).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lib/io/scene.hpp"
#include "lib/math/vec.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::validation {

struct RawState {
  std::int64_t step = 0;
  std::array<double, 6> box{};                         // xlo xhi ylo yhi zlo zhi (periodic: the box; walls: unused, eq. 119 gives them)
  std::vector<math::Vec3<double>> position, velocity;  // by sphere number 1..N
};

struct ImportedRun {
  std::string source;           // the file(s), for messages
  std::vector<RawState> relax;  // with [relax]: step 0 and every relaxation check up to its end
  std::vector<RawState> run;    // the start of the run phase, then every sample step
};

// The run steps of the protocol for a case's scene: the relaxation checks, the sample steps after a run phase
// starting at rs (what an adapter's deck or a user's run must write).
std::vector<std::int64_t> sample_steps(const Case& c, const io::Scene& sc, std::int64_t rs);

// Measures the case's observables on an imported run of scene sc (vars, rec: as EngineAdapter::measure).
// Throws std::runtime_error naming run.source when the states are not the ones listed above.
void measure_imported(const Case& c, const io::Scene& sc, const ImportedRun& run, RunRecord& rec, std::map<std::string, double>& vars);

}  // namespace grainproof::validation
