// [packing] file = "PATH" (lib/io/packing_file.hpp, lib/io/scene.hpp): MercuryDPM .data (3D, 2D) and LAMMPS data
// files read into dem::Particles exactly (positions, radii, ids, masses compared bit for bit with what the file
// holds), the format detected, paths relative to the scene file, and every rule of a starting packing an error
// naming the file, the line, the value and the rule.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <fmt/format.h>

#include "lib/io/mercury.hpp"
#include "lib/io/packing_file.hpp"
#include "lib/io/scene.hpp"
#include "lib/physics/sphere.hpp"

namespace io = grainproof::io;
namespace fs = std::filesystem;

namespace {

// A scratch folder per test process.
fs::path scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("gp_packing_file_test_" + std::to_string(::getpid()));
    fs::create_directories(d / "sub");
    return d;
  }();
  return dir;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const char* kMaterialRun = R"(
[material]
density = 2000.0
stiffness = 1e5

[run]
duration = 1e-4
dt = "auto"
)";

// A scene in scratch()/sub with the given [packing] body (file paths are relative to sub/).
std::string scene_with(const std::string& packing) { return "[packing]\n" + packing + "\n" + kMaterialRun; }

io::Scene parse(const std::string& packing) {
  const fs::path p = write("sub/scene.toml", scene_with(packing));
  return io::parse_scene_file(p.string());
}

std::string error_of(const std::string& packing) {
  try {
    parse(packing);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_HAS(msg, part) EXPECT_NE(std::string(msg).find(part), std::string::npos) << "expected: " << (part) << "\ngot: " << (msg)

// Three spheres in a 3D MercuryDPM file (format 14), full 17-digit values.
const char* kMercury3D =
    "3 0 0 0 0 0.01 0.01 0.01\n"
    "0.0012345678901234567 0.002 0.003 0 0 0 0.0011 0 0 0 0 0 0 0\n"
    "0.005 0.005 0.005 0.25 -0.5 0 0.00095000000000000001 0 0 0 0 0 0 1\n"
    "0.008 0.002 0.007 0 0 0 0.001 0 0 0 0 0 0 0\n"
    "3 1e-3 0 0 0 0.01 0.01 0.01\n"
    "0.9 0.002 0.003 0 0 0 0.0011 0 0 0 0 0 0 0\n"
    "0.005 0.005 0.005 0 0 0 0.00095 0 0 0 0 0 0 1\n"
    "0.008 0.002 0.007 0 0 0 0.001 0 0 0 0 0 0 0\n";

// Four disks in a 2D MercuryDPM file (format 8).
const char* kMercury2D =
    "4 0 0 0 0.01 0.02\n"
    "0.002 0.002 0 0 0.001 0 0 0\n"
    "0.006 0.002 0 0 0.0012 0 0 0\n"
    "0.002 0.008 0 0 0.0009 0 0 0\n"
    "0.007 0.015 0 0 0.001 0 0 0\n";

// A LAMMPS data file, atom_style sphere, ids out of order and not 1..N, one image flag.
const char* kLammps =
    "grainproof test packing\n"
    "\n"
    "3 atoms\n"
    "1 atom types\n"
    "0 0.01 xlo xhi\n"
    "0 0.01 ylo yhi\n"
    "0 0.01 zlo zhi\n"
    "\n"
    "Atoms # sphere\n"
    "\n"
    "17 1 0.002 2500 0.005 0.005 0.005 0 0 0\n"
    "4 1 0.0022 2000 0.002 0.002 0.002 0 0 0\n"
    "9 1 0.0018 3000 0.0085 0.002 0.007 -1 0 0\n";

}  // namespace

TEST(PackingFile, Mercury3DFirstSnapshotExactly) {
  write("sub/m3.data", kMercury3D);
  const io::Scene sc = parse("file = \"m3.data\"\nboundary = \"periodic\"");
  ASSERT_TRUE(sc.system.particles.has_value());
  const auto& p = *sc.system.particles;
  EXPECT_EQ(sc.lattice, "file");
  EXPECT_EQ(sc.packing_format, "mercury-data");
  EXPECT_EQ(sc.system.dimension, 3);
  ASSERT_EQ(p.position.size(), 3u);
  // the first snapshot, parsed by strtod: exactly the file's doubles
  EXPECT_EQ(p.position[0][0], std::strtod("0.0012345678901234567", nullptr));
  EXPECT_EQ(p.radius[1], std::strtod("0.00095000000000000001", nullptr));
  EXPECT_EQ(p.position[2], (std::array<double, 3>{0.008, 0.002, 0.007}));
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_TRUE(p.mass.empty());  // from [material] density
  EXPECT_EQ(p.box_low, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(p.box_high, (std::array<double, 3>{0.01, 0.01, 0.01}));
  EXPECT_EQ(sc.system.packing.boundary, grainproof::packing::BoundaryKind::periodic);
  // the file's velocities are the initial state
  ASSERT_EQ(sc.system.initial_velocity.size(), 3u);
  EXPECT_EQ(sc.system.initial_velocity[1], (std::array<double, 3>{0.25, -0.5, 0}));
  EXPECT_EQ(sc.system.radius, 0.0011);  // the largest radius
}

TEST(PackingFile, Mercury2DIsTwoDimensional) {
  write("sub/m2.data", kMercury2D);
  const io::Scene sc = parse("file = \"m2.data\"\nboundary = \"walls\"");
  ASSERT_TRUE(sc.system.particles.has_value());
  const auto& p = *sc.system.particles;
  EXPECT_EQ(sc.system.dimension, 2);
  EXPECT_EQ(sc.system.packing.boundary, grainproof::packing::BoundaryKind::walls);
  ASSERT_EQ(p.position.size(), 4u);
  EXPECT_EQ(p.position[3], (std::array<double, 3>{0.007, 0.015, 0}));
  EXPECT_EQ(p.radius[1], 0.0012);
  EXPECT_EQ(p.box_high[1], 0.02);
  EXPECT_TRUE(sc.system.initial_velocity.empty());  // all zero: nothing to set
  // dimension = 2 agrees; dimension = 3 is a conflict
  EXPECT_EQ(parse("dimension = 2\nfile = \"m2.data\"").system.dimension, 2);
  EXPECT_HAS(error_of("dimension = 3\nfile = \"m2.data\""), "a MercuryDPM 2D file (its header has 6 numbers) but packing.dimension = 3");
}

TEST(PackingFile, LammpsSphereIdsMassesImages) {
  write("sub/l.data", kLammps);
  const io::Scene sc = parse("file = \"l.data\"");
  ASSERT_TRUE(sc.system.particles.has_value());
  const auto& p = *sc.system.particles;
  EXPECT_EQ(sc.packing_format, "lammps-data");
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{4, 9, 17}));  // the file's ids, ascending
  EXPECT_EQ(p.radius, (std::vector<double>{0.0022 / 2, 0.0018 / 2, 0.002 / 2}));
  // m = density 4/3 pi r^3 (LAMMPS atom_style sphere), the same expression
  ASSERT_EQ(p.mass.size(), 3u);
  EXPECT_EQ(p.mass[0], grainproof::physics::sphere_mass(2000.0, 0.0022 / 2));
  EXPECT_EQ(p.mass[2], grainproof::physics::sphere_mass(2500.0, 0.002 / 2));
  // image flag -1 along x: x - Lx, unwrapped (within one box length of the box: accepted)
  EXPECT_EQ(p.position[1][0], 0.0085 - 0.01);
  // 2D: the scene says so (a data file does not); z must be 0
  std::string two_atoms = std::string(kLammps).substr(0, std::string(kLammps).find("0 0.01 zlo"));
  two_atoms.replace(two_atoms.find("3 atoms"), 7, "2 atoms");
  write("sub/l2.data", two_atoms + "-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n1 1 0.002 1 0.003 0.003 0\n2 1 0.002 1 0.007 0.007 0\n");
  const io::Scene s2 = parse("dimension = 2\nfile = \"l2.data\"");
  EXPECT_EQ(s2.system.dimension, 2);
  EXPECT_EQ(s2.system.particles->mass[0], grainproof::physics::sphere_mass(1.0, 0.001));  // LAMMPS 20220106 in 2D too
}

