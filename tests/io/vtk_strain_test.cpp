// Per-particle strain in the particle .vtu files (scene key output.vtk_strain, lib/io/vtk_strain.hpp): a slow
// periodic HCP compression writes bagi_strain / bestfit_strain close to the imposed strain at every sphere,
// exactly zero at t = 0 (the reference), and nothing of it without the key. The files are parsed back with
// Boost.PropertyTree's XML reader, a parser independent of the writer. Scene-parse errors for bad values.
// output.vtk_strain_reference = "relaxed" (VtkStrainReference): the same compression after a relaxation of
// random velocities counts from the end of the relaxation; resume across it is byte-identical; GPRUN002
// checkpoints are read or rejected clearly.
#include <gtest/gtest.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "lib/analysis/particle_strain.hpp"
#include "lib/sim/run_scene.hpp"
#include "lib/io/scene.hpp"
#include "tests/fixtures/vtk.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;
namespace pt = boost::property_tree;
using grainproof::testing::numbers;
using grainproof::testing::slurp;

struct Vtu {
  std::size_t points = 0;
  std::vector<double> xyz;                                            // 3 per point
  std::map<std::string, std::pair<int, std::vector<double>>> arrays;  // name -> (components, values)
};

Vtu read_vtu(const fs::path& p) {
  std::istringstream is(slurp(p));
  pt::ptree tree;
  pt::read_xml(is, tree);  // throws on malformed XML
  Vtu out;
  const auto& piece = tree.get_child("VTKFile.UnstructuredGrid.Piece");
  out.points = piece.get<std::size_t>("<xmlattr>.NumberOfPoints");
  out.xyz = numbers(piece.get_child("Points.DataArray").data());
  for (const auto& [tag, a] : piece.get_child("PointData")) {
    if (tag != "DataArray") continue;
    out.arrays[a.get<std::string>("<xmlattr>.Name")] = {a.get<int>("<xmlattr>.NumberOfComponents"), numbers(a.data())};
  }
  return out;
}

// 128 spheres compressed along x by 1e-6 m over a half period of 2e-2 s, ~100 wave transits of the 8 mm box
// (sound ~200 m/s), with the dashpot damping the waves: an almost affine uniaxial compression.
std::string scene(const std::string& output_extra) {
  return grainproof::testing::periodic_x_compression({.material_extra = "dashpot = 4e-2\n",
                                                      .duration = "1e-2",
                                                      .period = "2e-2",
                                                      .every = "5e-3",
                                                      .observables = "[\"box\"]",
                                                      .files = "[\"vtk\"]"}) +
         output_extra;
}

std::string fmt_index(std::size_t k) {
  std::string d = std::to_string(k);
  return "hcp_particles_" + std::string(6 - d.size(), '0') + d + ".vtu";
}

struct RunDir {
  fs::path dir;
  explicit RunDir(const std::string& tag) : dir(fs::temp_directory_path() / ("grainproof_vtk_strain_" + tag + std::to_string(::getpid()))) {
    fs::remove_all(dir);
  }
  ~RunDir() { fs::remove_all(dir); }
};

// Runs `sc` into `rd` with the default options.
sim::RunResult run_into(const io::Scene& sc, const RunDir& rd) {
  sim::RunOptions o;
  o.out_dir = rd.dir.string();
  return sim::run_scene(sc, o);
}

// The imposed strain along x (tension positive) from the first and the last box of the summary's series.
double imposed_strain(const nlohmann::json& boxes) {
  const double L0 = boxes.front()["high"][0].get<double>() - boxes.front()["low"][0].get<double>();
  const double L1 = boxes.back()["high"][0].get<double>() - boxes.back()["low"][0].get<double>();
  return (L1 - L0) / L0;
}

