// What a check's formula reads outside the run: theory('path') from the exact theory document of the run's
// radius and overlap, printed('path') from the thesis' printed values (verify/thesis-printed.json).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace grainproof::validation {

// The exact theory for the run's radius and overlap (cached per pair).
const nlohmann::json& theory_for(double radius, double overlap);
// theory('path'): the exact quantity at path, as a decimal of 60 digits (or the number itself).
std::string theory_decimal(const nlohmann::json& doc, const std::string& path);
// printed('path'): the thesis' printed value (a matrix or vector element by trailing indices: 'sim/eq156/0/0').
std::string printed_decimal(const std::string& path);

}  // namespace grainproof::validation
