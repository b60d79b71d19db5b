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

json packing2d_document(lattice2d::Lattice lattice, lattice2d::PackingSize s, bool periodic, const ThesisParameters& p) {
  const auto v =
      periodic ? lattice2d::periodic_packing(lattice, s, p.radius, p.overlap) : lattice2d::wall_packing(lattice, s, p.radius, p.overlap);
  json doc{{"lattice", std::string(lattice2d::name(lattice))},
           {"n", s.n},
           {"p", s.p},
           {"boundary", periodic ? "periodic" : "walls"},
           {"N", v.disks},
           {"pair_contacts", v.pair_contacts},
           {"box", json::array({to_json_number(v.box[0]), to_json_number(v.box[1])})},
           {"area", to_json_number(v.area)},
           {"area_fraction", to_json_number(v.area_fraction)},
           {"energy_density_coefficient", to_json_number(v.energy_density_coefficient)},
           {"units", "box m, area m^2 (Table 15's a and delta); energy density u = energy_density_coefficient * k delta^2 (1/m^2)"}};
  if (!periodic) {
    const char* walls[] = {"x-", "x+", "y-", "y+"};
    json contacts;
    for (std::size_t i = 0; i < 4; ++i) contacts[walls[i]] = v.wall_contacts[i];
    doc["wall_contacts"] = contacts;
  }
  return doc;
}

}  // namespace grainproof::theory
