// The table model of thesis_tables.hpp: finding each cell's values in the results and the theory, and rendering.
// The tables of each page (which printed quantities, which cases) are in thesis_tables_pages.cpp.
#include "lib/report/thesis_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "lib/report/results_json.hpp"
#include "lib/report/thesis_tables_detail.hpp"
#include "lib/report/thesis_status_detail.hpp"
#include "lib/validation/expression.hpp"
#include "theory/exact/expr.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report::tables_detail {

using detail::field;
using detail::str;

std::string fmt6(double x) { return detail::g(x + 0.0, 6); }  // + 0.0: -0 prints as 0
std::string fmt3(double x) { return detail::g(x + 0.0, 3); }

TableContext::TableContext(const json& results_, const json& theory_, const json& printed_)
    : results(results_), theory(theory_), entries(printed_.is_object() && printed_.contains("entries") ? printed_["entries"] : printed_) {
  if (!entries.is_array())
    throw std::invalid_argument("thesis tables: the printed document (verify/thesis-printed.json) has no entries array");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i].is_object() || !entries[i].contains("quantity") || !entries[i]["quantity"].is_string())
      throw std::invalid_argument("thesis tables: verify/thesis-printed.json entries[" + std::to_string(i) + "] has no quantity (string)");
    by_quantity[entries[i]["quantity"].get<std::string>()].push_back(i);
  }
}

std::pair<std::string, std::vector<std::size_t>> TableContext::split(std::string path) const {
  return thesis_detail::split_printed_path(by_quantity, std::move(path));
}

json TableContext::printed_at(const std::string& path) const {
  const auto [q, index] = split(path);
  auto it = by_quantity.find(q);
  if (it == by_quantity.end()) return json();
  json any;
  for (const std::size_t i : it->second) {
    json v = entries[i].at("printed");
    for (const std::size_t k : index) {
      if (!v.is_array() || k >= v.size()) return json();
      json sub = v[k];
      v = std::move(sub);
    }
    if (v.is_string() && exact::is_decimal_literal(v.get<std::string>())) return v;  // the decimal the thesis prints
    if (any.is_null()) any = v;
  }
  return any;
}

const json& TableContext::entry(const std::string& quantity) const {
  static const json none;
  auto it = by_quantity.find(quantity);
  return it == by_quantity.end() ? none : entries[it->second.front()];
}

std::optional<double> TableContext::theory_value(const std::string& path) const { return thesis_detail::theory_decimal(theory, path); }

bool of_size(const json& c, long size) {
  if (size == 0) {
    for (const auto& l : field(c, "labels"))
      if (l == "full") return true;
    return false;
  }
  const json& runs = field(c, "runs");
  if (!runs.is_array() || runs.empty()) return false;
  for (const auto& r : runs)
    if (detail::num(r, "N", 0) != static_cast<double>(size)) return false;
  return true;
}

