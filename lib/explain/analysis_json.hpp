// JSON views of the analysis results for `grainproof analyze --json` (issue 4): `strain.<name>` with
// `gradient` (3x3, e_ij = du_i/dx_j; 2x2 for a 2D snapshot), `symmetric`, `volume` (left out when the definition has
// none; an area in 2D), `n_used`;
// `stress` (3x3, tension positive); `emt` (6x6 Voigt 11,22,33,23,13,12, tensor components; 2D: the 3x3 block
// 11,22,12, emt_json_2d). Numbers as
// doubles; the library keeps the working precision, the JSON is for reading. Rendering only (lib/explain):
// the numbers come from lib/analysis.
#pragma once

#include <nlohmann/json.hpp>

#include "lib/analysis/emt.hpp"
#include "lib/analysis/emt_slopes.hpp"
#include "lib/analysis/strain_bestfit.hpp"

namespace grainproof::explain {

using analysis::as_double;

template <class T, std::size_t R, std::size_t C>
nlohmann::json matrix_json(const math::Mat<T, R, C>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < R; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (std::size_t j = 0; j < C; ++j) row.push_back(as_double(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

// The top-left 2x2 block of a 3x3 matrix: a 2D result (disks in the x-y plane; its third row and column are zero).
template <class T>
nlohmann::json matrix_json_2d(const math::Mat3<T>& m) {
  return nlohmann::json::array(
      {nlohmann::json::array({as_double(m(0, 0)), as_double(m(0, 1))}), nlohmann::json::array({as_double(m(1, 0)), as_double(m(1, 1))})});
}

// A matrix of a `dimension`-D result: 3x3, or its 2x2 block in 2D.
template <class T>
nlohmann::json matrix_json(const math::Mat3<T>& m, int dimension) {
  return dimension == 2 ? matrix_json_2d(m) : matrix_json(m);
}

// strain.<name>: gradient and symmetric (3x3; 2x2 in 2D), volume (an area in 2D; left out when the definition has none: best-fit, Liao and
// Cambou on an open packing average over no region), n_used.
template <class T>
nlohmann::json strain_json(const analysis::StrainResult<T>& s, int dimension = 3) {
  nlohmann::json j = {{"gradient", matrix_json(s.gradient, dimension)}, {"symmetric", matrix_json(s.symmetric, dimension)}};
  if (s.volume) j["volume"] = as_double(*s.volume);  // no null in an output
  j["n_used"] = s.n_used;
  return j;
}

template <class T>
nlohmann::json emt_json(const analysis::StaticEmt<T>& e, analysis::EmtConvention conv) {
  return {{"convention", conv == analysis::EmtConvention::canonical ? "eq74" : "eq147_tav"},
          {"C", matrix_json(e.C)},
          {"volume", as_double(e.volume)},
          {"n_spheres", e.n_spheres},
          {"n_contacts", e.n_contacts},
          {"fabric_per_sphere", matrix_json(e.fabric_per_sphere)}};
}

// The 3x3 Voigt block 11,22,12 of a 6x6 Voigt matrix (rows and columns 0, 1, 5): a 2D EMT, whose z rows and
// columns are zero.
template <class T>
nlohmann::json voigt_json_2d(const math::Voigt6<T>& C) {
  constexpr std::size_t idx[3] = {0, 1, 5};
  nlohmann::json rows = nlohmann::json::array();
  for (const std::size_t I : idx) {
    nlohmann::json row = nlohmann::json::array();
    for (const std::size_t J : idx) row.push_back(as_double(C(I, J)));
    rows.push_back(row);
  }
  return rows;
}

// emt of a 2D snapshot (eq. 74 per unit area): `C` and `fabric_per_disk` as the 3x3 Voigt block named by
// `voigt` ("11,22,12"), `area` the A of C = (1/A) sum_c k l^2 n n n n.
template <class T>
nlohmann::json emt_json_2d(const analysis::StaticEmt<T>& e, analysis::EmtConvention conv) {
  return {{"convention", conv == analysis::EmtConvention::canonical ? "eq74" : "eq147_tav"},
          {"voigt", "11,22,12"},
          {"C", voigt_json_2d(e.C)},
          {"area", as_double(e.volume)},
          {"n_disks", e.n_spheres},
          {"n_contacts", e.n_contacts},
          {"fabric_per_disk", voigt_json_2d(e.fabric_per_sphere)}};
}

template <class T>
nlohmann::json emt_slopes_json(const analysis::EmtFromSlopes<T>& e) {
  return {{"C", matrix_json(e.C)}, {"uncertainty", matrix_json(e.uncertainty)}, {"known_columns", e.known}};
}

}  // namespace grainproof::explain
