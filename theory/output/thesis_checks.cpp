#include "theory/output/thesis_checks.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "theory/exact/expr.hpp"
#include "theory/output/thesis_data.hpp"

namespace grainproof::theory {

using exact::ExactValue;
using nlohmann::json;

const json& thesis_printed_values() {
  static const json data = json::parse(embedded_thesis_printed_json());
  return data;
}

const json& thesis_errata_notes() {
  static const json data = json::parse(embedded_thesis_errata_json());
  return data;
}

mpq_class thesis_input(const std::string& quantity) {
  for (const auto& e : thesis_printed_values().at("entries")) {
    if (e.value("role", "") == "input" && e.at("quantity") == quantity) {
      const ExactValue v = exact::parse_exact_expression(e.at("printed").get<std::string>());
      if (v.has_pi() || !v.coefficient.is_rational())
        throw std::invalid_argument("thesis input " + quantity + " is not rational: " + e.at("printed").dump());
      return v.coefficient.coeff(0);
    }
  }
  throw std::out_of_range("verify/thesis-printed.json has no input entry for '" + quantity + "'");
}

std::vector<json> thesis_printed(const std::string& quantity) {
  std::vector<json> out;
  for (const auto& e : thesis_printed_values().at("entries"))
    if (e.at("quantity") == quantity) out.push_back(e.at("printed"));
  return out;
}

const json* resolve_path(const json& doc, const std::string& path) {
  const json* node = &doc;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (node->is_object()) {
      auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array()) {
      char* end = nullptr;
      const long i = std::strtol(part.c_str(), &end, 10);
      if (part.empty() || *end != '\0' || i < 0 || static_cast<std::size_t>(i) >= node->size()) return nullptr;
      node = &(*node)[static_cast<std::size_t>(i)];
    } else {
      return nullptr;
    }
  }
  return node;
}

namespace {

bool is_number_object(const json& j) { return j.is_object() && j.contains("value") && j.contains("decimal"); }

// Names that mean the same shape.
std::string canonical_shape(std::string s) {
  if (s == "diamond") return "rhombus";
  return s;
}

struct Verdict {
  bool agrees = true;
  std::string comparison;  // "exact", "printed digits", "tolerance", "text"
};

mpq_class decimal_to_rational(const std::string& d) {
  const ExactValue v = exact::parse_exact_expression(d);
  return v.coefficient.coeff(0);
}

// One printed scalar against one computed value.
Verdict compare_scalar(const json& printed, const json& computed, const json* tolerance) {
  if (printed.is_string() && computed.is_string()) {
    return {canonical_shape(printed.get<std::string>()) == canonical_shape(computed.get<std::string>()), "text"};
  }
  if (printed.is_string() && computed.is_number_integer()) {  // counts: exact integers
    const ExactValue pv = exact::parse_exact_expression(printed.get<std::string>());
    return {pv == ExactValue{exact::Q23(computed.get<long>()), 0}, "exact"};
  }
  if (!printed.is_string() || !is_number_object(computed))
    throw std::invalid_argument("cannot compare printed " + printed.dump() + " with " + computed.dump().substr(0, 80));
  const std::string p = printed.get<std::string>();
  const ExactValue pv = exact::parse_exact_expression(p);
  const mpq_class x = decimal_to_rational(computed["decimal"].get<std::string>());  // 30 digits
  if (tolerance) {  // values the thesis fitted from rounded data: agreement within a stated relative tolerance
    const mpq_class rel = decimal_to_rational(tolerance->at("relative").get<std::string>());
    const mpq_class ref = decimal_to_rational(pv.decimal(40));
    return {abs(x - ref) <= rel * abs(x), "tolerance"};
  }
  // A bare integer ("1", "12") is an exact value; only a literal with a decimal point or an exponent is
  // judged by its printed digits.
  if (exact::is_decimal_literal(p) && p.find_first_of(".eE") != std::string::npos) {
    // A printed decimal agrees when it is within one unit of its last printed digit of the exact value
    // (rounded or truncated printing both pass; a wrong digit does not).
    const int e = exact::printed_last_digit_exponent(p);
    mpq_class unit = 1;
    for (int i = 0; i < std::abs(e); ++i) unit *= mpq_class(e < 0 ? mpq_class(1, 10) : mpq_class(10));
    return {abs(x - pv.coefficient.coeff(0)) <= unit, "printed digits"};
  }
  if (computed["exact"].is_null()) {
    throw std::invalid_argument("printed exact form '" + p + "' compared with a value that has no exact form");
  }
  const ExactValue cv = exact::parse_exact_expression(computed["exact"].get<std::string>());
  return {cv == pv, "exact"};
}

// Walks printed and computed in parallel (scalars, vectors, matrices; null = not printed).
void compare_tree(const json& printed, const json& computed, const json* tolerance, const std::string& index, Verdict& verdict,
                  std::vector<std::string>& differing, json& exact_out) {
  if (printed.is_null()) {
    exact_out = computed.is_object() && computed.contains("exact") ? computed["exact"] : json();
    return;
  }
  if (printed.is_array()) {
    if (!computed.is_array() || computed.size() != printed.size())
      throw std::invalid_argument("shape mismatch at [" + index + "]: printed has " + std::to_string(printed.size()) +
                                  " entries, the theory " + (computed.is_array() ? std::to_string(computed.size()) : "a scalar"));
    exact_out = json::array();
    for (std::size_t i = 0; i < printed.size(); ++i) {
      json sub;
      compare_tree(printed[i], computed[i], tolerance, index.empty() ? std::to_string(i) : index + "," + std::to_string(i), verdict,
                   differing, sub);
      exact_out.push_back(sub);
    }
    return;
  }
  const Verdict v = compare_scalar(printed, computed, tolerance);
  if (verdict.comparison.empty() || v.comparison == "printed digits") verdict.comparison = v.comparison;
  if (!v.agrees) {
    verdict.agrees = false;
    differing.push_back(index.empty() ? "value" : "[" + index + "]");
  }
  exact_out = computed.is_string() || computed.is_number() ? computed
              : computed["exact"].is_null()                ? computed["decimal"]
                                                           : computed["exact"];
}

}  // namespace

