// Per-particle strain as VTK point data (lib/io/vtk.hpp, lib/analysis/particle_strain.hpp): for each asked
// definition NAME (bagi, bestfit) two arrays, "NAME_strain" (the symmetric part of the displacement gradient,
// 9 components row-major) and "NAME_valid" (Int64, 1 computed / 0 not computable). A sphere that is not
// computable carries zeros and valid = 0, never a NaN (threshold on NAME_valid in ParaView to hide it).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/particle_strain.hpp"
#include "lib/io/vtk.hpp"
#include "lib/io/vtk_strain_names.hpp"

namespace grainproof::io {

template <class T>
void add_vtk_strain(std::vector<VtkField>& out, const analysis::ParticleStrains<T>& s) {
  VtkField e{s.name + "_strain", 9, {}, false}, v{s.name + "_valid", 1, {}, true};
  e.values.reserve(9 * s.symmetric.size());
  for (std::size_t p = 0; p < s.symmetric.size(); ++p) {
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) e.values.push_back(s.valid[p] ? static_cast<double>(s.symmetric[p](i, j)) : 0.0);
    v.values.push_back(s.valid[p] ? 1.0 : 0.0);
  }
  out.push_back(std::move(e));
  out.push_back(std::move(v));
}

// The strains `names` (each "bagi" or "bestfit") of `current` against the system's reference, appended to `out`.
// Throws std::invalid_argument naming an unknown definition, or what displacement_to throws.
template <class T>
void add_vtk_strains(std::vector<VtkField>& out, const analysis::ParticleStrainSystem<T>& system, const core::PointSet<T>& current,
                     const std::vector<std::string>& names) {
  if (names.empty()) return;
  const auto u = system.displacement_to(current);
  for (const auto& n : names) {
    if (n == "bagi")
      add_vtk_strain(out, system.bagi_strain(u));
    else if (n == "bestfit")
      add_vtk_strain(out, system.bestfit_strain(u));
    else
      throw std::invalid_argument("VTK strain \"" + n + "\": must be one of \"bagi\", \"bestfit\"");
  }
}

}  // namespace grainproof::io
