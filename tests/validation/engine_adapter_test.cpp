// The engine adapter interface (lib/validation/engine_adapter.hpp): an imported state reads as the engine whose
// state it is (contacts, energies, stress, box, walls), grainproof's adapter is the runner's default path, an
// adapter that cannot run a case has it listed with the reason, and where two engines part is found and named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <limits>
#include <string>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/engine_adapter.hpp"
#include "lib/validation/engine_compare.hpp"
#include "lib/validation/imported_state.hpp"
#include "lib/validation/lammps_adapter.hpp"
#include "lib/validation/runner.hpp"

namespace gv = grainproof::validation;
namespace dem = grainproof::dem;
namespace io = grainproof::io;

namespace {

const std::string root = GRAINPROOF_SOURCE_DIR;

// A scene file with its packing size replaced (the text must be there: the test fails otherwise).
io::Scene small_scene(const std::string& file, const std::string& from, const std::string& to) {
  std::ifstream in(root + file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error(file + ": no \"" + from + "\"");
  text.replace(at, from.size(), to);
  return io::parse_scene(text, file);
}

// The engine's state as another engine would write it: wrapped positions, velocities, the box.
gv::ImportedState imported_from(const dem::Engine<double>& e, const dem::SystemSpec& spec) {
  std::vector<grainproof::math::Vec3<double>> x, v;
  for (std::size_t i = 0; i < e.size(); ++i) x.push_back(e.wrapped_position(i)), v.push_back(e.velocity(i));
  const auto lo = e.box_low(), hi = e.box_high();
  dem::SystemSpec s0 = spec;
  s0.loads.clear();
  const dem::Engine<double> e0(s0);
  const gv::ImportedConstants k{e.radius(), e.branch(), e.mass(), e.dt(), e0.wall_positions()};
  return gv::ImportedState(spec, k, e.steps(), e.time(), {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]}, x, v);
}

// An overlap formed from absolute positions (as another engine's file gives them) carries an absolute error of a few
// eps l (|x_j - x_i| of numbers of size l); the engine's site + displacement form keeps the overlap's digits. So each
// overlap agrees to 16 eps l, the elastic energy to sum_c k delta_c 16 eps l, a stress diagonal to
// (sum_c k l 16 eps l + the same for the arm) / V; the kinetic energy (the same velocities) to the summation's
// 64 eps (the engine sums compensated).
void expect_same_state(const dem::Engine<double>& e, const gv::ImportedState& s) {
  const double eps = std::numeric_limits<double>::epsilon(), l = e.branch(), k = e.spec().material.stiffness;
  const double dx = 16 * eps * l;
  ASSERT_EQ(s.size(), e.size());
  EXPECT_EQ(s.volume(), e.volume());
  EXPECT_NEAR(s.kinetic_energy(), e.kinetic_energy(), 64 * eps * e.kinetic_energy());
  const auto ce = e.contacts();
  const auto& cs = s.contacts();
  ASSERT_EQ(cs.size(), ce.size());
  double sum_overlap = 0;
  for (const auto& a : ce) {
    sum_overlap += a.overlap;
    bool found = false;
    for (const auto& b : cs) {
      const bool same =
          (a.i == b.i && a.j == b.j) || (a.j >= 0 && b.j >= 0 && a.i == static_cast<std::size_t>(b.j) && a.j == static_cast<long>(b.i));
      if (!same) continue;
      found = true;
      EXPECT_NEAR(b.overlap, a.overlap, dx) << "contact " << a.i + 1 << "-" << a.j + 1;
    }
    EXPECT_TRUE(found) << "contact " << a.i + 1 << "-" << a.j + 1 << " of the engine is missing";
  }
  EXPECT_NEAR(s.potential_energy(), e.potential_energy(), k * dx * sum_overlap);
  const auto se = e.stress(), ss = s.stress();
  const double dsigma = 2 * k * l * dx * static_cast<double>(ce.size()) / e.volume();
  for (std::size_t q = 0; q < 3; ++q) EXPECT_NEAR(ss(q, q), se(q, q), dsigma) << "sigma_" << q + 1 << q + 1;
  for (std::size_t q = 0; q < 3; ++q) {
    EXPECT_EQ(s.box_low()[q], e.box_low()[q]);
    EXPECT_EQ(s.box_high()[q], e.box_high()[q]);
  }
}

}  // namespace

TEST(ImportedState, ReadsAsTheEngineOfAPeriodicCrystal) {
  // undamped: the dashpot would see the engine's predicted velocity, the import the file's v(t)
  auto sc = small_scene("/scenes/fig31_static_periodic.toml", "n = 6\np = 3\nq = 3", "n = 3\np = 2\nq = 2");
  sc.system.material.dashpot = 0;
  for (std::size_t i = 0; i < 48; ++i)
    sc.system.initial_velocity.push_back({1e-7 * std::sin(i + 1.0), 1e-7 * std::cos(3.0 * i), 1e-7 * std::sin(7.0 * i)});
  dem::Engine<double> e(sc.system);
  e.advance(50);
  expect_same_state(e, imported_from(e, sc.system));
}

