#include "lib/io/snapshot_reader.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/analysis/rotation.hpp"
#include "lib/io/lammps_data.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/io/lammps_walls.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/packing_file.hpp"

namespace grainproof::io {

namespace fs = std::filesystem;

std::string missing_wall_file_warning(const std::string& dump) {
  return fmt::format(
      "{} has no wall file (--walls, or grainproof.walls beside it): the walls are the dump's box, where they "
      "started (LAMMPS does not move the box with a region wall)",
      dump);
}

std::pair<std::string, std::string> split_snapshot_name(const std::string& name) {
  std::error_code ec;
  if (fs::exists(name, ec)) return {name, ""};
  const auto colon = name.rfind(':');
  if (colon == std::string::npos) return {name, ""};
  return {name.substr(0, colon), name.substr(colon + 1)};
}

namespace {

// Index of the snapshot WHICH names among `times`.
std::size_t pick(const std::string& which, const std::vector<double>& times, const std::string& file) {
  const std::size_t n = times.size();
  if (n == 0) throw std::runtime_error(file + ": no snapshot in the file");
  if (which == "first") return 0;
  if (which == "last") return n - 1;
  if (!which.empty() && which[0] == '#') {
    char* end = nullptr;
    const long k = std::strtol(which.c_str() + 1, &end, 10);
    if (end == which.c_str() + 1 || *end != '\0' || k < 0 || static_cast<std::size_t>(k) >= n)
      throw std::invalid_argument(fmt::format("snapshot {}:{}: index must be #0..#{} (the file has {} snapshots)", file, which, n - 1, n));
    return static_cast<std::size_t>(k);
  }
  char* end = nullptr;
  const double t = std::strtod(which.c_str(), &end);
  if (end == which.c_str() || *end != '\0')
    throw std::invalid_argument(fmt::format("snapshot {}:{}: WHICH must be first, last, #K or a time", file, which));
  double scale = 0;
  for (double x : times) scale = std::max(scale, std::abs(x));
  const double tol = 1e-9 * std::max(scale, 1e-300);  // times are printed with up to 17 digits
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(times[k] - t) <= tol) return k;
  throw std::invalid_argument(fmt::format("snapshot {}:{}: no snapshot at time {} (the file has {} from {} to {})", file, which, t, n,
                                          times.front(), times.back()));
}

// "walls" / "box" in a summary.json, if there is one.
std::optional<core::Boundary> boundary_from_summary(const fs::path& summary) {
  std::ifstream in(summary);
  if (!in) return std::nullopt;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(summary.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (j.contains("walls")) return core::Boundary::walls;
  if (j.contains("box")) return core::Boundary::periodic;
  throw std::runtime_error(summary.string() + ": expected a \"box\" (periodic) or \"walls\" entry");
}

Snapshot from_data(const std::string& file, const std::string& which, std::optional<core::Boundary> boundary, const std::string& format) {
  std::vector<DataSnapshot> all;
  try {
    all = read_data_file(file);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(file, 0) == 0 ? what : file + ": " + what);
  }
  std::vector<double> times;
  for (const auto& s : all) times.push_back(s.time);
  const std::size_t k = pick(which, times, file);
  const auto& d = all[k];
  Snapshot out;
  out.source = file;
  out.format = format;
  out.index = k;
  out.count = all.size();
  out.time = d.time;
  auto& ps = out.points;
  ps.boundary = boundary.value_or(core::Boundary::periodic);
  for (std::size_t a = 0; a < 3; ++a) {
    ps.box_low[a] = d.box[a];
    ps.box_length[a] = d.box[3 + a] - d.box[a];
  }
  if (d.format == 8) {  // a 2D file: disks in the x-y plane; z (0) ignored, its box -0.5..0.5 (a disk of unit thickness)
    ps.dimension = 2;
    ps.box_low[2] = -0.5;
    ps.box_length[2] = 1.0;
  }
  for (std::size_t i = 0; i < d.particles.size(); ++i) {
    const auto& p = d.particles[i];
    ps.position.push_back({p[0], p[1], p[2]});
    ps.radius.push_back(p[6]);
    ps.id.push_back(static_cast<long>(i + 1));
    out.orientation.push_back(analysis::euler_xyz_orientation(p[7], p[8], p[9]));
    out.orientation_angles = out.orientation_angles || p[7] != 0 || p[8] != 0 || p[9] != 0;
  }
  return out;
}

Snapshot from_dump(const std::string& file, const std::string& which, const SnapshotOptions& o) {
  const auto all = read_lammps_dump_file(file);
  std::vector<double> times;
  for (const auto& s : all) times.push_back(static_cast<double>(s.timestep));
  const std::size_t k = pick(which, times, file);
  const auto& d = all[k];
  Snapshot out;
  out.source = file;
  out.format = "lammps-dump";
  out.index = k;
  out.count = all.size();
  out.time = static_cast<double>(d.timestep);
  auto& ps = out.points;
  const int pp = int(d.periodic[0]) + int(d.periodic[1]) + int(d.periodic[2]);
  if (o.boundary) {
    ps.boundary = *o.boundary;
  } else if (pp == 3) {
    ps.boundary = core::Boundary::periodic;
  } else if (pp == 0) {
    ps.boundary = core::Boundary::walls;
  } else {
    throw std::runtime_error(file + ": BOX BOUNDS periodic on some axes only (grainproof needs pp pp pp or none; give --boundary)");
  }
  // a wall dump's walls: the wall file's line of this TIMESTEP (the given file, else the exporter's beside the dump)
  std::array<double, 6> box = d.box;  // xlo xhi ylo yhi zlo zhi
  if (pp == 0) {
    std::string wall_file = o.walls;
    if (wall_file.empty()) {
      const auto beside = fs::path(file).parent_path() / "grainproof.walls";
      std::error_code ec;
      if (fs::exists(beside, ec)) wall_file = beside.string();
    }
    if (wall_file.empty()) {
      out.warning = missing_wall_file_warning(file);
    } else {
      bool found = false;
      for (const auto& r : read_lammps_walls_file(wall_file))
        if (r.step == d.timestep) {
          box = r.position;
          found = true;
        }
      if (!found)
        throw std::runtime_error(
            fmt::format("{}: no line for TIMESTEP {} of {} (the wall file has one line per dump snapshot, "
                        "at its TIMESTEPs)",
                        wall_file, d.timestep, file));
      out.walls = wall_file;
    }
  } else if (!o.walls.empty()) {
    throw std::invalid_argument(
        fmt::format("wall file {}: {} is not a wall dump (its BOX BOUNDS are periodic); a wall file belongs to "
                    "a dump with no periodic axis (boundary f f f)",
                    o.walls, file));
  }
  for (std::size_t a = 0; a < 3; ++a) {
    ps.box_low[a] = box[2 * a];
    ps.box_length[a] = box[2 * a + 1] - box[2 * a];
  }
  if (d.radius.empty() && !o.radius)
    throw std::runtime_error(file + ": the dump has no radius or diameter column: give the radius (--radius)");
  for (std::size_t i = 0; i < d.position.size(); ++i) {
    ps.position.push_back({d.position[i][0], d.position[i][1], d.position[i][2]});
    ps.radius.push_back(d.radius.empty() ? *o.radius : d.radius[i]);
  }
  for (const auto& q : d.quaternion) {  // quatw quati quatj quatk: the orientation, identity at (1, 0, 0, 0)
    out.orientation.push_back(analysis::quaternion_orientation(q[0], q[1], q[2], q[3]));
    out.orientation_angles = out.orientation_angles || q[1] != 0 || q[2] != 0 || q[3] != 0;
  }
  ps.id = d.id;
  return out;
}

// A LAMMPS data file (read_data format) as one snapshot: atom_style sphere gives the radii, atomic needs
// options.radius; the file's ids; periodic unless the caller says otherwise (a data file does not say).
Snapshot from_lammps_data(const std::string& file, const std::string& which, const SnapshotOptions& o) {
  const LammpsData d = read_lammps_data_file(file);
  (void)pick(which, {0.0}, file);  // one snapshot: first, last, #0 or 0
  Snapshot out;
  out.source = file;
  out.format = "lammps-data";
  out.count = 1;
  auto& ps = out.points;
  ps.boundary = o.boundary.value_or(core::Boundary::periodic);
  for (std::size_t a = 0; a < 3; ++a) {
    ps.box_low[a] = d.box[2 * a];
    ps.box_length[a] = d.box[2 * a + 1] - d.box[2 * a];
  }
  if (d.radius.empty() && !o.radius)
    throw std::runtime_error(file + ": atom_style " + d.atom_style + " has no diameter column: give the radius (--radius)");
  for (std::size_t i = 0; i < d.position.size(); ++i) {
    ps.position.push_back({d.position[i][0], d.position[i][1], d.position[i][2]});
    ps.radius.push_back(d.radius.empty() ? *o.radius : d.radius[i]);
    ps.id.push_back(d.id[i]);
  }
  return out;
}

bool is_lammps_data(const std::string& path) {
  try {
    return detect_packing_format(path) == "lammps-data";
  } catch (const std::runtime_error&) {
    return false;  // the MercuryDPM reader names what is wrong
  }
}

}  // namespace