// Both definitions' arrays in `v`: 9 components per sphere, every strain value exactly 0 and every flag `valid`.
void expect_zero_strain(const Vtu& v, double valid, const std::string& where) {
  for (const char* n : {"bagi", "bestfit"}) {
    const auto& e = v.arrays.at(std::string(n) + "_strain");
    ASSERT_EQ(e.first, 9) << where << " " << n;
    ASSERT_EQ(e.second.size(), 9 * v.points) << where << " " << n;
    for (double x : e.second) EXPECT_EQ(x, 0.0) << where << " " << n;
    for (double x : v.arrays.at(std::string(n) + "_valid").second) EXPECT_EQ(x, valid) << where << " " << n;
  }
}

// The spheres of a .vtu file in the periodic box of its output, as lib/analysis reads them.
core::PointSet<double> vtu_points(const Vtu& v, const nlohmann::json& box) {
  core::PointSet<double> ps;
  ps.boundary = core::Boundary::periodic;
  for (std::size_t p = 0; p < v.points; ++p) ps.position.push_back({v.xyz[3 * p], v.xyz[3 * p + 1], v.xyz[3 * p + 2]});
  ps.radius.assign(v.points, 1e-3);
  for (std::size_t k = 0; k < 3; ++k) {
    ps.box_low[k] = box["low"][k].get<double>();
    ps.box_length[k] = box["high"][k].get<double>() - box["low"][k].get<double>();
  }
  return ps;
}

// The per-sphere strains of `cur` against `ref` (two .vtu files of one run, with the boxes of their outputs)
// recomputed through lib/analysis/particle_strain.hpp from the files alone.
struct Recomputed {
  analysis::ParticleStrains<double> bagi, bestfit;
  std::vector<double> tributary;
};
Recomputed recompute(const Vtu& ref, const nlohmann::json& ref_box, const Vtu& cur, const nlohmann::json& cur_box) {
  const analysis::ParticleStrainSystem<double> sys(vtu_points(ref, ref_box));
  const auto u = sys.displacement_to(vtu_points(cur, cur_box));
  return {sys.bagi_strain(u), sys.bestfit_strain(u), sys.tributary_volume()};
}

// The written arrays are exactly the recomputed strains (the same doubles in, 17 digits out).
void expect_written(const Vtu& v, const Recomputed& r) {
  for (const auto* s : {&r.bagi, &r.bestfit}) {
    const auto& e = v.arrays.at(s->name + "_strain").second;
    const auto& ok = v.arrays.at(s->name + "_valid").second;
    ASSERT_EQ(e.size(), 9 * v.points);
    for (std::size_t p = 0; p < v.points; ++p) {
      ASSERT_EQ(ok[p], 1.0) << s->name << " " << p;
      for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(e[9 * p + k], s->symmetric[p](k / 3, k % 3)) << s->name << " " << p << " " << k;
    }
  }
}

// A run of `st.scene` into `st.dir` stopped at step `stop` (a checkpoint every `checkpoint_every` s), its
// options then set to resume from the last checkpoint.
struct Stopped {
  RunDir dir;
  io::Scene scene;
  sim::RunOptions options;
};
void run_until(Stopped& st, std::int64_t stop, double checkpoint_every) {
  st.options.out_dir = st.dir.dir.string();
  st.options.checkpoint_every = checkpoint_every;
  st.options.stop_after_steps = stop;
  ASSERT_FALSE(sim::run_scene(st.scene, st.options).completed);
  st.options.stop_after_steps = -1;
  st.options.resume = true;
}

// That running `sc` with `o` throws E whose message holds every one of `parts`.
template <class E>
void expect_run_error(const io::Scene& sc, const sim::RunOptions& o, const std::vector<std::string>& parts, const std::string& why) {
  try {
    sim::run_scene(sc, o);
    FAIL() << why;
  } catch (const E& e) {
    const std::string m = e.what();
    for (const auto& part : parts) EXPECT_NE(m.find(part), std::string::npos) << m << " lacks " << part;
  }
}

