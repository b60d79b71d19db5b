// Per-particle strain in the particle .vtu files (scene key output.vtk_strain, lib/io/vtk_strain.hpp): a slow
// periodic HCP compression writes bagi_strain / best_fit_strain close to the imposed strain at every sphere,
// exactly zero at t = 0 (the reference), and nothing of it without the key. The files are parsed back with
// Boost.PropertyTree's XML reader, a parser independent of the writer. Scene-parse errors for bad values.
#include <gtest/gtest.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "lib/analysis/particle_strain.hpp"
#include "lib/io/run_scene.hpp"
#include "lib/io/scene.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;
namespace pt = boost::property_tree;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<double> numbers(const std::string& s) {
  std::istringstream is(s);
  std::vector<double> v;
  for (std::string t; is >> t;) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

struct Vtu {
  std::size_t points = 0;
  std::vector<double> xyz;  // 3 per point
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
  return R"(
[packing]
lattice = "hcp"
boundary = "periodic"
n = 4
p = 4
q = 2
radius = 1e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2
[run]
duration = 1e-2
[[load]]
boundary = "x+"
amplitude = 1e-6
period = 2e-2
[output]
every = 5e-3
observables = ["box"]
files = ["vtk"]
name = "hcp"
)" + output_extra;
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

TEST(VtkStrain, CompressionWritesTheImposedStrainAtEverySphere) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"bagi\", \"best_fit\"]\n"), "strain.toml");
  RunDir rd("on");
  io::RunOptions o;
  o.out_dir = rd.dir.string();
  const auto r = io::run_scene(sc, o);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.summary["vtk"]["strain"]["definitions"], nlohmann::json::array({"bagi", "best_fit"}));
  const auto& boxes = r.summary["series"]["box"];
  const double L0 = boxes.front()["high"][0].get<double>() - boxes.front()["low"][0].get<double>();
  const double L1 = boxes.back()["high"][0].get<double>() - boxes.back()["low"][0].get<double>();
  const double eps = (L1 - L0) / L0;  // the imposed strain (tension positive): -1e-6 / 8e-3
  ASSERT_LT(eps, -1e-4);
  const std::size_t outputs = r.summary["vtk"]["outputs"].get<std::size_t>();
  ASSERT_GE(outputs, 3u);
  // t = 0 is the reference itself: every displacement and so every strain is exactly zero, every sphere valid.
  const Vtu first = read_vtu(rd.dir / "hcp_particles_000000.vtu");
  for (const char* name : {"bagi", "best_fit"}) {
    const auto& e = first.arrays.at(std::string(name) + "_strain");
    ASSERT_EQ(e.first, 9);
    ASSERT_EQ(e.second.size(), 9 * first.points);
    for (double x : e.second) EXPECT_EQ(x, 0.0) << name;
    for (double v : first.arrays.at(std::string(name) + "_valid").second) EXPECT_EQ(v, 1.0) << name;
  }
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
  // best_fit sees the shift through the unbalanced Delaunay neighbours (a deviation of order sigma / l from E,
  // measured ~0.1 |eps|), so it is checked by recomputing it from the files alone: the reference (first file's
  // points, initial box) and the current state (last file's points, final box) through
  // lib/analysis/particle_strain.hpp give exactly the written numbers (the same doubles in, 17 digits out).
  auto points = [&](const Vtu& v, const nlohmann::json& box) {
    analysis::PointSet<double> ps;
    ps.boundary = analysis::Boundary::periodic;
    for (std::size_t p = 0; p < v.points; ++p) ps.position.push_back({v.xyz[3 * p], v.xyz[3 * p + 1], v.xyz[3 * p + 2]});
    ps.radius.assign(v.points, 1e-3);
    for (std::size_t k = 0; k < 3; ++k) {
      ps.box_low[k] = box["low"][k].get<double>();
      ps.box_length[k] = box["high"][k].get<double>() - box["low"][k].get<double>();
    }
    return ps;
  };
  const analysis::ParticleStrainSystem<double> sys(points(first, boxes.front()));
  const auto bf = sys.best_fit_strain(sys.displacement_to(points(last, boxes.back())));
  const auto& ef = last.arrays.at("best_fit_strain").second;
  const auto& vf = last.arrays.at("best_fit_valid").second;
  ASSERT_EQ(ef.size(), 9 * last.points);
  double worst = 0;
  for (std::size_t p = 0; p < last.points; ++p) {
    EXPECT_EQ(vf[p], 1.0);
    for (std::size_t k = 0; k < 9; ++k) {
      EXPECT_EQ(ef[9 * p + k], bf.symmetric[p](k / 3, k % 3)) << p << " " << k;
      worst = std::max(worst, std::abs(ef[9 * p + k] - (k == 0 ? eps : 0.0)));
    }
  }
  EXPECT_GT(worst, 1e-3 * std::abs(eps));  // the shift is seen (else the check above would be the bagi one again)
  EXPECT_LT(worst, std::abs(eps));         // and is a fraction of the strain
}

