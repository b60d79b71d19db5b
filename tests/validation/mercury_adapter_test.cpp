// The MercuryDPM file-only adapter (lib/validation/mercury_adapter.hpp) on files written by grainproof in
// MercuryDPM's layout: a grainproof run's states at the protocol's sample steps as .data, .ene and .fstat
// (io::write_data, write_ene, write_fstat), judged through the adapter, give the verdicts of the direct run -- and
// the position-only observables (strains, wall spans) the same numbers, bit for bit (17 digits round-trip a double).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "lib/dem/engine.hpp"
#include "lib/io/mercury.hpp"
#include "lib/sim/probe.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/engine_compare.hpp"
#include "lib/validation/imported_run.hpp"
#include "lib/validation/mercury_adapter.hpp"
#include "lib/validation/runner.hpp"

namespace gv = grainproof::validation;
namespace dem = grainproof::dem;
namespace io = grainproof::io;
namespace sim = grainproof::sim;
namespace fs = std::filesystem;

namespace {

const std::string root = GRAINPROOF_SOURCE_DIR;

// Writes MercuryDPM files of each run of the case into the adapter's layout while the runner runs it on grainproof:
// every relaxation check, the run start and every step of the run phase that the protocol samples.
class MercuryWriter {
 public:
  MercuryWriter(const gv::Case& c, std::string dir, bool side_files) : c_(c), dir_(std::move(dir)), side_(side_files) {}
  sim::Probe probe() {
    return [this](sim::Event ev, sim::EngineRef ref) {
      const auto* e = std::get<const dem::Engine<double>*>(ref);
      if (ev == sim::Event::start) {
        ++n_;
        data_.str(""), ene_.str(""), fstat_.str("");
        io::write_ene_header(ene_);
        last_ = -1;
        if (c_.runs.size() >= static_cast<std::size_t>(n_)) write(*e);
      }
      if (ev == sim::Event::relax_check) write(*e);
      if (ev == sim::Event::run_start) {
        const io::Scene sc = scene_of(*e);
        wanted_.clear();
        for (const auto s : gv::sample_steps(c_, sc, e->steps())) wanted_.insert(s);
        write(*e);
      }
      if (ev == sim::Event::step && wanted_.count(e->steps())) write(*e);
      if (ev == sim::Event::end) flush();
    };
  }

