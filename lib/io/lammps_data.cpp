#include "lib/io/lammps_data.hpp"
#include "lib/io/text_fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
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

struct Reader {
  std::istream& is;
  const std::string& name;
  std::size_t line_no = 0;
  std::string raw, line, comment;  // line: without the comment, trimmed
  bool next() {
    if (!std::getline(is, raw)) return false;
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const auto h = raw.find('#');
    line = raw.substr(0, h);
    comment = h == std::string::npos ? "" : raw.substr(h + 1);
    const auto b = line.find_first_not_of(" \t"), e = line.find_last_not_of(" \t");
    line = b == std::string::npos ? "" : line.substr(b, e - b + 1);
    return true;
  }
  bool next_nonblank() {
    while (next())
      if (!line.empty()) return true;
    return false;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw std::runtime_error(fmt::format("{}:{}: expected {}, found \"{}\"", name, line_no, expected, raw.substr(0, 120)));
  }
  [[noreturn]] void truncated(const std::string& expected) const {
    throw std::runtime_error(fmt::format("{}:{}: file ends early: expected {}", name, line_no + 1, expected));
  }
};

using text::split;
const auto& num = text::to_double;
const auto& integer = text::to_long;
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool is_section(const std::string& l) {
  const auto w = split(l);
  return !w.empty() && std::isalpha(static_cast<unsigned char>(w[0][0])) != 0;
}

// A finite number (LAMMPS rejects nan and inf in a data file; so do we).
bool finite_num(const std::string& t, double& x) { return num(t, x) && std::isfinite(x); }

// The header after the title line: until the first section keyword (r.line holds it, or the file ended: returns
// false). Sets the box; returns the number of atoms in n_atoms.
bool read_header(Reader& r, LammpsData& d, long& n_atoms) {
  n_atoms = -1;
  std::array<bool, 3> have_box{};
  bool more = r.next_nonblank();
  while (more && !is_section(r.line)) {
    const auto v = split(r.line);
    long x = 0;
    if (ends_with(r.line, "atom types") && v.size() == 3 && integer(v[0], x)) {
    } else if (ends_with(r.line, "atoms") && v.size() == 2 && integer(v[0], x)) {
      if (x < 0) r.fail("a non-negative number of atoms");
      n_atoms = x;
    } else if (v.size() == 4 && (v[2] == "xlo" || v[2] == "ylo" || v[2] == "zlo")) {
      const std::size_t k = static_cast<std::size_t>(v[2][0] - 'x');
      if (v[3] != std::string(1, v[2][0]) + "hi" || !num(v[0], d.box[2 * k]) || !num(v[1], d.box[2 * k + 1]))
        r.fail(fmt::format("\"{0}lo {0}hi\" after two numbers", "xyz"[k]));
      if (!(d.box[2 * k + 1] > d.box[2 * k])) r.fail(fmt::format("{0}hi > {0}lo", "xyz"[k]));
      have_box[k] = true;
    } else if (v.size() == 6 && v[3] == "xy") {
      r.fail("an orthogonal box (triclinic \"xy xz yz\" is not supported)");
    } else if (v.size() >= 2 && integer(v[0], x) && std::isalpha(static_cast<unsigned char>(v[1][0])) != 0 && v[1] != "xlo" &&
               v[1] != "ylo" && v[1] != "zlo") {
      // other counts (bonds, ellipsoids, ...): not used by a granular run, accepted
    } else {
      r.fail("a header line (\"N atoms\", \"N atom types\", \"lo hi xlo xhi\", ...) or a section name");
    }
    more = r.next_nonblank();
  }
  if (n_atoms < 0) throw std::runtime_error(fmt::format("{}:{}: the header has no \"N atoms\" line", r.name, r.line_no));
  for (std::size_t k = 0; k < 3; ++k)
    if (!have_box[k])
      throw std::runtime_error(fmt::format("{}:{}: the header has no \"{}lo {}hi\" line", r.name, r.line_no, "xyz"[k], "xyz"[k]));
  return more;
}

// One line of the Atoms section: "id type diameter density x y z [ix iy iz]" (sphere) or "id type x y z [ix iy iz]"
// (atomic), stored as row a; image flags unwrap the position by the box.
void read_atom_line(Reader& r, LammpsData& d, std::size_t a, bool sphere, std::map<long, std::size_t>& index) {
  const std::size_t base = sphere ? 7 : 5;
  const auto v = split(r.line);
  const std::string what = sphere ? "\"id type diameter density x y z [ix iy iz]\"" : "\"id type x y z [ix iy iz]\"";
  if (v.size() != base && v.size() != base + 3) r.fail(what);
  long id = 0, type = 0;
  if (!integer(v[0], id) || !integer(v[1], type)) r.fail(what + " with integer id and type");
  if (id < 1) r.fail(fmt::format("an atom id >= 1 (LAMMPS ids are positive; found {})", id));
  if (!index.emplace(id, a).second)
    r.fail(fmt::format("a unique atom id (id {} appears twice: lines {} and {})", id, d.line[index.at(id)], r.line_no));
  d.id[a] = id;
  d.line[a] = r.line_no;
  d.type[a] = static_cast<int>(type);
  std::size_t c = 2;
  if (sphere) {
    double dia = 0, rho = 0;
    if (!finite_num(v[2], dia) || !(dia > 0)) r.fail("a positive finite diameter in column 3");
    if (!finite_num(v[3], rho) || !(rho > 0)) r.fail("a positive finite density in column 4");
    d.radius[a] = dia / 2;
    d.density[a] = rho;
    c = 4;
  }
  for (std::size_t k = 0; k < 3; ++k) {
    double x = 0;
    if (!finite_num(v[c + k], x)) r.fail(fmt::format("a finite number for {} in column {}", "xyz"[k], c + k + 1));
    if (v.size() == base + 3) {
      long im = 0;
      if (!integer(v[base + k], im)) r.fail(fmt::format("an integer image flag in column {}", base + k + 1));
      x += static_cast<double>(im) * (d.box[2 * k + 1] - d.box[2 * k]);
    }
    d.position[a][k] = x;
  }
}

