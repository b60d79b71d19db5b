// LAMMPS as an engine adapter (engine_adapter.hpp): each run of a case is exported with the deck of `grainproof
// export lammps` (lib/sim/lammps_export.hpp, the same schedule) plus the validation's sample dumps (the states the
// recorder samples: every relaxation check, the start of the run phase, the sample steps), run with
// `mpirun -np N lmp -in in.grainproof` (or `lmp` alone for N = 1) in a work directory, and the dumps imported
// as ImportedState (imported_state.hpp) and replayed through the recorder in the protocol's order; the
// observables are then measured by the same code as for grainproof's engine (measurements.hpp).
//
// What LAMMPS cannot run (cannot_run gives the reason; the case is listed with it):
//   - precision quad or mpfr50 (LAMMPS computes in double);
//   - cases that expect grainproof's engine to refuse a run (expect_error: a check of grainproof's stability
//     guard, not of a trajectory; LAMMPS has no such guard);
//   - observables of grainproof's own process (peak_rss_bytes);
//   - scenes the exporter refuses (its message: an open packing with a load, ...).
// Known causes where LAMMPS and grainproof part (engine_adapter.hpp lists them per case in the report):
//   the dashpot's velocity (LAMMPS the half-step v(t + dt/2), grainproof the predicted v(t + dt): O(dt) in the
//   damping force), the periodic box moved at the end of a step (one dt later than grainproof's), absolute
//   positions (an overlap of delta carries eps l / delta relative error), LAMMPS' order of summation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/io/scene.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/engine_adapter.hpp"

namespace grainproof::validation {

struct LammpsAdapterOptions {
  int np = 1;               // MPI ranks: mpirun -np N (1: lmp without mpirun)
  std::string work;         // work directory: one sub-directory per run (created); kept for inspection
  std::string lmp = "lmp";  // the LAMMPS executable (a name looked up on PATH, or a path)
  std::string mpirun = "mpirun";
};

// "" when lmp (and mpirun for np > 1) can be found, else what is missing and how to install it.
std::string lammps_missing(const LammpsAdapterOptions& options);

// The adapter; options are copied. Throws std::invalid_argument for np < 1 or an empty work directory.
std::unique_ptr<EngineAdapter> lammps_adapter(const LammpsAdapterOptions& options);

// The known causes why a LAMMPS run of this scene differs from grainproof's (for the report of a case where they
// part): one sentence each, only those that apply to the scene.
std::vector<std::string> lammps_known_differences(const io::Scene& sc);

}  // namespace grainproof::validation
