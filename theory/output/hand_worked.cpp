#include "theory/output/hand_worked.hpp"

#include <stdexcept>

#include "theory/exact/expr.hpp"
#include "theory/hcp/lattice.hpp"
#include "theory/output/json_number.hpp"
#include "theory/output/thesis_checks.hpp"

namespace grainproof::theory {

using nlohmann::json;

namespace {
using M3 = math::Mat3<exact::Q23>;

Q23 parse(const json& printed) {
  const auto v = exact::parse_exact_expression(printed.get<std::string>());
  if (v.has_pi()) throw std::invalid_argument("unexpected pi in " + printed.dump());
  return v.coefficient;
}

V3 parse_vector(const json& printed) { return {parse(printed[0]), parse(printed[1]), parse(printed[2])}; }

// The first printed form of `quantity` that is an exact expression (not a decimal column).
V3 printed_exact_vector(const std::string& quantity) {
  for (const auto& p : thesis_printed(quantity))
    if (p.is_array() && p.size() == 3 && !exact::is_decimal_literal(p[0].get<std::string>()) &&
        !exact::is_decimal_literal(p[1].get<std::string>()))
      return parse_vector(p);
  for (const auto& p : thesis_printed(quantity))
    if (p.is_array() && p.size() == 3) return parse_vector(p);
  throw std::out_of_range("no printed vector for " + quantity);
}

Q23 printed_decimal(const std::string& quantity) {
  for (const auto& p : thesis_printed(quantity))
    if (p.is_string() && exact::is_decimal_literal(p.get<std::string>())) return parse(p);
  throw std::out_of_range("no printed decimal for " + quantity);
}

V3 exact_vector(const json& doc, const std::string& path) {
  const json* v = resolve_path(doc, path);
  if (!v) throw std::out_of_range("theory document has no " + path);
  return {Q23::parse((*v)[0]["exact"].get<std::string>()), Q23::parse((*v)[1]["exact"].get<std::string>()),
          Q23::parse((*v)[2]["exact"].get<std::string>())};
}

// (1/V) sum_e a_e (x) b_e
M3 outer_sum(const std::vector<std::pair<V3, V3>>& terms, const Q23& volume) {
  M3 m;
  for (const auto& [a, b] : terms) m += math::outer(a, b);
  return m * (Q23(1) / volume);
}
}  // namespace

void add_hand_worked_section(json& doc, const ThesisParameters& p) {
  const mpq_class l = 2 * p.radius - p.overlap;
  const Q23 l2(mpq_class(l * l)), l3(mpq_class(l * l * l));
  const Q23 imposed(mpq_class(-p.amplitude / (10 * l)));  // P_1000_x: the box of n = 10 spheres, shortened in x
  const std::vector<std::string> bagi_edges{"1-2",   "1-3",  "1-4",  "1-8",  "1-9",  "1-10", "1-14",
                                            "10-14", "8-10", "9-10", "1-11", "1-12", "1-13", "1-15"};
  const std::vector<std::string> satake_edges{"1-2", "1-3", "1-4", "1-8", "1-9", "1-10", "10-14", "8-10", "9-10", "1-11", "1-12", "1-13"};
  auto du = [](const std::string& e) { return printed_exact_vector("sim/table19/" + e + "/du"); };

  // eq. (21)/(173): e_ij = (1/V) sum Delta u_i d_j, Delta u = u_m - u_n (Table 19), d of Table 18 times l^2.
  std::vector<std::pair<V3, V3>> printed_terms, exact_terms;
  for (const auto& e : bagi_edges) {
    printed_terms.push_back({du(e), printed_exact_vector("complementary_area/" + e) * l2});
    exact_terms.push_back({du(e), exact_vector(doc, "complementary_area/" + e) * l2});
  }
  const Q23 v_printed = printed_decimal("thesis_parameters/representative_volume");  // eq. (172) as printed
  const M3 bagi_printed = outer_sum(printed_terms, v_printed);
  const M3 bagi_exact = outer_sum(exact_terms, Q23::sqrt2() * l3);

  // eq. (56)/(199), the thesis' orientation: eps_ij = (1/V) sum h_i Delta u_j with h of Table 22 (n from n to m).
  std::vector<std::pair<V3, V3>> s_printed, s_exact;
  for (const auto& e : satake_edges) {
    s_printed.push_back({printed_exact_vector("thesis_conventions/dual_branch_table22/" + e) * l2, du(e)});
    s_exact.push_back({exact_vector(doc, "thesis_conventions/dual_branch_table22/" + e) * l2, du(e)});
  }
  const Q23 vs_printed = printed_decimal("thesis_parameters/satake_representative_volume");  // eq. (198) as printed
  const M3 satake_printed = outer_sum(s_printed, vs_printed);
  const M3 satake_exact = outer_sum(s_exact, Q23::sqrt2() * l3);

  doc["hand_worked"] = {{"imposed_strain_xx", to_json_number(imposed)},
                        {"bagi_eq173",
                         {{"with_printed_vectors", to_json_number(bagi_printed)},
                          {"with_exact_vectors", to_json_number(bagi_exact)},
                          {"inputs", "Delta u of Table 19 (printed); d of Table 18 and V = 1.384e-8 as printed, or exact"}}},
                        {"satake_eq199",
                         {{"with_printed_vectors", to_json_number(satake_printed)},
                          {"with_exact_vectors", to_json_number(satake_exact)},
                          {"inputs", "Delta u of Table 19 (printed); h of Table 22 and V = 1.412e-8 as printed, or exact"}}}};
}

}  // namespace grainproof::theory
