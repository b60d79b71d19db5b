#include "lib/validation/mercury_adapter.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "lib/dem/engine.hpp"
#include "lib/io/mercury.hpp"
#include "lib/sim/schedule.hpp"
#include "lib/validation/imported_run.hpp"
#include "lib/validation/imported_state.hpp"
#include "lib/validation/observables_static.hpp"

namespace grainproof::validation {

namespace {

namespace fs = std::filesystem;

std::string file_name_of(const std::string& label) {
  std::string s;
  for (char ch : label) s += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_' ? ch : '_';
  return s;
}

fs::path the_data_file(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".data") found.push_back(e.path());
  if (ec) throw std::runtime_error(dir.string() + ": cannot read the run directory: " + ec.message());
  if (found.size() != 1)
    throw std::runtime_error(fmt::format("{}: {} .data files, expected one (MercuryDPM's output of this run)", dir.string(), found.size()));
  return found.front();
}

class MercuryFilesAdapter final : public EngineAdapter {
 public:
  explicit MercuryFilesAdapter(std::string dir) : dir_(std::move(dir)) {
    if (dir_.empty()) throw std::invalid_argument("MercuryDPM files adapter: the directory is empty");
  }
  std::string name() const override { return "mercurydpm-files"; }
  std::vector<std::string> known_differences(const io::Scene& sc) const override {
    std::vector<std::string> out{
        "MercuryDPM writes 10 significant digits by default: an overlap delta formed from positions of size l carries a relative error of "
        "about 1e-10 l / delta (write 17 digits with setPrecision for a fair test)",
        "the time integrator and the damper's velocity of the MercuryDPM run (its velocity Verlet damps with the half-step velocity)"};
    if (sc.relax.enabled) out.push_back("the relaxation's end is found from the imported states by the protocol's rule");
    return out;
  }
  std::string cannot_run(const Case& c, const io::Scene& sc) const override {
    if (sc.precision != math::Precision::double_)
      return fmt::format("precision {}: MercuryDPM's files hold doubles (at most 17 digits)", math::precision_name(sc.precision));
    if (!c.expect_error.empty())
      return "the case expects grainproof's engine to refuse the run (\"" + c.expect_error + "\"): a check of grainproof's stability guard";
    if (static_detail::names(c, {"peak_rss"})) return "peak_rss_bytes measures grainproof's own process, not a trajectory";
    return "";
  }

  void measure(const Case& c, const io::Scene& sc, const RunnerOptions&, RunRecord& rec,
               std::map<std::string, double>& vars) const override {
    const fs::path dir = next_dir(c, rec.label);
    if (!fs::is_directory(dir))
      throw std::runtime_error(dir.string() + ": no such run directory (the MercuryDPM output of this run: mercury_adapter.hpp)");
    const fs::path data = the_data_file(dir);
    dem::SystemSpec s0 = sc.system;
    s0.loads.clear();
    const dem::Engine<double> e0(s0);
    const double dt = e0.dt(), m = e0.mass();
    const sim::Schedule sch = sim::schedule(sc, dt);
    // each snapshot at its step; those at no step of the protocol are MercuryDPM's own output, ignored
    std::map<std::int64_t, RawState> at;
    for (const auto& d : io::read_data_file(data.string())) {
      const double steps = d.time / dt;
      const auto s = static_cast<std::int64_t>(std::llround(steps));
      if (std::abs(steps - static_cast<double>(s)) > 1e-2) continue;  // not on a step: not a state the protocol samples
      RawState r;
      r.step = s;
      r.box = {d.box[0], d.box[3], d.box[1], d.box[4], d.box[2], d.box[5]};
      for (const auto& p : d.particles) {
        r.position.push_back({p[0], p[1], p[2]});
        r.velocity.push_back({p[3], p[4], p[5]});
        if (std::abs(p[6] - e0.radius()) > 1e-9 * e0.radius())
          throw std::runtime_error(
              fmt::format("{}: time {}: radius {} differs from the scene's {}", data.string(), d.time, p[6], e0.radius()));
      }
      at[s] = std::move(r);
    }
    auto ke_of = [&](const RawState& r) {
      double s = 0;
      for (const auto& v : r.velocity) s += math::dot(v, v);
      return m * s / 2;
    };
    // the start of the run phase: the protocol's relaxation rule on the imported states
    std::int64_t rs = 0;
    if (sc.relax.enabled && c.dynamics) {
      rs = -1;
      for (const auto& [s, r] : at) {
        if (s == 0 || (s % sch.relax_check != 0 && s < sch.relax_limit)) continue;
        if (ke_of(r) < sc.relax.kinetic_energy_below || s >= sch.relax_limit) {
          rs = s;
          break;
        }
      }
      if (rs < 0)
        throw std::runtime_error(data.string() + ": no relaxation check ends the relaxation (E_kin below the threshold or the time limit)");
    }
    ImportedRun run;
    run.source = data.string();
    const auto wanted = sample_steps(c, sc, rs);
    for (const auto s : wanted) {
      const auto it = at.find(s);
      if (it == at.end())
        throw std::runtime_error(fmt::format("{}: no snapshot at time {} (step {}): the protocol samples this state", data.string(),
                                             static_cast<double>(s) * dt, s));
      if (sc.relax.enabled && c.dynamics && s <= rs) run.relax.push_back(it->second);
      if (s >= rs) run.run.push_back(it->second);
    }
    dem::SystemSpec spec = sc.system;  // the loads from the end of the relaxation, as sim::Protocol sets them
    if (sc.relax.enabled && c.dynamics)
      for (auto& ld : spec.loads) ld.start += static_cast<double>(rs) * dt;
    check_side_files(data, at, spec, e0);
    measure_imported(c, sc, run, rec, vars);
  }

