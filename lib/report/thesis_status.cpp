#include "lib/report/thesis_status.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "lib/io/atomic_file.hpp"
#include "lib/report/builder.hpp"
#include "lib/report/thesis_status_detail.hpp"
#include "theory/exact/expr.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::report {

using nlohmann::json;
using namespace thesis_detail;  // NOLINT: this file's own helpers

namespace thesis_detail {

std::optional<Scalar> printed_scalar(const json& s) {
  if (!s.is_string()) return std::nullopt;
  const std::string p = s.get<std::string>();
  try {
    const exact::ExactValue v = exact::parse_exact_expression(p);
    Scalar out{v.to_double(), 0};
    if (exact::is_decimal_literal(p)) out.unit = std::pow(10.0, exact::printed_last_digit_exponent(p));
    return out;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

bool within_digits(const Scalar& printed, double ours, double slack) {
  const double d = std::abs(ours - printed.value);
  if (printed.unit == 0) return d <= 1e-12 * std::abs(printed.value) + slack;
  return d <= printed.unit * (1 + 1e-9) + slack;  // 1e-9: the binary representation of the printed decimal
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::optional<Scalar> Context::printed(const std::string& quantity, const std::vector<std::size_t>& element) const {
  auto it = by_quantity.find(quantity);
  if (it == by_quantity.end()) return std::nullopt;
  std::optional<Scalar> any;
  for (const std::size_t i : it->second) {
    json v = entries[i].at("printed");
    for (const std::size_t k : element) {
      if (!v.is_array() || k >= v.size()) return std::nullopt;
      json sub = v[k];
      v = std::move(sub);
    }
    auto s = printed_scalar(v);
    if (!s) continue;
    if (exact::is_decimal_literal(v.get<std::string>())) return s;
    if (!any) any = s;
  }
  return any;
}

std::optional<double> theory_decimal(const json& theory, const std::string& path) {
  const json* node = theory::resolve_path(theory, path);
  if (!node) return std::nullopt;
  if (node->is_number()) return node->get<double>();
  if (node->is_object() && node->contains("decimal") && (*node)["decimal"].is_string())
    return std::stod((*node)["decimal"].get<std::string>());
  return std::nullopt;
}

std::pair<std::string, std::vector<std::size_t>> split_printed_path(const std::map<std::string, std::vector<std::size_t>>& by_quantity,
                                                                    std::string path) {
  std::vector<std::size_t> index;
  while (!by_quantity.count(path)) {
    const std::size_t slash = path.rfind('/');
    if (slash == std::string::npos || slash + 1 == path.size() || path.find_first_not_of("0123456789", slash + 1) != std::string::npos)
      break;
    index.insert(index.begin(), static_cast<std::size_t>(std::stoul(path.substr(slash + 1))));
    path.erase(slash);
  }
  return {path, index};
}

std::optional<double> Context::theory_value(const std::string& path) const { return theory_decimal(theory, path); }

void Context::cross_check(const std::string& quantity, CrossCheck c) {
  auto it = by_quantity.find(quantity);
  if (it == by_quantity.end()) return;
  for (const std::size_t i : it->second) checks[i].push_back(c);
}

}  // namespace thesis_detail

namespace {

bool is_order_statement(const std::string& quantity) { return quantity.size() > 6 && quantity.substr(quantity.size() - 6) == "_order"; }

// A simulation value printed as a power of ten ("10**3", "-10**(-14)") states its order only.
bool is_power_of_ten(const json& printed) {
  static const std::regex power(R"(^-?10\*\*\(?[-+]?\d+\)?$)");
  return printed.is_string() && std::regex_match(printed.get<std::string>(), power);
}

// An order-of-magnitude statement ("10**(-25)", "of the order of 10^22") holds within a factor 10; another power of ten
// (the "-10**(-14)" of a zero in Table 19) holds for anything between 0 and twice it.
bool agrees(const std::string& quantity, const json& printed, const Scalar& p, double ours) {
  if (is_order_statement(quantity)) return p.value != 0 && ours / p.value > 0 && std::abs(std::log10(ours / p.value)) < 1;
  if (is_power_of_ten(printed)) return std::abs(ours - p.value) <= std::abs(p.value);
  return within_digits(p, ours);
}

// The printed scalar at an element path of an entry's printed value.
const json& printed_at(const json& printed, const std::vector<std::size_t>& index) {
  const json* p = &printed;
  for (const std::size_t k : index) p = &(*p)[k];
  return *p;
}

// The exact value of the theory comparison as numbers (a label stays text).
json exact_numbers(const json& exact) {
  if (exact.is_array()) {
    json out = json::array();
    for (const auto& e : exact) out.push_back(exact_numbers(e));
    return out;
  }
  if (exact.is_string()) {
    try {
      return exact::parse_exact_expression(exact.get<std::string>()).to_double();
    } catch (const std::invalid_argument&) {
      return exact;
    }
  }
  return exact;
}

struct Element {
  std::vector<std::size_t> index;
  std::string path;  // quantity/i/j
  Scalar printed;
};

void elements_of(const json& printed, const std::string& path, std::vector<std::size_t> index, std::vector<Element>& out) {
  if (printed.is_array()) {
    for (std::size_t i = 0; i < printed.size(); ++i) {
      auto sub = index;
      sub.push_back(i);
      elements_of(printed[i], path + "/" + std::to_string(i), sub, out);
    }
    return;
  }
  if (auto s = printed_scalar(printed)) out.push_back({index, path, *s});
}

std::string index_text(const std::vector<std::size_t>& index) {
  if (index.empty()) return "";
  std::string s = " at [";
  for (std::size_t i = 0; i < index.size(); ++i) s += (i ? "," : "") + std::to_string(index[i] + 1);
  return s + "]";
}

// ours shaped as the printed value: a value found, the mirror of a blank, or a text saying what is missing.
json ours_tree(const json& printed, const std::string& path, const std::map<std::string, Ours>& ours, const std::string& mirror_path) {
  if (printed.is_array()) {
    json out = json::array();
    for (std::size_t i = 0; i < printed.size(); ++i) {
      // the mirror of element (i, j) of a matrix is (j, i)
      std::string mirror;
      if (printed[i].is_array()) {
        out.push_back(json::array());
        for (std::size_t j = 0; j < printed[i].size(); ++j) {
          const std::string p = path + "/" + std::to_string(i) + "/" + std::to_string(j);
          const std::string m = path + "/" + std::to_string(j) + "/" + std::to_string(i);
          if (auto it = ours.find(p); it != ours.end())
            out.back().push_back(it->second.value);
          else if (auto mt = ours.find(m); printed[i][j].is_null() && mt != ours.end())
            out.back().push_back(mt->second.value);
          else
            out.back().push_back(printed[i][j].is_null() ? "not printed" : "not measured");
        }
      } else {
        out.push_back(ours_tree(printed[i], path + "/" + std::to_string(i), ours, mirror));
      }
    }
    return out;
  }
  if (auto it = ours.find(path); it != ours.end()) return it->second.value;
  (void)mirror_path;
  return printed.is_null() ? json("not printed") : json("not measured");
}

std::string join_checks(const std::vector<CrossCheck>& cs, bool holds) {
  std::string s;
  for (const auto& c : cs)
    if (c.holds == holds) s += (s.empty() ? "" : "; ") + c.text;
  return s;
}

json judge_sim(const json& entry, const std::vector<CrossCheck>& checks, const Context& cx) {
  const std::string q = entry.at("quantity").get<std::string>();
  json r{{"where", entry.at("where")}, {"quantity", q}, {"printed", entry.at("printed")}};
  const std::string bad = join_checks(checks, false), good = join_checks(checks, true);
  std::vector<Element> elems;
  if (entry.value("kind", "") != "label") elements_of(entry.at("printed"), q, {}, elems);
  int found = 0, agree = 0;
  bool simulated = false, exact_only = true;
  const Element* worst = nullptr;
  double worst_rel = -1;
  const Ours* source = nullptr;
  for (const auto& e : elems) {
    auto it = cx.ours.find(e.path);
    if (it == cx.ours.end()) continue;
    ++found;
    if (!source) source = &it->second;
    simulated = simulated || it->second.simulated;
    exact_only = exact_only && !it->second.simulated;
    if (agrees(q, printed_at(entry.at("printed"), e.index), e.printed, it->second.value)) {
      ++agree;
      continue;
    }
    const double rel = std::abs(it->second.value - e.printed.value) / std::max(std::abs(e.printed.value), 1e-300);
    if (rel > worst_rel) worst_rel = rel, worst = &e;
  }
  if (found == 0) {
    r["ours"] = "not computed";
    r["status"] = bad.empty() ? "differs" : "erratum";
    std::string why = entry.value("kind", "") == "label"
                          ? "a label of the thesis' own run (sphere numbers of its packing); no case of ours records it"
                          : "no grainproof case or theory quantity computes it yet";
    r["reason"] = bad.empty() ? "not computed: " + why + (good.empty() ? "" : "; the thesis' own numbers agree: " + good)
                              : "the thesis' own numbers disagree: " + bad + " (ours: not computed, " + why + ")";
    return r;
  }
  r["ours"] = elems.size() == 1 && elems.front().index.empty() ? json(cx.ours.at(q).value) : ours_tree(entry.at("printed"), q, cx.ours, "");
  std::string what = source->what + (source->why.empty() ? "" : " -- checked: " + source->why);
  std::string verdict;
  if (elems.size() == 1) {
    const double o = cx.ours.at(elems.front().path).value, p = elems.front().printed.value;
    verdict = agree ? "ours " + num(o) + " gives the printed " + num(p) + " within its printed digits"
                    : "ours " + num(o) + " differs from the printed " + num(p) + " by " + num(o - p) +
                          (p != 0 ? " (" + num(100 * (o - p) / std::abs(p)) + " % of it)" : "");
  } else {
    verdict = std::to_string(agree) + " of " + std::to_string(elems.size()) + " printed elements within their printed digits" +
              (found < static_cast<int>(elems.size()) ? ", " + std::to_string(elems.size() - found) + " not measured by any case" : "");
    if (worst) {
      const double o = cx.ours.at(worst->path).value;
      verdict += "; the largest difference" + index_text(worst->index) + ": ours " + num(o) + ", printed " + num(worst->printed.value) +
                 " (" + num(100 * worst_rel) + " %)";
    }
  }
  const bool all = found == static_cast<int>(elems.size()) && agree == found;
  if (!bad.empty()) {
    r["status"] = "erratum";
    r["reason"] = "the thesis' own numbers disagree: " + bad + ". Ours: " + verdict + "; ours is " + what;
  } else if (all) {
    r["status"] = exact_only ? "confirmed" : "reproduced";
    r["reason"] = verdict + "; ours is " + what + (good.empty() ? "" : ". Cross-check: " + good);
  } else {
    r["status"] = "differs";
    r["reason"] = verdict + "; ours is " + what + (good.empty() ? "" : ". Cross-check of the thesis' own numbers: " + good);
  }
  (void)simulated;
  return r;
}

}  // namespace

// A matrix the thesis prints as a triangle has null where it prints nothing (verify/thesis-printed.json); an output
// says so in words, never with a null.
namespace {
json without_nulls(const json& v, const char* text) {
  if (v.is_null()) return text;
  if (!v.is_array()) return v;
  json out = json::array();
  for (const auto& e : v) out.push_back(without_nulls(e, text));
  return out;
}
}  // namespace

json thesis_status(const json& printed, const json& theory_doc, const json& errata, const json& results) {
  if (!printed.is_object() || !printed.contains("entries") || !printed["entries"].is_array())
    throw std::invalid_argument("thesis-printed.json: no \"entries\" array");
  const json& entries = printed["entries"];
  Context cx{entries, theory_doc, results, {}, {}, {}};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const json& e = entries[i];
    for (const char* f : {"where", "quantity", "printed"})
      if (!e.contains(f)) throw std::invalid_argument("thesis-printed.json entry " + std::to_string(i + 1) + ": no \"" + f + "\"");
    if (!e["quantity"].is_string() || !e["where"].is_string())
      throw std::invalid_argument("thesis-printed.json entry " + std::to_string(i + 1) + ": \"where\" and \"quantity\" must be text");
    cx.by_quantity[e["quantity"].get<std::string>()].push_back(i);
  }
  add_results_ours(cx);
  add_derived_ours(cx);
  add_cross_checks(cx);
  const json theory_checks = theory::check_thesis_values(theory_doc, printed, errata);  // the non-sim entries, in file order
  std::size_t ti = 0;
  json out = json::array();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const json& e = entries[i];
    const std::string q = e["quantity"].get<std::string>();
    const bool sim = q.rfind("sim/", 0) == 0;
    const json* tc = sim ? nullptr : &theory_checks.at(ti++);
    const auto cit = cx.checks.find(i);
    const std::vector<CrossCheck> none;
    const auto& checks = cit == cx.checks.end() ? none : cit->second;
    json r;
    if (e.value("role", "") == "input") {
      r = json{{"where", e["where"]}, {"quantity", q}, {"printed", e["printed"]}};
      const auto s = printed_scalar(e["printed"]);
      r["ours"] = s ? json(s->value) : e["printed"];
      const std::string bad = join_checks(checks, false), good = join_checks(checks, true);
      r["status"] = bad.empty() ? "input" : "erratum";  // a parameter its own other numbers contradict is shown wrong
      r["reason"] = bad.empty()
                        ? "a parameter the thesis chose (" + e.value("what", q) +
                              "); grainproof's scenes and theory read it from this file" + (good.empty() ? "" : "; " + good)
                        : "a parameter the thesis chose (" + e.value("what", q) + "), which its own other numbers contradict: " + bad;
    } else if (sim) {
      r = judge_sim(e, checks, cx);
    } else {
      r = json{{"where", e["where"]}, {"quantity", q}, {"printed", e["printed"]}};
      const std::string st = (*tc)["status"].get<std::string>();
      r["ours"] = tc->contains("exact") ? exact_numbers((*tc)["exact"]) : json("not computed");
      if (st == "confirmed") {
        r["status"] = "confirmed";
        const std::string how = tc->value("comparison", "");
        r["reason"] = "the exact theory (" + q + ") equals it" +
                      (how == "exact"    ? " exactly"
                       : how == "text"   ? " (the same name)"
                       : how == "set"    ? " (the same set of names)"
                       : how == "member" ? " (one of the list's members)"
                                         : " within its printed digits") +
                      ((*tc)["reason"].get<std::string>().empty()
                           ? ""
                           : "; within the tolerance of a fit to rounded data: " + (*tc)["reason"].get<std::string>());
      } else if (st == "erratum") {
        r["status"] = "erratum";
        r["reason"] = "the exact theory (" + q + ") shows it wrong: " + (*tc)["reason"].get<std::string>();
      } else {
        r["status"] = "differs";
        r["reason"] = "not compared: " + (*tc)["reason"].get<std::string>();
      }
    }
    if (!r.contains("ours") || r["ours"].is_null()) r["ours"] = "not computed";
    out.push_back(json{{"where", r["where"]},
                       {"quantity", r["quantity"]},
                       {"printed", without_nulls(r["printed"], "not printed")},
                       {"ours", without_nulls(r["ours"], "not computed")},
                       {"status", r["status"]},
                       {"reason", r["reason"]}});
  }
  return out;
}

std::map<std::string, int> thesis_status_counts(const json& records) {
  std::map<std::string, int> n{{"confirmed", 0}, {"reproduced", 0}, {"erratum", 0}, {"differs", 0}, {"input", 0}};
  for (const auto& r : records) ++n[r.at("status").get<std::string>()];
  return n;
}

namespace {
// A printed value as text, with a space after each comma so that a long matrix can break across lines.
std::string printed_text(const json& p) {
  if (p.is_string()) return p.get<std::string>();
  if (p.is_null()) return "-";
  if (p.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + printed_text(p[i]);
    s += "]";
    return s.size() > 160 ? s.substr(0, 157) + "..." : s;
  }
  return p.dump();
}
std::string ours_text(const json& o) {
  if (o.is_number()) return num(o.get<double>());
  if (o.is_string()) return o.get<std::string>();
  if (o.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < o.size(); ++i) s += (i ? ", " : "") + ours_text(o[i]);
    s += "]";
    return s.size() > 160 ? s.substr(0, 157) + "..." : s;
  }
  return o.dump();
}
}  // namespace

