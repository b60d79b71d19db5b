#include "theory/output/packing_document.hpp"

#include <charconv>
#include <stdexcept>
#include <string_view>
#include <vector>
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
  json doc{
      {"lattice", std::string(lattice2d::name(lattice))},
      {"n", s.n},
      {"p", s.p},
      {"boundary", periodic ? "periodic" : "walls"},
      {"N", v.disks},
      {"pair_contacts", v.pair_contacts},
      {"box", json::array({to_json_number(v.box[0]), to_json_number(v.box[1])})},
      {"area", to_json_number(v.area)},
      {"area_fraction", to_json_number(v.area_fraction)},
      {"energy_density_coefficient", to_json_number(v.energy_density_coefficient)},
      {"radius", to_json_number(Q23(p.radius))},
      {"overlap", to_json_number(Q23(p.overlap))},
      {"units", "box m, area m^2 (for the radius and overlap above); energy density u = energy_density_coefficient * k delta^2 (1/m^2)"}};
  if (!periodic) {
    const char* walls[] = {"x-", "x+", "y-", "y+"};
    json contacts;
    for (std::size_t i = 0; i < 4; ++i) contacts[walls[i]] = v.wall_contacts[i];
    doc["wall_contacts"] = contacts;
  }
  return doc;
}

namespace {
// A comma-separated list of `count` positive integers (the sizes of a packing spec); throws std::invalid_argument
// naming the spec and the rule.
std::vector<int> parse_sizes(std::string_view text, std::size_t count, const std::string& what, const std::string& spec) {
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    int v = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || v < 1)
      throw std::invalid_argument("packing '" + spec + "': '" + std::string(part) + "' is not a positive integer (" + what + ")");
    out.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() != count)
    throw std::invalid_argument("packing '" + spec + "': " + std::to_string(out.size()) + " numbers, expected " + std::to_string(count) +
                                " (" + what + ")");
  return out;
}
}  // namespace

json packing_document_of(const std::string& spec, const ThesisParameters& params) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos) {
    const auto v = parse_sizes(spec, 3, "n,p,q of the HCP wall packing, or LATTICE:n,p for a 2D lattice", spec);
    return packing_document(PackingSize{v[0], v[1], v[2]}, params);
  }
  const auto lattice = lattice2d::parse_lattice(std::string_view(spec).substr(0, colon));
  std::string rest = spec.substr(colon + 1);
  bool periodic = false;
  if (const std::size_t c2 = rest.find(':'); c2 != std::string::npos) {
    const std::string boundary = rest.substr(c2 + 1);
    if (boundary != "walls" && boundary != "periodic")
      throw std::invalid_argument("packing '" + spec + "': boundary '" + boundary + "' is not walls or periodic");
    periodic = boundary == "periodic";
    rest.erase(c2);
  }
  const auto v = parse_sizes(rest, 2, "n,p of the 2D lattice: n disks a row, p rows", spec);
  return packing2d_document(lattice, lattice2d::PackingSize{v[0], v[1]}, periodic, params);
}

}  // namespace grainproof::theory
