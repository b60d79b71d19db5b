#include "lib/io/lammps_dump.hpp"
#include "lib/io/text_fields.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace grainproof::io {

namespace {

struct LineReader {
  std::istream& is;
  const std::string& name;
  std::size_t line_no = 0;
  std::string line;
  bool next() {
    if (!std::getline(is, line)) return false;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw std::runtime_error(fmt::format("{}:{}: expected {}, found \"{}\"", name, line_no, expected, line.substr(0, 120)));
  }
  [[noreturn]] void truncated(const std::string& expected) const {
    throw std::runtime_error(fmt::format("{}:{}: file ends early: expected {}", name, line_no + 1, expected));
  }
  void need(const std::string& expected) {
    if (!next()) truncated(expected);
  }
};

using text::split;
using text::to_double;
using text::to_long;

// The lines after "ITEM: TIMESTEP" up to the box bounds: the timestep, the atom count (returned), the box.
long read_snapshot_header(LineReader& r, LammpsSnapshot& s) {
  r.need("the timestep number");
  {
    const auto v = split(r.line);
    if (v.size() != 1 || !to_long(v[0], s.timestep)) r.fail("one integer timestep");
  }
  r.need("\"ITEM: NUMBER OF ATOMS\"");
  if (r.line.rfind("ITEM: NUMBER OF ATOMS", 0) != 0) r.fail("\"ITEM: NUMBER OF ATOMS\"");
  r.need("the number of atoms");
  long n = 0;
  {
    const auto v = split(r.line);
    if (v.size() != 1 || !to_long(v[0], n) || n < 0) r.fail("one non-negative integer (the number of atoms)");
  }
  r.need("\"ITEM: BOX BOUNDS\"");
  if (r.line.rfind("ITEM: BOX BOUNDS", 0) != 0) r.fail("\"ITEM: BOX BOUNDS xx yy zz\"");
  {
    const auto v = split(r.line.substr(16));
    if (!v.empty() && (v[0] == "xy" || v.size() > 3)) r.fail("an orthogonal box (triclinic boxes are not supported)");
    for (std::size_t k = 0; k < 3; ++k) s.periodic[k] = k < v.size() && v[k] == "pp";
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string what = fmt::format("\"{0}lo {0}hi\" (two numbers)", "xyz"[k]);
    r.need(what);
    const auto v = split(r.line);
    if (v.size() != 2 || !to_double(v[0], s.box[2 * k]) || !to_double(v[1], s.box[2 * k + 1])) r.fail(what);
    if (!(s.box[2 * k + 1] > s.box[2 * k])) r.fail(fmt::format("{0}hi > {0}lo", "xyz"[k]));
  }
  return n;
}

// The "ITEM: ATOMS" header: where each quantity is (-1: absent).
struct Columns {
  std::vector<std::string> names;
  long id = -1;
  std::array<long, 3> x{}, scaled{}, v{};
  long radius = -1, diameter = -1;
  std::array<long, 4> quat{};
  bool has_r = false, has_v = false, has_q = false;
};

Columns read_columns(LineReader& r) {
  r.need("\"ITEM: ATOMS id x y z ...\"");
  if (r.line.rfind("ITEM: ATOMS", 0) != 0) r.fail("\"ITEM: ATOMS id x y z ...\"");
  Columns c;
  c.names = split(r.line.substr(11));
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < c.names.size(); ++k) col.emplace(c.names[k], k);
  auto find = [&](std::initializer_list<const char*> names) -> long {
    for (const char* nm : names)
      if (auto it = col.find(nm); it != col.end()) return static_cast<long>(it->second);
    return -1;
  };
  c.id = find({"id"});
  c.x = {find({"x", "xu"}), find({"y", "yu"}), find({"z", "zu"})};
  c.scaled = {find({"xs", "xsu"}), find({"ys", "ysu"}), find({"zs", "zsu"})};
  c.radius = find({"radius"}), c.diameter = find({"diameter"});
  c.v = {find({"vx"}), find({"vy"}), find({"vz"})};
  c.has_v = c.v[0] >= 0 && c.v[1] >= 0 && c.v[2] >= 0;
  c.quat = {find({"quatw"}), find({"quati"}), find({"quatj"}), find({"quatk"})};
  c.has_q = c.quat[0] >= 0 && c.quat[1] >= 0 && c.quat[2] >= 0 && c.quat[3] >= 0;
  if (c.id < 0) r.fail("an \"id\" column in \"ITEM: ATOMS\"");
  for (std::size_t k = 0; k < 3; ++k)
    if (c.x[k] < 0 && c.scaled[k] < 0) r.fail(fmt::format("a \"{0}\" (or {0}u, {0}s) column in \"ITEM: ATOMS\"", "xyz"[k]));
  c.has_r = c.radius >= 0 || c.diameter >= 0;
  return c;
}

