// A LAMMPS `dump custom` (any column order), optionally its data file and the wall file of `grainproof export
// lammps`, as a grainproof run directory: DIR/grainproof.data (MercuryDPM .data, every snapshot) and
// DIR/summary.json, which `grainproof analyze --ref DIR:first --cur DIR:last` and the validation reader take like
// one of our runs. The rules (snapshot times, radii, boundary, reference state, wall file) are those of
// `grainproof import lammps` (lib/cli/import_cmd.cpp, which only parses its options, calls import_lammps and prints).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace grainproof::io {

struct LammpsImportRequest {
  std::string dump;       // the dump file
  std::string data;       // the LAMMPS data file ("" = none): radii, and the reference state if the dump lacks timestep 0
  std::string out;        // output directory (created if missing)
  std::string walls;      // the wall file ("" = grainproof.walls beside the dump, if there is one; wall dumps only)
  double dt = 1.0;        // seconds per timestep
  bool dt_given = false;  // dt was given: times are timestep x dt, and the wall file's times are checked against them
  double radius = 0.0;    // sphere radius when neither the dump nor the data file gives one (0 = none)
  std::function<void(const std::string&)> warn;  // called with each warning when it arises (before any file is written)
};

struct LammpsImportResult {
  std::size_t snapshots = 0;  // written to grainproof.data (the data file's reference state included)
  std::size_t atoms = 0;      // of the last snapshot
  std::string walls_file;     // the wall file used ("" = none)
};

// Throws std::invalid_argument for a request that does not fit the files (the messages name file, value and
// rule), std::runtime_error for malformed input files.
LammpsImportResult import_lammps(const LammpsImportRequest& rq);

}  // namespace grainproof::io
