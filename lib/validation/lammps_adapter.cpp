#include "lib/validation/lammps_adapter.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/dem/engine.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/sim/lammps_export.hpp"
#include "lib/validation/imported_run.hpp"
#include "lib/validation/observables_static.hpp"
#include "lib/validation/run_util.hpp"

namespace grainproof::validation {

namespace {

namespace fs = std::filesystem;

// A name on PATH (or a path) as an executable file; "" when there is none.
std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  for (std::string dir; std::getline(ss, dir, ':');) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

std::string tail_of(const fs::path& file, std::size_t chars) {
  std::ifstream in(file);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return s.size() > chars ? "..." + s.substr(s.size() - chars) : s;
}

// Runs argv in dir with stdout/stderr to dir/lammps.out (OMP_NUM_THREADS=1; as root, Open MPI's consent);
// throws std::runtime_error with the tail of the log when it fails.
void run_in_dir(const std::vector<std::string>& argv, const fs::path& dir) {
  const fs::path out = dir / "lammps.out";
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("LAMMPS: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, 1), dup2(fd, 2), close(fd);
    setenv("OMP_NUM_THREADS", "1", 1);
    if (geteuid() == 0) setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1), setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("LAMMPS: waitpid failed: ") + std::strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  std::string cmd;
  for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
  throw std::runtime_error(fmt::format("LAMMPS failed ({}) in {}: {}\n{}{}",
                                       WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : "signal", dir.string(), cmd,
                                       tail_of(out, 800), tail_of(dir / "log.lammps", 800)));
}

std::string file_name_of(const std::string& label) {
  std::string s;
  for (char ch : label) s += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_' ? ch : '_';
  return s;
}

class LammpsAdapter final : public EngineAdapter {
 public:
  explicit LammpsAdapter(LammpsAdapterOptions o) : o_(std::move(o)) {
    if (o_.np < 1) throw std::invalid_argument("--np " + std::to_string(o_.np) + ": must be >= 1 (MPI ranks)");
    if (o_.work.empty()) throw std::invalid_argument("LAMMPS adapter: the work directory is empty");
  }
  std::string name() const override { return "lammps"; }
  std::vector<std::string> known_differences(const io::Scene& sc) const override { return lammps_known_differences(sc); }

  std::string cannot_run(const Case& c, const io::Scene& sc) const override {
    if (sc.precision != math::Precision::double_)
      return fmt::format("precision {}: LAMMPS computes in double only", math::precision_name(sc.precision));
    if (!c.expect_error.empty())
      return "the case expects grainproof's engine to refuse the run (\"" + c.expect_error +
             "\"): a check of grainproof's stability guard, not of a trajectory; LAMMPS has no such guard";
    if (static_detail::names(c, {"peak_rss"})) return "peak_rss_bytes measures grainproof's own process, not a trajectory";
    try {
      (void)sim::lammps_deck(lammps_scene(c, sc));
    } catch (const std::invalid_argument& e) {
      return std::string("the LAMMPS export refuses the scene: ") + e.what();
    }
    return "";
  }

  void measure(const Case& c, const io::Scene& sc, const RunnerOptions&, RunRecord& rec,
               std::map<std::string, double>& vars) const override {
    auto t0 = Clock::now();
    const io::Scene lsc = lammps_scene(c, sc);
    const fs::path dir = run_dir(c, rec.label);
    fs::remove_all(dir);
    sim::LammpsExportOptions eo;
    eo.samples = std::max(1, c.samples);
    const sim::LammpsDeck deck = sim::export_lammps(lsc, dir.string(), eo);  // the engine's initial state, 17 digits
    const double radius = lsc.system.radius;
    rec.stages.push_back({"LAMMPS export (deck and data file of the engine's initial state)", since(t0), 0});

    auto t1 = Clock::now();
    std::vector<std::string> argv;
    const std::string lmp = find_executable(o_.lmp);
    if (lmp.empty()) throw std::runtime_error(lammps_missing(o_));
    if (o_.np > 1) argv = {o_.mpirun, "-np", std::to_string(o_.np), "--oversubscribe"};
    if (o_.np > 1 && geteuid() == 0) argv.push_back("--allow-run-as-root");
    argv.push_back(lmp);
    for (const char* a : {"-in", "in.grainproof", "-log", "log.lammps", "-screen", "none"}) argv.emplace_back(a);
    run_in_dir(argv, dir);
    rec.stages.push_back({fmt::format("LAMMPS run ({}{} -in in.grainproof, {})",
                                      o_.np > 1 ? "mpirun -np " + std::to_string(o_.np) + " " : "", o_.lmp, dir.string()),
                          since(t1), 0});

    auto t2 = Clock::now();
    ImportedRun run;
    run.source = (dir / eo.samples_name).string();
    for (const auto& snap : io::read_lammps_dump_file(run.source)) run.run.push_back(raw_state(snap, radius, run.source));
    if (lsc.relax.enabled) {
      const std::string relax = (dir / eo.relax_dump_name).string();
      for (const auto& snap : io::read_lammps_dump_file(relax)) run.relax.push_back(raw_state(snap, radius, relax));
      run.source += " and " + relax;
    }
    rec.stages.push_back({fmt::format("LAMMPS dumps read ({} states)", run.relax.size() + run.run.size()), since(t2), 0});
    measure_imported(c, lsc, run, rec, vars);
    rec.stages.push_back({fmt::format("LAMMPS deck: {} steps of relaxation at most, {} of the run phase, dt = {} s",
                                      deck.mapping.relax_steps, deck.mapping.run_steps, deck.mapping.dt),
                          0, 0});
  }