 private:
  io::Scene scene_of(const dem::Engine<double>&) const {
    // the case's scene with its overrides, as the runner builds it (these cases have no sweep)
    return sc_;
  }
  void write(const dem::Engine<double>& e) {
    if (e.steps() == last_) return;
    last_ = e.steps();
    io::DataSnapshot d;
    d.time = e.time();
    const auto lo = e.box_low(), hi = e.box_high();
    d.box = {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    for (std::size_t i = 0; i < e.size(); ++i) {
      const auto x = e.wrapped_position(i), v = e.velocity(i);
      d.particles.push_back({x[0], x[1], x[2], v[0], v[1], v[2], e.radius(), 0, 0, 0, 0, 0, 0, 0});
    }
    io::write_data(data_, d, 17);
    io::write_ene(ene_, {e.time(), 0, e.kinetic_energy(), 0, e.potential_energy(), {0, 0, 0}}, 17);
    io::FstatSnapshot f;
    f.time = e.time();
    f.box = d.box;
    f.rmin = f.rmax = e.radius();
    for (const auto& ct : e.contacts()) {
      if (ct.j < 0) continue;
      io::FstatContact k;
      k.time = e.time(), k.i = static_cast<long>(ct.i), k.j = ct.j, k.delta = ct.overlap, k.fn = ct.force;
      k.normal = {-ct.normal[0], -ct.normal[1], -ct.normal[2]};  // MercuryDPM: from j to i
      f.contacts.push_back(k);
      std::swap(k.i, k.j);
      k.normal = {ct.normal[0], ct.normal[1], ct.normal[2]};
      f.contacts.push_back(k);
    }
    io::write_fstat(fstat_, f, 17);
  }
  void flush() {
    const std::string label = fs::path(c_.runs[static_cast<std::size_t>(n_ - 1)].scene).stem().string();
    const fs::path d = gv::mercury_run_dir(dir_, c_.name, n_, label);
    fs::create_directories(d);
    std::ofstream(d / "run.data") << data_.str();
    if (side_) std::ofstream(d / "run.ene") << ene_.str(), std::ofstream(d / "run.fstat") << fstat_.str();
  }

 public:
  io::Scene sc_;

 private:
  const gv::Case& c_;
  std::string dir_;
  bool side_;
  int n_ = 0;
  std::int64_t last_ = -1;
  std::set<std::int64_t> wanted_;
  std::ostringstream data_, ene_, fstat_;
};

void expect_same_verdicts(const std::string& name, bool side_files) {
  const auto c = gv::load_case(root + "/verify/cases/" + name + ".toml");
  const std::string dir =
      (fs::temp_directory_path() / "grainproof_mercury_adapter_test" / (name + (side_files ? "_with_side" : "_data_only")))
          .string();  // one per test: ctest runs them in parallel
  fs::remove_all(dir);
  MercuryWriter writer(c, dir, side_files);
  writer.sc_ = gv::run_scene(c, 0, 0, {root, {}});
  gv::RunnerOptions direct{root, writer.probe()};
  const auto ours = gv::run_case(c, direct);
  ASSERT_TRUE(ours.pass) << ours.failure;
  const auto adapter = gv::mercury_files_adapter(dir);
  gv::RunnerOptions o{root, {}};
  o.engine = adapter.get();
  const auto theirs = gv::run_case(c, o);
  EXPECT_EQ(theirs.engine, "mercurydpm-files");
  EXPECT_TRUE(theirs.failure.empty()) << theirs.failure;
  EXPECT_TRUE(theirs.not_run.empty()) << theirs.not_run;
  ASSERT_EQ(theirs.checks.size(), ours.checks.size());
  for (std::size_t i = 0; i < ours.checks.size(); ++i) {
    EXPECT_EQ(theirs.checks[i].pass, ours.checks[i].pass) << ours.checks[i].check->observable;
    // positions round-trip (17 digits), and these observables read positions only: the same number
    EXPECT_EQ(theirs.checks[i].simulated_decimal, ours.checks[i].simulated_decimal) << ours.checks[i].check->observable;
  }
  EXPECT_FALSE(gv::where_they_part(ours, theirs).parts);
}

}  // namespace

TEST(MercuryFilesAdapter, PeriodicStrainCaseGivesTheDirectRunsVerdicts) { expect_same_verdicts("table23_quick_x", true); }

TEST(MercuryFilesAdapter, WallCaseWithRelaxationGivesTheDirectRunsVerdicts) { expect_same_verdicts("table23_W_quick_x", true); }

TEST(MercuryFilesAdapter, DataFileAloneIsEnough) { expect_same_verdicts("table23_quick_x", false); }

TEST(MercuryFilesAdapter, MissingFilesAndStatesAreNamed) {
  const auto c = gv::load_case(root + "/verify/cases/table23_quick_x.toml");
  const std::string dir = (fs::temp_directory_path() / "grainproof_mercury_adapter_test" / "missing").string();
  fs::remove_all(dir);
  const auto adapter = gv::mercury_files_adapter(dir);
  gv::RunnerOptions o{root, {}};
  o.engine = adapter.get();
  const auto r = gv::run_case(c, o);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.failure.find("no such run directory"), std::string::npos) << r.failure;
  // a .data file without the sample states: the first missing state is named by its time and step
  const fs::path d = gv::mercury_run_dir(dir, c.name, 1, "P_1000_x");
  fs::create_directories(d);
  std::ofstream(d / "run.data") << "1 0 0 0 0 1 1 1\n0.5 0.5 0.5 0 0 0 0.001 0 0 0 0 0 0 0\n";
  const auto adapter2 = gv::mercury_files_adapter(dir);
  o.engine = adapter2.get();
  const auto r2 = gv::run_case(c, o);
  EXPECT_FALSE(r2.pass);
  EXPECT_NE(r2.failure.find("run.data"), std::string::npos) << r2.failure;
}