TEST(PackingFile, FormatDetectedOrGiven) {
  write("sub/m3.data", kMercury3D);
  write("sub/l.data", kLammps);
  write("sub/dump.txt", "ITEM: TIMESTEP\n0\n");
  write("sub/junk.txt", "hello\nworld\n");
  EXPECT_EQ(io::detect_packing_format((scratch() / "sub/m3.data").string()), "mercury-data");
  EXPECT_EQ(io::detect_packing_format((scratch() / "sub/l.data").string()), "lammps-data");
  EXPECT_EQ(parse("file = \"m3.data\"\nformat = \"mercury-data\"").packing_format, "mercury-data");
  EXPECT_HAS(error_of("file = \"l.data\"\nformat = \"mercury-data\""), "l.data:1: expected a snapshot header");
  EXPECT_HAS(error_of("file = \"m3.data\"\nformat = \"lammps-data\""), "m3.data");
  EXPECT_HAS(error_of("file = \"dump.txt\""), "a LAMMPS dump, not a packing file");
  EXPECT_HAS(error_of("file = \"junk.txt\""), "cannot tell the format");
  EXPECT_HAS(error_of("file = \"l.data\"\nformat = \"xyz\""), "packing.format = \"xyz\": must be one of \"mercury-data\", \"lammps-data\"");
  EXPECT_HAS(error_of("file = \"missing.data\""), "missing.data: cannot open");
}

