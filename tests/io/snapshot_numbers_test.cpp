// Snapshots for `grainproof analyze` (lib/io/snapshot_reader.hpp): MercuryDPM 2D .data gives dimension 2, a LAMMPS
// data file is a snapshot, and coordinates that make the box arithmetic meaningless (1e308, nan, more than 1e6
// box lengths away) are an error naming the file, the sphere, the value and the rule -- before this, a dump
// coordinate of 1e308 gave `null` strain gradients with exit 0.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <fmt/format.h>

#include "lib/io/mercury.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("gp_snapshot_numbers_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string dump(const std::string& x2) {
  return "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 0.01\n0 0.01\n0 0.01\nITEM: ATOMS id x y z radius\n"
         "1 0.002 0.002 0.002 0.001\n2 " +
         x2 + " 0.007 0.007 0.001\n";
}

std::string error_of(const std::string& name) {
  try {
    io::read_snapshot(name);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_HAS(msg, part) EXPECT_NE(std::string(msg).find(part), std::string::npos) << "expected: " << (part) << "\ngot: " << (msg)

}  // namespace

TEST(SnapshotNumbers, Mercury2DIsDimension2) {
  io::DataSnapshot s;
  s.format = 8;
  s.box = {0, 0, 0, 0.01, 0.02, 0};
  s.particles.push_back({0.002, 0.003, 0, 0, 0, 0, 0.001, 0, 0, 0, 0, 0, 0, 0});
  s.particles.push_back({0.006, 0.012, 0, 0, 0, 0, 0.0015, 0, 0, 0, 0, 0, 0, 0});
  std::ofstream out(dir() / "two.data");
  io::write_data(out, s);
  out.close();
  const auto snap = io::read_snapshot((dir() / "two.data").string());
  EXPECT_EQ(snap.points.dimension, 2);
  EXPECT_EQ(snap.points.box_length[0], 0.01);
  EXPECT_EQ(snap.points.box_length[1], 0.02);
  EXPECT_EQ(snap.points.box_length[2], 1.0);  // unused in 2D: a disk of unit thickness
  EXPECT_EQ(snap.points.position[1][1], 0.012);
  EXPECT_EQ(snap.points.radius[1], 0.0015);
  // a 3D file stays 3D
  s.format = 14;
  s.box = {0, 0, 0, 0.01, 0.02, 0.01};
  std::ofstream out3(dir() / "three.data");
  io::write_data(out3, s);
  out3.close();
  EXPECT_EQ(io::read_snapshot((dir() / "three.data").string()).points.dimension, 3);
}

TEST(SnapshotNumbers, LammpsDataIsASnapshot) {
  const std::string f = write("p.lmpdata",
                              "title\n\n2 atoms\n1 atom types\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n0 0.01 zlo zhi\n\nAtoms # sphere\n\n"
                              "12 1 0.002 2000 0.007 0.007 0.007 1 0 0\n5 1 0.003 2000 0.002 0.002 0.002\n");
  const auto s = io::read_snapshot(f);
  EXPECT_EQ(s.format, "lammps-data");
  EXPECT_EQ(s.count, 1u);
  EXPECT_EQ(s.points.id, (std::vector<long>{5, 12}));
  EXPECT_EQ(s.points.radius, (std::vector<double>{0.0015, 0.001}));
  EXPECT_EQ(s.points.position[1][0], 0.007 + 0.01);  // image flag 1: unwrapped
  EXPECT_EQ(s.points.boundary, core::Boundary::periodic);
  EXPECT_EQ(io::read_snapshot(f + ":first").points.size(), 2u);
  EXPECT_THROW(io::read_snapshot(f + ":#1"), std::invalid_argument);  // one snapshot only
}

TEST(SnapshotNumbers, HugeOrNonFiniteCoordinatesAreErrors) {
  EXPECT_EQ(error_of(write("ok.dump", dump("0.007"))), "no error");
  EXPECT_HAS(error_of(write("huge.dump", dump("1e308"))),
             "huge.dump: sphere id 2: x = 1e+308: |x - xlo| must be <= 1e6 box lengths (box length 0.01)");
  EXPECT_HAS(error_of(write("nan.dump", dump("nan"))), "nan.dump: sphere id 2: x = nan: coordinates must be finite");
  EXPECT_HAS(error_of(write("inf.dump", dump("-inf"))), "inf.dump: sphere id 2: x = -inf: coordinates must be finite");
  // the limit: 1e6 box lengths from the low face is accepted, 1.5e6 is not
  EXPECT_EQ(error_of(write("edge.dump", dump("1e4"))), "no error");  // 1e6 box lengths of 0.01
  EXPECT_HAS(error_of(write("far.dump", dump("1.5e4"))), "far.dump: sphere id 2: x = 15000: |x - xlo| must be <= 1e6 box lengths");
  // the same rule on a MercuryDPM file
  EXPECT_HAS(error_of(write("huge.data",
                            "2 0 0 0 0 0.01 0.01 0.01\n0.002 0.002 0.002 0 0 0 0.001 0 0 0 0 0 0 0\n"
                            "0.007 1e308 0.007 0 0 0 0.001 0 0 0 0 0 0 0\n")),
             "huge.data: sphere id 2: y = 1e+308: |y - ylo| must be <= 1e6 box lengths");
  EXPECT_HAS(error_of(write("rinf.data", "1 0 0 0 0 0.01 0.01 0.01\n0.002 0.002 0.002 0 0 0 inf 0 0 0 0 0 0 0\n")),
             "rinf.data: sphere id 1: radius = inf: must be finite");
}
