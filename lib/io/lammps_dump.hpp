// LAMMPS `dump custom` text files (https://docs.lammps.org/dump.html), reader and writer.
//   ITEM: TIMESTEP / <step>
//   ITEM: NUMBER OF ATOMS / <N>
//   ITEM: BOX BOUNDS <bx> <by> <bz> / xlo xhi / ylo yhi / zlo zhi   (orthogonal boxes only; "pp" = periodic)
//   ITEM: ATOMS <col> <col> ... / one line per atom
// The ATOMS header decides the column order: `id`, `x`, `y`, `z` are required (`xu yu zu` unwrapped or
// `xs ys zs` scaled are accepted instead), `radius` (or `diameter`) and `vx vy vz` are optional; other columns
// (type, fx, ...) are ignored.
// Atoms come back sorted by id (LAMMPS writes them in processor order). Several snapshots per file.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace grainproof::io {

struct LammpsSnapshot {
  long timestep = 0;
  std::array<double, 6> box{};     // xlo xhi ylo yhi zlo zhi
  std::array<bool, 3> periodic{};  // BOX BOUNDS flag "pp" per axis
  std::vector<long> id;            // ascending
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;                     // empty when the file has neither radius nor diameter
  std::vector<std::array<double, 3>> velocity;    // vx vy vz; empty when the file lacks any of them
  std::vector<std::array<double, 4>> quaternion;  // quatw quati quatj quatk (orientation); empty when absent
};

// Throws std::runtime_error "<name>:<line>: expected <what>, found \"...\"" on malformed or truncated input,
// and for duplicate ids or a triclinic box.
std::vector<LammpsSnapshot> read_lammps_dump(std::istream& is, const std::string& name);
std::vector<LammpsSnapshot> read_lammps_dump_file(const std::string& path);

// Writes one snapshot with the given column order (names from {id, x, y, z, radius, type, vx, vy, vz}); for tests
// and for exporting. Atoms are written in `order` (indices into the snapshot) if given, else as stored.
void write_lammps_dump(std::ostream& os, const LammpsSnapshot& s, const std::vector<std::string>& columns,
                       const std::vector<std::size_t>& order = {}, int digits = 17);

// True if the stream starts with "ITEM: TIMESTEP" (used to tell a dump from a MercuryDPM .data file).
bool looks_like_lammps_dump(const std::string& path);

}  // namespace grainproof::io
