// A packing read from a file for `[packing] file = "PATH"` (scenes/README.md): a MercuryDPM .data file (3D
// format 14 or XBalls 7, 2D format 8; its first snapshot) or a LAMMPS data file (atom_style sphere: id type
// diameter density x y z [ix iy iz]), into dem::Particles, and the checks a starting packing must pass.
//   Format: detected from the content (`detect_packing_format`) unless given.
//   Ids: LAMMPS keeps the file's ids (sorted ascending); MercuryDPM has none: 1..N in line order.
//   Positions: image flags applied (unwrapped, x + ix Lx).
//   Mass: MercuryDPM gives none (Particles::mass empty: from [material] density, INTERFACES mass convention);
//         LAMMPS: m = density 4/3 pi r^3 in 3D and in 2D, as LAMMPS 20220106 computes it for atom_style
//         sphere (AtomVecSphere::data_atom_post), so that the same file gives the same masses in both codes.
//   Dimension: a MercuryDPM 2D header (6 numbers) is 2D; otherwise 3D unless the scene asks for 2, which
//         needs z = 0 for every particle (a LAMMPS data file does not record its dimension).
//   Box: the file's (MercuryDPM: xmin..zmax; LAMMPS: xlo..zhi); a MercuryDPM 2D file's z range is
//        -0.5..0.5 (unused in 2D: a disk of unit thickness).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "lib/dem/system.hpp"

namespace grainproof::io {

struct PackingFile {
  std::string path;    // as opened (messages name it)
  std::string format;  // "mercury-data" | "lammps-data"
  int dimension = 3;
  dem::Particles particles;
  std::vector<std::array<double, 3>> velocity;  // the file's velocities (all zero if it has none)
  std::vector<std::size_t> line;                // the file line (1-based) of each particle
  std::size_t snapshots = 1;                    // MercuryDPM: snapshots in the file (the first is read)
};

// "mercury-data" if the first non-blank line is a MercuryDPM header (6 or 8 numbers, the first a whole
// number), "lammps-data" if a later header line reads "N atoms"; otherwise std::runtime_error naming the file.
std::string detect_packing_format(const std::string& path);
std::string detect_packing_format_text(const std::string& text, const std::string& path);

// Reads `path` as `format` ("" = detect). `dimension`: 0 = from the file, 2 or 3 = what the scene asks (a
// MercuryDPM 2D file with 3, or a particle with z != 0 with 2, is an error). Throws std::runtime_error
// "<path>:<line>: ..." naming the value and the rule.
PackingFile read_packing_file(const std::string& path, const std::string& format, int dimension);
// The same on the file's text (`path` only names it in messages; tests/fuzz).
PackingFile read_packing(const std::string& text, const std::string& path, const std::string& format, int dimension);

// The rules of a starting packing (std::runtime_error "<path>:<line>: ...", naming the particle, its id, the
// value and the rule):
//   radius finite and > 0; periodic: 2 r < half the smallest box edge (two spheres meet through one image
//     only), walls: 2 r < the smallest box edge (2D: the x and y edges);
//   coordinates finite; walls: every center inside the walls (box faces); periodic: unwrapped positions are
//     accepted within one box length outside the box (low - L <= x <= high + L), farther is an error;
//   2D: z = 0;
//   ids >= 1 and unique;
//   initial overlaps: r_i + r_j - |x_i - x_j| <= max_overlap min(r_i, r_j) for every pair (minimum image in a
//     periodic box; found with a cell list, O(N log N)), and r - (distance to a wall) <= max_overlap r.
// `overlap_key` is the scene key that raises the limit (named in the message).
void check_packing(const PackingFile& f, bool periodic, double max_overlap, const std::string& overlap_key);

}  // namespace grainproof::io
