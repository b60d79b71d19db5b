// LAMMPS dump custom reader (lib/io/lammps_dump.hpp): the ITEM: ATOMS header decides the column order.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/io/lammps_dump.hpp"

namespace grainproof::io {
namespace {

LammpsSnapshot sample() {
  LammpsSnapshot s;
  s.timestep = 1234;
  s.box = {0, 0.0214, -0.001, 0.02, 0.5, 1.5};
  s.periodic = {true, true, true};
  s.id = {3, 7, 9};
  s.position = {{0.001, 0.002, 0.6}, {0.011, 0.0123456789012345, 0.7}, {0.02, -0.0005, 1.49}};
  s.radius = {1.07e-3, 1.07e-3, 1.1e-3};
  s.velocity = {{1e-3, -2e-3, 3e-3}, {0, 0, 0}, {-1.5e-7, 2.5e-9, 1}};
  return s;
}

TEST(LammpsDump, AnyColumnOrderRoundTripsExactly) {
  const auto s = sample();
  for (const std::vector<std::string>& cols : {std::vector<std::string>{"id", "type", "radius", "x", "y", "z", "vx", "vy", "vz"},
                                               std::vector<std::string>{"vz", "z", "radius", "vy", "x", "id", "vx", "type", "y"}}) {
    std::ostringstream os;
    write_lammps_dump(os, s, cols, {2, 0, 1});   // processor order: not sorted by id
    std::istringstream in(os.str() + os.str());  // two snapshots
    const auto r = read_lammps_dump(in, "t.dump");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[1].timestep, 1234);
    EXPECT_EQ(r[0].id, s.id);  // sorted by id again
    // exact: 17 significant digits round-trip a double
    EXPECT_EQ(r[0].position, s.position);
    EXPECT_EQ(r[0].radius, s.radius);
    EXPECT_EQ(r[0].velocity, s.velocity);
    EXPECT_EQ(r[0].box, s.box);
    EXPECT_EQ(r[0].periodic, s.periodic);
  }
}

TEST(LammpsDump, DiameterScaledCoordinatesAndNoVelocities) {
  const std::string text =
      "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 2\n0 4\n-1 1\nITEM: ATOMS xs diameter ys id zs vx fx\n"
      "0.25 0.5 0.5 1 0.75 1 2\n";
  std::istringstream in(text);
  const auto r = read_lammps_dump(in, "s.dump");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].position[0][0], 0.5);  // 0 + 0.25 * 2
  EXPECT_EQ(r[0].position[0][1], 2.0);
  EXPECT_EQ(r[0].position[0][2], 0.5);  // -1 + 0.75 * 2
  EXPECT_EQ(r[0].radius[0], 0.25);
  EXPECT_TRUE(r[0].velocity.empty());  // vx alone is not a velocity
  EXPECT_FALSE(r[0].periodic[0]);
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    read_lammps_dump(in, "e.dump");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(LammpsDump, ErrorsNameFileLineAndRule) {
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n";
  EXPECT_NE(error_of(head + "ITEM: ATOMS x y z\n").find("e.dump:9: expected an \"id\" column"), std::string::npos);
  EXPECT_NE(error_of(head + "ITEM: ATOMS id x y z vx vy vz\n1 0 0 0 0 0 0\n").find("e.dump:11: file ends early: expected atom line 2 of 2"),
            std::string::npos)
      << error_of(head + "ITEM: ATOMS id x y z vx vy vz\n1 0 0 0 0 0 0\n");
  EXPECT_NE(
      error_of(head + "ITEM: ATOMS id x y z vx vy vz\n1 0 0 0 0 0 0\n2 0 0 0 a 0 0\n").find("e.dump:11: expected a number in column vx"),
      std::string::npos);
}

// A corrupt atom count (fuzzer finding: 1e14 atoms announced, one line given) must not allocate for the
// count: the reader fails at the first missing line, naming it.
TEST(LammpsDump, HugeAtomCountFailsAtTheMissingLineNotInTheAllocator) {
  const std::string text =
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n100000000000000\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id xs ys zs\n1 0.5 0.5 0.5\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("e.dump:11: file ends early: expected atom line 2 of 100000000000000"), std::string::npos) << e;
}

}  // namespace
}  // namespace grainproof::io
