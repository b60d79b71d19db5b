#include "lib/io/packing_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/io/lammps_data.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/text_fields.hpp"
#include "lib/physics/sphere.hpp"

namespace grainproof::io {

namespace {

std::string g17(double x) { return fmt::format("{:.17g}", x); }

// The MercuryDPM .data header: 6 (2D) or 8 (3D) numbers, the first a whole number >= 0.
bool mercury_header(const std::string& line) {
  const auto f = text::split(line);
  if (f.size() != 6 && f.size() != 8) return false;
  std::vector<double> v(f.size());
  for (std::size_t k = 0; k < f.size(); ++k)
    if (!text::to_double(f[k], v[k])) return false;
  return std::isfinite(v[0]) && v[0] >= 0 && v[0] == std::floor(v[0]);
}

// "N atoms" (a LAMMPS data header line), '#' comments removed.
bool lammps_atoms_line(std::string line) {
  line = line.substr(0, line.find('#'));
  const auto f = text::split(line);
  long n = 0;
  return f.size() == 2 && f[1] == "atoms" && text::to_long(f[0], n);
}

PackingFile from_mercury(const std::string& text, const std::string& path) {
  std::istringstream is(text);
  const auto all = read_data(is, path);
  if (all.empty())
    throw std::runtime_error(path + ": no snapshot (expected a MercuryDPM .data header \"N time xmin ymin zmin xmax ymax zmax\")");
  const DataSnapshot& s = all.front();
  PackingFile f;
  f.path = path;
  f.format = "mercury-data";
  f.snapshots = all.size();
  f.dimension = s.format == 8 ? 2 : 3;
  auto& p = f.particles;
  for (std::size_t k = 0; k < 3; ++k) p.box_low[k] = s.box[k], p.box_high[k] = s.box[3 + k];
  if (f.dimension == 2) p.box_low[2] = -0.5, p.box_high[2] = 0.5;  // unused in 2D: a disk of unit thickness
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const auto& q = s.particles[i];
    p.position.push_back({q[0], q[1], q[2]});
    p.radius.push_back(q[6]);
    p.id.push_back(static_cast<std::int64_t>(i + 1));
    f.velocity.push_back({q[3], q[4], q[5]});
    f.line.push_back(s.line[i]);
  }
  return f;
}

PackingFile from_lammps(const std::string& text, const std::string& path) {
  std::istringstream is(text);
  const LammpsData d = read_lammps_data(is, path);
  if (d.atom_style != "sphere")
    throw std::runtime_error(path + ": atom style \"" + d.atom_style +
                             "\": a packing needs atom_style sphere (\"Atoms # sphere\": id type diameter density x y z)");
  PackingFile f;
  f.path = path;
  f.format = "lammps-data";
  auto& p = f.particles;
  for (std::size_t k = 0; k < 3; ++k) p.box_low[k] = d.box[2 * k], p.box_high[k] = d.box[2 * k + 1];
  for (std::size_t i = 0; i < d.id.size(); ++i) {
    p.position.push_back(d.position[i]);
    p.radius.push_back(d.radius[i]);
    // LAMMPS 20220106 AtomVecSphere::data_atom_post: rmass = density 4/3 pi r^3, in 2D as well
    p.mass.push_back(physics::sphere_mass(d.density[i], d.radius[i]));
    p.id.push_back(static_cast<std::int64_t>(d.id[i]));
    f.velocity.push_back(d.velocity.empty() ? std::array<double, 3>{0, 0, 0} : d.velocity[i]);
    f.line.push_back(d.line[i]);
  }
  return f;
}

}  // namespace