 private:
  fs::path next_dir(const Case& c, const std::string& label) const {
    std::lock_guard<std::mutex> lock(m_);
    return mercury_run_dir(dir_, c.name, ++runs_[c.name], label);
  }

  // .ene and .fstat beside the .data: the same states (energies, touching pairs) at every .data time they have.
  static void check_side_files(const fs::path& data, const std::map<std::int64_t, RawState>& at, const dem::SystemSpec& spec,
                               const dem::Engine<double>& e0) {
    const ImportedConstants k{e0.radius(), e0.branch(), e0.mass(), e0.dt(), e0.wall_positions()};
    auto state = [&](const RawState& r) {
      return ImportedState(spec, k, r.step, static_cast<double>(r.step) * k.dt, r.box, r.position, r.velocity);
    };
    auto step_of = [&](double t) -> std::int64_t {
      const double s = t / k.dt;
      const auto n = static_cast<std::int64_t>(std::llround(s));
      return std::abs(s - static_cast<double>(n)) <= 1e-2 && at.count(n) ? n : -1;
    };
    const fs::path ene = fs::path(data).replace_extension(".ene"), fstat = fs::path(data).replace_extension(".fstat");
    if (fs::exists(ene))
      for (const auto& e : io::read_ene_file(ene.string())) {
        const auto s = step_of(e.time);
        if (s < 0) continue;
        const ImportedState st = state(at.at(s));
        const double ke = st.kinetic_energy(), pe = st.potential_energy(), scale = 1e-6 * (ke + pe) + 1e-300;
        if (std::abs(e.kinetic - ke) > scale || std::abs(e.elastic - pe) > scale)
          throw std::runtime_error(fmt::format("{}: time {}: E_kin {} and E_el {}, the .data state has {} and {} (to 1e-6 of their sum)",
                                               ene.string(), e.time, e.kinetic, e.elastic, ke, pe));
      }
    if (fs::exists(fstat))
      for (const auto& f : io::read_fstat_file(fstat.string())) {
        const auto s = step_of(f.time);
        if (s < 0) continue;
        const double thr = 1e-9 * k.radius;
        long file_pairs = 0, state_pairs = 0;
        for (const auto& ct : f.contacts) file_pairs += ct.j >= 0 && ct.i < ct.j && ct.delta > thr;
        const auto st = state(at.at(s));  // named: contacts() refers into it
        for (const auto& ct : st.contacts()) state_pairs += ct.j >= 0 && ct.overlap > thr;
        if (file_pairs != state_pairs)
          throw std::runtime_error(fmt::format("{}: time {}: {} touching sphere pairs, the .data state has {}", fstat.string(), f.time,
                                               file_pairs, state_pairs));
      }
  }

  std::string dir_;
  mutable std::mutex m_;
  mutable std::map<std::string, int> runs_;
};

}  // namespace

std::string mercury_run_dir(const std::string& dir, const std::string& case_name, int n, const std::string& label) {
  return (fs::path(dir) / file_name_of(case_name) / fmt::format("{}_{}", n, file_name_of(label))).string();
}

std::unique_ptr<EngineAdapter> mercury_files_adapter(const std::string& dir) { return std::make_unique<MercuryFilesAdapter>(dir); }

}  // namespace grainproof::validation