TEST(VtkStrain, CompressionWritesTheImposedStrainAtEverySphere) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"bagi\", \"bestfit\"]\n"), "strain.toml");
  RunDir rd("on");
  const auto r = run_into(sc, rd);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.summary["vtk"]["strain"]["definitions"], nlohmann::json::array({"bagi", "bestfit"}));
  const auto& boxes = r.summary["series"]["box"];
  const double eps = imposed_strain(boxes);  // -1e-6 / 8e-3
  ASSERT_LT(eps, -1e-4);
  const std::size_t outputs = r.summary["vtk"]["outputs"].get<std::size_t>();
  ASSERT_GE(outputs, 3u);
  // t = 0 is the reference itself: every displacement and so every strain is exactly zero, every sphere valid.
  const Vtu first = read_vtu(rd.dir / "hcp_particles_000000.vtu");
  expect_zero_strain(first, 1.0, "t = 0");
  // The final state. Its non-affine part r_p = u_p - E x_p (u: the file's "displacement", from t = 0; x: the
  // reference points; E = diag(eps, 0, 0)) is the HCP's internal relaxation, a shift sigma of the B layers
  // against the A layers: every r_p lies within 1e-3 |sigma| of its sublattice's mean (the 1e-2 s ramp is
  // ~100 wave transits, damped: quasi-static), and |sigma| is a sizeable fraction of eps l.
  const Vtu last = read_vtu(rd.dir / fmt_index(outputs - 1));
  ASSERT_EQ(last.points, 128u);
  const double l = 2e-3 - 1e-6, layer = l * std::sqrt(2.0 / 3.0);
  const auto& u = last.arrays.at("displacement").second;
  std::vector<std::array<double, 3>> nonaffine(last.points);
  std::vector<int> sub(last.points);
  std::array<std::array<double, 3>, 2> mean{};
  for (std::size_t p = 0; p < last.points; ++p) {
    sub[p] = int(std::lround((first.xyz[3 * p + 2] - first.xyz[2]) / layer)) % 2;
    for (std::size_t k = 0; k < 3; ++k) {
      nonaffine[p][k] = u[3 * p + k] - (k == 0 ? eps * first.xyz[3 * p] : 0.0);
      mean[sub[p]][k] += nonaffine[p][k] / (last.points / 2.0);
    }
  }
  double sigma = 0;
  for (std::size_t k = 0; k < 3; ++k) sigma = std::max(sigma, std::abs(mean[1][k] - mean[0][k]));
  EXPECT_GT(sigma, 0.1 * std::abs(eps) * l);
  for (std::size_t p = 0; p < last.points; ++p)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_LT(std::abs(nonaffine[p][k] - mean[sub[p]][k]), 1e-3 * sigma) << p;
  // bagi: the per-sphere cell mean does not see such a shift (tests/analysis/particle_strain_test.cpp), so it is
  // the imposed strain at every sphere, component by component, to round-off: each displacement (~1e-6 m) is a
  // difference of positions ~1e-2 m (error ~eps 1e-2 m = 1e-18 m), over branches ~2e-3 m: ~6e-16 per term, so
  // 2e-15 absolute (1.6e-11 |eps|). A wrong component order, sign, reference or box image is off by ~|eps|.
  const auto& eb = last.arrays.at("bagi_strain").second;
  ASSERT_EQ(eb.size(), 9 * last.points);
  for (std::size_t p = 0; p < last.points; ++p)
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(eb[9 * p + k], k == 0 ? eps : 0.0, 2e-15) << p << " " << k;
  // bestfit sees the shift through the unbalanced Delaunay neighbours (a deviation of order sigma / l from E,
  // measured ~0.1 |eps|), so it is checked by recomputing it from the files alone: the reference (first file's
  // points, initial box) and the current state (last file's points, final box) through
  // lib/analysis/particle_strain.hpp give exactly the written numbers, valid at every sphere (bagi too).
  expect_written(last, recompute(first, boxes.front(), last, boxes.back()));
  const auto& ef = last.arrays.at("bestfit_strain").second;
  ASSERT_EQ(ef.size(), 9 * last.points);
  double worst = 0;
  for (std::size_t p = 0; p < last.points; ++p)
    for (std::size_t k = 0; k < 9; ++k) worst = std::max(worst, std::abs(ef[9 * p + k] - (k == 0 ? eps : 0.0)));
  EXPECT_GT(worst, 1e-3 * std::abs(eps));  // the shift is seen (else the check above would be the bagi one again)
  EXPECT_LT(worst, std::abs(eps));         // and is a fraction of the strain
}

