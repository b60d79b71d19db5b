// LAMMPS data files (https://docs.lammps.org/read_data.html), the subset a granular run uses: the header
// ("N atoms", "N atom types", "xlo xhi", "ylo yhi", "zlo zhi"; a tilt line "xy xz yz" is rejected: orthogonal
// boxes only), then sections. "Atoms" is read for atom_style sphere ("id type diameter density x y z
// [ix iy iz]", the default and the style `grainproof export lammps` writes) or atomic ("id type x y z [ix iy
// iz]"), chosen by the section's style comment ("Atoms # sphere"); "Velocities" (id vx vy vz [wx wy wz]) is
// read; other sections (Masses, ...) are skipped by their line count. '#' starts a comment everywhere.
// Image flags are applied (x + ix Lx), so positions come back unwrapped.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace grainproof::io {

struct LammpsData {
  std::string title;                  // the first line
  std::array<double, 6> box{};        // xlo xhi ylo yhi zlo zhi
  std::string atom_style = "sphere";  // "sphere" | "atomic"
  std::vector<long> id;               // ascending
  std::vector<int> type;
  std::vector<std::array<double, 3>> position;
  std::vector<double> radius;                   // sphere: diameter / 2; atomic: empty
  std::vector<double> density;                  // sphere only
  std::vector<std::array<double, 3>> velocity;  // empty without a Velocities section
  std::vector<std::size_t> line;                // the file line (1-based) of each atom's Atoms entry
};

// Throws std::runtime_error "<name>:<line>: expected <what>, found \"...\"" on malformed or truncated input,
// for a triclinic box, duplicate, unknown or non-positive atom ids, non-finite numbers, and an atom count that
// does not match the header (more Atoms lines than "N atoms": the line after the N-th is not a section name).
LammpsData read_lammps_data(std::istream& is, const std::string& name);
LammpsData read_lammps_data_file(const std::string& path);

}  // namespace grainproof::io
