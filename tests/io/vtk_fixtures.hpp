// Shared pieces of the VTK tests (tests/io/vtk_test.cpp, tests/io/vtk_strain_test.cpp): a file's bytes, the
// numbers of a DataArray's text, and the periodic HCP x compression both run. Each test keeps its own XML parser.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace grainproof::testing {

// The bytes of the file at `p` (empty if it cannot be read: the caller's checks then fail).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The white-space separated numbers of a DataArray's text, read back at full precision by strtod.
inline std::vector<double> numbers(const std::string& s) {
  std::istringstream is(s);
  std::vector<double> v;
  for (std::string t; is >> t;) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

// The keys that differ between the tests' compressions; values are TOML text, as written into the scene.
struct Compression {
  std::string material_extra;  // lines added to [material], e.g. "dashpot = 4e-2\n"
  std::string duration, period, every, observables, files;
};

// 4 x 4 x 2 periodic HCP cells of spheres of radius 1e-3 m (overlap 1e-6 m, Table 15 density and stiffness),
// the x+ boundary moving by 1e-6 m over a half `period`; output name "hcp". One table a line.
inline std::string periodic_x_compression(const Compression& c) {
  return "[packing]\nlattice = \"hcp\"\nboundary = \"periodic\"\nn = 4\np = 4\nq = 2\nradius = 1e-3\noverlap = 1e-6\n"
         "[material]\ndensity = 2000.0\nstiffness = 1e5\n" + c.material_extra +
         "[run]\nduration = " + c.duration + "\n" +
         "[[load]]\nboundary = \"x+\"\namplitude = 1e-6\nperiod = " + c.period + "\n" +
         "[output]\nevery = " + c.every + "\nobservables = " + c.observables + "\nfiles = " + c.files + "\nname = \"hcp\"\n";
}

}  // namespace grainproof::testing
