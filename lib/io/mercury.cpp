#include "lib/io/mercury.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace grainproof::io {

namespace {

std::string g(double x, int digits) { return fmt::format("{:.{}g}", x, digits); }

[[noreturn]] void malformed(const char* what, std::size_t line, const std::string& text) {
  throw std::runtime_error(std::string(what) + ": line " + std::to_string(line) + " is malformed: \"" + text.substr(0, 120) + "\"");
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::istringstream is(s);
  std::string tok;
  while (is >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return {};
    v.push_back(x);
  }
  return v;
}

}  // namespace

void write_data(std::ostream& os, const DataSnapshot& s, int digits) {
  std::string out = fmt::format("{} {}", s.particles.size(), g(s.time, digits));
  for (double b : s.box) out += " " + g(b, digits);
  out += "\n";
  for (const auto& p : s.particles) {
    for (std::size_t k = 0; k < 14; ++k) {
      if (k) out += ' ';
      out += k == 13 ? fmt::format("{}", static_cast<long>(p[k])) : g(p[k], digits);
    }
    out += '\n';
  }
  os << out;
}

void write_fstat(std::ostream& os, const FstatSnapshot& s, int digits) {
  std::string out = fmt::format("# {} 1\n#", g(s.time, digits));
  for (double b : s.box) out += " " + g(b, digits);
  out += fmt::format("\n# {} {} 0 0 0 0\n", g(s.rmin, digits), g(s.rmax, digits));
  for (const auto& c : s.contacts) {
    out += fmt::format("{} {} {}", g(c.time, digits), c.i, c.j);
    for (double x : c.point) out += " " + g(x, digits);
    out += " " + g(c.delta, digits) + " " + g(c.deltat, digits) + " " + g(c.fn, digits) + " " + g(c.ft, digits);
    for (double x : c.normal) out += " " + g(x, digits);
    for (double x : c.tangent) out += " " + g(x, digits);
    out += '\n';
  }
  os << out;
}

void write_ene_header(std::ostream& os) {
  os << "time gravitEnergy traKineticEnergy rotKineticEnergy elasticEnergy centerOfMassX centerOfMassY centerOfMassZ\n";
}

void write_ene(std::ostream& os, const EneRecord& r, int digits) {
  os << g(r.time, digits) << ' ' << g(r.gravitational, digits) << ' ' << g(r.kinetic, digits) << ' '
     << g(r.rotational, digits) << ' ' << g(r.elastic, digits) << ' ' << g(r.centre_of_mass[0], digits) << ' '
     << g(r.centre_of_mass[1], digits) << ' ' << g(r.centre_of_mass[2], digits) << '\n';
}

std::vector<DataSnapshot> read_data(std::istream& is) {
  std::vector<DataSnapshot> out;
  std::string line;
  std::size_t ln = 0;
  while (std::getline(is, line)) {
    ++ln;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto h = numbers(line);
    if (h.size() != 8) malformed(".data header", ln, line);
    DataSnapshot s;
    s.time = h[1];
    for (std::size_t k = 0; k < 6; ++k) s.box[k] = h[2 + k];
    const auto n = static_cast<std::size_t>(h[0]);
    s.particles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::getline(is, line)) malformed(".data (truncated snapshot)", ln, "");
      ++ln;
      const auto v = numbers(line);
      if (v.size() != 14) malformed(".data particle", ln, line);
      for (std::size_t k = 0; k < 14; ++k) s.particles[i][k] = v[k];
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<FstatSnapshot> read_fstat(std::istream& is) {
  std::vector<FstatSnapshot> out;
  std::string line;
  std::size_t ln = 0;
  int header = 0;
  while (std::getline(is, line)) {
    ++ln;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line[0] == '#') {
      const auto v = numbers(line.substr(1));
      if (header == 0) {
        if (v.size() != 2) malformed(".fstat '# time 1' line", ln, line);
        out.emplace_back();
        out.back().time = v[0];
        header = 1;
      } else if (header == 1) {
        if (v.size() != 6) malformed(".fstat box line", ln, line);
        for (std::size_t k = 0; k < 6; ++k) out.back().box[k] = v[k];
        header = 2;
      } else if (header == 2) {
        if (v.size() != 6) malformed(".fstat radius line", ln, line);
        out.back().rmin = v[0];
        out.back().rmax = v[1];
        header = 0;
      }
      continue;
    }
    if (out.empty() || header != 0) malformed(".fstat contact before a snapshot header", ln, line);
    const auto v = numbers(line);
    if (v.size() != 16) malformed(".fstat contact", ln, line);
    FstatContact c;
    c.time = v[0];
    c.i = static_cast<long>(v[1]);
    c.j = static_cast<long>(v[2]);
    for (std::size_t k = 0; k < 3; ++k) c.point[k] = v[3 + k], c.normal[k] = v[10 + k], c.tangent[k] = v[13 + k];
    c.delta = v[6], c.deltat = v[7], c.fn = v[8], c.ft = v[9];
    out.back().contacts.push_back(c);
  }
  if (header != 0) malformed(".fstat (truncated header)", ln, "");
  return out;
}

std::vector<EneRecord> read_ene(std::istream& is) {
  std::vector<EneRecord> out;
  std::string line;
  std::size_t ln = 0;
  while (std::getline(is, line)) {
    ++ln;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (ln == 1 && line.rfind("time", 0) == 0) continue;
    const auto v = numbers(line);
    if (v.size() != 8) malformed(".ene", ln, line);
    out.push_back({v[0], v[1], v[2], v[3], v[4], {v[5], v[6], v[7]}});
  }
  return out;
}

namespace {
std::ifstream open_in(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return in;
}
}  // namespace

std::vector<DataSnapshot> read_data_file(const std::string& path) {
  auto in = open_in(path);
  return read_data(in);
}
std::vector<FstatSnapshot> read_fstat_file(const std::string& path) {
  auto in = open_in(path);
  return read_fstat(in);
}
std::vector<EneRecord> read_ene_file(const std::string& path) {
  auto in = open_in(path);
  return read_ene(in);
}

}  // namespace grainproof::io