json check_thesis_values(const json& theory, const json& printed, const json& errata_notes) {
  json results = json::array();
  for (const auto& entry : printed.at("entries")) {
    const std::string quantity = entry.at("quantity").get<std::string>();
    if (quantity.rfind("sim/", 0) == 0) continue;  // simulation results: the validation suite checks them
    const std::string where = entry.at("where").get<std::string>();
    json r{{"where", where}, {"what", entry.value("what", "")}, {"quantity", quantity}, {"printed", entry.at("printed")}};
    // A note is keyed by "where" or, where one equation prints several values, by "where @ quantity".
    const std::string specific = where + " @ " + quantity;
    const json* note = errata_notes.contains(specific) ? &errata_notes.at(specific)
                       : errata_notes.contains(where)  ? &errata_notes.at(where)
                                                       : nullptr;
    const json* tolerance = note && note->contains("tolerance") ? &note->at("tolerance") : nullptr;
    const json* target = resolve_path(theory, quantity);
    if (!target) {
      r["status"] = "unresolved";
      r["reason"] = "the theory document has no quantity '" + quantity + "'";
      results.push_back(r);
      continue;
    }
    try {
      Verdict verdict;
      std::vector<std::string> differing;
      json exact_out;
      if (entry.value("kind", "") == "label" && entry.at("printed").is_array() && target->is_array()) {
        // a list of names (e.g. the cells of Table 16): the same set, in any order
        auto a = entry.at("printed").get<std::vector<std::string>>();
        auto b = target->get<std::vector<std::string>>();
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        verdict.agrees = a == b;
        verdict.comparison = "set";
        exact_out = *target;
        if (!verdict.agrees) differing.push_back("the set of names");
      } else if (entry.value("match", "") == "member") {
        verdict.agrees = false;
        for (const auto& candidate : *target) {
          Verdict v;
          std::vector<std::string> d;
          json e;
          compare_tree(entry.at("printed"), candidate, tolerance, "", v, d, e);
          if (v.agrees) {
            verdict = v;
            exact_out = e;
            break;
          }
        }
        if (!verdict.agrees) differing.push_back("not a member of " + quantity);
        verdict.comparison = "member";
      } else {
        compare_tree(entry.at("printed"), *target, tolerance, "", verdict, differing, exact_out);
      }
      r["exact"] = exact_out;
      r["comparison"] = verdict.comparison;
      r["status"] = verdict.agrees ? "confirmed" : "erratum";
      std::string reason;  // our explanation, shown where the printed value is wrong or only agrees within a tolerance
      if (note && note->contains("reason") && (!verdict.agrees || tolerance)) reason = note->at("reason").get<std::string>();
      if (!verdict.agrees && reason.empty()) {
        std::string list;
        for (const auto& d : differing) list += (list.empty() ? "" : ", ") + d;
        reason = "differs from the exact value at " + list + "; no explanation recorded";
      }
      r["reason"] = reason;
    } catch (const std::exception& e) {
      r["status"] = "unresolved";
      r["reason"] = e.what();
    }
    results.push_back(r);
  }
  return results;
}

}  // namespace grainproof::theory