// The atom lines as read (file order), one entry per line in each vector the columns give.
struct AtomRows {
  std::vector<long> ids;
  std::vector<std::array<double, 3>> pos;
  std::vector<double> rad;
  std::vector<std::array<double, 3>> vel;
  std::vector<std::array<double, 4>> quat;
};

// One atom line: its numbers appended to rows (scaled coordinates unscaled by the box).
void read_atom_line(LineReader& r, const Columns& c, const std::array<double, 6>& box, AtomRows& rows) {
  const auto& cols = c.names;
  const auto v = split(r.line);
  if (v.size() != cols.size()) r.fail(fmt::format("{} columns ({})", cols.size(), r.line.empty() ? "" : "as in ITEM: ATOMS"));
  const std::size_t i = rows.ids.size();
  rows.ids.emplace_back(), rows.pos.emplace_back();
  if (c.has_r) rows.rad.emplace_back();
  if (c.has_v) rows.vel.emplace_back();
  if (c.has_q) rows.quat.emplace_back();
  if (!to_long(v[static_cast<std::size_t>(c.id)], rows.ids[i])) r.fail("an integer atom id");
  for (std::size_t k = 0; k < 3; ++k) {
    double x = 0;
    if (c.x[k] >= 0) {
      if (!to_double(v[static_cast<std::size_t>(c.x[k])], x))
        r.fail(fmt::format("a number in column {}", cols[static_cast<std::size_t>(c.x[k])]));
    } else {
      if (!to_double(v[static_cast<std::size_t>(c.scaled[k])], x))
        r.fail(fmt::format("a number in column {}", cols[static_cast<std::size_t>(c.scaled[k])]));
      x = box[2 * k] + x * (box[2 * k + 1] - box[2 * k]);
    }
    rows.pos[i][k] = x;
  }
  if (c.has_r) {
    const long rc = c.radius >= 0 ? c.radius : c.diameter;
    double x = 0;
    if (!to_double(v[static_cast<std::size_t>(rc)], x) || !(x > 0))
      r.fail("a positive number in column " + cols[static_cast<std::size_t>(rc)]);
    rows.rad[i] = c.radius >= 0 ? x : x / 2;
  }
  if (c.has_v)
    for (std::size_t k = 0; k < 3; ++k)
      if (!to_double(v[static_cast<std::size_t>(c.v[k])], rows.vel[i][k])) r.fail(fmt::format("a number in column v{}", "xyz"[k]));
  if (c.has_q)
    for (std::size_t k = 0; k < 4; ++k)
      if (!to_double(v[static_cast<std::size_t>(c.quat[k])], rows.quat[i][k])) r.fail(fmt::format("a number in column quat{}", "wijk"[k]));
}

// The n atom lines of a snapshot.
AtomRows read_atoms(LineReader& r, const Columns& c, const std::array<double, 6>& box, long n) {
  // The header's atom count is not trusted for allocation (a corrupt count must give an error at the first
  // missing line, not an out-of-memory abort): grow per atom line, reserving at most 65536 ahead.
  const std::size_t ahead = static_cast<std::size_t>(std::min<long>(n, 65536));
  AtomRows rows;
  rows.ids.reserve(ahead), rows.pos.reserve(ahead);
  if (c.has_r) rows.rad.reserve(ahead);
  if (c.has_v) rows.vel.reserve(ahead);
  if (c.has_q) rows.quat.reserve(ahead);
  for (long a = 0; a < n; ++a) {
    r.need(fmt::format("atom line {} of {}", a + 1, n));
    read_atom_line(r, c, box, rows);
  }
  return rows;
}

