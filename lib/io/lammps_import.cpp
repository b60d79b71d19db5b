#include "lib/io/lammps_import.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/io/atomic_file.hpp"
#include "lib/io/lammps_data.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/io/lammps_walls.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace grainproof::io {

namespace {

namespace fs = std::filesystem;
using WallsByStep = std::map<long, LammpsWallRecord>;

// the wall file: the given one, else the exporter's beside the dump (wall dumps only)
std::string resolve_walls_file(const LammpsImportRequest& rq, bool periodic, bool walls) {
  std::string walls_file = rq.walls;
  if (walls_file.empty() && walls) {
    const auto beside = fs::path(rq.dump).parent_path() / "grainproof.walls";
    std::error_code ec;
    if (fs::exists(beside, ec)) walls_file = beside.string();
  }
  if (!walls_file.empty() && periodic)
    throw std::invalid_argument(
        fmt::format("--walls {}: {} is periodic (BOX BOUNDS pp pp pp); a wall file belongs to a boundary f f f dump", walls_file, rq.dump));
  return walls_file;
}

// The wall file's lines by timestep: one per dump snapshot, times checked against timestep x dt when dt is given.
WallsByStep read_walls(const LammpsImportRequest& rq, const std::string& walls_file, const std::vector<LammpsSnapshot>& snaps) {
  WallsByStep wall_at;
  for (const auto& r : read_lammps_walls_file(walls_file)) {
    if (rq.dt_given) {
      // LAMMPS' time is the sum of its runs' step counts times dt: timestep x dt to round-off, 1e-12 relative
      const double t = static_cast<double>(r.step) * rq.dt;
      if (std::abs(r.time - t) > 1e-12 * std::max(std::abs(t), rq.dt))
        throw std::invalid_argument(fmt::format("{}:{}: time = {}: must be timestep x --dt = {} x {} = {} (to 1e-12 relative)", walls_file,
                                                r.line, r.time, r.step, rq.dt, t));
    }
    wall_at[r.step] = r;
  }
  for (const auto& [step, r] : wall_at) {
    bool found = false;
    for (const auto& s : snaps) found = found || s.timestep == step;
    if (!found)
      throw std::invalid_argument(
          fmt::format("{}:{}: step = {}: not a TIMESTEP of {} (one line per dump snapshot)", walls_file, r.line, step, rq.dump));
  }
  for (const auto& s : snaps)
    if (!wall_at.count(s.timestep))
      throw std::invalid_argument(
          fmt::format("{}: no line for TIMESTEP {} of {} (one line per dump snapshot)", walls_file, s.timestep, rq.dump));
  return wall_at;
}

// The MercuryDPM snapshots: the data file's reference state at time 0 (when the dump has no timestep 0), then
// every dump snapshot; a box is xmin ymin zmin xmax ymax zmax, the walls at that step when the wall file gives them.
std::vector<DataSnapshot> to_data_snapshots(const LammpsImportRequest& rq, const std::vector<LammpsSnapshot>& snaps,
                                            const std::optional<LammpsData>& data, const WallsByStep& wall_at) {
  auto box_of = [&](long step, const std::array<double, 6>& b) -> std::array<double, 6> {
    const auto it = wall_at.find(step);
    const auto& w = it == wall_at.end() ? b : it->second.position;
    return {w[0], w[2], w[4], w[1], w[3], w[5]};
  };
  auto time_of = [&](long step) {
    const auto it = wall_at.find(step);
    return it != wall_at.end() && !rq.dt_given ? it->second.time : static_cast<double>(step) * rq.dt;
  };
  auto radius_of = [&](const LammpsSnapshot& s, std::size_t i) -> double {
    if (!s.radius.empty()) return s.radius[i];
    if (data && !data->radius.empty()) return data->radius[i];
    if (rq.radius > 0) return rq.radius;
    throw std::invalid_argument(rq.dump + ": no radius or diameter column; give --data DATA or --radius R");
  };
  std::vector<DataSnapshot> out;
  if (data && snaps.front().timestep != 0) {
    DataSnapshot r;
    r.time = 0;
    r.box = box_of(0, data->box);
    for (std::size_t i = 0; i < data->id.size(); ++i) {
      const auto& x = data->position[i];
      const auto v = data->velocity.empty() ? std::array<double, 3>{0, 0, 0} : data->velocity[i];
      r.particles.push_back({x[0], x[1], x[2], v[0], v[1], v[2], data->radius.empty() ? rq.radius : data->radius[i], 0, 0, 0, 0, 0, 0, 0});
    }
    out.push_back(std::move(r));
  }
  for (const auto& s : snaps) {
    if (data && s.id != data->id)
      throw std::invalid_argument(fmt::format("{}: timestep {}: the atom ids differ from those of {}", rq.dump, s.timestep, rq.data));
    if (s.id.size() != snaps.front().id.size() || s.id != snaps.front().id)
      throw std::invalid_argument(fmt::format("{}: timestep {}: the atom ids differ from the first snapshot's", rq.dump, s.timestep));
    DataSnapshot d;
    d.time = time_of(s.timestep);
    d.box = box_of(s.timestep, s.box);
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      const auto& x = s.position[i];
      const auto v = s.velocity.empty() ? std::array<double, 3>{0, 0, 0} : s.velocity[i];
      d.particles.push_back({x[0], x[1], x[2], v[0], v[1], v[2], radius_of(s, i), 0, 0, 0, 0, 0, 0, 0});
    }
    out.push_back(std::move(d));
  }
  return out;
}

