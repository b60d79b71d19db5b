// Internal to lib/report/thesis_tables*.cpp: finding the values of one cell of a thesis table.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/report/thesis_tables.hpp"

namespace grainproof::report::tables_detail {

using json = nlohmann::json;

std::string fmt6(double x);  // ours and the exact value: 6 significant digits
std::string fmt3(double x);  // deviations: 3 significant digits

// Whether all runs of a case are of `size` spheres (0: the case is of the full label).
bool of_size(const json& caze, long size);
std::optional<double> number_of(const json& check, const char* key);
// The check of `observable` in a case (of run `run_index`, or of any run for -1); nullptr if none.
const json* find_check(const json& caze, const std::string& observable, int run_index = -1);
std::string size_text(long size);
// ours, the exact value and the deviation ours - exact of a cell, from a check (exact: nullopt, with why).
void set_values(ThesisCell& cell, const json& caze, const json& check, double ours, std::optional<double> exact,
                const std::string& no_exact);

struct TableContext {
  TableContext(const json& results, const json& theory, const json& printed);
  const json& results;  // grainproof verify --json (grainproof_results)
  const json& theory;   // grainproof theory --json
  const json& entries;  // verify/thesis-printed.json entries
  std::map<std::string, std::vector<std::size_t>> by_quantity;

  // A printed path as its quantity and element indices ('sim/eq156/0/1' -> 'sim/eq156', {0, 1}).
  std::pair<std::string, std::vector<std::size_t>> split(std::string path) const;
  // The printed value at a path (the decimal the thesis prints where an entry has several forms); null if none.
  json printed_at(const std::string& path) const;
  // The first entry of a quantity (its note, compare_to); null if none.
  const json& entry(const std::string& quantity) const;
  std::optional<double> theory_value(const std::string& path) const;
  // The result of a case whose runs are of `size` spheres; nullptr if none.
  const json* find_case(const std::string& name, long size) const;
  // f(p) = first + second p: a check's thesis formula as a linear map of the printed value at `target`.
  std::optional<std::pair<double, double>> linear_map(const std::string& formula, const std::string& target) const;

  // A cell with only the printed value (or why the thesis prints none).
  ThesisCell printed_cell(const std::string& path) const;
  // The cell of a printed path: the check (of a case run at the thesis' `size`) whose thesis formula reads it, ours
  // and the exact value mapped into the printed value's units by the inverse of that formula; among several checks
  // the first whose observable contains `prefer`. No such check: a note says why.
  ThesisCell cell_of_printed(const std::string& path, long size, const std::string& prefer = "") const;
  // The cell of a printed path from a named observable of a case, times `scale` (ours and exact alike).
  ThesisCell cell_of_observable(const std::string& path, const std::string& case_name, long size, const std::string& observable,
                                double scale = 1, int run_index = -1) const;
};

}  // namespace grainproof::report::tables_detail
