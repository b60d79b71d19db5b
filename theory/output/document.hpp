// `grainproof theory --json`: every exact HCP quantity of the thesis in one JSON document.
#pragma once

#include <gmpxx.h>

#include <nlohmann/json.hpp>

namespace grainproof::theory {

// The physical parameters of the thesis' simulations (Tables 13 and 15), exact.
struct ThesisParameters {
  mpq_class radius{107, 100000};   // a, m
  mpq_class overlap{1, 1000000};   // delta, m
  mpq_class stiffness{100000};     // k, N/m
  mpq_class density{2000};         // kg/m^3
  mpq_class dashpot{4, 100};       // gamma_0 of eq. 117, kg/s
  mpq_class amplitude{1, 100000};  // moving wall / box amplitude, m (eq. 119)
};

// Builds the document. Every number is {"exact", "value", "decimal"}; see theory/CONVENTIONS.md.
nlohmann::json theory_document(const ThesisParameters& params = {});

}  // namespace grainproof::theory
