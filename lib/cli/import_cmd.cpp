// grainproof import lammps DUMP [--data DATA] --out DIR [--dt S] [--walls FILE]: a LAMMPS `dump custom` (any column order) and
// optionally its data file as a grainproof run directory (DIR/summary.json + DIR/grainproof.data, MercuryDPM
// .data with every snapshot), which `grainproof analyze --ref DIR:first --cur DIR:last` and the validation
// reader take like one of our runs. (analyze also reads the dump itself: --ref DUMP:first.)
//   time of a snapshot: timestep * --dt (default: the data file has no time step, so --dt 1 = timesteps);
//   radii: the dump's radius/diameter column, else the data file's diameters, else --radius;
//   boundary: periodic when every BOX BOUNDS flag is "pp" (summary "box"), walls when none is (summary "walls"
//     at the box faces: `grainproof export lammps` writes the box as the walls); mixed is rejected;
//   --data also gives the reference state: written as the first snapshot (time 0) when the dump has no timestep 0.
//   --walls FILE (default: grainproof.walls beside the dump, if there is one; wall dumps only): the wall file of
//     `grainproof export lammps` (lib/io/lammps_walls.hpp). LAMMPS keeps the box of a boundary f f f dump where
//     the walls started, so without it a moved wall stays at its initial position (a warning says so). With
//     it, every snapshot's box in DIR/grainproof.data is the six walls at that step (as our own wall runs write
//     them), the summary's "walls" are the last line's positions and forces, and the snapshot times are the
//     file's LAMMPS times (checked against timestep x --dt when --dt is given). Every dump TIMESTEP must have
//     its line and every line its TIMESTEP.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/cli/commands.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/lammps_data.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/io/lammps_walls.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace grainproof::cli {