// Without the key nothing is computed (no strain entry in the summary) and nothing written: the .vtu holds
// the four standard arrays only.
TEST(VtkStrain, WithoutTheKeyNoStrainIsComputedOrWritten) {
  const auto sc = io::parse_scene(scene(""), "plain.toml");
  EXPECT_TRUE(sc.output.vtk_strain.empty());
  RunDir rd("off");
  const auto r = run_into(sc, rd);
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.summary["vtk"].contains("strain"));
  const Vtu v = read_vtu(rd.dir / fmt_index(r.summary["vtk"]["outputs"].get<std::size_t>() - 1));
  std::vector<std::string> names;
  for (const auto& [n, a] : v.arrays) names.push_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"displacement", "id", "radius", "velocity"}));
}

// One definition only: only its two arrays.
TEST(VtkStrain, OnlyTheAskedDefinitionIsWritten) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"bestfit\"]\n"), "one.toml");
  RunDir rd("one");
  const auto r = run_into(sc, rd);
  ASSERT_TRUE(r.completed);
  const Vtu v = read_vtu(rd.dir / fmt_index(0));
  EXPECT_EQ(v.arrays.count("bestfit_strain"), 1u);
  EXPECT_EQ(v.arrays.count("bestfit_valid"), 1u);
  EXPECT_EQ(v.arrays.count("bagi_strain"), 0u);
  EXPECT_EQ(v.arrays.count("bagi_valid"), 0u);
}

// A run stopped after a checkpoint and resumed writes the same strains, bit for bit, as the uninterrupted run:
// the reference (the initial state) is rebuilt from the scene, not stored in the checkpoint.
TEST(VtkStrain, ResumedRunWritesTheSameStrains) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"bagi\", \"bestfit\"]\n"), "resume.toml");
  RunDir whole("whole");
  const auto r = run_into(sc, whole);
  ASSERT_TRUE(r.completed);
  Stopped parts{RunDir("parts"), sc, {}};
  run_until(parts, r.steps * 2 / 3, 3e-3);
  const auto rr = sim::run_scene(parts.scene, parts.options);
  ASSERT_TRUE(rr.completed);
  ASSERT_GT(rr.resumed_from_step, 0);
  const std::size_t outputs = r.summary["vtk"]["outputs"].get<std::size_t>();
  ASSERT_EQ(rr.summary["vtk"]["outputs"].get<std::size_t>(), outputs);
  const Vtu a = read_vtu(whole.dir / fmt_index(outputs - 1)), b = read_vtu(parts.dir.dir / fmt_index(outputs - 1));
  for (const char* n : {"bagi_strain", "bestfit_strain", "bagi_valid", "bestfit_valid"}) {
    EXPECT_EQ(a.arrays.at(n).second, b.arrays.at(n).second) << n;
    EXPECT_FALSE(a.arrays.at(n).second.empty()) << n;
  }
}

// ---- output.vtk_strain_reference: the same compression after a relaxation of random velocities --------------
// The spheres start on the lattice with random velocities of 1e-3 m/s (no net momentum); [relax] ends at the
// first check (every 1e-3 s, the output interval, so the output at that step is the reference itself) where the
// kinetic energy is below the bound, and the x+ compression starts from there.
std::string relax_scene(const std::string& output_extra) {
  std::string s = scene("vtk_strain = [\"bagi\", \"bestfit\"]\n" + output_extra);
  s.replace(s.find("[[load]]"), 8, R"([initial]
random_velocity = 1e-3
seed = 7
[relax]
kinetic_energy_below = 1e-16
time_limit = 1.0
check_every = 1e-3
[[load]])");
  s.replace(s.find("every = 5e-3"), 12, "every = 1e-3");
  s.replace(s.find("observables = [\"box\"]"), 21, "observables = [\"box\", \"energy\"]");
  return s;
}