void check_snapshot_numbers(const Snapshot& s) {
  // Coordinates beyond 1e6 box lengths from the box (or 1e308) make the box arithmetic meaningless: wrapping
  // and minimum image keep fewer than 33 of the 53 bits, and L + x overflows to inf at 1e308.
  constexpr double kMaxBoxLengths = 1e6;
  const auto& ps = s.points;
  const std::size_t dim = ps.dimension == 2 ? 2 : 3;
  const char* axis = "xyz";
  for (std::size_t k = 0; k < dim; ++k)
    if (!std::isfinite(ps.box_low[k]) || !std::isfinite(ps.box_length[k]))
      throw std::runtime_error(
          fmt::format("{}: box {}: low = {:.17g}, length = {:.17g}: must be finite", s.source, axis[k], ps.box_low[k], ps.box_length[k]));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const long id = ps.id.empty() ? static_cast<long>(i + 1) : ps.id[i];
    if (!std::isfinite(ps.radius[i]))
      throw std::runtime_error(fmt::format("{}: sphere id {}: radius = {:.17g}: must be finite", s.source, id, ps.radius[i]));
    for (std::size_t k = 0; k < dim; ++k) {
      const double x = ps.position[i][k];
      if (!std::isfinite(x))
        throw std::runtime_error(fmt::format("{}: sphere id {}: {} = {:.17g}: coordinates must be finite", s.source, id, axis[k], x));
      if (ps.boundary != core::Boundary::open && !(std::abs(x - ps.box_low[k]) <= kMaxBoxLengths * ps.box_length[k]))
        throw std::runtime_error(fmt::format(
            "{}: sphere id {}: {} = {:.17g}: |{} - {}lo| must be <= 1e6 box lengths (box length {:.17g}): farther, wrapping and minimum "
            "image lose the position's precision",
            s.source, id, axis[k], x, axis[k], axis[k], ps.box_length[k]));
    }
  }
}