namespace {
struct ImportOptions {
  std::string dump, data, out, walls;
  double dt = 1.0, radius = 0.0;
  bool dt_given = false, quiet = false;
};

void import_lammps(const ImportOptions& o) {
  if (!(o.dt > 0)) throw std::invalid_argument(fmt::format("--dt = {}: must be > 0 (s per timestep)", o.dt));
  auto snaps = io::read_lammps_dump_file(o.dump);
  std::optional<io::LammpsData> data;
  if (!o.data.empty()) data = io::read_lammps_data_file(o.data);
  const auto& last = snaps.back();
  const bool periodic = last.periodic[0] && last.periodic[1] && last.periodic[2];
  const bool walls = !last.periodic[0] && !last.periodic[1] && !last.periodic[2];
  if (!periodic && !walls)
    throw std::invalid_argument(o.dump +
                                ": BOX BOUNDS mixes periodic and non-periodic axes (grainproof knows a periodic box or six walls)");
  // the wall file: the given one, else the exporter's beside the dump
  std::string walls_file = o.walls;
  namespace fs = std::filesystem;
  if (walls_file.empty() && walls) {
    const auto beside = fs::path(o.dump).parent_path() / "grainproof.walls";
    std::error_code ec;
    if (fs::exists(beside, ec)) walls_file = beside.string();
  }
  if (!walls_file.empty() && periodic)
    throw std::invalid_argument(
        fmt::format("--walls {}: {} is periodic (BOX BOUNDS pp pp pp); a wall file belongs to a boundary f f f dump", walls_file, o.dump));
  std::map<long, io::LammpsWallRecord> wall_at;  // by timestep
  if (!walls_file.empty()) {
    for (const auto& r : io::read_lammps_walls_file(walls_file)) {
      if (o.dt_given) {
        // LAMMPS' time is the sum of its runs' step counts times dt: timestep x dt to round-off, 1e-12 relative
        const double t = static_cast<double>(r.step) * o.dt;
        if (std::abs(r.time - t) > 1e-12 * std::max(std::abs(t), o.dt))
          throw std::invalid_argument(fmt::format("{}:{}: time = {}: must be timestep x --dt = {} x {} = {} (to 1e-12 relative)",
                                                  walls_file, r.line, r.time, r.step, o.dt, t));
      }
      wall_at[r.step] = r;
    }
    for (const auto& [step, r] : wall_at) {
      bool found = false;
      for (const auto& s : snaps) found = found || s.timestep == step;
      if (!found)
        throw std::invalid_argument(
            fmt::format("{}:{}: step = {}: not a TIMESTEP of {} (one line per dump snapshot)", walls_file, r.line, step, o.dump));
    }
    for (const auto& s : snaps)
      if (!wall_at.count(s.timestep))
        throw std::invalid_argument(
            fmt::format("{}: no line for TIMESTEP {} of {} (one line per dump snapshot)", walls_file, s.timestep, o.dump));
  } else if (walls && !o.quiet) {
    std::cerr << "grainproof import lammps: warning: " << io::missing_wall_file_warning(o.dump) << "\n";
  }
  // a snapshot's box: xmin ymin zmin xmax ymax zmax (MercuryDPM), the walls at that step when the file gives them
  auto box_of = [&](long step, const std::array<double, 6>& b) -> std::array<double, 6> {
    const auto it = wall_at.find(step);
    const auto& w = it == wall_at.end() ? b : it->second.position;
    return {w[0], w[2], w[4], w[1], w[3], w[5]};
  };
  auto time_of = [&](long step) {
    const auto it = wall_at.find(step);
    return it != wall_at.end() && !o.dt_given ? it->second.time : static_cast<double>(step) * o.dt;
  };
  std::vector<io::DataSnapshot> out;
  auto radius_of = [&](const io::LammpsSnapshot& s, std::size_t i) -> double {
    if (!s.radius.empty()) return s.radius[i];
    if (data && !data->radius.empty()) return data->radius[i];
    if (o.radius > 0) return o.radius;
    throw std::invalid_argument(o.dump + ": no radius or diameter column; give --data DATA or --radius R");
  };
  if (data && snaps.front().timestep != 0) {
    io::DataSnapshot r;
    r.time = 0;
    r.box = box_of(0, data->box);
    for (std::size_t i = 0; i < data->id.size(); ++i) {
      const auto& x = data->position[i];
      const auto v = data->velocity.empty() ? std::array<double, 3>{0, 0, 0} : data->velocity[i];
      r.particles.push_back({x[0], x[1], x[2], v[0], v[1], v[2], data->radius.empty() ? o.radius : data->radius[i], 0, 0, 0, 0, 0, 0, 0});
    }
    out.push_back(std::move(r));
  }
  for (const auto& s : snaps) {
    if (data && s.id != data->id)
      throw std::invalid_argument(fmt::format("{}: timestep {}: the atom ids differ from those of {}", o.dump, s.timestep, o.data));
    if (s.id.size() != snaps.front().id.size() || s.id != snaps.front().id)
      throw std::invalid_argument(fmt::format("{}: timestep {}: the atom ids differ from the first snapshot's", o.dump, s.timestep));
    io::DataSnapshot d;
    d.time = time_of(s.timestep);
    d.box = box_of(s.timestep, s.box);
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      const auto& x = s.position[i];
      const auto v = s.velocity.empty() ? std::array<double, 3>{0, 0, 0} : s.velocity[i];
      d.particles.push_back({x[0], x[1], x[2], v[0], v[1], v[2], radius_of(s, i), 0, 0, 0, 0, 0, 0, 0});
    }
    out.push_back(std::move(d));
  }
  std::filesystem::create_directories(o.out);
  std::ostringstream os;
  for (const auto& d : out) io::write_data(os, d, 17);
  io::write_file_atomically((std::filesystem::path(o.out) / "grainproof.data").string(), os.str());
  nlohmann::json j;
  j["N"] = last.id.size();
  j["source"] = {{"dump", o.dump}, {"data", o.data}, {"format", "lammps dump custom"}, {"snapshots", out.size()}, {"dt", o.dt}};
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
    j["source"]["times"] = wall_at.empty() || o.dt_given ? "timestep x dt" : "the wall file's LAMMPS times (no --dt)";
  }
  j["time"] = out.back().time;
  j["steps"] = last.timestep;
  io::write_file_atomically((std::filesystem::path(o.out) / "summary.json").string(), j.dump(1) + "\n");
  if (!o.quiet)
    std::cout << fmt::format("grainproof import lammps: {} snapshots of {} atoms from {} -> {}/grainproof.data, {}/summary.json\n",
                             out.size(), last.id.size(), o.dump, o.out, o.out);
}
}  // namespace

void register_import(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Read another engine's output into a grainproof run directory: `import lammps DUMP --out DIR`");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ImportOptions>();
  auto* lmp = cmd->add_subcommand("lammps",
                                  "LAMMPS dump custom (any column order: the ITEM: ATOMS header decides; id and x y z needed) and "
                                  "optionally its data file -> DIR/grainproof.data (MercuryDPM .data, every snapshot) + "
                                  "DIR/summary.json, read by grainproof analyze");
  lmp->add_option("dump", o->dump, "the dump file")->required();
  lmp->add_option("--data", o->data, "the LAMMPS data file of the run (radii; the reference state if the dump lacks timestep 0)");
  lmp->add_option("--out", o->out, "output directory (created if missing)")->required();
  auto* dt = lmp->add_option("--dt", o->dt,
                             "seconds per timestep for the snapshot times (default: the wall file's times, else 1: times are timesteps)");
  lmp->add_option("--walls", o->walls,
                  "the wall file of a wall run (default: grainproof.walls beside the dump, if present): the walls of "
                  "every snapshot and their forces");
  lmp->add_option("--radius", o->radius, "sphere radius (m) when neither the dump nor the data file gives one");
  lmp->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  lmp->callback([o, dt] {
    try {
      o->dt_given = dt->count() > 0;
      import_lammps(*o);
      set_exit_code(exit_ok);
    } catch (const std::invalid_argument& e) {
      std::cerr << "grainproof import lammps: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::exception& e) {
      std::cerr << "grainproof import lammps: " << e.what() << "\n";
      set_exit_code(exit_usage);
    }
  });
}

}  // namespace grainproof::cli
