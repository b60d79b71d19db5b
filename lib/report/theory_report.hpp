// The human theory report (reports/theory.md, reports/theory.tex) rendered from the theory document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace grainproof::report {

std::string theory_markdown(const nlohmann::json& theory);
std::string theory_latex(const nlohmann::json& theory);

}  // namespace grainproof::report