// The Atoms section ("Atoms # <style>", style sphere or atomic, default sphere): n atom lines.
void read_atoms(Reader& r, LammpsData& d, std::size_t n, const std::string& style, std::map<long, std::size_t>& index) {
  if (!style.empty() && style != "sphere" && style != "atomic")
    r.fail("atom style sphere or atomic in \"Atoms # <style>\" (found \"" + style + "\")");
  d.atom_style = style.empty() ? "sphere" : style;
  const bool sphere = d.atom_style == "sphere";
  // The header's atom count is not trusted for allocation (a corrupt count must give an error at the first
  // missing line, not an out-of-memory abort; found by fuzzing): grow per atom line.
  for (std::size_t a = 0; a < n; ++a) {
    if (!r.next_nonblank()) r.truncated(fmt::format("atom line {} of {} in Atoms", a + 1, n));
    if (is_section(r.line))
      r.fail(fmt::format("atom line {} of {} in Atoms (the header says {} atoms; the section has {} lines)", a + 1, n, n, a));
    d.id.resize(a + 1);
    d.line.resize(a + 1);
    d.type.resize(a + 1);
    d.position.resize(a + 1);
    if (sphere) {
      d.radius.resize(a + 1);
      d.density.resize(a + 1);
    }
    read_atom_line(r, d, a, sphere, index);
  }
}

// The Velocities section: n lines "id vx vy vz [wx wy wz]" of atoms already read.
void read_velocities(Reader& r, LammpsData& d, std::size_t n, const std::map<long, std::size_t>& index) {
  d.velocity.assign(n, {0, 0, 0});
  for (std::size_t a = 0; a < n; ++a) {
    if (!r.next_nonblank()) r.truncated(fmt::format("velocity line {} of {}", a + 1, n));
    const auto v = split(r.line);
    long id = 0;
    if ((v.size() != 4 && v.size() != 7) || !integer(v[0], id)) r.fail("\"id vx vy vz [wx wy wz]\"");
    const auto it = index.find(id);
    if (it == index.end()) r.fail(fmt::format("the id of an atom in Atoms (id {} is not there)", id));
    for (std::size_t k = 0; k < 3; ++k)
      if (!finite_num(v[1 + k], d.velocity[it->second][k])) r.fail(fmt::format("a finite number in column {}", k + 2));
  }
}

// A section we do not use: its lines until the next blank line followed by a section name (false: the file ended).
bool skip_section(Reader& r) {
  while (r.next_nonblank())
    if (is_section(r.line)) return true;
  return false;
}

// Every per-atom vector in ascending id order.
void sort_by_id(LammpsData& d, std::size_t n) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d.id[a] < d.id[b]; });
  auto permute = [&](auto& vec) {
    if (vec.empty()) return;
    auto copy = vec;
    for (std::size_t k = 0; k < n; ++k) vec[k] = copy[order[k]];
  };
  permute(d.id);
  permute(d.line);
  permute(d.type);
  permute(d.position);
  permute(d.radius);
  permute(d.density);
  permute(d.velocity);
}

}  // namespace

LammpsData read_lammps_data(std::istream& is, const std::string& name) {
  Reader r{is, name, 0, {}, {}, {}};
  LammpsData d;
  if (!r.next()) throw std::runtime_error(name + ": empty file (expected a LAMMPS data file: a title line, then the header)");
  d.title = r.raw;
  long n_atoms = -1;
  bool more = read_header(r, d, n_atoms);
  const auto n = static_cast<std::size_t>(n_atoms);
  std::map<long, std::size_t> index;  // id -> row in d
  bool have_atoms = false;
  while (more) {
    const std::string section = r.line;
    const std::string style = trim(r.comment);
    if (!is_section(section))
      r.fail(fmt::format("a section name (Atoms, Velocities, ...) after the last section: more lines than the header's {} atoms?", n));
    if (!r.next()) r.truncated("a blank line after the section name \"" + section + "\"");
    if (!r.line.empty()) r.fail("a blank line after the section name \"" + section + "\"");
    if (section == "Atoms") {
      read_atoms(r, d, n, style, index);
      have_atoms = true;
    } else if (section == "Velocities") {
      if (!have_atoms) r.fail("the Atoms section before Velocities");
      read_velocities(r, d, n, index);
    } else {
      more = skip_section(r);
      continue;
    }
    more = r.next_nonblank();
  }
  if (!have_atoms) throw std::runtime_error(name + ": no Atoms section (expected \"Atoms # sphere\")");
  sort_by_id(d, n);
  return d;
}

LammpsData read_lammps_data_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_lammps_data(in, path);
}

}  // namespace grainproof::io
