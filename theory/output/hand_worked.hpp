// The thesis' hand-worked strain tensors of sec. 5.3 (eqs. 173 and 199) redone exactly: once with the vectors
// the thesis printed (reproducing its arithmetic) and once with the exact ones, from the same printed
// relative displacements of Table 19.
#pragma once

#include <nlohmann/json.hpp>

#include "theory/output/document.hpp"

namespace grainproof::theory {

void add_hand_worked_section(nlohmann::json& doc, const ThesisParameters& params);

}  // namespace grainproof::theory
