// `grainproof theory --lattice hex2d|square2d --json`: the exact theory of a 2D lattice of equal disks in one JSON
// document (theory/CONVENTIONS.md, section "2D lattices"), and the same document under the keys "hex2d" and
// "square2d" of the validation suite's theory('...') (lib/validation/theory_lookup.cpp).
#pragma once

#include <nlohmann/json.hpp>

#include "theory/lattice2d/lattice2d.hpp"
#include "theory/output/document.hpp"

namespace grainproof::theory {

// Every number {"exact", "value", "decimal"}; lengths in units of l, areas l^2, EMT and stresses k, energy density
// k delta^2 / l^2. The pre-stressed EMT and the overlap area fraction use the radius and overlap of `params`.
nlohmann::json lattice2d_document(lattice2d::Lattice lattice, const ThesisParameters& params = thesis_parameters());

}  // namespace grainproof::theory
