// Helpers shared by the validation pages' files (results_report.cpp, results_figures.cpp): reading the
// fields of `grainproof verify --json` without throwing on a missing one. Internal to lib/report.
#pragma once

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace grainproof::report::detail {

using nlohmann::json;

inline std::string g(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

inline const json& field(const json& j, const char* key) {
  static const json null;
  return j.is_object() && j.contains(key) ? j[key] : null;
}
inline std::string str(const json& j, const char* key) {
  const json& v = field(j, key);
  return v.is_string() ? v.get<std::string>() : "";
}
inline double num(const json& j, const char* key, double fallback = std::nan("")) {
  const json& v = field(j, key);
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    try {
      return std::stod(v.get<std::string>());
    } catch (const std::exception&) {
    }
  }
  return fallback;
}

// The results of `grainproof verify --engine lammps --json` (each entry the LAMMPS result with grainproof's under
// "grainproof", engine_compare.hpp) as grainproof's entries with the LAMMPS result under "lammps"; entries of a
// plain `grainproof verify --json` unchanged. The pages read grainproof's results and put LAMMPS' beside them.
inline json with_engines(const json& results) {
  if (!results.is_array()) return results;
  json out = json::array();
  for (const auto& c : results) {
    if (!c.is_object() || !c.contains("engine") || !c.contains("grainproof") || !c["grainproof"].is_object()) {
      out.push_back(c);
      continue;
    }
    json ours = c["grainproof"], other = c;
    other.erase("grainproof");
    ours[other.value("engine", std::string("other"))] = other;
    out.push_back(ours);
  }
  return out;
}

inline std::vector<const json*> cases_of(const json& results, const std::string& page) {
  std::vector<const json*> out;
  for (const auto& c : results)
    if (str(c, "report") == page) out.push_back(&c);
  return out;
}

inline const json& run_of(const json& caze, const json& check) {
  static const json null;
  const json& runs = field(caze, "runs");
  const double i = num(check, "run_index", 0);
  if (!runs.is_array() || i < 0 || i >= static_cast<double>(runs.size())) return null;
  return runs[static_cast<std::size_t>(i)];
}
inline std::string precision_of(const json& caze, const json& check) {
  const std::string p = str(run_of(caze, check), "precision");
  return p.empty() ? "double" : p;
}

}  // namespace grainproof::report::detail