// The .pvd's particle files in order, with their times.
std::vector<std::pair<double, std::string>> pvd_particles(const fs::path& pvd) {
  std::istringstream is(slurp(pvd));
  pt::ptree tree;
  pt::read_xml(is, tree);
  std::vector<std::pair<double, std::string>> out;
  for (const auto& [tag, d] : tree.get_child("VTKFile.Collection"))
    if (tag == "DataSet" && d.get<int>("<xmlattr>.part") == 0)
      out.push_back({d.get<double>("<xmlattr>.timestep"), d.get<std::string>("<xmlattr>.file")});
  return out;
}

struct RelaxRun {
  explicit RelaxRun(const std::string& tag) : dir(tag) {}
  RunDir dir;
  sim::RunResult result;
  std::vector<std::pair<double, std::string>> files;  // (time, .vtu) per output
  std::size_t reference = 0;                          // index of the output at the end of the relaxation
};

void run_relax(RelaxRun& r, const std::string& reference_line) {
  r.result = run_into(io::parse_scene(relax_scene(reference_line), "relax.toml"), r.dir);
  ASSERT_TRUE(r.result.completed);
  r.files = pvd_particles(r.dir.dir / "hcp.pvd");
  const double t_relax = r.result.summary["relaxed_at"].get<double>();
  r.reference = r.files.size();
  for (std::size_t k = 0; k < r.files.size(); ++k)
    if (r.files[k].first == t_relax) r.reference = k;
  ASSERT_LT(r.reference, r.files.size()) << "no output at the end of the relaxation, t = " << t_relax;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(VtkStrainReference, RelaxedCountsFromTheEndOfTheRelaxation) {
  RelaxRun rel("rel"), ini("ini");
  run_relax(rel, "vtk_strain_reference = \"relaxed\"\n");
  run_relax(ini, "");
  const auto& s = rel.result.summary;
  const double t_relax = s["relaxed_at"].get<double>();
  ASSERT_GT(t_relax, 0.0);
  EXPECT_EQ(s["vtk"]["strain"]["reference"], "relaxed");
  EXPECT_EQ(s["vtk"]["strain"]["reference_time"].get<double>(), t_relax);
  EXPECT_EQ(ini.result.summary["vtk"]["strain"]["reference"], "initial");
  EXPECT_EQ(ini.result.summary["vtk"]["strain"]["reference_time"].get<double>(), 0.0);
  // The reference key changes what is written, not the run: the same outputs at the same times.
  ASSERT_EQ(rel.files, ini.files);
  ASSERT_EQ(rel.reference, ini.reference);
  ASSERT_GE(rel.reference, 1u);                     // at least one output during the relaxation
  ASSERT_GE(rel.files.size(), rel.reference + 3u);  // and some under load
  const auto& boxes = s["series"]["box"];
  ASSERT_EQ(boxes.size(), rel.files.size());
  // During the relaxation: the arrays are there, every sphere not computable, zeros.
  for (std::size_t k = 0; k < rel.reference; ++k)
    expect_zero_strain(read_vtu(rel.dir.dir / rel.files[k].second), 0.0, "output " + std::to_string(k));
  // The output at the end of the relaxation is the reference: exactly zero strain, every sphere valid. The
  // "initial" run writes there the relaxation's own strain (the residual of the random velocities, ~1e-9,
  // against round-off 2e-15: see CompressionWritesTheImposedStrainAtEverySphere), recomputed exactly from
  // its t = 0 file.
  const Vtu ref = read_vtu(rel.dir.dir / rel.files[rel.reference].second);
  expect_zero_strain(ref, 1.0, "the reference output");
  const Vtu ini0 = read_vtu(ini.dir.dir / ini.files.front().second), ini_ref = read_vtu(ini.dir.dir / ini.files[ini.reference].second);
  EXPECT_EQ(ini_ref.xyz, ref.xyz);  // the same state
  expect_written(ini_ref, recompute(ini0, boxes.front(), ini_ref, boxes[ini.reference]));
  const double relaxation_part = max_abs(ini_ref.arrays.at("bagi_strain").second);
  EXPECT_GT(relaxation_part, 1e-6 * 1e-6 / 8e-3);  // ~1e-9 measured; > 1e-10, so far above round-off
  // The final output: "relaxed" writes the strain from the reference output's state, "initial" from t = 0,
  // each exactly as recomputed from its files.
  const Vtu rl = read_vtu(rel.dir.dir / rel.files.back().second), il = read_vtu(ini.dir.dir / ini.files.back().second);
  EXPECT_EQ(rl.xyz, il.xyz);
  const Recomputed from_relaxed = recompute(ref, boxes[rel.reference], rl, boxes.back());
  const Recomputed from_initial = recompute(ini0, boxes.front(), il, boxes.back());
  expect_written(rl, from_relaxed);
  expect_written(il, from_initial);
  EXPECT_NE(rl.arrays.at("bagi_strain").second, il.arrays.at("bagi_strain").second);
  EXPECT_NE(rl.arrays.at("bestfit_strain").second, il.arrays.at("bestfit_strain").second);
  // Both against the imposed strain: the box does not move during the relaxation (the loads start after it),
  // so both references have the initial box and the imposed strain from either is eps = (L1 - L0) / L0. The
  // tributary-volume mean of bagi is the global Bagi strain (eq. 21), which in a periodic box is the box
  // strain whatever the periodic fluctuation (the relaxation's residual, the B-against-A shift): eps to
  // round-off for both references (2e-15 absolute: the per-term bound of the first test; a mean does not
  // grow it). A wrong reference box or image shows as a deviation ~|eps|.
  EXPECT_EQ(boxes[rel.reference], boxes.front());
  const double eps = imposed_strain(boxes);
  ASSERT_LT(eps, -1e-4);
  for (const auto* r : {&from_relaxed, &from_initial}) {
    math::Mat3<double> mean;
    double V = 0;
    for (std::size_t p = 0; p < r->tributary.size(); ++p) mean += r->bagi.symmetric[p] * r->tributary[p], V += r->tributary[p];
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(mean(k / 3, k % 3) / V, k == 0 ? eps : 0.0, 2e-15) << k;
  }
  // Per sphere, "initial" is the imposed strain to the final residual of the relaxation's waves (measured
  // 3e-12; 1e-10 bounds it and is far below the relaxation part); "relaxed" is not: the perfect lattice at
  // t = 0 and the relaxed state (perturbed by the residual) split the HCP's degenerate octahedra differently,
  // and the per-sphere bagi mean sees the B-against-A shift through the split (measured 2e-6 ~ 0.016 |eps|).
  for (std::size_t p = 0; p < il.points; ++p)
    for (std::size_t k = 0; k < 9; ++k)
      EXPECT_NEAR(from_initial.bagi.symmetric[p](k / 3, k % 3), k == 0 ? eps : 0.0, 1e-10) << p << " " << k;
}

// A run stopped and resumed writes the same files, byte for byte, as the uninterrupted run, whether the
// checkpoint is before the end of the relaxation (the resumed run makes the reference), at it, or after it
// (the checkpoint holds the reference's points).
std::map<std::string, std::string> outputs_of(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n == "summary.json") {
      auto j = nlohmann::json::parse(slurp(e.path()));
      j.erase("wall_seconds");
      m[n] = j.dump();
    } else {
      m[n] = slurp(e.path());
    }
  }
  return m;
}

