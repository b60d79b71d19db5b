// The LAMMPS export of the 2D lattices (hex2d, square2d: lib/sim/lammps_export.hpp), tested by the text of the
// deck and the data file against the engine `grainproof run` builds of the same scene: positions, masses, dt and
// walls. The LAMMPS run of the exported static hex2d scene is lammps.lattice2d_static (check_lammps.py lattice2d).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include "lib/dem/engine.hpp"
#include "lib/io/scene.hpp"
#include "lib/sim/lammps_export.hpp"

namespace io = grainproof::io;
namespace sim = grainproof::sim;

namespace {

const double pi = 3.14159265358979323846;

// The scene file with its boundary and lattice replaced in the text (the packing's walls are built when parsed).
io::Scene hex2d_scene(const std::string& boundary, const std::string& lattice = "hex2d") {
  const std::string path = std::string(GRAINPROOF_SOURCE_DIR) + "/scenes/lattice2d/hex2d_static_periodic.toml";
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  const auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(path + ": no " + from);
    text.replace(at, from.size(), to);
  };
  swap("boundary = \"periodic\"", "boundary = \"" + boundary + "\"");
  swap("lattice = \"hex2d\"", "lattice = \"" + lattice + "\"");
  return io::parse_scene(text, "hex2d_" + boundary + ".toml");
}

// The Atoms lines: id type diameter density x y z
std::vector<std::vector<std::string>> atoms_of(const std::string& data) {
  std::istringstream is(data.substr(data.find("Atoms # sphere")));
  std::string line;
  std::getline(is, line), std::getline(is, line);
  std::vector<std::vector<std::string>> out;
  while (std::getline(is, line) && !line.empty()) {
    std::istringstream ls(line);
    std::vector<std::string> f;
    for (std::string w; ls >> w;) f.push_back(w);
    out.push_back(f);
  }
  return out;
}

// lo, hi of the data file's line "lo hi xlo xhi" (tag "xlo xhi")
std::array<double, 2> box_of(const std::string& data, const std::string& tag) {
  const auto end = data.find(" " + tag);
  const auto start = data.rfind('\n', end) + 1;
  std::istringstream is(data.substr(start, end - start));
  double lo = 0, hi = 0;
  is >> lo >> hi;
  return {lo, hi};
}

bool has_line(const std::string& text, const std::string& line) { return ("\n" + text).find("\n" + line + "\n") != std::string::npos; }

// The deck and data of a 2D lattice scene against the engine of `grainproof run`: every atom at the engine's
// position (exact: the data file's decimals read back as the same doubles), z = 0, LAMMPS' mass 4/3 pi r^3 col of
// the density column = the engine's disk mass rho pi a^2, and the mapping's mass and dt the engine's, exactly.
void expect_engine_state(const io::Scene& sc, const sim::LammpsDeck& d) {
  const grainproof::dem::Engine<double> e(sc.system);
  const bool periodic = sc.system.packing.boundary == grainproof::packing::BoundaryKind::periodic;
  ASSERT_EQ(e.dimension(), 2);
  EXPECT_EQ(e.mass(), 2.853 * pi * 1.07e-3 * 1.07e-3) << "the engine's disk mass rho pi a^2";
  EXPECT_TRUE(has_line(d.data, "36 atoms"));
  const auto atoms = atoms_of(d.data);
  ASSERT_EQ(atoms.size(), e.size());
  ASSERT_EQ(atoms.size(), 36u);
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const auto x = periodic ? e.wrapped_position(i) : e.position(i);
    EXPECT_EQ(atoms[i][0], std::to_string(i + 1));
    EXPECT_EQ(std::stod(atoms[i][2]), 2 * e.radius());
    EXPECT_EQ(std::stod(atoms[i][4]), x[0]) << "atom " << i + 1;
    EXPECT_EQ(std::stod(atoms[i][5]), x[1]) << "atom " << i + 1;
    EXPECT_EQ(atoms[i][6], "0") << "atom " << i + 1 << ": z = 0";
    const double r = std::stod(atoms[i][2]) / 2, col = std::stod(atoms[i][3]);
    // col = m / (4/3 pi r^3) and back: a few roundings, 8 eps
    EXPECT_NEAR(col * 4.0 / 3.0 * pi * r * r * r, e.mass(), 8e-16 * e.mass()) << "atom " << i + 1;
  }
  EXPECT_EQ(d.mapping.mass, e.mass());
  EXPECT_EQ(d.mapping.dt, e.dt());
  EXPECT_TRUE(has_line(d.input, "dimension 2"));
  EXPECT_TRUE(has_line(d.input, "fix plane all enforce2d"));
  EXPECT_TRUE(has_line(d.input, "fix integrate all nve/sphere disc"));
  EXPECT_TRUE(has_line(d.data, "-0.00107 0.00107 zlo zhi")) << "the z slab: -a..a";
}

}  // namespace

