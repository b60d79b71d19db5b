// grainproof run SCENE.toml --out DIR: run one scene (lib/sim/run_scene.hpp); the format is in scenes/README.md.
// A progress bar with ETA on stderr when stderr is a terminal and not --quiet; --json prints
// DIR/summary.json on stdout. Exit 0 ok, 1 the run failed, 2 a bad scene or option.
#include <iostream>
#include <memory>
#include <string>

#include "lib/cli/commands.hpp"
#include "lib/cli/progress.hpp"
#include "lib/sim/run_scene.hpp"
#include "lib/io/scene.hpp"

namespace grainproof::cli {

namespace {
struct RunCmdOptions {
  std::string scene, out;
  double checkpoint_every = 0.0;
  bool resume = false;
  long long stop_after_steps = -1;
  bool quiet = false;
  bool json = false;
};
}  // namespace

void register_run(CLI::App& app) {
  auto o = std::make_shared<RunCmdOptions>();
  auto* cmd = app.add_subcommand("run", "Run a DEM scene (TOML, see scenes/README.md); writes DIR/summary.json and the files it asks for");
  cmd->add_option("scene", o->scene, "the scene file (TOML)")->required();
  cmd->add_option("--out", o->out, "output directory (created if missing)")->required();
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "write DIR/checkpoint.bin every this many seconds of simulated time (atomically)");
  cmd->add_flag("--resume", o->resume, "continue from DIR/checkpoint.bin (bit-identical to an uninterrupted run)");
  cmd->add_option("--stop-after-steps", o->stop_after_steps,
                  "testing: stop after this step as if the process were killed (nothing is committed)");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success, no progress bar");
  cmd->add_flag("--json", o->json, "print the summary (DIR/summary.json) as JSON on stdout instead of the one line");
  cmd->callback([o] {
    try {
      const auto scene = io::parse_scene_file(o->scene);
      sim::RunOptions ro;
      ro.out_dir = o->out;
      ro.checkpoint_every = o->checkpoint_every;
      ro.resume = o->resume;
      ro.stop_after_steps = o->stop_after_steps;
      if (o->checkpoint_every < 0) throw std::invalid_argument("--checkpoint-every must be >= 0 (s)");
      ProgressBar bar("grainproof run", "steps", !o->quiet && stderr_is_terminal());
      if (bar.enabled()) ro.progress = [&bar](std::int64_t done, std::int64_t total) { bar.update(done, total); };
      const auto res = sim::run_scene(scene, ro);
      bar.finish();
      if (o->json) {
        std::cout << (res.completed ? res.summary : nlohmann::json{{"completed", false}, {"steps", res.steps}}).dump(1) << "\n";
      } else if (!o->quiet) {
        if (res.completed)
          std::cout << "grainproof run: " << o->scene << ": " << res.steps << " steps, t = " << res.summary["time"].get<double>()
                    << " s, wrote " << o->out << "/summary.json\n";
        else
          std::cout << "grainproof run: stopped after step " << res.steps << " (--stop-after-steps); resume with --resume\n";
      }
      set_exit_code(exit_ok);
    } catch (const std::invalid_argument& e) {
      std::cerr << "grainproof run: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::exception& e) {
      std::cerr << "grainproof run: " << o->scene << ": " << e.what() << "\n";
      set_exit_code(exit_failed);
    }
  });
}

}  // namespace grainproof::cli