// The relaxation scenes' checkpoint interval: 1e-3 s, every 2500 steps, the output interval.
constexpr double kRelaxCheckpoint = 1e-3;

TEST(VtkStrainReference, ResumeAcrossTheRelaxationIsByteIdentical) {
  const auto sc = io::parse_scene(relax_scene("vtk_strain_reference = \"relaxed\"\n"), "resume.toml");
  RunDir whole("rwhole");
  const auto r = run_into(sc, whole);
  ASSERT_TRUE(r.completed);
  const auto expected = outputs_of(whole.dir);
  ASSERT_GT(expected.size(), 30u);
  const std::int64_t relax_end = std::llround(r.summary["relaxed_at"].get<double>() / r.summary["dt"].get<double>());
  const std::int64_t every = std::llround(1e-3 / r.summary["dt"].get<double>());
  ASSERT_EQ(relax_end % every, 0);
  // checkpoint during the relaxation, at its end, after it
  for (const std::int64_t stop : {relax_end - every / 2, relax_end + every / 2, relax_end + 3 * every / 2}) {
    Stopped st{RunDir("rpart" + std::to_string(stop)), sc, {}};
    run_until(st, stop, kRelaxCheckpoint);
    const auto rr = sim::run_scene(st.scene, st.options);
    ASSERT_TRUE(rr.completed);
    EXPECT_EQ(rr.resumed_from_step, (stop / every) * every);
    const auto got = outputs_of(st.dir.dir);
    ASSERT_EQ(got.size(), expected.size()) << stop;
    for (const auto& [name, text] : expected) EXPECT_TRUE(got.count(name) && got.at(name) == text) << name << " after a stop at " << stop;
  }
}

