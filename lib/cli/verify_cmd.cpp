// grainproof verify [--engine grainproof|lammps] [--label quick|full] [--case NAME] [--np N] [--work DIR] [--json]:
// the physics validation suite outside ctest (verify/cases/*.toml, format in verify/cases/README.md). A line per
// case on stderr (none with --quiet) and, on a terminal, a progress bar with ETA over the cases; then the summary
// table (Markdown) or the JSON of every case on stdout.
// --engine mercurydpm-files --work DIR: the same with a MercuryDPM run's files read from DIR (mercury_adapter.hpp).
// --engine lammps: every case is run on LAMMPS (lib/validation/lammps_adapter.hpp) and on grainproof's engine, both
// judged by the same checks; the table puts them side by side, lists the cases LAMMPS cannot run with the reason
// and says where the engines part (lib/validation/engine_compare.hpp).
// Exit 0 all passed (with --engine lammps: every case LAMMPS ran passed on LAMMPS; the cases it cannot run are
// listed, not counted), 1 a case failed, 2 bad usage or a bad case file, 77 (--engine lammps) LAMMPS or mpirun is
// not installed (the message says what to install; ctest treats 77 as skipped).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "lib/cli/commands.hpp"
#include "lib/cli/progress.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/engine_compare.hpp"
#include "lib/validation/lammps_adapter.hpp"
#include "lib/validation/mercury_adapter.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::cli {

namespace {
struct VerifyOptions {
  std::string label, name, cases = "verify/cases", root, engine = "grainproof", work;
  int np = 1;
  bool json = false, quiet = false;
};
constexpr int exit_engine_missing = 77;  // --engine lammps without LAMMPS (ctest: skipped)
}  // namespace

namespace {
// --engine lammps | mercurydpm-files: each case on that engine and on grainproof, side by side.
void verify_on_engine(const VerifyOptions& o, const std::vector<validation::Case>& todo, const validation::RunnerOptions& ro) {
  std::unique_ptr<validation::EngineAdapter> adapter;
  if (o.engine == "lammps") {
    validation::LammpsAdapterOptions lo;
    lo.np = o.np;
    lo.work = o.work.empty() ? (std::filesystem::path(ro.root) / "build" / "verify-lammps").string() : o.work;
    if (const std::string missing = validation::lammps_missing(lo); !missing.empty()) {
      std::cerr << "grainproof verify --engine lammps: " << missing << "\n";
      set_exit_code(exit_engine_missing);
      return;
    }
    adapter = validation::lammps_adapter(lo);
  } else {
    if (o.work.empty()) throw std::invalid_argument("--engine mercurydpm-files: give --work DIR, the directory of the MercuryDPM runs");
    adapter = validation::mercury_files_adapter(o.work);
  }
  const std::string eng = adapter->name();
  std::vector<validation::EngineComparison> results;
  ProgressBar bar("grainproof verify --engine " + eng, "cases", !o.quiet && stderr_is_terminal());
  const auto n = static_cast<std::int64_t>(todo.size());
  for (std::size_t i = 0; i < todo.size(); ++i) {
    bar.update(static_cast<std::int64_t>(i), n);
    results.push_back(validation::compare_engines(todo[i], ro, *adapter));
    const auto& r = results.back();
    bar.finish();
    if (!o.quiet) {
      std::cerr << "[" << i + 1 << "/" << todo.size() << "] " << todo[i].name << " ... ";
      if (!r.other.not_run.empty())
        std::cerr << "NOT RUN on " << eng << ": " << r.other.not_run << "\n";
      else
        std::cerr << eng << " " << (r.other.pass ? "PASS" : "FAIL") << " (" << r.other.seconds << " s), grainproof "
                  << (r.grainproof.pass ? "PASS" : "FAIL") << (r.other.failure.empty() ? "" : ": " + r.other.failure)
                  << (r.parting.parts ? "; " + r.parting.text : "") << "\n";
    }
  }
  if (o.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : results) j.push_back(validation::to_json(r));
    std::cout << j.dump(1) << "\n";
  } else {
    std::cout << validation::comparison_table(results);
  }
  const bool ok = std::all_of(results.begin(), results.end(), [](const auto& r) { return !r.other.not_run.empty() || r.other.pass; });
  set_exit_code(ok ? exit_ok : exit_failed);
}
}  // namespace

