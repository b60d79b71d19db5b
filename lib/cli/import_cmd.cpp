// grainproof import lammps DUMP [--data DATA] --out DIR [--dt S]: a LAMMPS `dump custom` (any column order) and
// optionally its data file as a grainproof run directory (DIR/summary.json + DIR/grainproof.data, MercuryDPM
// .data with every snapshot), which `grainproof analyze --ref DIR:first --cur DIR:last` and the validation
// reader take like one of our runs. (analyze also reads the dump itself: --ref DUMP:first.)
//   time of a snapshot: timestep * --dt (default: the data file has no time step, so --dt 1 = timesteps);
//   radii: the dump's radius/diameter column, else the data file's diameters, else --radius;
//   boundary: periodic when every BOX BOUNDS flag is "pp" (summary "box"), walls when none is (summary "walls"
//     at the box faces: `grainproof export lammps` writes the box as the walls); mixed is rejected;
//   --data also gives the reference state: written as the first snapshot (time 0) when the dump has no timestep 0.
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/cli/commands.hpp"
#include "lib/io/atomic_file.hpp"
#include "lib/io/lammps_data.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/io/mercury.hpp"

namespace grainproof::cli {

namespace {
struct ImportOptions {
  std::string dump, data, out;
  double dt = 1.0, radius = 0.0;
  bool quiet = false;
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
    throw std::invalid_argument(o.dump + ": BOX BOUNDS mixes periodic and non-periodic axes (grainproof knows a periodic box or six walls)");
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
    r.box = {data->box[0], data->box[2], data->box[4], data->box[1], data->box[3], data->box[5]};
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
    d.time = static_cast<double>(s.timestep) * o.dt;
    d.box = {s.box[0], s.box[2], s.box[4], s.box[1], s.box[3], s.box[5]};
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
    for (std::size_t k = 0; k < 6; ++k) w[names[k]] = {{"position", last.box[k]}};
    j["walls"] = w;
  }
  j["time"] = out.back().time;
  j["steps"] = last.timestep;
  io::write_file_atomically((std::filesystem::path(o.out) / "summary.json").string(), j.dump(1) + "\n");
  if (!o.quiet)
    std::cout << fmt::format("grainproof import lammps: {} snapshots of {} atoms from {} -> {}/grainproof.data, {}/summary.json\n", out.size(),
                             last.id.size(), o.dump, o.out, o.out);
}
}  // namespace

void register_import(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Read another engine's output into a grainproof run directory: `import lammps DUMP --out DIR`");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ImportOptions>();
  auto* lmp = cmd->add_subcommand("lammps", "LAMMPS dump custom (any column order: the ITEM: ATOMS header decides; id and x y z needed) and "
                                            "optionally its data file -> DIR/grainproof.data (MercuryDPM .data, every snapshot) + "
                                            "DIR/summary.json, read by grainproof analyze");
  lmp->add_option("dump", o->dump, "the dump file")->required();
  lmp->add_option("--data", o->data, "the LAMMPS data file of the run (radii; the reference state if the dump lacks timestep 0)");
  lmp->add_option("--out", o->out, "output directory (created if missing)")->required();
  lmp->add_option("--dt", o->dt, "seconds per timestep for the snapshot times (default 1: times are timesteps)");
  lmp->add_option("--radius", o->radius, "sphere radius (m) when neither the dump nor the data file gives one");
  lmp->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  lmp->callback([o] {
    try {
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