Snapshot read_snapshot(const std::string& name, const SnapshotOptions& o) {
  auto [path, which] = split_snapshot_name(name);
  if (which.empty()) which = o.default_which;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file or directory");
  Snapshot s;
  if (fs::is_directory(path, ec)) {
    const fs::path dir(path);
    const fs::path summary = dir / "summary.json";
    if (!fs::exists(summary, ec)) throw std::runtime_error(path + ": not a grainproof run directory (expected " + summary.string() + ")");
    std::vector<fs::path> data;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".data") data.push_back(e.path());
    if (data.empty()) throw std::runtime_error(path + ": the run wrote no .data file (the scene's [output] needs files = [\"data\"])");
    if (data.size() > 1) throw std::runtime_error(path + ": more than one .data file; name the file instead of the directory");
    const auto b = o.boundary ? o.boundary : boundary_from_summary(summary);
    s = from_data(data[0].string(), which, b, "grainproof-run");
  } else if (looks_like_lammps_dump(path)) {
    s = from_dump(path, which, o);
  } else if (is_lammps_data(path)) {
    s = from_lammps_data(path, which, o);
  } else {
    auto b = o.boundary;
    const fs::path summary = fs::path(path).parent_path() / "summary.json";
    if (!b && fs::exists(summary, ec)) b = boundary_from_summary(summary);
    s = from_data(path, which, b, "mercury-data");
    if (!b)  // a .data file does not say its boundary: say what was assumed, so a walled snapshot is not silently periodic
      s.warning = path +
                  ": a MercuryDPM .data file does not say its boundary and no summary.json is beside it: read as periodic "
                  "(give --boundary periodic|walls|open)";
  }
  try {
    s.points.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(s.source + ": " + e.what());
  }
  check_snapshot_numbers(s);
  return s;
}

}  // namespace grainproof::io
