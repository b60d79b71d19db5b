// grainproof export lammps (lib/io/lammps_export.hpp): the numbers of the mapping, the data file read back by
// our own data reader against the engine's initial state, and the deck's lines for each kind of scene.
// (That LAMMPS computes k delta + gamma0 d(delta)/dt from these lines is checked against LAMMPS itself in
// tests/lammps, lammps.pair_force.)
#include <gtest/gtest.h>

#include <cmath>
#include <charconv>
#include <limits>
#include <sstream>
#include <string>

#include "lib/dem/engine.hpp"
#include "lib/io/lammps_data.hpp"
#include "lib/io/lammps_export.hpp"
#include "lib/io/scene.hpp"

namespace grainproof::io {
namespace {

Scene scene(const std::string& rel) { return parse_scene_file(std::string(GRAINPROOF_SOURCE_DIR) + "/" + rel); }

std::string exact_decimal(double x) {  // as the exporter writes numbers: the shortest round-trip decimal
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

bool has_line(const std::string& text, const std::string& line) { return ("\n" + text).find("\n" + line + "\n") != std::string::npos; }

TEST(LammpsExport, MappingOfThePeriodicCompression) {
  const auto sc = scene("scenes/table23/P_1000_x.toml");
  const auto d = lammps_deck(sc);
  const auto& m = d.mapping;
  const dem::Engine<double> e(sc.system);
  EXPECT_EQ(m.dt, e.dt());  // the same time step, bit for bit
  EXPECT_EQ(m.mass, e.mass());
  EXPECT_EQ(m.kn, 1e5);
  // gamma_n m_eff = gamma0: LAMMPS multiplies by m_eff = m/2; two roundings (divide, multiply): 2 eps
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(m.gamma_n_pair * (m.mass / 2), 4e-2, 2 * eps * 4e-2);
  EXPECT_NEAR(m.gamma_n_wall * m.mass, 4e-2, 2 * eps * 4e-2);
  EXPECT_EQ(m.skin, 0.2 * 1.07e-3);
  EXPECT_EQ(m.run_steps, std::lround(0.06 / e.dt()));
  EXPECT_EQ(m.dump_every, std::lround(0.005 / e.dt()));
  EXPECT_EQ(m.relax_steps, 0);
  EXPECT_TRUE(has_line(d.input, "atom_style sphere"));
  EXPECT_TRUE(has_line(d.input, "boundary p p p"));
  EXPECT_NE(d.input.find("pair_style gran/hooke " + exact_decimal(1e5) + " NULL "), std::string::npos);
  EXPECT_NE(d.input.find(" NULL 0.0 0\n"), std::string::npos);  // xmu = 0, dampflag 0: frictionless
  EXPECT_NE(d.input.find("fix load all deform 1 x variable v_dLx v_ratex remap x\n"), std::string::npos) << d.input;
  EXPECT_NE(d.input.find("dump out all custom " + std::to_string(m.dump_every) + " grainproof.dump id type radius x y z vx vy vz\n"),
            std::string::npos);
  EXPECT_EQ(d.input.find("fx fy fz"), std::string::npos);
  LammpsExportOptions with_forces;
  with_forces.forces = true;
  EXPECT_NE(lammps_deck(sc, with_forces).input.find("vx vy vz fx fy fz"), std::string::npos);
}

TEST(LammpsExport, DataFileHoldsTheEngineStateExactly) {
  const auto sc = scene("scenes/table23/P_1000_x.toml");
  const auto d = lammps_deck(sc);
  std::istringstream in(d.data);
  const auto data = read_lammps_data(in, "exported.data");
  const dem::Engine<double> e(sc.system);
  ASSERT_EQ(data.id.size(), e.size());
  const auto hi = e.box_high();
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(data.box[2 * k], 0.0);
    EXPECT_EQ(data.box[2 * k + 1], hi[k]);  // 17 significant digits: exact
  }
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_EQ(data.id[i], static_cast<long>(i + 1));  // id = the thesis' sphere number
    const auto x = e.wrapped_position(i);
    for (std::size_t k = 0; k < 3; ++k) ASSERT_EQ(data.position[i][k], x[k]) << i;
    EXPECT_EQ(data.radius[i], 1.07e-3);
    EXPECT_EQ(data.density[i], 2000.0);
  }
  EXPECT_TRUE(data.velocity.empty());
}

TEST(LammpsExport, WallsRelaxationAndMovingWall) {
  const auto sc = scene("scenes/table23/W_900_x.toml");
  const auto d = lammps_deck(sc);
  const dem::Engine<double> e(sc.system);
  const auto w = e.wall_positions();
  EXPECT_TRUE(has_line(d.input, "boundary f f f"));
  // the unmoved walls: y and z both, x only the low one; the x+ wall moves on a plane region
  EXPECT_NE(d.input.find("fix wall_y all wall/gran hooke " + exact_decimal(1e5) + " 0.0 "), std::string::npos) << d.input;
  EXPECT_NE(d.input.find(" xplane " + exact_decimal(w[0]) + " NULL\n"), std::string::npos) << d.input;
  EXPECT_NE(d.input.find("region load0 plane " + exact_decimal(w[1]) + " 0 0 -1 0 0 side in move v_load0 NULL NULL units box\n"),
            std::string::npos)
      << d.input;
  EXPECT_NE(d.input.find("fix wall_load0 all wall/gran/region hooke"), std::string::npos);
  // [relax]: fix halt on E_kin every check_every, then the run phase
  EXPECT_EQ(d.mapping.relax_steps, std::lround(0.5 / e.dt()));
  EXPECT_EQ(d.mapping.relax_check, std::lround(1e-3 / e.dt()));
  EXPECT_NE(d.input.find("fix relax all halt " + std::to_string(d.mapping.relax_check) + " v_ke < 1e-24 error continue\n"), std::string::npos)
      << d.input;
  // the box is the walls (boundary f: the sphere centres lie inside)
  std::istringstream in(d.data);
  const auto data = read_lammps_data(in, "walls.data");
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(data.box[k], w[k]);
}

}  // namespace
}  // namespace grainproof::io
