// grainproof export lammps (lib/sim/lammps_export.hpp): the numbers of the mapping, the data file read back by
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
#include "lib/sim/lammps_export.hpp"
#include "lib/io/scene.hpp"

namespace grainproof::sim {
namespace {

using io::parse_scene_file;
using io::read_lammps_data;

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
  // nothing of the walls in a periodic deck (no wall file, t0 frozen as before)
  EXPECT_EQ(d.input.find("wall"), std::string::npos);
  EXPECT_TRUE(has_line(d.input, "variable t0 equal $(time:%.17g)"));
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
  // the unmoved walls, one fix each (its contacts array gives that wall's force): y and z both, x only the low
  // one; the x+ wall moves on a plane region
  const std::string law = "hooke " + exact_decimal(1e5) + " 0.0 " + exact_decimal(d.mapping.gamma_n_wall) + " 0.0 0.0 0 ";
  EXPECT_TRUE(has_line(d.input, "fix wall_xlo all wall/gran " + law + "xplane " + exact_decimal(w[0]) + " NULL contacts")) << d.input;
  EXPECT_EQ(d.input.find("fix wall_xhi "), std::string::npos);
  EXPECT_TRUE(has_line(d.input, "fix wall_ylo all wall/gran " + law + "yplane " + exact_decimal(w[2]) + " NULL contacts"));
  EXPECT_TRUE(has_line(d.input, "fix wall_yhi all wall/gran " + law + "yplane NULL " + exact_decimal(w[3]) + " contacts"));
  EXPECT_TRUE(has_line(d.input, "fix wall_zlo all wall/gran " + law + "zplane " + exact_decimal(w[4]) + " NULL contacts"));
  EXPECT_TRUE(has_line(d.input, "fix wall_zhi all wall/gran " + law + "zplane NULL " + exact_decimal(w[5]) + " contacts"));
  EXPECT_TRUE(has_line(d.input, "region load0 plane " + exact_decimal(w[1]) + " 0 0 -1 0 0 side in move v_load0 NULL NULL units box"))
      << d.input;
  EXPECT_TRUE(has_line(d.input, "fix wall_load0 all wall/gran/region " + law + "region load0 contacts"));
  // the moved wall is there during the relaxation, at rest: eq. 119 from t0, and t0 starts past the relaxation's
  // last step (an internal variable: LAMMPS reads it exactly), set to the relaxation's end after it
  const auto pos = [&](const std::string& s) { return d.input.find(s); };
  const std::string t0_before = "variable t0 internal " + exact_decimal(static_cast<double>(d.mapping.relax_steps + 1) * e.dt()) + "\n";
  ASSERT_NE(pos(t0_before), std::string::npos) << d.input;
  EXPECT_GT(static_cast<double>(d.mapping.relax_steps + 1) * e.dt(), static_cast<double>(d.mapping.relax_steps) * e.dt());
  EXPECT_LT(pos(t0_before), pos("variable load0 equal "));
  EXPECT_NE(pos("(time-v_t0-0)"), std::string::npos);
  EXPECT_EQ(pos("${t0}"), std::string::npos);
  EXPECT_LT(pos("fix wall_load0 "), pos("\nrun " + std::to_string(d.mapping.relax_steps) + "\n"));
  EXPECT_GT(pos("variable t0 delete\nvariable t0 internal $(time:%.17g)\n"), pos("\nrun " + std::to_string(d.mapping.relax_steps) + "\n"));
  EXPECT_LT(pos("variable t0 delete\n"), pos("\nrun " + std::to_string(d.mapping.run_steps) + "\n"));
  // wall forces: minus the sum of each wall fix's contact forces along its axis (columns 2-4), in the thermo
  EXPECT_TRUE(has_line(d.input, "compute wf_xlo all reduce sum f_wall_xlo[2]"));
  EXPECT_TRUE(has_line(d.input, "compute wf_xhi all reduce sum f_wall_load0[2]"));
  EXPECT_TRUE(has_line(d.input, "compute wf_yhi all reduce sum f_wall_yhi[3]"));
  EXPECT_TRUE(has_line(d.input, "compute wf_zlo all reduce sum f_wall_zlo[4]"));
  EXPECT_TRUE(
      has_line(d.input, "thermo_style custom step time c_ke pe press lx ly lz c_wf_xlo c_wf_xhi c_wf_ylo c_wf_yhi c_wf_zlo c_wf_zhi"));
  // the wall file: fix print at the dump's interval from before the relaxation, 14 fields, the moved wall as
  // the region's point plus its displacement; the final state's line after the run when the dump writes it
  const std::string line = "$(step) $(time:%.17g) $(" + exact_decimal(w[0]) + ":%.17g) $(" + exact_decimal(w[1]) + "+v_load0:%.17g) $(" +
                           exact_decimal(w[2]) + ":%.17g) $(" + exact_decimal(w[3]) + ":%.17g) $(" + exact_decimal(w[4]) + ":%.17g) $(" +
                           exact_decimal(w[5]) +
                           ":%.17g) $(-c_wf_xlo:%.17g) $(-c_wf_xhi:%.17g) $(-c_wf_ylo:%.17g) $(-c_wf_yhi:%.17g) "
                           "$(-c_wf_zlo:%.17g) $(-c_wf_zhi:%.17g)";
  const std::string every = std::to_string(d.mapping.dump_every);
  const std::string fix_print = "fix walls all print " + every + " \"" + line +
                                "\" file grainproof.walls screen no title \"# grainproof walls: step time xlo xhi ylo yhi zlo zhi "
                                "F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi\"";
  EXPECT_TRUE(has_line(d.input, fix_print)) << d.input;
  EXPECT_LT(pos(fix_print), pos("fix relax "));
  EXPECT_LT(pos("dump out all custom " + every + " "), pos(fix_print));  // the same interval N as the dump
  EXPECT_TRUE(has_line(d.input, "if \"$(step%" + every + ") != 0\" then \"print '" + line + "' append grainproof.walls screen no\""));
  // after the relaxation (which may end on a dump step, printed already) the next print is the next multiple of N
  const std::string second = "fix walls all print v_walls_next \"" + line +
                             "\" append grainproof.walls screen no title \"# the loading, from the end of the relaxation\"";
  EXPECT_TRUE(has_line(d.input, "variable walls_next equal (floor(step/" + every + ")+1)*" + every));
  EXPECT_TRUE(has_line(d.input, second)) << d.input;
  EXPECT_GT(pos("unfix walls\n"), pos("\nrun " + std::to_string(d.mapping.relax_steps) + "\n"));
  EXPECT_LT(pos(second), pos("\nrun " + std::to_string(d.mapping.run_steps) + "\n"));
  // [relax]: fix halt on E_kin every check_every, then the run phase
  EXPECT_EQ(d.mapping.relax_steps, std::lround(0.5 / e.dt()));
  EXPECT_EQ(d.mapping.relax_check, std::lround(1e-3 / e.dt()));
  EXPECT_NE(d.input.find("fix relax all halt " + std::to_string(d.mapping.relax_check) + " v_ke < 1e-24 error continue\n"),
            std::string::npos)
      << d.input;
  // the box is the walls (boundary f: the sphere centers lie inside)
  std::istringstream in(d.data);
  const auto data = read_lammps_data(in, "walls.data");
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(data.box[k], w[k]);
}

}  // namespace
}  // namespace grainproof::sim
