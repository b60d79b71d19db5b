// Scene files (TOML, scenes/README.md): what to simulate and what to output. The parser checks every
// key: an unknown key is an error that suggests the nearest valid one (edit distance), and every error
// names the file, the key, the value and the rule.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/math/scalar.hpp"
#include "lib/dem/system.hpp"

namespace grainproof::io {

struct RelaxSpec {
  bool enabled = false;
  double kinetic_energy_below = 0.0;  // J: the relaxation ends when E_kin falls below this...
  double time_limit = 0.0;            // s: ...or after this time
  double check_every = 0.0;           // s between checks; 0 = every 100 steps
};

struct OutputSpec {
  double every = 0.0;                            // s between snapshots; 0 = the final state only
  std::vector<std::string> observables;          // energy, stress, contacts, positions, wall_forces, box
  std::vector<std::string> files;                // ene, fstat, data (MercuryDPM formats), vtk (ParaView, lib/io/vtk.hpp)
  std::vector<std::string> vtk_strain;           // bagi, bestfit: per-particle strain in the .vtu (lib/analysis/particle_strain.hpp)
  std::string vtk_strain_reference = "initial";  // the strain's reference: "initial" (t = 0) or "relaxed" (end of [relax])
  int digits = 17;                               // significant digits in the MercuryDPM files
  std::string name = "grainproof";               // file stem: DIR/<name>.ene, ...
  bool wants(std::string_view observable) const;
  bool writes(std::string_view file) const;
};

struct Scene {
  std::string path;  // the file it came from (for messages)
  std::string description;
  std::string lattice = "hcp";  // hcp, fcc, sc, hex2d, square2d, "random", or "file" ([packing] file = ...)
  std::string boundary = "periodic";
  std::string packing_file;          // [packing] file, resolved against the scene file's folder; empty: none
  std::string packing_format;        // "mercury-data" | "lammps-data": the packing file's format, as read
  double max_initial_overlap = 0.1;  // [packing] max_initial_overlap: the largest starting overlap / smaller radius
  math::Precision precision = math::Precision::double_;
  dem::SystemSpec system;
  double duration = 0.0;  // s of the run phase (after the relaxation, if any)
  bool dt_auto = true;
  RelaxSpec relax;
  OutputSpec output;
};

// Throws std::invalid_argument "<file>: <key> = <value>: <rule>" on any bad key or value.
Scene parse_scene_file(const std::string& path);
Scene parse_scene(std::string_view toml_text, const std::string& name);

// The keys a scene may contain, "table.key" (for documentation and for the suggestion).
const std::vector<std::string>& scene_keys();

// Levenshtein distance (for "did you mean").
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace grainproof::io
