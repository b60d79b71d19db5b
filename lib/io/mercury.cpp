#include "lib/io/mercury.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace grainproof::io {

namespace {

std::string g(double x, int digits) { return fmt::format("{:.{}g}", x, digits); }

// What operator>> skips: a line of only these is blank (a stray \r or \f included; found by tests/fuzz).
constexpr const char* kBlank = " \t\r\n\v\f";

// Reads a text file line by line and names the line in every error.
class LineReader {
 public:
  LineReader(std::istream& is, const std::string& name) : is_(is), name_(name) {}
  // The next non-blank line (trailing \r removed), or nullopt at the end of the input.
  std::optional<std::string> next() {
    std::string line;
    while (std::getline(is_, line)) {
      ++line_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(kBlank) != std::string::npos) return line;
    }
    return std::nullopt;
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw std::runtime_error(fmt::format("{}:{}: expected {}, found \"{}\"", name_, line_, expected, found.substr(0, 120)));
  }
  [[noreturn]] void fail_eof(const std::string& expected) const {
    throw std::runtime_error(fmt::format("{}:{}: expected {}, found the end of the file (truncated?)", name_, line_, expected));
  }
  std::size_t line() const { return line_; }

 private:
  std::istream& is_;
  const std::string& name_;
  std::size_t line_ = 0;
};

// All whitespace-separated tokens of `s` as numbers (nan/inf accepted, as MercuryDPM writes them); nullopt if
// one is not a number.
std::optional<std::vector<double>> numbers(const std::string& s) {
  std::vector<double> v;
  std::istringstream is(s);
  std::string tok;
  while (is >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') return std::nullopt;
    v.push_back(x);
  }
  return v;
}

std::vector<double> numbers_or_fail(const LineReader& r, const std::string& line, std::size_t count, const std::string& what) {
  const auto v = numbers(line);
  if (!v || v->size() != count) r.fail(fmt::format("{} ({} numbers)", what, count), line);
  return *v;
}

// An integer written as a number (MercuryDPM writes indices with operator<<, so they are exact).
bool integral(double x, double lo, double hi) { return std::isfinite(x) && x == std::floor(x) && x >= lo && x <= hi; }

}  // namespace

void write_data(std::ostream& os, const DataSnapshot& s, int digits) {
  // format 8 (2D): header "N time xmin ymin xmax ymax", lines "x y vx vy r angleZ omegaZ info" = columns
  // 0 1 3 4 6 9 12 13 of the 14 (the reader's mapping, inverted)
  const bool two_d = s.format == 8;
  static constexpr std::array<std::size_t, 14> kAll = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  static constexpr std::array<std::size_t, 8> k2D = {0, 1, 3, 4, 6, 9, 12, 13};
  std::string out = fmt::format("{} {}", s.particles.size(), g(s.time, digits));
  if (two_d)
    for (std::size_t k : {0, 1, 3, 4}) out += " " + g(s.box[k], digits);
  else
    for (double b : s.box) out += " " + g(b, digits);
  out += "\n";
  for (const auto& p : s.particles) {
    const std::size_t* cols = two_d ? k2D.data() : kAll.data();
    const std::size_t ncols = two_d ? k2D.size() : kAll.size();
    for (std::size_t c = 0; c < ncols; ++c) {
      const std::size_t k = cols[c];
      if (c) out += ' ';
      out += k == 13 ? fmt::format("{}", static_cast<long>(p[k])) : g(p[k], digits);
    }
    out += '\n';
  }
  os << out;
}

void write_fstat(std::ostream& os, const FstatSnapshot& s, int digits) {
  std::string out = fmt::format("# {} {}\n#", g(s.time, digits), s.contact_point ? 1 : 0);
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
  os << g(r.time, digits) << ' ' << g(r.gravitational, digits) << ' ' << g(r.kinetic, digits) << ' ' << g(r.rotational, digits) << ' '
     << g(r.elastic, digits) << ' ' << g(r.center_of_mass[0], digits) << ' ' << g(r.center_of_mass[1], digits) << ' '
     << g(r.center_of_mass[2], digits) << '\n';
}