// The rows into s in ascending id order; duplicate ids are an error.
void store_by_id(const std::string& name, const Columns& c, const AtomRows& rows, LammpsSnapshot& s) {
  std::vector<std::size_t> order(rows.ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rows.ids[a] < rows.ids[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (rows.ids[order[k]] == rows.ids[order[k - 1]])
      throw std::runtime_error(
          fmt::format("{}: snapshot at timestep {}: atom id {} appears twice (ids must be unique)", name, s.timestep, rows.ids[order[k]]));
  for (const auto i : order) {
    s.id.push_back(rows.ids[i]);
    s.position.push_back(rows.pos[i]);
    if (c.has_r) s.radius.push_back(rows.rad[i]);
    if (c.has_v) s.velocity.push_back(rows.vel[i]);
    if (c.has_q) s.quaternion.push_back(rows.quat[i]);
  }
}

}  // namespace

std::vector<LammpsSnapshot> read_lammps_dump(std::istream& is, const std::string& name) {
  std::vector<LammpsSnapshot> out;
  LineReader r{is, name, 0, {}};
  while (r.next()) {
    if (r.line.find_first_not_of(" \t") == std::string::npos) continue;
    if (r.line.rfind("ITEM: TIMESTEP", 0) != 0) r.fail("\"ITEM: TIMESTEP\"");
    LammpsSnapshot s;
    const long n = read_snapshot_header(r, s);
    const Columns c = read_columns(r);
    const AtomRows rows = read_atoms(r, c, s.box, n);
    store_by_id(name, c, rows, s);
    out.push_back(std::move(s));
  }
  if (out.empty()) throw std::runtime_error(name + ": no snapshot (expected \"ITEM: TIMESTEP\")");
  return out;
}

std::vector<LammpsSnapshot> read_lammps_dump_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_lammps_dump(in, path);
}

void write_lammps_dump(std::ostream& os, const LammpsSnapshot& s, const std::vector<std::string>& columns,
                       const std::vector<std::size_t>& order, int digits) {
  std::string out = fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS", s.timestep, s.position.size());
  for (std::size_t k = 0; k < 3; ++k) out += s.periodic[k] ? " pp" : " ff";
  out += '\n';
  for (std::size_t k = 0; k < 3; ++k) out += fmt::format("{:.{}g} {:.{}g}\n", s.box[2 * k], digits, s.box[2 * k + 1], digits);
  out += "ITEM: ATOMS";
  for (const auto& c : columns) out += " " + c;
  out += '\n';
  const std::size_t n = s.position.size();
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t i = order.empty() ? r : order[r];
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out += ' ';
      const auto& nm = columns[c];
      if (nm == "id")
        out += std::to_string(s.id.empty() ? static_cast<long>(i + 1) : s.id[i]);
      else if (nm == "type")
        out += "1";
      else if (nm == "x" || nm == "y" || nm == "z")
        out += fmt::format("{:.{}g}", s.position[i][static_cast<std::size_t>(nm[0] - 'x')], digits);
      else if (nm == "radius")
        out += fmt::format("{:.{}g}", s.radius.at(i), digits);
      else if (nm == "vx" || nm == "vy" || nm == "vz")
        out += fmt::format("{:.{}g}", s.velocity.at(i)[static_cast<std::size_t>(nm[1] - 'x')], digits);
      else
        throw std::invalid_argument("write_lammps_dump: column \"" + nm + "\" is not one of id, type, x, y, z, radius, vx, vy, vz");
    }
    out += '\n';
  }
  os << out;
}

bool looks_like_lammps_dump(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line.rfind("ITEM: TIMESTEP", 0) == 0;
  return false;
}

}  // namespace grainproof::io