// A GPRUN002 checkpoint (the layout before the reference block: no flag byte) is still read: before the end
// of the relaxation it resumes to the same files; after it, with "relaxed", it lacks the reference and is
// rejected naming the version and the key.
TEST(VtkStrainReference, Version002CheckpointsAreReadOrRejectedClearly) {
  const auto sc = io::parse_scene(relax_scene("vtk_strain_reference = \"relaxed\"\n"), "v002.toml");
  RunDir whole("v2whole");
  const auto r = run_into(sc, whole);
  ASSERT_TRUE(r.completed);
  const double dt = r.summary["dt"].get<double>();
  const std::int64_t relax_end = std::llround(r.summary["relaxed_at"].get<double>() / dt), every = std::llround(1e-3 / dt);
  // the 003 layout: magic, phase (1), relax_end (8), relaxed_at (8), three file offsets (24), series, VTK list, flag
  auto to_002 = [](const fs::path& ck) {
    std::string b = slurp(ck);
    ASSERT_EQ(b.substr(0, 8), "GPRUN003");
    std::size_t at = 8 + 1 + 8 + 8 + 24;
    for (int k = 0; k < 2; ++k) {
      std::uint64_t len = 0;
      std::memcpy(&len, b.data() + at, 8);
      at += 8 + len;
    }
    const bool ref = b[at] != 0;
    const std::size_t block = 1 + (ref ? 8 + 6 * 8 + 128 * 3 * 8 : 0);  // flag, N, box, positions (double)
    b.erase(at, block);
    b.replace(0, 8, "GPRUN002");
    std::ofstream(ck, std::ios::binary) << b;
  };
  {
    Stopped st{RunDir("v2before"), sc, {}};
    run_until(st, relax_end - every / 2, kRelaxCheckpoint);
    to_002(st.dir.dir / "checkpoint.bin");
    ASSERT_TRUE(sim::run_scene(st.scene, st.options).completed);
    EXPECT_EQ(outputs_of(st.dir.dir), outputs_of(whole.dir));
  }
  {
    Stopped st{RunDir("v2after"), sc, {}};
    run_until(st, relax_end + 3 * every / 2, kRelaxCheckpoint);
    to_002(st.dir.dir / "checkpoint.bin");
    expect_run_error<std::runtime_error>(st.scene, st.options,
                                         {"checkpoint.bin", "GPRUN002", "output.vtk_strain_reference = \"relaxed\"", "without --resume"},
                                         "a 002 checkpoint after the relaxation resumed without its reference");
  }
  // and a 003 checkpoint with a relaxed reference does not resume a scene that asks for "initial"
  {
    Stopped st{RunDir("v3mismatch"), sc, {}};
    run_until(st, relax_end + 3 * every / 2, kRelaxCheckpoint);
    st.scene = io::parse_scene(relax_scene(""), "v002.toml");
    expect_run_error<std::runtime_error>(st.scene, st.options, {"output.vtk_strain_reference = \"initial\""},
                                         "a relaxed reference resumed a scene with the initial one");
  }
}