// summary.json: N, the source, the box (periodic) or the walls (the last wall line's positions and forces, else the
// dump's box), the last time and timestep.
nlohmann::json summary(const LammpsImportRequest& rq, const LammpsSnapshot& last, bool periodic, const std::string& walls_file,
                       const WallsByStep& wall_at, const std::vector<DataSnapshot>& out) {
  nlohmann::json j;
  j["N"] = last.id.size();
  j["source"] = {{"dump", rq.dump}, {"data", rq.data}, {"format", "lammps dump custom"}, {"snapshots", out.size()}, {"dt", rq.dt}};
  if (periodic) {
    j["box"] = {{"low", {last.box[0], last.box[2], last.box[4]}}, {"high", {last.box[1], last.box[3], last.box[5]}}};
  } else {
    const char* names[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};
    nlohmann::json w;
    if (wall_at.empty()) {
      for (std::size_t k = 0; k < 6; ++k) w[names[k]] = {{"position", last.box[k]}};
    } else {
      const auto& r = wall_at.at(last.timestep);
      for (std::size_t k = 0; k < 6; ++k) {
        nlohmann::json f = {0.0, 0.0, 0.0};
        f[k / 2] = r.force[k];  // frictionless walls: the force is normal to the wall
        w[names[k]] = {{"position", r.position[k]}, {"force", f}};
      }
    }
    j["walls"] = w;
    j["source"]["walls"] = walls_file.empty() ? "the dump's box (no wall file: a moved wall stays at its start)" : walls_file;
    j["source"]["times"] = wall_at.empty() || rq.dt_given ? "timestep x dt" : "the wall file's LAMMPS times (no --dt)";
  }
  j["time"] = out.back().time;
  j["steps"] = last.timestep;
  return j;
}

}  // namespace

LammpsImportResult import_lammps(const LammpsImportRequest& rq) {
  if (!(rq.dt > 0)) throw std::invalid_argument(fmt::format("--dt = {}: must be > 0 (s per timestep)", rq.dt));
  auto snaps = read_lammps_dump_file(rq.dump);
  std::optional<LammpsData> data;
  if (!rq.data.empty()) data = read_lammps_data_file(rq.data);
  const auto& last = snaps.back();
  const bool periodic = last.periodic[0] && last.periodic[1] && last.periodic[2];
  const bool walls = !last.periodic[0] && !last.periodic[1] && !last.periodic[2];
  if (!periodic && !walls)
    throw std::invalid_argument(rq.dump +
                                ": BOX BOUNDS mixes periodic and non-periodic axes (grainproof knows a periodic box or six walls)");
  const std::string walls_file = resolve_walls_file(rq, periodic, walls);
  WallsByStep wall_at;
  if (!walls_file.empty())
    wall_at = read_walls(rq, walls_file, snaps);
  else if (walls && rq.warn)
    rq.warn(missing_wall_file_warning(rq.dump));
  const std::vector<DataSnapshot> out = to_data_snapshots(rq, snaps, data, wall_at);
  fs::create_directories(rq.out);
  std::ostringstream os;
  for (const auto& d : out) write_data(os, d, 17);
  write_file_atomically((fs::path(rq.out) / "grainproof.data").string(), os.str());
  const nlohmann::json j = summary(rq, last, periodic, walls_file, wall_at, out);
  write_file_atomically((fs::path(rq.out) / "summary.json").string(), j.dump(1) + "\n");
  return {out.size(), last.id.size(), walls_file};
}

}  // namespace grainproof::io
