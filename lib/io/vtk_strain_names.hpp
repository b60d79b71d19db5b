// The per-particle strain definitions a scene may ask for in its .vtu files (output.vtk_strain): one list,
// for the scene parser (which must not pull in the analysis) and the writer (lib/io/vtk_strain.hpp).
#pragma once

#include <string>
#include <vector>

namespace grainproof::io {

inline const std::vector<std::string>& vtk_strain_names() {
  static const std::vector<std::string> names = {"bagi", "bestfit"};  // lib/analysis/particle_strain.hpp
  return names;
}

}  // namespace grainproof::io