// Without the key nothing is computed (no strain entry in the summary) and nothing written: the .vtu holds
// the four standard arrays only.
TEST(VtkStrain, WithoutTheKeyNoStrainIsComputedOrWritten) {
  const auto sc = io::parse_scene(scene(""), "plain.toml");
  EXPECT_TRUE(sc.output.vtk_strain.empty());
  RunDir rd("off");
  io::RunOptions o;
  o.out_dir = rd.dir.string();
  const auto r = io::run_scene(sc, o);
  ASSERT_TRUE(r.completed);
  EXPECT_FALSE(r.summary["vtk"].contains("strain"));
  const Vtu v = read_vtu(rd.dir / fmt_index(r.summary["vtk"]["outputs"].get<std::size_t>() - 1));
  std::vector<std::string> names;
  for (const auto& [n, a] : v.arrays) names.push_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"displacement", "id", "radius", "velocity"}));
}

// One definition only: only its two arrays.
TEST(VtkStrain, OnlyTheAskedDefinitionIsWritten) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"best_fit\"]\n"), "one.toml");
  RunDir rd("one");
  io::RunOptions o;
  o.out_dir = rd.dir.string();
  const auto r = io::run_scene(sc, o);
  ASSERT_TRUE(r.completed);
  const Vtu v = read_vtu(rd.dir / fmt_index(0));
  EXPECT_EQ(v.arrays.count("best_fit_strain"), 1u);
  EXPECT_EQ(v.arrays.count("best_fit_valid"), 1u);
  EXPECT_EQ(v.arrays.count("bagi_strain"), 0u);
  EXPECT_EQ(v.arrays.count("bagi_valid"), 0u);
}

// A run stopped after a checkpoint and resumed writes the same strains, bit for bit, as the uninterrupted run:
// the reference (the initial state) is rebuilt from the scene, not stored in the checkpoint.
TEST(VtkStrain, ResumedRunWritesTheSameStrains) {
  const auto sc = io::parse_scene(scene("vtk_strain = [\"bagi\", \"best_fit\"]\n"), "resume.toml");
  RunDir whole("whole"), parts("parts");
  io::RunOptions o;
  o.out_dir = whole.dir.string();
  const auto r = io::run_scene(sc, o);
  ASSERT_TRUE(r.completed);
  io::RunOptions oc;
  oc.out_dir = parts.dir.string();
  oc.checkpoint_every = 3e-3;
  oc.stop_after_steps = r.steps * 2 / 3;
  ASSERT_FALSE(io::run_scene(sc, oc).completed);
  oc.stop_after_steps = -1;
  oc.resume = true;
  const auto rr = io::run_scene(sc, oc);
  ASSERT_TRUE(rr.completed);
  ASSERT_GT(rr.resumed_from_step, 0);
  const std::size_t outputs = r.summary["vtk"]["outputs"].get<std::size_t>();
  ASSERT_EQ(rr.summary["vtk"]["outputs"].get<std::size_t>(), outputs);
  const Vtu a = read_vtu(whole.dir / fmt_index(outputs - 1)), b = read_vtu(parts.dir / fmt_index(outputs - 1));
  for (const char* n : {"bagi_strain", "best_fit_strain", "bagi_valid", "best_fit_valid"}) {
    EXPECT_EQ(a.arrays.at(n).second, b.arrays.at(n).second) << n;
    EXPECT_FALSE(a.arrays.at(n).second.empty()) << n;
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
               {"bad.toml", "output.vtk_strain = \"satake\"", "must be one of \"bagi\", \"best_fit\""});
  expect_error("vtk_strain = [\"bestfit\"]\n", {"output.vtk_strain = \"bestfit\"", "did you mean \"best_fit\""});
  expect_error("vtk_strain = \"bagi\"\n", {"output.vtk_strain = \"bagi\"", "must be an array of strings"});
  expect_error("vtk_strain = [\"bagi\", \"bagi\"]\n", {"output.vtk_strain = \"bagi\"", "listed twice"});
  expect_error("vtk_strain = [\"bagi\"]\n", {"output.vtk_strain", "needs \"vtk\" in output.files"}, "files = [\"data\"]");
  expect_error("vtk_strains = [\"bagi\"]\n", {"output.vtk_strains", "did you mean output.vtk_strain?"});
}

}  // namespace
