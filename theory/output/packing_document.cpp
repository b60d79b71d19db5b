#include "theory/output/packing_document.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lib/physics/contact_time.hpp"
#include "lib/physics/sphere.hpp"
#include "theory/output/json_number.hpp"

namespace grainproof::theory {

using nlohmann::json;

mpq_class decimal_rational(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);  // shortest: d.ddde-XX
  const std::string s(buf, res.ptr);
  const std::size_t e = s.find('e');
  std::string digits;
  for (char c : s.substr(0, e))
    if (c != '.') digits += c;
  const bool negative = !digits.empty() && digits[0] == '-';
  if (negative) digits.erase(0, 1);
  const long exp10 = std::atol(s.c_str() + e + 1) - static_cast<long>(digits.size()) + 1;
  mpz_class num(digits), ten;
  mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  mpq_class q = exp10 < 0 ? mpq_class(num, ten) : mpq_class(num * ten);
  q.canonicalize();
  return negative ? mpq_class(-q) : q;
}

std::array<double, 3> wall_box(PackingSize s, double radius, double overlap) {
  const auto v = wall_packing(s, decimal_rational(radius), decimal_rational(overlap));
  std::array<double, 3> out;
  for (std::size_t i = 0; i < 3; ++i) out[i] = to_json_number(v.box[i])["value"].get<double>();
  return out;
}

std::array<long long, 6> wall_contact_counts(PackingSize s) {
  const long long n = s.n, p = s.p, q = s.q;
  return {(2 * p - 1) * q, (2 * p - 1) * q, n * q, (n - 1) * q, (2 * n - 1) * p, (2 * n - 1) * (p - 1) + n - 1};
}

double contact_time_of(const ThesisParameters& p) {
  using L = long double;
  const L m = physics::sphere_mass<L>(p.density.get_d(), p.radius.get_d());
  return static_cast<double>(physics::contact_time<L>(p.stiffness.get_d(), p.dashpot.get_d(), physics::reduced_mass(m, m)));
}

json packing_document(PackingSize s, const ThesisParameters& p) {
  const auto v = wall_packing(s, p.radius, p.overlap);
  const auto c = wall_contact_counts(s);
  const char* walls[] = {"x-", "x+", "y-", "y+", "z-", "z+"};
  json contacts;
  for (std::size_t i = 0; i < 6; ++i) contacts[walls[i]] = c[i];
  const double tc = contact_time_of(p);
  auto inexact = [](double x, const std::string& formula) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return json{{"exact", nullptr}, {"value", x}, {"decimal", buf}, {"formula", formula}};
  };
  return {{"n", s.n},
          {"p", s.p},
          {"q", s.q},
          {"N", v.spheres},
          {"box", to_json_number(v.box)},
          {"volume_fraction", to_json_number(v.volume_fraction)},
          {"wall_contacts", contacts},
          {"t_c", inexact(tc, "eq. 117 for two spheres of the thesis material (Table 15)")},
          {"dt", inexact(tc / 50, "t_c/50 (sec. 4.1.1), the engine's dt = \"auto\"")}};
}

}  // namespace grainproof::theory