TEST(PackingFile, PathRelativeToTheSceneFile) {
  write("m3.data", kMercury3D);  // beside sub/, not in it
  const io::Scene sc = parse("file = \"../m3.data\"");
  EXPECT_EQ(sc.packing_file, (scratch() / "m3.data").lexically_normal().string());
  EXPECT_EQ(sc.system.particles->position.size(), 3u);
}

TEST(PackingFile, LatticeKeysConflictWithFile) {
  write("sub/m3.data", kMercury3D);
  for (const std::string key : {"lattice = \"hcp\"", "n = 3", "p = 2", "q = 2", "radius = 1e-3", "overlap = 0.0", "count = 5"}) {
    const std::string msg = error_of("file = \"m3.data\"\n" + key);
    EXPECT_HAS(msg, "packing." + key.substr(0, key.find(' ')) + " = ");
    EXPECT_HAS(msg, "conflicts with packing.file = \"m3.data\"");
  }
  EXPECT_HAS(error_of("lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-3\noverlap = 0.0\nformat = \"lammps-data\""),
             "packing.format = \"lammps-data\": needs packing.file");
}

// Each bad start: the message names the file and line, the value and the rule.
TEST(PackingFile, BadParticlesNameFileLineValueRule) {
  struct Case {
    std::string name, file, scene_extra, expect1, expect2;
  };
  const std::string h3 = "2 0 0 0 0 0.01 0.01 0.01\n";
  const std::string ok2 = "0.007 0.007 0.007 0 0 0 0.001 0 0 0 0 0 0 0\n";
  const Case cases[] = {
      {"negative radius", h3 + "0.002 0.002 0.002 0 0 0 -0.001 0 0 0 0 0 0 0\n" + ok2, "", "bad.data:2: particle id 1: radius = -0.001",
       "must be finite and > 0"},
      {"zero radius", h3 + "0.002 0.002 0.002 0 0 0 0 0 0 0 0 0 0 0\n" + ok2, "", "radius = 0:", "must be finite and > 0"},
      {"nan radius", h3 + "0.002 0.002 0.002 0 0 0 nan 0 0 0 0 0 0 0\n" + ok2, "", "radius = nan:", "must be finite and > 0"},
      {"inf radius", h3 + "0.002 0.002 0.002 0 0 0 inf 0 0 0 0 0 0 0\n" + ok2, "", "radius = inf:", "must be finite and > 0"},
      {"radius 1e308", h3 + "0.002 0.002 0.002 0 0 0 1e308 0 0 0 0 0 0 0\n" + ok2, "", "radius = 1e+308",
       "the diameter must be < half the smallest box edge (0.01) in a periodic box"},
      {"radius above half the box", h3 + "0.002 0.002 0.002 0 0 0 0.0026 0 0 0 0 0 0 0\n" + ok2, "",
       "bad.data:2: particle id 1: radius = 0.0025999999999999999", "half the smallest box edge"},
      {"radius larger than the walls' box", h3 + "0.005 0.005 0.005 0 0 0 0.0051 0 0 0 0 0 0 0\n" + ok2, "boundary = \"walls\"",
       "radius = 0.0051", "the diameter must be < the smallest box edge (0.01) between walls"},
      {"nan coordinate", h3 + "nan 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n" + ok2, "", "particle id 1: x = nan",
       "coordinates must be finite"},
      {"inf coordinate", h3 + "0.002 -inf 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n" + ok2, "", "particle id 1: y = -inf",
       "coordinates must be finite"},
      {"outside the walls", h3 + ok2 + "0.002 0.002 0.0105 0 0 0 0.001 0 0 0 0 0 0 0\n", "boundary = \"walls\"",
       "bad.data:3: particle id 2: z = 0.010500000000000001", "outside the walls zlo = 0, zhi = 0.01"},
      {"far outside the periodic box", h3 + ok2 + "0.002 0.0305 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n", "",
       "bad.data:3: particle id 2: y = 0.030499999999999999", "more than one box length outside the periodic box [0, 0.01]"},
      {"overlap", h3 + "0.002 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n" + "0.0037 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n", "",
       "particles id 1 (line 2) and id 2 (line 3) overlap by 0.00029999999999999992 = 0.3 of the smaller radius",
       "the limit is packing.max_initial_overlap = 0.1"},
      {"overlap through the periodic boundary",
       h3 + "0.0005 0.005 0.005 0 0 0 0.001 0 0 0 0 0 0 0\n" + "0.0092 0.005 0.005 0 0 0 0.001 0 0 0 0 0 0 0\n", "",
       "particles id 1 (line 2) and id 2 (line 3) overlap by", "packing.max_initial_overlap = 0.1"},
      {"overlap with a wall", h3 + "0.0008 0.005 0.005 0 0 0 0.001 0 0 0 0 0 0 0\n" + ok2, "boundary = \"walls\"",
       "bad.data:2: particle id 1: x = 0.00080000000000000004, radius 0.001: overlaps the xlo wall by",
       "packing.max_initial_overlap = 0.1"},
      {"count larger than the lines", "3 0 0 0 0 0.01 0.01 0.01\n" + ok2 + ok2, "", "bad.data",
       "3 particle lines after the header at line 1 (read 2)"},
      {"count smaller than the lines", "1 0 0 0 0 0.01 0.01 0.01\n" + ok2 + ok2, "", "bad.data:3: expected a snapshot header",
       ok2.substr(0, 20)},
      {"2D count smaller than the lines", "1 0 0 0 0.01 0.01\n0.002 0.002 0 0 0.001 0 0 0\n0 0 0 0 0.01 0.01 0 0\n", "",
       "bad.data:3: expected a 2D snapshot header", "does the previous count N match its lines?"},
  };
  for (const auto& c : cases) {
    write("sub/bad.data", c.file);
    const std::string msg = error_of("file = \"bad.data\"\n" + c.scene_extra);
    EXPECT_HAS(msg, "scene.toml: packing.file = \"bad.data\": ") << c.name;
    EXPECT_HAS(msg, c.expect1) << c.name;
    EXPECT_HAS(msg, c.expect2) << c.name;
  }
}