std::vector<DataSnapshot> read_data(std::istream& is, const std::string& name) {
  std::vector<DataSnapshot> out;
  LineReader r(is, name);
  while (auto header = r.next()) {
    const auto h = numbers(*header);
    if (!h || (h->size() != 8 && h->size() != 6))
      r.fail("a snapshot header \"N time xmin ymin zmin xmax ymax zmax\" (3D) or \"N time xmin ymin xmax ymax\" (2D)", *header);
    if (!out.empty() && (h->size() == 6) != (out.front().format == 8))
      r.fail(out.front().format == 8 ? "a 2D snapshot header \"N time xmin ymin xmax ymax\" (6 numbers, as the file's first; does the "
                                       "previous count N match its lines?)"
                                     : "a 3D snapshot header \"N time xmin ymin zmin xmax ymax zmax\" (8 numbers, as the file's first; "
                                       "does the previous count N match its lines?)",
             *header);
    if (!integral((*h)[0], 0, 1e12)) r.fail("the particle count N (a whole number >= 0) first in the snapshot header", *header);
    const bool three_d = h->size() == 8;
    DataSnapshot s;
    s.time = (*h)[1];
    if (three_d)
      for (std::size_t k = 0; k < 6; ++k) s.box[k] = (*h)[2 + k];
    else
      s.box = {(*h)[2], (*h)[3], 0.0, (*h)[4], (*h)[5], 0.0};
    const auto n = static_cast<std::size_t>((*h)[0]);
    const std::size_t header_line = r.line();
    s.particles.reserve(std::min<std::size_t>(n, 1u << 16));  // N is not trusted before the lines exist
    s.format = three_d ? 0 : 8;
    // later 3D snapshots keep the first one's column layout (14 or 7)
    if (three_d && !out.empty() && !out.front().particles.empty()) s.format = out.front().format;
    for (std::size_t i = 0; i < n; ++i) {
      const auto line = r.next();
      if (!line) r.fail_eof(fmt::format("{} particle lines after the header at line {} (read {})", n, header_line, i));
      const auto v = numbers(*line);
      if (three_d && s.format == 0 && v && (v->size() == 14 || v->size() == 8)) s.format = static_cast<int>(v->size() == 14 ? 14 : 7);
      const std::size_t cols = s.format == 7 ? 8 : static_cast<std::size_t>(s.format);  // 0: not decided, always an error
      if (!v || cols == 0 || v->size() != cols)
        r.fail(s.format == 14  ? "a 3D particle line \"x y z vx vy vz r e1 e2 e3 wx wy wz info\" (14 numbers)"
               : s.format == 7 ? "an XBalls format-7 particle line \"x z y vx vz vy r info\" (8 numbers, as the snapshot's first)"
               : s.format == 8 ? "a 2D particle line \"x y vx vy r angleZ omegaZ info\" (8 numbers)"
                               : "a 3D particle line (14 numbers, or 8 in XBalls format 7)",
               *line);
      const auto& x = *v;
      std::array<double, 14> p{};
      if (s.format == 14)
        for (std::size_t k = 0; k < 14; ++k) p[k] = x[k];
      else if (s.format == 7)
        p = {x[0], x[2], x[1], x[3], x[5], x[4], x[6], 0, 0, 0, 0, 0, 0, x[7]};
      else
        p = {x[0], x[1], 0, x[2], x[3], 0, x[4], 0, 0, x[5], 0, 0, x[6], x[7]};
      s.particles.push_back(p);
      s.line.push_back(r.line());
    }
    if (s.format == 0) s.format = 14;  // N = 0
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<FstatSnapshot> read_fstat(std::istream& is, const std::string& name) {
  std::vector<FstatSnapshot> out;
  LineReader r(is, name);
  int header = 0;  // the header lines of the current snapshot still to come: 0 = none (contacts may follow)
  auto starts_header = [](const std::string& l) { return l[l.find_first_not_of(kBlank)] == '#'; };
  while (auto line = r.next()) {
    const bool hash = starts_header(*line);
    if (header > 0 && !hash)
      r.fail(header == 2 ? "the box line \"# xmin ymin zmin xmax ymax zmax\"" : "the radius line \"# rmin rmax 0 0 0 0\"", *line);
    if (hash) {
      const std::string rest = line->substr(line->find('#') + 1);
      if (header == 0) {
        const auto v = numbers_or_fail(r, rest, 2, "a snapshot header \"# time marker\"");
        if (v[1] != 0 && v[1] != 1) r.fail("the marker 1 (contact point) or 0 (center) after the time", *line);
        out.emplace_back();
        out.back().time = v[0];
        out.back().contact_point = v[1] == 1;
        header = 2;
      } else if (header == 2) {
        const auto v = numbers_or_fail(r, rest, 6, "the box line \"# xmin ymin zmin xmax ymax zmax\"");
        for (std::size_t k = 0; k < 6; ++k) out.back().box[k] = v[k];
        header = 1;
      } else {
        const auto v = numbers_or_fail(r, rest, 6, "the radius line \"# rmin rmax 0 0 0 0\"");
        out.back().rmin = v[0];
        out.back().rmax = v[1];
        header = 0;
      }
      continue;
    }
    if (out.empty()) r.fail("a snapshot header \"# time 1\" before the first contact line", *line);
    const auto v = numbers_or_fail(r, *line, 16, "a contact line \"time i j cx cy cz delta deltat fn ft nx ny nz tx ty tz\"");
    if (!integral(v[1], 0, 2e9) || !integral(v[2], -2e9, 2e9))
      r.fail("whole-number indices i >= 0 and j (j < 0 for a wall) in columns 2 and 3", *line);
    FstatContact c;
    c.time = v[0];
    c.i = static_cast<long>(v[1]);
    c.j = static_cast<long>(v[2]);
    for (std::size_t k = 0; k < 3; ++k) c.point[k] = v[3 + k], c.normal[k] = v[10 + k], c.tangent[k] = v[13 + k];
    c.delta = v[6], c.deltat = v[7], c.fn = v[8], c.ft = v[9];
    out.back().contacts.push_back(c);
  }
  if (header == 2) r.fail_eof("the box line \"# xmin ymin zmin xmax ymax zmax\" of the last snapshot");
  if (header == 1) r.fail_eof("the radius line \"# rmin rmax 0 0 0 0\" of the last snapshot");
  return out;
}

std::vector<EneRecord> read_ene(std::istream& is, const std::string& name) {
  static const std::vector<std::string> kColumns = {"time",          "gravitEnergy",  "traKineticEnergy", "rotKineticEnergy",
                                                    "elasticEnergy", "centerOfMassX", "centerOfMassY",    "centerOfMassZ"};
  std::vector<EneRecord> out;
  LineReader r(is, name);
  std::vector<std::size_t> where(kColumns.size());  // column of each kColumns entry
  for (std::size_t k = 0; k < where.size(); ++k) where[k] = k;
  std::size_t width = kColumns.size();
  while (auto line = r.next()) {
    std::string text = *line;
    const auto first = text.find_first_not_of(kBlank);
    if (text[first] == '#') text = text.substr(first + 1);
    const auto v = numbers(text);
    if (!v) {  // a header line: the names decide the columns
      std::istringstream hs(text);
      std::vector<std::string> names;
      for (std::string t; hs >> t;) names.push_back(t);
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        std::size_t c = 0;
        while (c < names.size() && names[c] != kColumns[k]) ++c;
        if (c == names.size()) r.fail(fmt::format("a header naming the column \"{}\" (or a line of numbers)", kColumns[k]), *line);
        where[k] = c;
      }
      width = names.size();
      continue;
    }
    if (v->size() != width) r.fail(fmt::format("{} numbers, one per column", width), *line);
    const auto& x = *v;
    out.push_back({x[where[0]], x[where[1]], x[where[2]], x[where[3]], x[where[4]], {x[where[5]], x[where[6]], x[where[7]]}});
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
  return read_data(in, path);
}
std::vector<FstatSnapshot> read_fstat_file(const std::string& path) {
  auto in = open_in(path);
  return read_fstat(in, path);
}
std::vector<EneRecord> read_ene_file(const std::string& path) {
  auto in = open_in(path);
  return read_ene(in, path);
}

}  // namespace grainproof::io
