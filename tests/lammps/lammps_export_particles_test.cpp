// The LAMMPS export of packings given particle by particle (SystemSpec::particles: a file or the generator) and of
// 2D scenes (lib/sim/lammps_export.hpp), tested by the text of the deck and the data file; with LAMMPS installed
// also by the masses LAMMPS makes of the data file (skipped with the reason otherwise).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lib/io/scene.hpp"
#include "lib/sim/lammps_export.hpp"

namespace io = grainproof::io;
namespace sim = grainproof::sim;
namespace fs = std::filesystem;

namespace {

const double pi = 3.14159265358979323846;

// Three particles of different radii in a box; dashpot 0 (unequal masses are not mapped with a dashpot).
io::Scene particle_scene(int dimension, const std::string& boundary) {
  std::string text =
      "description = \"particles\"\n[packing]\nlattice = \"hcp\"\nboundary = \"" + boundary +
      "\"\nn = 4\np = 2\nq = 2\nradius = 1e-3\noverlap = 1e-6\n[material]\ndensity = 2000.0\nstiffness = 1e5\ndashpot = 0.0\n"
      "[run]\nduration = 1e-4\ndt = 1e-6\n[output]\nevery = 5e-5\n";
  io::Scene sc = io::parse_scene(text, "particles.toml");
  grainproof::dem::Particles p;
  p.position = {
      {1e-3, 1e-3, dimension == 2 ? 0.0 : 1e-3}, {3.1e-3, 1e-3, dimension == 2 ? 0.0 : 1e-3}, {2e-3, 3e-3, dimension == 2 ? 0.0 : 2e-3}};
  p.radius = {1e-3, 1.2e-3, 0.8e-3};
  p.id = {7, 8, 9};
  p.box_low = {0, 0, 0};
  p.box_high = {6e-3, 6e-3, dimension == 2 ? 0.0 : 6e-3};
  sc.system.particles = p;
  sc.system.dimension = dimension;
  return sc;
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

bool has_line(const std::string& text, const std::string& line) { return ("\n" + text).find("\n" + line + "\n") != std::string::npos; }

}  // namespace

TEST(LammpsExportParticles, ThreeDimensionalKeepsIdsDiametersAndDensity) {
  const auto d = sim::lammps_deck(particle_scene(3, "periodic"));
  const auto atoms = atoms_of(d.data);
  ASSERT_EQ(atoms.size(), 3u);
  EXPECT_EQ(atoms[0][0], "7");  // the file's ids
  EXPECT_EQ(atoms[1][2], "0.0024");
  EXPECT_EQ(atoms[2][3], "2000") << "3D: LAMMPS' m = 4/3 pi r^3 density is grainproof's sphere mass";
  EXPECT_TRUE(has_line(d.data, "0 0.006 zlo zhi"));
  EXPECT_TRUE(has_line(d.input, "boundary p p p"));
  EXPECT_EQ(d.input.find("dimension 2"), std::string::npos);
  EXPECT_EQ(d.mapping.mass, 2000.0 * 4.0 / 3.0 * pi * 0.8e-3 * 0.8e-3 * 0.8e-3) << "the lightest sphere";
  EXPECT_EQ(d.mapping.dt, 1e-6);
}

TEST(LammpsExportParticles, GivenMassesBecomeTheDensityColumn) {
  auto sc = particle_scene(3, "periodic");
  sc.system.particles->mass = {1e-5, 2e-5, 3e-5};
  const auto atoms = atoms_of(sim::lammps_deck(sc).data);
  const double col = std::stod(atoms[1][3]);
  const double r = 1.2e-3;
  EXPECT_NEAR(col * 4.0 / 3.0 * pi * r * r * r, 2e-5, 4e-16 * 2e-5) << "LAMMPS' mass from the column is the given one (a few eps)";
}

TEST(LammpsExportParticles, TwoDimensionalDeckIsAPlaneWithASlab) {
  const auto d = sim::lammps_deck(particle_scene(2, "walls"));
  EXPECT_TRUE(has_line(d.input, "dimension 2"));
  EXPECT_TRUE(has_line(d.input, "boundary f f p")) << "LAMMPS 2D: z periodic";
  EXPECT_TRUE(has_line(d.input, "fix plane all enforce2d"));
  EXPECT_TRUE(has_line(d.input, "fix integrate all nve/sphere disc"));
  EXPECT_EQ(d.input.find("wall_zlo"), std::string::npos) << "no z walls in 2D";
  EXPECT_NE(d.input.find("fix wall_ylo all wall/gran"), std::string::npos);
  EXPECT_TRUE(has_line(d.data, "-0.0012 0.0012 zlo zhi")) << "the slab: -r_max..r_max";
  const auto atoms = atoms_of(d.data);
  for (std::size_t i = 0; i < 3; ++i) {
    const double r = std::stod(atoms[i][2]) / 2, col = std::stod(atoms[i][3]);
    // grainproof's 2D disk: m = rho pi r^2 (rho per unit area); LAMMPS makes 4/3 pi r^3 col of the column
    EXPECT_NEAR(col * 4.0 / 3.0 * pi * r * r * r, 2000.0 * pi * r * r, 8e-16 * 2000.0 * pi * r * r) << "atom " << atoms[i][0];
    EXPECT_EQ(atoms[i][6], "0") << "z = 0";
  }
}

TEST(LammpsExportParticles, RefusesWhatItCannotMap) {
  auto sc = particle_scene(3, "periodic");
  sc.system.material.dashpot = 0.04;
  try {
    sim::lammps_deck(sc);
    ADD_FAILURE() << "unequal masses with a dashpot must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("material.dashpot = 0.04"), std::string::npos) << e.what();
  }
  auto bad = particle_scene(3, "periodic");
  bad.system.particles->radius.pop_back();
  EXPECT_THROW(sim::lammps_deck(bad), std::invalid_argument);
  auto lattice2d = io::parse_scene(
      "[packing]\nlattice = \"hcp\"\nn = 4\np = 2\nq = 2\nradius = 1e-3\noverlap = 1e-6\n[material]\ndensity = 2000.0\nstiffness = "
      "1e5\ndashpot = 0.0\n[run]\nduration = 1e-4\n",
      "l.toml");
  lattice2d.system.dimension = 2;
  EXPECT_THROW(sim::lammps_deck(lattice2d), std::invalid_argument);
}

// LAMMPS itself: the masses it makes of the 2D and 3D data files (dump custom mass) are grainproof's.
TEST(LammpsExportParticles, LammpsMakesGrainproofsMasses) {
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) GTEST_SKIP() << "lmp not found (GRAINPROOF_WITH_LAMMPS=1 script/bootstrap)";
  for (int dim : {3, 2}) {
    auto sc = particle_scene(dim, dim == 2 ? "walls" : "periodic");
    sc.duration = 0;
    const fs::path dir = fs::temp_directory_path() / ("grainproof_lammps_particles_" + std::to_string(dim));
    fs::remove_all(dir);
    auto d = sim::export_lammps(sc, dir.string());
    std::ofstream(dir / "in.grainproof", std::ios::app) << "write_dump all custom masses.dump id mass modify sort id format float %.17g\n";
    const std::string cmd = "cd " + dir.string() + " && OMP_NUM_THREADS=1 lmp -in in.grainproof -log log.lammps -screen none";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "LAMMPS failed: see " << (dir / "log.lammps").string();
    std::ifstream in(dir / "masses.dump");
    std::string line;
    for (int i = 0; i < 9; ++i) std::getline(in, line);
    const double radii[3] = {1e-3, 1.2e-3, 0.8e-3};
    for (int i = 0; i < 3; ++i) {
      long id = 0;
      double m = 0;
      in >> id >> m;
      const double r = radii[i];
      const double ours = dim == 2 ? 2000.0 * pi * r * r : 2000.0 * 4.0 / 3.0 * pi * r * r * r;
      EXPECT_NEAR(m, ours, 8e-16 * ours) << "dimension " << dim << ", atom " << id;
    }
  }
}