TEST(LammpsExportLattice2d, Hex2dPeriodicIsTheEnginesState) {
  const auto sc = hex2d_scene("periodic");
  const auto d = sim::lammps_deck(sc);
  expect_engine_state(sc, d);
  EXPECT_TRUE(has_line(d.input, "boundary p p p"));
  const grainproof::dem::Engine<double> e(sc.system);
  const auto hi = e.box_high();
  // the periodic box: 0..L of the engine in x and y (6 disks a row of l, 6 rows of l sqrt3/2)
  EXPECT_EQ(box_of(d.data, "xlo xhi"), (std::array<double, 2>{0.0, hi[0]}));
  EXPECT_EQ(box_of(d.data, "ylo yhi"), (std::array<double, 2>{0.0, hi[1]}));
  EXPECT_NEAR(hi[0], 6 * e.branch(), 1e-15 * hi[0]);
  EXPECT_NEAR(hi[1], 6 * e.branch() * std::sqrt(3.0) / 2, 1e-15 * hi[1]);
}

TEST(LammpsExportLattice2d, Hex2dWallsHasFourWallsAtTheEnginesWalls) {
  const auto sc = hex2d_scene("walls");
  const auto d = sim::lammps_deck(sc);
  expect_engine_state(sc, d);
  EXPECT_TRUE(has_line(d.input, "boundary f f p")) << "LAMMPS 2D: z periodic";
  const grainproof::dem::Engine<double> e(sc.system);
  const auto w = e.wall_positions();
  int fixes = 0;
  for (std::size_t pos = 0; (pos = d.input.find("all wall/gran hooke", pos)) != std::string::npos; ++pos) ++fixes;
  EXPECT_EQ(fixes, 4) << "x-, x+, y-, y+; no z walls in 2D";
  EXPECT_EQ(d.input.find("wall_zlo"), std::string::npos);
  // the walls: the data file's x and y box is the engine's walls (the exact decimals read back as the same doubles)
  EXPECT_EQ(box_of(d.data, "xlo xhi"), (std::array<double, 2>{w[0], w[1]}));
  EXPECT_EQ(box_of(d.data, "ylo yhi"), (std::array<double, 2>{w[2], w[3]}));
  EXPECT_LT(w[0], w[1]);
  EXPECT_LT(w[2], w[3]);
}

TEST(LammpsExportLattice2d, Square2dOpenIsShrinkWrappedInXyOnly) {
  // a scene file refuses an open 2D lattice; a SystemSpec made in code may have one (no walls to build)
  auto sc = hex2d_scene("periodic", "square2d");
  sc.system.packing.boundary = grainproof::packing::BoundaryKind::open;
  const auto d = sim::lammps_deck(sc);
  EXPECT_TRUE(has_line(d.input, "boundary s s p")) << "LAMMPS 2D: z periodic";
  EXPECT_TRUE(has_line(d.input, "dimension 2"));
  EXPECT_EQ(atoms_of(d.data).size(), 36u);
}

TEST(LammpsExportLattice2d, A3dLatticeIn2dIsRefusedByName) {
  try {
    const auto sc = hex2d_scene("periodic", "hcp");
    sim::lammps_deck(sc);
    ADD_FAILURE() << "hcp with dimension = 2 must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lattice = \"hex2d\", \"square2d\""), std::string::npos) << e.what();
  }
}