void register_verify(CLI::App& app) {
  auto o = std::make_shared<VerifyOptions>();
  auto* cmd = app.add_subcommand("verify",
                                 "Run the physics validation cases (verify/cases/*.toml): simulation against exact theory, thesis beside");
  cmd->add_option("--label", o->label, "only the cases with this label")->check(CLI::IsMember({"quick", "full"}));
  cmd->add_option("--case", o->name, "only the case with this name");
  cmd->add_option("--cases", o->cases, "the case directory (default verify/cases)");
  cmd->add_option("--root", o->root, "repository root the scene paths are relative to (default: two levels above --cases)");
  cmd->add_option("--engine", o->engine, "the engine the cases run on (default grainproof); lammps: also grainproof, side by side")
      ->check(CLI::IsMember({"grainproof", "lammps", "mercurydpm-files"}));
  cmd->add_option("--np", o->np, "--engine lammps: MPI ranks, mpirun -np N lmp (default 1: lmp without mpirun)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--work", o->work,
                  "--engine lammps: work directory of the LAMMPS runs (default: build/verify-lammps under the root); "
                  "--engine mercurydpm-files: the directory of the MercuryDPM runs (lib/validation/mercury_adapter.hpp)");
  cmd->add_flag("--json", o->json, "print the results as JSON instead of the table");
  cmd->add_flag("-q,--quiet", o->quiet, "no per-case lines and no progress bar on stderr");
  cmd->callback([o] {
    try {
      auto all = validation::load_cases(o->cases);
      std::vector<validation::Case> todo;
      for (auto& c : all)
        if ((o->label.empty() || std::count(c.labels.begin(), c.labels.end(), o->label)) && (o->name.empty() || c.name == o->name))
          todo.push_back(std::move(c));
      if (todo.empty())
        throw std::invalid_argument("no case in " + o->cases + " matches" + (o->name.empty() ? "" : " --case " + o->name) +
                                    (o->label.empty() ? "" : " --label " + o->label));
      validation::RunnerOptions ro;
      if (o->root.empty()) {
        auto dir = std::filesystem::absolute(o->cases).lexically_normal();
        if (dir.filename().empty()) dir = dir.parent_path();  // "verify/cases/"
        ro.root = dir.parent_path().parent_path().string();   // verify/cases -> the repository root
      } else {
        ro.root = o->root;
      }
      if (o->engine != "grainproof") return verify_on_engine(*o, todo, ro);
      std::vector<validation::CaseResult> results;
      ProgressBar bar("grainproof verify", "cases", !o->quiet && stderr_is_terminal());
      const auto n = static_cast<std::int64_t>(todo.size());
      for (std::size_t i = 0; i < todo.size(); ++i) {
        bar.update(static_cast<std::int64_t>(i), n);
        results.push_back(validation::run_case(todo[i], ro));
        const auto& r = results.back();
        bar.finish();
        if (!o->quiet)
          std::cerr << "[" << i + 1 << "/" << todo.size() << "] " << todo[i].name << " ... " << (r.pass ? "PASS" : "FAIL") << " ("
                    << r.seconds << " s)" << (r.failure.empty() ? "" : ": " + r.failure) << "\n";
      }
      if (o->json) {
        nlohmann::json j = nlohmann::json::array();
        for (const auto& r : results) j.push_back(validation::to_json(r));
        std::cout << j.dump(1) << "\n";
      } else {
        std::cout << validation::summary_table(results);
      }
      const bool ok = std::all_of(results.begin(), results.end(), [](const auto& r) { return r.pass; });
      set_exit_code(ok ? exit_ok : exit_failed);
    } catch (const std::invalid_argument& e) {
      std::cerr << "grainproof verify: " << e.what() << "\n";
      set_exit_code(exit_usage);
    } catch (const std::exception& e) {
      std::cerr << "grainproof verify: " << e.what() << "\n";
      set_exit_code(exit_failed);
    }
  });
}

}  // namespace grainproof::cli
