// `grainproof theory --json`: every exact HCP quantity of the thesis in one JSON document.
#pragma once

#include <gmpxx.h>

#include <nlohmann/json.hpp>

namespace grainproof::theory {

// The physical parameters of the thesis' simulations (Table 15), exact, in SI units.
struct ThesisParameters {
  mpq_class radius;     // a, m
  mpq_class overlap;    // delta, m
  mpq_class stiffness;  // k, N/m
  mpq_class density;    // kg/m^3
  mpq_class dashpot;    // gamma_0 of eq. 117, kg/s
  mpq_class amplitude;  // moving wall / box amplitude, m (eq. 119)
};

// Table 15 as transcribed in verify/thesis-printed.json (the one place the thesis' numbers are typed in).
ThesisParameters thesis_parameters();

// Builds the document. Every number is {"exact", "value", "decimal"}; see theory/CONVENTIONS.md.
nlohmann::json theory_document(const ThesisParameters& params = thesis_parameters());

}  // namespace grainproof::theory