TEST(ImportedState, ReadsAsTheEngineBetweenMovingWalls) {
  auto sc = small_scene("/scenes/table23/W_900_x.toml", "n = 10\np = 5\nq = 5", "n = 4\np = 2\nq = 2");
  sc.system.material.dashpot = 0, sc.system.material.background_damping = 0;
  for (auto& ld : sc.system.loads) ld.period = 0.004;
  dem::Engine<double> e(sc.system);
  e.advance(1500);  // the load wall has moved (eq. 119 from t = 0 here: no relaxation in a bare engine)
  const gv::ImportedState s = imported_from(e, sc.system);
  EXPECT_NE(e.wall_positions()[1], dem::Engine<double>([&] {
                                     auto s0 = sc.system;
                                     s0.loads.clear();
                                     return s0;
                                   }())
                                       .wall_positions()[1])
      << "the test must see a moved wall";
  for (std::size_t w = 0; w < 6; ++w) EXPECT_EQ(s.wall_positions()[w], e.wall_positions()[w]) << "wall " << w;
  expect_same_state(e, s);
}

TEST(EngineAdapter, GrainproofIsTheRunnersDefaultPath) {
  const auto c = gv::load_case(root + "/verify/cases/fig32_energy_density_n48.toml");
  const auto a = gv::run_case(c, {root, {}});
  gv::RunnerOptions o{root, {}};
  o.engine = &gv::grainproof_adapter();
  const auto b = gv::run_case(c, o);
  ASSERT_TRUE(a.pass) << a.failure;
  EXPECT_EQ(a.engine, "grainproof");
  ASSERT_EQ(a.checks.size(), b.checks.size());
  for (std::size_t i = 0; i < a.checks.size(); ++i) EXPECT_EQ(a.checks[i].simulated_decimal, b.checks[i].simulated_decimal);
}

TEST(EngineAdapter, LammpsListsWhatItCannotRunWithTheReason) {
  gv::LammpsAdapterOptions lo;
  lo.work = (std::filesystem::temp_directory_path() / "grainproof_engine_adapter_test").string();
  const auto lammps = gv::lammps_adapter(lo);
  // quad: LAMMPS computes in double; the case is listed, not dropped, and no check is judged
  const auto quad = gv::run_case(gv::load_case(root + "/verify/cases/fig32_energy_density_quad_n48.toml"), {root, {}, lammps.get()});
  EXPECT_FALSE(quad.pass);
  EXPECT_EQ(quad.engine, "lammps");
  EXPECT_NE(quad.not_run.find("precision quad: LAMMPS computes in double"), std::string::npos) << quad.not_run;
  EXPECT_TRUE(quad.checks.empty());
  // a case about grainproof's own stability guard
  const auto guard = gv::run_case(gv::load_case(root + "/verify/cases/dt_above_stability_limit.toml"), {root, {}, lammps.get()});
  EXPECT_NE(guard.not_run.find("stability guard"), std::string::npos) << guard.not_run;
  const auto j = gv::to_json(guard);
  EXPECT_EQ(j.at("engine"), "lammps");
  EXPECT_EQ(j.at("not_run"), guard.not_run);
  EXPECT_THROW(gv::lammps_adapter({0, "w"}), std::invalid_argument);
}

TEST(EngineCompare, NamesTheFirstCheckWhereTheEnginesPart) {
  gv::Check c1, c2;
  c1.observable = "strain_bagi_11", c1.tolerance = 1e-6;
  c2.observable = "strain_satake_11", c2.tolerance = 1e-6;
  gv::CaseResult ours, other;
  ours.pass = true, other.engine = "lammps";
  other.known_differences = {"the damper's velocity"};
  auto add = [](gv::CaseResult& r, const gv::Check& c, double sim, bool pass) {
    gv::CheckResult x;
    x.check = &c, x.run = "P_1000_x", x.simulated = sim, x.pass = pass, x.deviation = sim - 1;
    r.checks.push_back(x);
  };
  add(ours, c1, 1.0, true), add(ours, c2, 2.0, true);
  add(other, c1, 1.0, true), add(other, c2, 2.5, false);
  const auto p = gv::where_they_part(ours, other);
  EXPECT_TRUE(p.parts);
  EXPECT_EQ(p.observable, "strain_satake_11");
  EXPECT_EQ(p.check_index, 1u);
  EXPECT_EQ(p.difference, 0.25);  // (2.5 - 2) / 2, exact in binary
  EXPECT_EQ(p.largest_at, "strain_satake_11");
  EXPECT_EQ(p.causes, other.known_differences);
  EXPECT_NE(p.text.find("check 2"), std::string::npos) << p.text;
  // both pass: they do not part, the largest difference is still reported
  other.checks[1].pass = true, other.pass = true;
  EXPECT_FALSE(gv::where_they_part(ours, other).parts);
  EXPECT_EQ(gv::where_they_part(ours, other).largest_difference, 0.25);
}

TEST(LammpsAdapter, KnownDifferencesFollowTheScene) {
  auto sc = io::parse_scene_file(root + "/scenes/table23/P_1000_x.toml");
  const auto d = gv::lammps_known_differences(sc);
  auto has = [&](const std::string& s) {
    for (const auto& x : d)
      if (x.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_EQ(has("damper's velocity"), sc.system.material.dashpot != 0 || sc.system.material.background_damping != 0);
  EXPECT_TRUE(has("moving box"));  // a periodic scene with a load
  sc.system.loads.clear();
  EXPECT_FALSE([&] {
    for (const auto& x : gv::lammps_known_differences(sc))
      if (x.find("moving box") != std::string::npos) return true;
    return false;
  }());
}