Page thesis_status_page(const json& records) {
  Page out;
  out.title = "Every printed number of the thesis, judged";
  ReportBuilder b(out.title);
  const auto n = thesis_status_counts(records);
  b.paragraph(
      "Generated by `grainproof report`: one record per entry of verify/thesis-printed.json (the only place of the thesis' printed "
      "numbers), in file order, in reports/data/thesis-status.json. A value is confirmed when the exact theory equals it within "
      "its printed digits (one unit of the last digit), reproduced when our simulation -- the committed results of `grainproof "
      "verify`, only from runs of the thesis' size -- gives it within its printed digits, an erratum when the exact theory or "
      "the thesis' own other numbers (an average against its column, a matrix against the equation that makes it, a percentage "
      "against the values it compares) show it wrong, differs when ours differs or nothing of ours computes it yet, and input "
      "when the thesis chose it.");
  std::vector<std::vector<std::string>> rows;
  int total = 0;
  for (const char* s : {"confirmed", "reproduced", "erratum", "differs", "input"})
    rows.push_back({s, std::to_string(n.at(s))}), total += n.at(s);
  rows.push_back({"all", std::to_string(total)});
  b.table({"status", "entries"}, rows);
  for (const char* s : {"erratum", "differs"}) {
    b.heading(1, std::string(s == std::string("erratum") ? "Errata" : "Differs") + " (" + std::to_string(n.at(s)) + ")");
    // one item each (a table of long reasons would not wrap in LaTeX): where (quantity): printed, ours. Why.
    std::vector<std::string> items;
    for (const auto& r : records)
      if (r["status"] == s)
        items.push_back(r["where"].get<std::string>() + " (" + r["quantity"].get<std::string>() + "): printed " +
                        printed_text(r["printed"]) + ", ours " + ours_text(r["ours"]) + ". " + r["reason"].get<std::string>());
    if (items.empty()) items.push_back("none");
    b.bullets(items);
  }
  out.markdown = b.markdown();
  out.latex = b.latex();
  return out;
}

std::map<std::string, int> write_thesis_status(const json& results, const json& theory_doc, const std::string& out) {
  namespace fs = std::filesystem;
  const json records = thesis_status(theory::thesis_printed_values(), theory_doc, theory::thesis_errata_notes(), results);
  fs::create_directories(fs::path(out) / "data");
  io::write_file_atomically((fs::path(out) / "data" / "thesis-status.json").string(), records.dump(1) + "\n");
  const Page page = thesis_status_page(records);
  io::write_file_atomically((fs::path(out) / "thesis-status.md").string(), page.markdown);
  io::write_file_atomically((fs::path(out) / "thesis-status.tex").string(), page.latex);
  return thesis_status_counts(records);
}

}  // namespace grainproof::report
