// LAMMPS data-file reader (lib/io/lammps_data.hpp): the sphere and atomic styles, image flags, Velocities,
// skipped sections, and the errors that name the file, the line and what was expected.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/io/lammps_data.hpp"

namespace grainproof::io {
namespace {

const char* sphere_file = R"(two spheres # title line
  2 atoms
  1 atom types

  0 0.01 xlo xhi
  -1 2.5 ylo yhi   # a comment
  0 4 zlo zhi

Masses

1 1.0

Atoms # sphere

2 1 0.002 2000 0.004 0.5 1.25 1 0 -1
1 1 0.00214 2500 1e-3 2e-3 3e-3

Velocities

2 1.5 -2 0 0 0 0
1 0 0 3e-3 0 0 0
)";

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    read_lammps_data(in, "t.data");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(LammpsData, SphereStyleSortedByIdWithImagesAndVelocities) {
  std::istringstream in(sphere_file);
  const auto d = read_lammps_data(in, "t.data");
  EXPECT_EQ(d.title, "two spheres # title line");
  EXPECT_EQ(d.atom_style, "sphere");
  ASSERT_EQ(d.id.size(), 2u);
  EXPECT_EQ(d.id[0], 1);
  EXPECT_EQ(d.id[1], 2);
  // exact: the numbers are read by strtod and halved / shifted by whole box lengths of exactly representable sums
  EXPECT_EQ(d.radius[0], 0.00214 / 2);
  EXPECT_EQ(d.density[1], 2000.0);
  EXPECT_EQ(d.position[0][2], 3e-3);
  EXPECT_EQ(d.position[1][0], 0.004 + 0.01);  // ix = 1: + Lx
  EXPECT_EQ(d.position[1][1], 0.5);
  EXPECT_EQ(d.position[1][2], 1.25 - 4.0);  // iz = -1: - Lz
  ASSERT_EQ(d.velocity.size(), 2u);
  EXPECT_EQ(d.velocity[0][2], 3e-3);  // the Velocities lines are matched by id, not by order
  EXPECT_EQ(d.velocity[1][0], 1.5);
  EXPECT_EQ(d.box[2], -1.0);
  EXPECT_EQ(d.box[3], 2.5);
}

TEST(LammpsData, AtomicStyle) {
  std::istringstream in("t\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # atomic\n\n7 1 0.25 0.5 0.75\n");
  const auto d = read_lammps_data(in, "a.data");
  EXPECT_EQ(d.atom_style, "atomic");
  EXPECT_TRUE(d.radius.empty());
  EXPECT_EQ(d.id[0], 7);
  EXPECT_EQ(d.position[0][1], 0.5);
}

TEST(LammpsData, ErrorsNameFileLineAndRule) {
  std::string s = sphere_file;
  EXPECT_NE(error_of(s.replace(s.find("0 0.01 xlo xhi"), 14, "0 0.01 xlo")).find("t.data:5: expected a header line"), std::string::npos)
      << error_of(s);
  EXPECT_NE(error_of("t\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n0.1 0 0 xy xz yz\n").find("orthogonal box"), std::string::npos);
  EXPECT_NE(error_of("t\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n").find("no \"zlo zhi\""), std::string::npos);
  // truncated: the Atoms section ends before the header's count
  const std::string trunc = "t\n3 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # sphere\n\n1 1 0.1 1 0 0 0\n";
  EXPECT_NE(error_of(trunc).find("t.data:10: file ends early: expected atom line 2 of 3"), std::string::npos) << error_of(trunc);
  const std::string dup = "t\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 0.1 1 0 0 0\n1 1 0.1 1 0 0 0\n";
  EXPECT_NE(error_of(dup).find("id 1 appears twice"), std::string::npos) << error_of(dup);
  const std::string neg = "t\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 -0.1 1 0 0 0\n";
  EXPECT_NE(error_of(neg).find("t.data:9: expected a positive finite diameter"), std::string::npos) << error_of(neg);
  EXPECT_NE(error_of("t\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # ellipsoid\n\n").find("sphere or atomic"),
            std::string::npos);
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
}

}  // namespace
}  // namespace grainproof::io
