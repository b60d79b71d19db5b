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
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "lib/cli/commands.hpp"
#include "lib/io/lammps_import.hpp"

namespace grainproof::cli {

namespace {
struct ImportOptions {
  io::LammpsImportRequest request;
  bool quiet = false;
};

void import_lammps(const ImportOptions& o) {
  io::LammpsImportRequest rq = o.request;
  if (!o.quiet) rq.warn = [](const std::string& w) { std::cerr << "grainproof import lammps: warning: " << w << "\n"; };
  const io::LammpsImportResult r = io::import_lammps(rq);
  if (!o.quiet)
    std::cout << fmt::format("grainproof import lammps: {} snapshots of {} atoms from {} -> {}/grainproof.data, {}/summary.json\n",
                             r.snapshots, r.atoms, rq.dump, rq.out, rq.out);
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
  lmp->add_option("dump", o->request.dump, "the dump file")->required();
  lmp->add_option("--data", o->request.data, "the LAMMPS data file of the run (radii; the reference state if the dump lacks timestep 0)");
  lmp->add_option("--out", o->request.out, "output directory (created if missing)")->required();
  auto* dt = lmp->add_option("--dt", o->request.dt,
                             "seconds per timestep for the snapshot times (default: the wall file's times, else 1: times are timesteps)");
  lmp->add_option("--walls", o->request.walls,
                  "the wall file of a wall run (default: grainproof.walls beside the dump, if present): the walls of "
                  "every snapshot and their forces");
  lmp->add_option("--radius", o->request.radius, "sphere radius (m) when neither the dump nor the data file gives one");
  lmp->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  lmp->callback([o, dt] {
    try {
      o->request.dt_given = dt->count() > 0;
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
