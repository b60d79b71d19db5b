// MercuryDPM as a file-only engine adapter (engine_adapter.hpp): the user runs the case's scene in MercuryDPM and
// leaves its output files in a directory per run; grainproof imports them and judges them by the same observables,
// references and tolerances as its own run. Nothing is exported or run here.
//
// The files of run n (1-based, in the case's order of scenes and sweep values) of case NAME, whose label is LABEL
// (the scene's stem and sweep value, as `grainproof verify` prints it, with every character other than letters,
// digits, '.', '-', '_' as '_'):
//   DIR/NAME/<n>_<LABEL>/<any>.data   MercuryDPM .data (lib/io/mercury.hpp: 3D format 14 or 7) with a snapshot at
//                                     every state imported_run.hpp lists: step 0 and every relaxation check (with
//                                     [relax]), the start of the run phase, every sample step; time = step x dt of
//                                     the scene (to 1e-2 dt); spheres in the scene's numbering
//   DIR/NAME/<n>_<LABEL>/<same>.ene   optional: at every .data time the kinetic (traKineticEnergy) and elastic
//                                     energy must be those of the .data state (to 1e-6 of E_kin + E_el)
//   DIR/NAME/<n>_<LABEL>/<same>.fstat optional: at every .data time the number of sphere pairs touching by more
//                                     than 1e-9 a must be that of the .data state
// Other snapshots (MercuryDPM's own output times) may be in the file; those not at a listed step are ignored.
// The run phase starts where the protocol's relaxation rule, applied to the imported states, ends it.
// A file written by grainproof in MercuryDPM's layout (io::write_data/write_ene/write_fstat) at those steps is
// judged as grainproof's own run (tests/validation/mercury_adapter_test.cpp).
#pragma once

#include <memory>
#include <string>

#include "lib/validation/engine_adapter.hpp"

namespace grainproof::validation {

std::unique_ptr<EngineAdapter> mercury_files_adapter(const std::string& dir);

// The run directory of run n (1-based) of a case, as the adapter reads it.
std::string mercury_run_dir(const std::string& dir, const std::string& case_name, int n, const std::string& label);

}  // namespace grainproof::validation