std::optional<double> number_of(const json& ck, const char* key) {
  const double v = detail::num(ck, key);
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

const json* TableContext::find_case(const std::string& name, long size) const {
  for (const auto& c : results)
    if (str(c, "name") == name && of_size(c, size)) return &c;
  return nullptr;
}

const json* find_check(const json& caze, const std::string& observable, int run_index) {
  for (const auto& ck : field(caze, "checks"))
    if (str(ck, "observable") == observable && (run_index < 0 || detail::num(ck, "run_index", 0) == run_index)) return &ck;
  return nullptr;
}

std::string size_text(long size) { return size > 0 ? "N = " + std::to_string(size) : "the full label"; }

// The linear map f(p) = f0 + slope p of a check's thesis formula in the printed value at `target` (the other printed
// values of the formula as printed); nullopt where it is not linear in it.
std::optional<std::pair<double, double>> TableContext::linear_map(const std::string& formula, const std::string& target) const {
  auto at = [&](double t) {
    validation::Lookup lookup = [&](const std::string& fn, const std::string& path) -> std::string {
      if (fn != "printed") throw std::invalid_argument("not a printed value");
      if (path == target) return detail::g(t, 17);
      const auto s = thesis_detail::printed_scalar(printed_at(path));
      if (!s) throw std::invalid_argument("no printed value " + path);
      return detail::g(s->value, 17);
    };
    return validation::Formula<double>(formula, {}, lookup).evaluate();
  };
  try {
    const double f0 = at(0), f1 = at(1), f2 = at(2), slope = f1 - f0;
    if (!(std::abs(slope) > 0) || std::abs((f2 - f0) - 2 * slope) > 1e-9 * std::abs(slope)) return std::nullopt;
    return std::make_pair(f0, slope);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

void set_values(ThesisCell& cell, const json& caze, const json& ck, double ours, std::optional<double> exact, const std::string& no_exact) {
  cell.case_name = str(caze, "name");
  cell.observable = str(ck, "observable");
  cell.ours_value = ours;
  cell.ours = fmt6(ours);
  cell.failed = !(field(ck, "pass").is_boolean() && ck["pass"].get<bool>());
  if (exact) {
    cell.exact_value = *exact;
    cell.exact = fmt6(*exact);
    cell.deviation = fmt3(ours - *exact);
  } else {
    cell.exact_note = no_exact;
  }
}

ThesisCell TableContext::printed_cell(const std::string& path) const {
  ThesisCell cell;
  const json p = printed_at(path);
  if (p.is_string())
    cell.thesis = p.get<std::string>();
  else
    cell.thesis_note = p.is_null() ? "the thesis prints nothing here (the lower triangle of a symmetric matrix is blank)" : "";
  return cell;
}

ThesisCell TableContext::cell_of_printed(const std::string& path, long size, const std::string& prefer) const {
  ThesisCell cell = printed_cell(path);
  const std::string call = "printed('" + path + "')";
  const json *best = nullptr, *best_case = nullptr;
  std::vector<long> other_sizes;
  for (const auto& c : results)
    for (const auto& ck : field(c, "checks")) {
      if (str(ck, "thesis_formula").find(call) == std::string::npos) continue;
      if (!of_size(c, size)) {
        const long n = static_cast<long>(detail::num(field(c, "runs")[0], "N", 0));
        if (std::find(other_sizes.begin(), other_sizes.end(), n) == other_sizes.end()) other_sizes.push_back(n);
        continue;
      }
      const bool preferred = prefer.empty() || str(ck, "observable").find(prefer) != std::string::npos;
      if (!best || (preferred && str(*best, "observable").find(prefer) == std::string::npos)) best = &ck, best_case = &c;
    }
  if (!best) {
    std::string sizes;
    for (const long n : other_sizes) sizes += (sizes.empty() ? "" : ", ") + std::to_string(n);
    cell.note = other_sizes.empty() ? "no check of these results reads this printed value"
                                    : "these results hold no run of the thesis' size (" + size_text(size) + "); only N = " + sizes;
    return cell;
  }
  const std::string formula = str(*best, "thesis_formula");
  const auto sim = number_of(*best, "simulated");
  if (!sim) {
    cell.note = "the check of `" + str(*best, "observable") + "` has no simulated value";
    return cell;
  }
  if (field(*best, "thesis_minus_simulated_pp").is_number()) {  // the printed value is 100 |deviation| in %
    const auto dev = number_of(*best, "deviation");
    set_values(cell, *best_case, *best, 100 * std::abs(dev.value_or(NAN)), 0.0, "");
    return cell;
  }
  const auto map = linear_map(formula, path);
  if (!map) {
    cell.note = "the case's thesis formula `" + formula + "` is not linear in this printed value";
    return cell;
  }
  const auto exact = number_of(*best, "exact_theory");
  set_values(cell, *best_case, *best, (*sim - map->first) / map->second,
             exact ? std::optional<double>((*exact - map->first) / map->second) : std::nullopt, "the check has no exact value");
  return cell;
}

ThesisCell TableContext::cell_of_observable(const std::string& path, const std::string& case_name, long size, const std::string& observable,
                                            double scale, int run_index) const {
  ThesisCell cell = printed_cell(path);
  const json* c = find_case(case_name, size);
  if (!c) {
    cell.note = "these results hold no run of case " + case_name + " at the thesis' size (" + size_text(size) + ")";
    return cell;
  }
  const json* ck = find_check(*c, observable, run_index);
  const auto sim = ck ? number_of(*ck, "simulated") : std::nullopt;
  if (!sim) {
    cell.note = "case " + case_name + " records no `" + observable + "`";
    return cell;
  }
  const auto exact = number_of(*ck, "exact_theory");
  set_values(cell, *c, *ck, *sim * scale, exact ? std::optional<double>(*exact * scale) : std::nullopt, "the check has no exact value");
  return cell;
}

}  // namespace grainproof::report::tables_detail

namespace grainproof::report {

void render_thesis_table(ReportBuilder& r, const ThesisTable& t) {
  r.heading(2, t.caption);
  if (!t.units.empty()) r.paragraph(t.units);
  std::vector<std::string> notes;
  auto mark = [&](const std::string& note) {
    auto it = std::find(notes.begin(), notes.end(), note);
    if (it == notes.end()) notes.push_back(note), it = notes.end() - 1;
    return "[" + std::to_string(it - notes.begin() + 1) + "]";
  };
  std::vector<std::string> header{t.corner, "value"};
  header.insert(header.end(), t.columns.begin(), t.columns.end());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    std::vector<std::string> th{t.rows[i], "thesis"}, ours{"", "grainproof"}, ex{"", t.exact_name}, dev{"", "deviation"};
    for (std::size_t j = 0; j < t.columns.size(); ++j) {
      const ThesisCell& c = t.cells[i][j];
      th.push_back(!c.thesis.empty() ? c.thesis : "- " + mark(c.thesis_note.empty() ? "not printed" : c.thesis_note));
      ours.push_back(!c.ours.empty() ? c.ours : "n/a " + mark(c.note.empty() ? "no value of ours" : c.note));
      ex.push_back(!c.exact.empty() ? c.exact : "n/a " + mark(c.exact_note.empty() ? c.note : c.exact_note));
      dev.push_back(!c.deviation.empty() ? c.deviation + (c.failed ? " FAIL" : "")
                                         : "n/a " + mark(!c.note.empty()         ? c.note
                                                         : !c.exact_note.empty() ? c.exact_note
                                                                                 : "no value"));
    }
    rows.push_back(th), rows.push_back(ours), rows.push_back(ex), rows.push_back(dev);
  }
  r.table(header, rows);
  if (!notes.empty()) {
    std::vector<std::string> items;
    for (std::size_t k = 0; k < notes.size(); ++k) items.push_back("[" + std::to_string(k + 1) + "] " + notes[k] + ".");
    r.bullets(items);
  }
}

}  // namespace grainproof::report