void expect_error(const std::string& extra, const std::vector<std::string>& parts, const std::string& files = "") {
  std::string text = scene(extra);
  if (!files.empty()) text.replace(text.find("files = [\"vtk\"]"), 15, files);
  try {
    io::parse_scene(text, "bad.toml");
    FAIL() << "no error for " << extra;
  } catch (const std::invalid_argument& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " lacks " << p;
  }
}

TEST(VtkStrain, BadValuesAreRejectedNamingKeyValueAndRule) {
  expect_error("vtk_strain = [\"bagi\", \"satake\"]\n",
               {"bad.toml", "output.vtk_strain = \"satake\"", "must be one of \"bagi\", \"bestfit\""});
  expect_error("vtk_strain = [\"best_fit\"]\n", {"output.vtk_strain = \"best_fit\"", "did you mean \"bestfit\""});  // one spelling: bestfit
  expect_error("vtk_strain = \"bagi\"\n", {"output.vtk_strain = \"bagi\"", "must be an array of strings"});
  expect_error("vtk_strain = [\"bagi\", \"bagi\"]\n", {"output.vtk_strain = \"bagi\"", "listed twice"});
  expect_error("vtk_strain = [\"bagi\"]\n", {"output.vtk_strain", "needs \"vtk\" in output.files"}, "files = [\"data\"]");
  expect_error("vtk_strains = [\"bagi\"]\n", {"output.vtk_strains", "did you mean output.vtk_strain?"});
}

TEST(VtkStrainReference, BadValuesAreRejectedNamingKeyValueAndRule) {
  const std::string strain = "vtk_strain = [\"bagi\"]\n";
  // scene() has no [relax]
  expect_error(strain + "vtk_strain_reference = \"relaxed\"\n",
               {"bad.toml", "output.vtk_strain_reference = \"relaxed\"", "needs a [relax] table"});
  expect_error(strain + "vtk_strain_reference = \"relax\"\n",
               {"output.vtk_strain_reference = \"relax\"", "must be one of \"initial\", \"relaxed\"", "did you mean \"relaxed\""});
  expect_error(strain + "vtk_strain_reference = 0\n", {"output.vtk_strain_reference = 0", "must be a string"});
  expect_error("vtk_strain_reference = \"initial\"\n", {"output.vtk_strain_reference = \"initial\"", "needs output.vtk_strain"});
  try {  // with [relax] both values parse, the default being "initial"
    EXPECT_EQ(io::parse_scene(relax_scene(""), "ok.toml").output.vtk_strain_reference, "initial");
    EXPECT_EQ(io::parse_scene(relax_scene("vtk_strain_reference = \"relaxed\"\n"), "ok.toml").output.vtk_strain_reference, "relaxed");
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  // a scene built in code is checked by the runner too
  auto sc = io::parse_scene(scene(strain), "code.toml");
  sc.output.vtk_strain_reference = "relaxed";
  RunDir rd("code");
  sim::RunOptions o;
  o.out_dir = rd.dir.string();
  expect_run_error<std::invalid_argument>(sc, o, {"output.vtk_strain_reference = \"relaxed\": needs a [relax] table"},
                                          "relaxed without [relax] ran");
}

}  // namespace
