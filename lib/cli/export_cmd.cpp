// grainproof export lammps SCENE.toml --out DIR [--forces]: the scene as a LAMMPS input deck and data file
// (lib/sim/lammps_export.hpp documents every mapping). Run it with `cd DIR && lmp -in in.grainproof` or
// `mpirun -np P lmp -in in.grainproof`. Exit 0 ok, 2 a bad scene or option, 1 an I/O failure.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "lib/cli/commands.hpp"
#include "lib/sim/lammps_export.hpp"
#include "lib/io/scene.hpp"

namespace grainproof::cli {

namespace {
struct ExportOptions {
  std::string scene, out;
  bool forces = false, quiet = false;
};
}  // namespace

void register_export(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Write a scene for another engine: `export lammps SCENE.toml --out DIR`");
  cmd->require_subcommand(1);
  auto o = std::make_shared<ExportOptions>();
  auto* lmp = cmd->add_subcommand("lammps",
                                  "LAMMPS input deck (DIR/in.grainproof) and data file (DIR/grainproof.data) of a scene: "
                                  "atom_style sphere, pair_style gran/hooke, fix deform or fix wall/gran for eq. 119, "
                                  "dump custom at the scene's output times (DIR/grainproof.dump when run)");
  lmp->add_option("scene", o->scene, "the scene file (TOML, scenes/README.md)")->required();
  lmp->add_option("--out", o->out, "output directory (created if missing)")->required();
  lmp->add_flag("--forces", o->forces, "dump fx fy fz too");
  lmp->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  lmp->callback([o] {
    try {
      const auto scene = io::parse_scene_file(o->scene);
      sim::LammpsExportOptions eo;
      eo.forces = o->forces;
      const auto d = sim::export_lammps(scene, o->out, eo);
      if (!o->quiet)
        std::cout << fmt::format(
            "grainproof export lammps: wrote {0}/{1} and {0}/{2} ({3} + {4} steps, dt = {5:.6g} s, dump every {6} steps); "
            "run: cd {0} && mpirun -np 2 lmp -in {1}\n",
            o->out, eo.input_name, eo.data_name, d.mapping.relax_steps, d.mapping.run_steps, d.mapping.dt, d.mapping.dump_every);
      set_exit_code(exit_ok);
    } catch (const std::invalid_argument& e) {
      std::cerr << "grainproof export lammps: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::exception& e) {
      std::cerr << "grainproof export lammps: " << o->scene << ": " << e.what() << "\n";
      set_exit_code(exit_failed);
    }
  });
}

}  // namespace grainproof::cli