 private:
  // The scene LAMMPS runs: a case without dynamics runs 0 steps (the exported state is measured after `run 0`).
  static io::Scene lammps_scene(const Case& c, const io::Scene& sc) {
    io::Scene s = sc;
    if (!c.dynamics) {
      s.duration = 0;
      s.relax.enabled = false;
    }
    return s;
  }

  fs::path run_dir(const Case& c, const std::string& label) const {
    std::lock_guard<std::mutex> lock(m_);
    const int n = ++runs_[c.name];
    return fs::path(o_.work) / file_name_of(c.name) / fmt::format("{}_{}", n, file_name_of(label));
  }

  // A dump snapshot as a raw state: ids 1..N in order, the radius the scene's.
  static RawState raw_state(const io::LammpsSnapshot& s, double radius, const std::string& file) {
    RawState r;
    r.step = s.timestep;
    r.box = s.box;
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      if (s.id[i] != static_cast<long>(i + 1))
        throw std::runtime_error(fmt::format("{}: timestep {}: atom ids are not 1..N (id {} at row {})", file, s.timestep, s.id[i], i + 1));
      if (!s.radius.empty() && std::abs(s.radius[i] - radius) > 1e-15 * radius)
        throw std::runtime_error(
            fmt::format("{}: timestep {}: radius of atom {} is {}, the scene's is {}", file, s.timestep, i + 1, s.radius[i], radius));
      r.position.push_back({s.position[i][0], s.position[i][1], s.position[i][2]});
      if (!s.velocity.empty()) r.velocity.push_back({s.velocity[i][0], s.velocity[i][1], s.velocity[i][2]});
    }
    return r;
  }

  LammpsAdapterOptions o_;
  mutable std::mutex m_;
  mutable std::map<std::string, int> runs_;
};

}  // namespace

std::string lammps_missing(const LammpsAdapterOptions& o) {
  if (find_executable(o.lmp).empty())
    return o.lmp +
           " not found on PATH: LAMMPS is not installed (Debian: apt-get install lammps openmpi-bin; "
           "GRAINPROOF_WITH_LAMMPS=1 script/bootstrap does it)";
  if (o.np > 1 && find_executable(o.mpirun).empty())
    return o.mpirun + " not found on PATH (--np " + std::to_string(o.np) +
           "): Open MPI is not installed (Debian: apt-get install openmpi-bin), or run with --np 1";
  return "";
}

std::unique_ptr<EngineAdapter> lammps_adapter(const LammpsAdapterOptions& options) { return std::make_unique<LammpsAdapter>(options); }

std::vector<std::string> lammps_known_differences(const io::Scene& sc) {
  std::vector<std::string> out;
  const auto& spec = sc.system;
  if (spec.material.dashpot != 0 || spec.material.background_damping != 0)
    out.push_back(
        "the damper's velocity: LAMMPS' dashpot and fix viscous see the half-step velocity v(t + dt/2), grainproof's the predicted "
        "v(t + dt): an O(dt) difference in the damping force only");
  if (spec.packing.boundary == packing::BoundaryKind::periodic && !spec.loads.empty())
    out.push_back(
        "the moving box: fix deform changes the periodic box at the end of a step, grainproof before the forces: LAMMPS' box lags by one "
        "dt, "
        "a relative strain difference of about dt / (period / 2)");
  if (spec.overlap > 0)
    out.push_back(
        fmt::format("absolute positions: LAMMPS forms the overlap 2a - |x_j - x_i| from positions of size l, a relative error of about eps "
                    "l / delta = {:.1e} "
                    "(grainproof's site + displacement keeps the overlap's digits)",
                    std::numeric_limits<double>::epsilon() * (2 * spec.radius - spec.overlap) / spec.overlap));
  if (sc.relax.enabled)
    out.push_back(
        "the relaxation ends at the first check with E_kin below the threshold: a trajectory that differs slightly may end it at "
        "another check, and every later time shifts with it");
  out.push_back("the order of summation (neighbour lists, MPI ranks): round-off of a few eps per step, which a dynamic packing amplifies");
  return out;
}

}  // namespace grainproof::validation
