// One snapshot of sphere positions for `grainproof analyze --ref A --cur B`, from any of the formats the
// project reads, as an core::PointSet<double>.
//
// A snapshot is named "PATH" or "PATH:WHICH":
//   PATH   a grainproof run directory (DIR/summary.json and the run's one DIR/<name>.data file), a MercuryDPM
//          .data file (several snapshots), a LAMMPS `dump custom` file (recognised by "ITEM: TIMESTEP"), or a
//          LAMMPS data file (recognised by "N atoms" in its header; one snapshot; atom_style sphere gives radii).
//   WHICH  first | last | #K (the K-th snapshot, 0-based) | a time (.data: the output time in s; dump: the
//          timestep), matched to 1e-9 relative of the largest time in the file.
//   Without WHICH, --ref takes the first snapshot and --cur the last (`default_which`).
// Boundary: a run directory's summary.json says "walls" or "box" (periodic); a .data file next to a
// summary.json uses it; a lone .data file is periodic unless the caller overrides; a dump is periodic when
// every BOX BOUNDS flag is "pp", walls when none is, and otherwise rejected. The box is the file's box of
// that snapshot (MercuryDPM: xmin ymin zmin xmax ymax zmax), except for a wall dump: LAMMPS keeps the box of a
// boundary f f f dump where the walls started, so its walls come, as in `grainproof import lammps`, from the
// wall file (lib/io/lammps_walls.hpp; `walls`, default grainproof.walls beside the dump, if there is one): the
// six positions on the line of the snapshot's TIMESTEP (none: an error naming file, step and rule). Without a
// wall file the box stays and `warning` says so (the caller prints it).
// Orientations: a .data file's Euler angles e1 e2 e3 (MercuryDPM's roll, pitch, yaw; lib/analysis/rotation.hpp)
// become one rotation matrix per sphere, and `orientation_angles` says whether any angle is nonzero (a run of
// frictionless spheres writes zeros). A dump carries none here.
// Radii: .data gives them; a dump gives them if it has a radius or diameter column, else `radius` must be
// given. Ids: .data -> 1..N (the thesis numbering), dump and LAMMPS data -> the file's ids, sorted.
// Dimension: a MercuryDPM 2D .data file (format 8) gives PointSet::dimension = 2 (its z box -0.5..0.5, unused);
// everything else 3 (`grainproof analyze --dimension 2` forces 2).
// Numbers (`check_snapshot_numbers`): radii and coordinates finite, and every coordinate within 1e6 box
// lengths of the box's low face (|x - xlo| <= 1e6 Lx; 2D: x and y), else std::runtime_error naming the file,
// the sphere id, the value and the rule: beyond that the box arithmetic (wrapping, minimum image) is meaningless.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"

namespace grainproof::io {

struct SnapshotOptions {
  std::string default_which = "last";      // used when the name has no ":WHICH"
  std::optional<core::Boundary> boundary;  // overrides what the files say
  std::optional<double> radius;            // for dumps without a radius column (and overrides none else)
  std::string walls;                       // wall file of a wall dump; empty: grainproof.walls beside it, if any
};

struct Snapshot {
  core::PointSet<double> points;
  std::string source;                           // the file read
  std::string format;                           // "grainproof-run", "mercury-data", "lammps-dump", "lammps-data"
  std::size_t index = 0;                        // which snapshot of the file (0-based)
  std::size_t count = 0;                        // snapshots in the file
  double time = 0;                              // .data: s; dump: the timestep
  std::vector<math::Mat3<double>> orientation;  // per sphere (.data); empty when the format carries none
  bool orientation_angles = false;              // some angle of this snapshot is nonzero
  std::string walls;                            // a wall dump's wall file that gave the box; empty: the file's own box
  std::string warning;                          // for the caller to print (a wall dump without a wall file); empty: none
};

// Throws std::runtime_error naming the file (and line, for malformed input) and std::invalid_argument for a
// bad WHICH, naming the value and the rule.
Snapshot read_snapshot(const std::string& name, const SnapshotOptions& options = {});

// The rule on radii and coordinates above (read_snapshot applies it; a caller that changes the dimension or
// boundary may apply it again). Throws std::runtime_error.
void check_snapshot_numbers(const Snapshot& s);

// The warning for a wall dump read without its wall file (the walls stay where they started).
std::string missing_wall_file_warning(const std::string& dump);

// "PATH:WHICH" -> (PATH, WHICH); a name that is an existing path is never split.
std::pair<std::string, std::string> split_snapshot_name(const std::string& name);

}  // namespace grainproof::io
