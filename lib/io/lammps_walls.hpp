// The wall file `grainproof export lammps` has LAMMPS write beside the dump of a wall scene (format in
// lib/sim/lammps_export.hpp): where the six walls are, and what force they carry, at each dump snapshot.
//   # grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi
//   <step> <time> <6 wall positions> <6 wall forces>      one line per snapshot, 14 numbers
// The first line must be that header (it names the format); later lines starting with '#' and blank lines
// are skipped. Rules, each checked with the file, line, value and rule in the message:
//   14 numbers per line; step an integer >= 0, strictly increasing; time finite, >= 0 and strictly
//   increasing; positions and forces finite; lo < hi on every axis; at least one line.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace grainproof::io {

struct LammpsWallRecord {
  long step = 0;                     // the dump's TIMESTEP this line belongs to
  double time = 0;                   // LAMMPS' simulated time at that step (s)
  std::array<double, 6> position{};  // xlo xhi ylo yhi zlo zhi (m)
  std::array<double, 6> force{};     // force of the spheres on each wall along its axis (N), same order
  int line = 0;                      // line number in the file, for messages
};

// Throws std::runtime_error "<name>:<line>: <what> = <value>: <rule>" (or "<name>: ..." for the whole file).
std::vector<LammpsWallRecord> read_lammps_walls(std::istream& is, const std::string& name);
std::vector<LammpsWallRecord> read_lammps_walls_file(const std::string& path);

}  // namespace grainproof::io