std::string detect_packing_format_text(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  std::size_t seen = 0;  // non-blank lines
  while (std::getline(in, line) && seen < 200) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t\r\n\v\f") == std::string::npos) continue;
    ++seen;
    if (seen == 1 && line.rfind("ITEM: TIMESTEP", 0) == 0)
      throw std::runtime_error(path + ": a LAMMPS dump, not a packing file (packing.file reads a MercuryDPM .data or a LAMMPS data file)");
    if (seen == 1 && mercury_header(line)) return "mercury-data";
    if (seen > 1 && lammps_atoms_line(line)) return "lammps-data";
  }
  throw std::runtime_error(path +
                           ": cannot tell the format: neither a MercuryDPM .data header (\"N time xmin ymin zmin xmax ymax zmax\" "
                           "first) nor a LAMMPS data header (\"N atoms\" after the title line); give packing.format");
}

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(path + ": not a regular file (a packing file is a MercuryDPM .data or LAMMPS data file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string detect_packing_format(const std::string& path) { return detect_packing_format_text(read_text(path), path); }

PackingFile read_packing(const std::string& text, const std::string& path, const std::string& format, int dimension) {
  const std::string fmt_ = format.empty() ? detect_packing_format_text(text, path) : format;
  PackingFile f;
  if (fmt_ == "mercury-data")
    f = from_mercury(text, path);
  else if (fmt_ == "lammps-data")
    f = from_lammps(text, path);
  else
    throw std::invalid_argument(path + ": format \"" + fmt_ + "\": must be \"mercury-data\" or \"lammps-data\"");
  if (dimension == 3 && f.dimension == 2)
    throw std::runtime_error(path +
                             ": a MercuryDPM 2D file (its header has 6 numbers) but packing.dimension = 3: leave dimension out or set 2");
  if (dimension == 2) f.dimension = 2;
  return f;
}

PackingFile read_packing_file(const std::string& path, const std::string& format, int dimension) {
  return read_packing(read_text(path), path, format, dimension);
}

void check_packing(const PackingFile& f, bool periodic, double max_overlap, const std::string& overlap_key) {
  const auto& p = f.particles;
  const std::size_t n = p.position.size();
  const std::size_t dim = static_cast<std::size_t>(f.dimension);
  const char* axis = "xyz";
  if (n == 0) throw std::runtime_error(f.path + ": no particles (a packing needs at least one)");
  // the box
  std::array<double, 3> L{};
  for (std::size_t k = 0; k < dim; ++k) {
    L[k] = p.box_high[k] - p.box_low[k];
    if (!std::isfinite(p.box_low[k]) || !std::isfinite(p.box_high[k]) || !std::isfinite(L[k]) || !(L[k] > 0))
      throw std::runtime_error(fmt::format("{}: box {}: low = {}, high = {}: must be finite with high > low", f.path, axis[k],
                                           g17(p.box_low[k]), g17(p.box_high[k])));
  }
  double Lmin = L[0];
  for (std::size_t k = 1; k < dim; ++k) Lmin = std::min(Lmin, L[k]);
  auto where = [&](std::size_t i) { return fmt::format("{}:{}: particle id {}", f.path, f.line[i], p.id[i]); };
  // per particle
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    if (!std::isfinite(r) || !(r > 0)) throw std::runtime_error(where(i) + ": radius = " + g17(r) + ": must be finite and > 0");
    if (periodic && !(4 * r < Lmin))
      throw std::runtime_error(where(i) + ": radius = " + g17(r) +
                               fmt::format(": the diameter must be < half the smallest box edge ({}) in a periodic box, so that two "
                                           "spheres meet through one periodic image only (minimum image)",
                                           g17(Lmin)));
    if (!periodic && !(2 * r < Lmin))
      throw std::runtime_error(where(i) + ": radius = " + g17(r) +
                               fmt::format(": the diameter must be < the smallest box edge ({}) between walls", g17(Lmin)));
    if (!p.mass.empty() && (!std::isfinite(p.mass[i]) || !(p.mass[i] > 0)))
      throw std::runtime_error(where(i) + ": mass = " + g17(p.mass[i]) + ": must be finite and > 0 (density x volume)");
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = p.position[i][k];
      if (!std::isfinite(x)) throw std::runtime_error(fmt::format("{}: {} = {}: coordinates must be finite", where(i), axis[k], g17(x)));
      if (!std::isfinite(f.velocity[i][k]))
        throw std::runtime_error(fmt::format("{}: v{} = {}: velocities must be finite", where(i), axis[k], g17(f.velocity[i][k])));
      if (k >= dim) {
        if (x != 0) throw std::runtime_error(fmt::format("{}: z = {}: a 2D packing needs z = 0 for every particle", where(i), g17(x)));
        if (f.velocity[i][k] != 0)
          throw std::runtime_error(
              fmt::format("{}: vz = {}: a 2D packing needs vz = 0 for every particle", where(i), g17(f.velocity[i][k])));
        continue;
      }
      const double lo = p.box_low[k], hi = p.box_high[k];
      if (!periodic && !(x >= lo && x <= hi))
        throw std::runtime_error(fmt::format("{}: {} = {}: outside the walls {}lo = {}, {}hi = {} (the walls are the box faces)", where(i),
                                             axis[k], g17(x), axis[k], g17(lo), axis[k], g17(hi)));
      if (periodic && !(x >= lo - L[k] && x <= hi + L[k]))
        throw std::runtime_error(fmt::format(
            "{}: {} = {}: more than one box length outside the periodic box [{}, {}]: positions are taken unwrapped, within one "
            "box length of the box (wrap them; each further box length costs precision)",
            where(i), axis[k], g17(x), g17(lo), g17(hi)));
      if (!periodic) {
        const double gap = std::min(x - lo, hi - x);
        if (r - gap > max_overlap * r)
          throw std::runtime_error(fmt::format(
              "{}: {} = {}, radius {}: overlaps the {} wall by {} = {:.3g} of its radius at the start; the limit is {} = {} (of the "
              "radius; raise it in the scene if intended)",
              where(i), axis[k], g17(x), g17(r), x - lo < hi - x ? fmt::format("{}lo", axis[k]) : fmt::format("{}hi", axis[k]),
              g17(r - gap), (r - gap) / r, overlap_key, max_overlap));
      }
    }
    if (p.id[i] < 1) throw std::runtime_error(fmt::format("{}: id = {}: ids must be >= 1", where(i), p.id[i]));
  }
  {
    std::map<std::int64_t, std::size_t> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const auto [it, fresh] = seen.emplace(p.id[i], i);
      if (!fresh)
        throw std::runtime_error(fmt::format("{}:{}: id {} appears twice (lines {} and {}): ids must be unique", f.path, f.line[i], p.id[i],
                                             f.line[it->second], f.line[i]));
    }
  }
  // initial overlaps: a cell list with cells of edge >= 2 r_max (every pair closer than r_i + r_j is in
  // neighbouring cells); particles sorted by cell key, a neighbour cell found by binary search
  const double rmax = *std::max_element(p.radius.begin(), p.radius.end());
  std::array<std::int64_t, 3> nc{1, 1, 1};
  for (std::size_t k = 0; k < dim; ++k)
    nc[k] = static_cast<std::int64_t>(
        std::clamp(std::floor(L[k] / (2 * rmax)), 1.0, double(1 << 20)));  // clamped as a double: no overflowing cast
  std::vector<std::array<double, 3>> u(n);  // position relative to the low corner; periodic: wrapped into [0, L)
  std::vector<std::array<std::int64_t, 3>> cell(n);
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      cell[i][k] = 0;
      u[i][k] = 0;
      if (k >= dim) continue;
      double x = p.position[i][k] - p.box_low[k];
      if (periodic) {
        x -= L[k] * std::floor(x / L[k]);
        if (x >= L[k]) x -= L[k];
        if (x < 0) x = 0;
      }
      u[i][k] = x;
      cell[i][k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(x / L[k] * static_cast<double>(nc[k]))), 0, nc[k] - 1);
    }
    key[i] = static_cast<std::uint64_t>((cell[i][0] * nc[1] + cell[i][1]) * nc[2] + cell[i][2]);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
  std::vector<std::uint64_t> sorted_keys(n);
  for (std::size_t s = 0; s < n; ++s) sorted_keys[s] = key[order[s]];
  // the particles of one cell: order[first, last); a table of cell starts when there are few cells (<= 4N + 64),
  // else a binary search (a dilute box has far more cells than particles)
  const double cells = double(nc[0]) * double(nc[1]) * double(nc[2]);
  std::vector<std::size_t> start;
  if (cells <= 4.0 * double(n) + 64) {
    start.assign(static_cast<std::size_t>(cells) + 1, 0);
    for (std::size_t s = 0; s < n; ++s) ++start[sorted_keys[s] + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  }
  auto cell_range = [&](std::uint64_t c) -> std::pair<std::size_t, std::size_t> {
    if (!start.empty()) return {start[c], start[c + 1]};
    const auto [lo, hi] = std::equal_range(sorted_keys.begin(), sorted_keys.end(), c);
    return {static_cast<std::size_t>(lo - sorted_keys.begin()), static_cast<std::size_t>(hi - sorted_keys.begin())};
  };
  std::vector<std::uint64_t> neighbours;
  const std::int64_t dz = dim == 3 ? 1 : 0;
  for (std::size_t i = 0; i < n; ++i) {
    neighbours.clear();
    for (std::int64_t a = -1; a <= 1; ++a)
      for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -dz; c <= dz; ++c) {
          std::array<std::int64_t, 3> m{cell[i][0] + a, cell[i][1] + b, cell[i][2] + c};
          bool inside = true;
          for (std::size_t k = 0; k < 3; ++k) {
            if (periodic)
              m[k] = ((m[k] % nc[k]) + nc[k]) % nc[k];
            else if (m[k] < 0 || m[k] >= nc[k])
              inside = false;
          }
          if (inside) neighbours.push_back(static_cast<std::uint64_t>((m[0] * nc[1] + m[1]) * nc[2] + m[2]));
        }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    for (const std::uint64_t nb : neighbours) {
      const auto [first, last] = cell_range(nb);
      for (std::size_t s = first; s != last; ++s) {
        const std::size_t j = order[s];
        if (j <= i) continue;
        double d2 = 0;
        for (std::size_t k = 0; k < dim; ++k) {
          double d = u[j][k] - u[i][k];
          if (periodic) {
            if (d > L[k] / 2) d -= L[k];
            if (d < -L[k] / 2) d += L[k];
          }
          d2 += d * d;
        }
        const double overlap = p.radius[i] + p.radius[j] - std::sqrt(d2);
        const double rsmall = std::min(p.radius[i], p.radius[j]);
        if (overlap > max_overlap * rsmall)
          throw std::runtime_error(fmt::format(
              "{}:{}: particles id {} (line {}) and id {} (line {}) overlap by {} = {:.3g} of the smaller radius at the start; the "
              "limit is {} = {} (of the smaller radius; raise it in the scene if intended)",
              f.path, f.line[j], p.id[i], f.line[i], p.id[j], f.line[j], g17(overlap), overlap / rsmall, overlap_key, max_overlap));
      }
    }
  }
}

}  // namespace grainproof::io