TEST(PackingFile, BadLammpsFiles) {
  const std::string head = "t\n\n2 atoms\n1 atom types\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n0 0.01 zlo zhi\n\nAtoms # sphere\n\n";
  const std::string a1 = "1 1 0.002 2000 0.002 0.002 0.002\n", a2 = "2 1 0.002 2000 0.007 0.007 0.007\n";
  struct Case {
    std::string name, file, scene_extra, expect1, expect2;
  };
  const Case cases[] = {
      {"duplicate ids", head + a1 + "1 1 0.002 2000 0.007 0.007 0.007\n", "", "bad.data:12:", "id 1 appears twice: lines 11 and 12"},
      {"more lines than atoms", head + a1 + a2 + "3 1 0.002 2000 0.005 0.005 0.005\n", "",
       "bad.data:13:", "a section name (Atoms, Velocities, ...) after the last section: more lines than the header's 2 atoms?"},
      {"fewer lines than atoms", head + a1 + "\nVelocities\n\n1 0 0 0\n", "",
       "bad.data:13:", "atom line 2 of 2 in Atoms (the header says 2 atoms; the section has 1 lines)"},
      {"negative diameter", head + a1 + "2 1 -0.002 2000 0.007 0.007 0.007\n", "",
       "bad.data:12:", "a positive finite diameter in column 3"},
      {"nan density", head + a1 + "2 1 0.002 nan 0.007 0.007 0.007\n", "", "bad.data:12:", "a positive finite density in column 4"},
      {"inf coordinate", head + a1 + "2 1 0.002 2000 0.007 inf 0.007\n", "", "bad.data:12:", "a finite number for y in column 6"},
      {"id 0", head + a1 + "0 1 0.002 2000 0.007 0.007 0.007\n", "", "bad.data:12:", "an atom id >= 1"},
      {"2D with z", head + a1 + "2 1 0.002 2000 0.007 0.007 0.007\n", "dimension = 2", "bad.data:11: particle id 1: z = 0.002",
       "a 2D packing needs z = 0 for every particle"},
      {"image flags far away", head + a1 + "2 1 0.002 2000 0.007 0.007 0.007 0 5 0\n", "",
       "bad.data:12: particle id 2: y = 0.057000000000000002", "more than one box length outside the periodic box"},
      {"atomic style", "t\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # atomic\n\n1 1 0.5 0.5 0.5\n", "", "bad.data",
       "a packing needs atom_style sphere"},
  };
  for (const auto& c : cases) {
    write("sub/bad.data", c.file);
    const std::string msg = error_of("file = \"bad.data\"\n" + c.scene_extra);
    EXPECT_HAS(msg, "scene.toml: packing.file = \"bad.data\": ") << c.name;
    EXPECT_HAS(msg, c.expect1) << c.name;
    EXPECT_HAS(msg, c.expect2) << c.name;
  }
}

TEST(PackingFile, OverlapLimitCanBeRaised) {
  const std::string f =
      "2 0 0 0 0 0.01 0.01 0.01\n0.002 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n"
      "0.0037 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n";  // overlap 0.3 r
  write("sub/ov.data", f);
  EXPECT_HAS(error_of("file = \"ov.data\"\nmax_initial_overlap = 0.29"), "packing.max_initial_overlap = 0.29");
  EXPECT_EQ(error_of("file = \"ov.data\"\nmax_initial_overlap = 0.31"), "no error");
  EXPECT_HAS(error_of("file = \"ov.data\"\nmax_initial_overlap = 1.5"), "packing.max_initial_overlap = 1.5: must be < 1");
  EXPECT_HAS(error_of("lattice = \"random\"\ncount = 5\nradius = [1e-3, 2e-3]\nvolume_fraction = 0.5\nmax_initial_overlap = 0.2"),
             "packing.max_initial_overlap = 0.20000000000000001: needs packing.file");
}

