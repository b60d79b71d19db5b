// The Dirichlet/Satake and Bagi parts of the theory document (kept apart from document.cpp).
#pragma once

#include <nlohmann/json.hpp>

#include "theory/output/document.hpp"

namespace grainproof::theory {

void add_dirichlet_section(nlohmann::json& doc, const ThesisParameters& params);
void add_space_cell_section(nlohmann::json& doc, const ThesisParameters& params);

}  // namespace grainproof::theory