// The overlap check is a cell list: 216000 spheres on a cubic grid (touching neighbours, no overlap) and one
// overlapping pair at the end are checked in well under the ctest timeout; all pairs (2.3e10) would take minutes.
TEST(PackingFile, OverlapCheckScalesWithACellList) {
  const int m = 60;
  const double r = 0.5e-3, step = 1e-3, L = m * step;
  io::PackingFile f;
  f.path = "grid.data";
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        f.particles.position.push_back({(i + 0.5) * step, (j + 0.5) * step, (k + 0.5) * step});
        f.particles.radius.push_back(r);
        f.particles.id.push_back(static_cast<std::int64_t>(f.particles.id.size() + 1));
        f.velocity.push_back({0, 0, 0});
        f.line.push_back(f.line.size() + 2);
      }
  f.particles.box_low = {0, 0, 0};
  f.particles.box_high = {L, L, L};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NO_THROW(io::check_packing(f, true, 0.1, "packing.max_initial_overlap"));
  EXPECT_NO_THROW(io::check_packing(f, false, 0.1, "packing.max_initial_overlap"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("seconds", std::to_string(seconds));
  // the last sphere moved onto its +x neighbour through the periodic boundary (x = L + 0.4 step wraps to 0.4 step)
  f.particles.position.back()[0] = L - 0.5 * step + 0.9 * step;  // 0.4 step from the first sphere of its row
  try {
    io::check_packing(f, true, 0.1, "packing.max_initial_overlap");
    ADD_FAILURE() << "no overlap found";
  } catch (const std::runtime_error& e) {
    EXPECT_HAS(e.what(), fmt::format("and id {} (line {}) overlap by", m * m * m, m * m * m + 1));
  }
}

TEST(PackingFile, RandomKeys) {
  const io::Scene sc =
      parse("lattice = \"random\"\ncount = 500\nradius = [1e-3, 1.5e-3]\nvolume_fraction = 0.6\nseed = 7\nboundary = \"walls\"");
  ASSERT_TRUE(sc.system.random.has_value());
  const auto& r = *sc.system.random;
  EXPECT_EQ(sc.lattice, "random");
  EXPECT_EQ(r.count, 500u);
  EXPECT_EQ(r.radius_min, 1e-3);
  EXPECT_EQ(r.radius_max, 1.5e-3);
  EXPECT_TRUE(r.radii.empty());
  EXPECT_EQ(r.volume_fraction, 0.6);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(sc.system.packing.boundary, grainproof::packing::BoundaryKind::walls);
  EXPECT_FALSE(sc.system.particles.has_value());
  const io::Scene s2 =
      parse("dimension = 2\nlattice = \"random\"\ncount = 10\nradii = [1e-3, 1.4e-3]\nfractions = [0.5, 0.5]\nvolume_fraction = 0.8");
  EXPECT_EQ(s2.system.dimension, 2);
  EXPECT_EQ(s2.system.random->radii, (std::vector<double>{1e-3, 1.4e-3}));
  EXPECT_EQ(s2.system.random->fractions, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(s2.system.random->seed, 1u);  // default
  const std::string base = "lattice = \"random\"\ncount = 10\nvolume_fraction = 0.5\n";
  EXPECT_HAS(error_of(base), "packing.radius: missing: lattice = \"random\" needs radius = [min, max] or radii");
  EXPECT_HAS(error_of(base + "radius = 1e-3"), "packing.radius = 0.001: lattice = \"random\" takes radius = [min, max]");
  EXPECT_HAS(error_of(base + "radius = [2e-3, 1e-3]"), "must be [min, max] with min <= max");
  EXPECT_HAS(error_of(base + "radius = [-1e-3, 1e-3]"), "every radius must be finite and > 0");
  EXPECT_HAS(error_of(base + "radius = [1e-3, inf]"), "every radius must be finite and > 0");
  EXPECT_HAS(error_of(base + "radii = [1e-3, 2e-3]\nfractions = [0.5, 0.6]"), "must sum to 1");
  EXPECT_HAS(error_of(base + "radii = [1e-3, 2e-3]\nfractions = [1.0]"), "must have one entry per radius (2 radii)");
  EXPECT_HAS(error_of(base + "radii = [1e-3, 2e-3]"), "packing.fractions: missing");
  EXPECT_HAS(error_of(base + "radius = [1e-3, 2e-3]\nradii = [1e-3]"), "conflicts with packing.radius");
  EXPECT_HAS(error_of(base + "radius = [1e-3, 2e-3]\nn = 3"), "packing.n = 3: not a key of lattice = \"random\"");
  EXPECT_HAS(error_of("lattice = \"random\"\ncount = 0\nradius = [1e-3, 2e-3]\nvolume_fraction = 0.5"),
             "packing.count = 0: must be an integer in 1..");
  EXPECT_HAS(error_of("lattice = \"random\"\ncount = 5\nradius = [1e-3, 2e-3]\nvolume_fraction = 1.0"),
             "packing.volume_fraction = 1: must be in (0, 1)");
  EXPECT_HAS(error_of("lattice = \"random\"\ncount = 5\nradius = [1e-3, 2e-3]"), "packing.volume_fraction: missing (required)");
  EXPECT_HAS(error_of("lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-3\noverlap = 0.0\ncount = 5"),
             "packing.count = 5: needs packing.lattice = \"random\"");
}

TEST(PackingFile, Lattices2D) {
  const io::Scene hex = parse("dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 4\nradius = 1e-3\noverlap = 1e-9");
  EXPECT_EQ(hex.system.dimension, 2);
  const auto& pk = hex.system.packing;
  ASSERT_EQ(pk.size(), 16u);
  EXPECT_EQ(pk.lattice, "hex2d");
  // row 1 is shifted by l/2 (one X unit of l/2) and lies l sqrt3/2 (one Y unit) above row 0 (lib/packing/lattice2d.hpp)
  EXPECT_EQ(pk.sites[4], (grainproof::packing::Int3{1, 1, 0}));
  EXPECT_EQ(pk.box_units, (grainproof::packing::Int3{8, 4, 0}));
  // every disk has six neighbours at distance l exactly (squared site distance 1, through the periodic box)
  for (std::size_t i = 0; i < pk.size(); ++i) {
    int at_l = 0;
    for (std::size_t j = 0; j < pk.size(); ++j)
      for (std::int64_t a = -1; a <= 1; ++a)
        for (std::int64_t b = -1; b <= 1; ++b)
          if ((i != j || a != 0 || b != 0) &&
              grainproof::packing::site_distance2(pk, i, j, {a, b, 0}) == grainproof::packing::Fraction{1, 1})
            ++at_l;
    EXPECT_EQ(at_l, 6) << "disk " << i + 1;
  }
  const io::Scene sq = parse("dimension = 2\nlattice = \"square2d\"\nn = 3\np = 4\nradius = 1e-3\noverlap = 0.0");
  EXPECT_EQ(sq.system.packing.size(), 12u);
  EXPECT_EQ(sq.system.packing.box_units, (grainproof::packing::Int3{3, 4, 0}));
  const io::Scene hw = parse("dimension = 2\nlattice = \"hex2d\"\nboundary = \"walls\"\nn = 4\np = 3\nradius = 1e-3\noverlap = 0.0");
  EXPECT_EQ(hw.system.packing.boundary, grainproof::packing::BoundaryKind::walls);
  EXPECT_EQ(hw.system.packing.size(), 12u);
  EXPECT_HAS(error_of("lattice = \"hex2d\"\nn = 4\np = 2\nradius = 1e-3\noverlap = 0.0"),
             "packing.lattice = \"hex2d\": a 2D lattice: needs packing.dimension = 2");
  EXPECT_HAS(error_of("dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 2\nq = 1\nradius = 1e-3\noverlap = 0.0"),
             "packing.q = 1: a 2D lattice has n disks");
  EXPECT_HAS(error_of("dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 3\nradius = 1e-3\noverlap = 0.0"),
             "packing.p = 3: a periodic hex2d needs an even number of rows");
  EXPECT_HAS(error_of("dimension = 2\nlattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-3\noverlap = 0.0"),
             "packing.dimension = 2: 2 needs a 2D packing");
  EXPECT_HAS(error_of("dimension = 4\nlattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-3\noverlap = 0.0"),
             "packing.dimension = 4: must be 3 (spheres) or 2");
  EXPECT_HAS(error_of("dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 2\nradius = 1e-3\noverlap = 0.0"),
             "packing.p = 2: a periodic hex2d needs an even number of rows, at least 4");
}

TEST(PackingFile, TwoDimensionalSceneRules) {
  const std::string hex = "dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 4\nradius = 1e-3\noverlap = 0.0\n";
  auto with = [&](const std::string& extra) {
    try {
      io::parse_scene("[packing]\n" + hex + kMaterialRun + extra, "s.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_HAS(with("gravity = [0, 0, -9.81]\n"), "a 2D scene (packing.dimension = 2) needs gravity z = 0");
  EXPECT_HAS(with("\n[initial]\nvelocity = [0, 0, 1]\n"), "a 2D scene (packing.dimension = 2) needs velocity z = 0");
  EXPECT_HAS(with("\n[[load]]\nboundary = \"z+\"\namplitude = 1e-6\nperiod = 1e-3\n"),
             "load.boundary = \"z+\": a 2D scene (packing.dimension = 2) has no z boundary");
  // a random velocity in 2D has no z component
  const io::Scene sc = io::parse_scene("[packing]\n" + hex + kMaterialRun + "\n[initial]\nrandom_velocity = 0.1\n", "s.toml");
  ASSERT_EQ(sc.system.initial_velocity.size(), 16u);
  for (const auto& v : sc.system.initial_velocity) EXPECT_EQ(v[2], 0.0);
}

TEST(PackingFile, UnknownKeySuggestionKnowsTheNewKeys) {
  EXPECT_HAS(error_of("fiel = \"x.data\""), "packing.fiel = \"x.data\": unknown key; did you mean packing.file?");
  EXPECT_HAS(error_of("max_initial_overlapp = 0.2"), "did you mean packing.max_initial_overlap?");
  EXPECT_HAS(error_of("volume_fractoin = 0.2"), "did you mean packing.volume_fraction?");
  const auto& keys = io::scene_keys();
  for (const char* k : {"packing.dimension", "packing.count", "packing.radii", "packing.fractions", "packing.volume_fraction",
                        "packing.seed", "packing.file", "packing.format", "packing.max_initial_overlap"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

// run.duration / dt must be a step count <= 2^53 (1e30 s used to give 0 steps and exit 0)
TEST(PackingFile, StepCountMustFit) {
  const std::string lat = "lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-3\noverlap = 0.0\n";
  auto run_error = [&](const std::string& run) {
    try {
      io::parse_scene("[packing]\n" + lat + "[material]\ndensity = 2000.0\nstiffness = 1e5\n[run]\n" + run, "s.toml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_HAS(run_error("duration = 1e30\ndt = 1e-6\n"),
             "s.toml: run.duration = 1e+30: 1e+36 steps of run.dt = 9.9999999999999995e-07: must be <= 2^53");
  EXPECT_HAS(run_error("duration = 1e30\ndt = \"auto\"\n"), "run.duration = 1e+30:");
  EXPECT_HAS(run_error("duration = 1e30\ndt = \"auto\"\n"), "steps of the \"auto\" run.dt = t_c/50");
  EXPECT_EQ(run_error("duration = 9e9\ndt = 1e-6\n"), "no error");            // 9e15 steps < 2^53
  EXPECT_HAS(run_error("duration = 9.1e9\ndt = 1e-6\n"), "must be <= 2^53");  // 9.1e15 > 2^53 = 9.007e15
  EXPECT_HAS(run_error("duration = 1e-3\ndt = 1e-6\n[relax]\nkinetic_energy_below = 1e-9\ntime_limit = 1e40\n"),
             "relax.time_limit = 1e+40");
  EXPECT_HAS(run_error("duration = 1e-3\ndt = 1e-6\n[relax]\nkinetic_energy_below = 1e-9\ntime_limit = 1\ncheck_every = 1e40\n"),
             "relax.check_every = 1e+40");
  // output.every = 1e30 used to become one snapshot every step (llround overflows, then max(1, ...))
  EXPECT_HAS(run_error("duration = 1e-3\ndt = 1e-6\n[output]\nevery = 1e30\n"), "output.every = 1e+30: 1e+36 steps");
}

// The 2D MercuryDPM layout (format 8) written and read back: the same doubles bit for bit with 17 digits, and
// `file =` reads the written file back into the same particles.
TEST(PackingFile, Mercury2DWriteReadRoundTrip) {
  io::DataSnapshot s;
  s.format = 8;
  s.time = 0.1 + 0.2;
  s.box = {-0.1 / 3, 1.0 / 7, 0, 0.2 + 1.0 / 3, 0.5 + 1.0 / 11, 0};
  std::uint64_t state = 12345;
  auto next = [&] {  // splitmix64 -> doubles in [0, 1) with full mantissas
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 50; ++i) {
    std::array<double, 14> p{};
    p[0] = s.box[0] + 0.05 + 0.05 * (i % 10) + 1e-3 * next();
    p[1] = s.box[1] + 0.05 + 0.08 * (i / 10) + 1e-3 * next();
    p[3] = next() - 0.5, p[4] = next() - 0.5;
    p[6] = 0.01 + 0.01 * next();
    p[9] = next() * 6, p[12] = next() - 0.5;
    p[13] = i % 2;
    s.particles.push_back(p);
  }
  std::ostringstream os;
  io::write_data(os, s, 17);
  const std::string text = os.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(std::count(header.begin(), header.end(), ' '), 5) << header;  // "N time xmin ymin xmax ymax"
  const std::string line1 = text.substr(header.size() + 1, text.find('\n', header.size() + 1) - header.size() - 1);
  EXPECT_EQ(std::count(line1.begin(), line1.end(), ' '), 7) << line1;  // "x y vx vy r angleZ omegaZ info"
  std::istringstream is(text);
  const auto back = io::read_data(is, "rt.data");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].format, 8);
  EXPECT_EQ(back[0].time, s.time);
  EXPECT_EQ(back[0].box, s.box);
  ASSERT_EQ(back[0].particles.size(), s.particles.size());
  for (std::size_t i = 0; i < s.particles.size(); ++i) EXPECT_EQ(back[0].particles[i], s.particles[i]) << "particle " << i + 1;
  // the scene reads it back bit for bit
  write("sub/rt.data", text);
  const io::Scene sc = parse("file = \"rt.data\"");
  EXPECT_EQ(sc.system.dimension, 2);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(sc.system.particles->position[i], (std::array<double, 3>{s.particles[i][0], s.particles[i][1], 0.0}));
    EXPECT_EQ(sc.system.particles->radius[i], s.particles[i][6]);
  }
  // a 3D snapshot (format 14) is still written with 14 columns
  s.format = 14;
  std::ostringstream os3;
  io::write_data(os3, s, 17);
  std::istringstream is3(os3.str());
  EXPECT_EQ(io::read_data(is3, "rt3.data")[0].format, 14);
}

// A file written by LAMMPS itself (29 Sep 2021 = Debian 20220106, `write_data` after `dimension 2`, `atom_style
// sphere`, three `create_atoms single` with `set atom N diameter D density 2500` and `velocity all set 0.01
// -0.02 0`), read as a 2D packing: ids, radii, velocities, and the masses LAMMPS gives them.
TEST(PackingFile, ReadsWhatLammpsWriteDataWrites) {
  write("sub/lmp2d.data",
        "LAMMPS data file via write_data, version 29 Sep 2021, timestep = 0\n\n3 atoms\n1 atom types\n\n0 0.01 xlo xhi\n0 0.01 ylo "
        "yhi\n-0.0005 0.0005 zlo zhi\n\nAtoms # sphere\n\n1 1 0.002 2500 0.002 0.002 0 0 0 0\n2 1 0.0024 2500 0.0065 0.0031 0 0 0 0\n3 1 "
        "0.0018 2500 0.004 0.008 0 0 0 0\n\nVelocities\n\n1 0.01 -0.02 0 0 0 0\n2 0.01 -0.02 0 0 0 0\n3 0.01 -0.02 0 0 0 0\n");
  const io::Scene sc = parse("file = \"lmp2d.data\"\ndimension = 2");
  const auto& p = *sc.system.particles;
  EXPECT_EQ(sc.system.dimension, 2);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(p.radius, (std::vector<double>{0.001, 0.0012, 0.0009}));
  EXPECT_EQ(sc.system.initial_velocity, (std::vector<std::array<double, 3>>(3, {0.01, -0.02, 0})));
  EXPECT_EQ(p.mass[1], grainproof::physics::sphere_mass(2500.0, 0.0012));
  // LAMMPS' own mass for diameter 2, density 3 in 2D (`variable m equal mass[1]`, printed with %.17g): 4 pi, the
  // sphere volume times the density, not 3 pi
  write("sub/lmp_mass.data",
        "t\n\n1 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n1 1 2.0 3.0 5 5 0\n");
  EXPECT_EQ(parse("file = \"lmp_mass.data\"\ndimension = 2").system.particles->mass[0], 12.566370614359172);
}

// A radius whose mass is not a finite normal number (1e308 used to be accepted, then reported as an
// "overdamped" dashpot of 0) is an error naming the radius, the density and the rule.
TEST(PackingFile, RadiusMustGiveAFiniteMass) {
  EXPECT_HAS(
      error_of("lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e308\noverlap = 0.0"),
      "scene.toml: packing.radius = 1e+308: a radius of 1e+308 m with material.density = 2000 gives the mass rho 4/3 pi r^3 = inf kg");
  EXPECT_HAS(error_of("lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-150\noverlap = 0.0"), "gives the mass rho 4/3 pi r^3 = 0 kg");
  EXPECT_HAS(error_of("dimension = 2\nlattice = \"hex2d\"\nn = 4\np = 4\nradius = 1e200\noverlap = 0.0"),
             "gives the mass rho pi r^2 = inf kg");
  EXPECT_HAS(error_of("lattice = \"random\"\ncount = 5\nradius = [1e-3, 1e200]\nvolume_fraction = 0.5"),
             "gives the mass rho 4/3 pi r^3 = inf kg");
  write("sub/tiny.data", "1 0 0 0 0 1e-300 1e-300 1e-300\n5e-301 5e-301 5e-301 0 0 0 1e-302 0 0 0 0 0 0 0\n");
  EXPECT_HAS(error_of("file = \"tiny.data\""), "packing.file = \"tiny.data\": a radius of 9.9999999999999996e-303 m");
  EXPECT_EQ(error_of("lattice = \"hcp\"\nn = 3\np = 2\nq = 2\nradius = 1e-9\noverlap = 0.0"), "no error");  // a nanometre sphere is fine
}
