// Snapshot readers (lib/io/snapshot_reader.hpp, lib/io/lammps_dump.hpp): round trips with the engine's writers,
// LAMMPS dumps with shuffled columns and ids, malformed and truncated files -> errors naming file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "lib/analysis/rotation.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "lib/io/lammps_dump.hpp"
#include "lib/io/mercury.hpp"
#include "lib/sim/run_scene.hpp"
#include "lib/io/scene.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grainproof_snapshot_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

io::DataSnapshot data_snapshot(double t, double shift) {
  io::DataSnapshot s;
  s.time = t;
  s.box = {0, 0, 0, 1, 2, 3};
  for (int i = 0; i < 5; ++i) s.particles.push_back({0.1 * i + shift, 0.3, 0.1 + 0.5 * i, 0, 0, 0, 0.05 + 0.01 * i, 0, 0, 0, 0, 0, 0, 0});
  return s;
}

// Euler angles e1 e2 e3 of a .data line become the orientation Rz(e3) Ry(e2) Rx(e1); all-zero angles (a
// frictionless run) say so through orientation_angles; a dump carries no orientation.
TEST(SnapshotReader, MercuryDataOrientationsFromEulerAngles) {
  const auto d = temp_dir("euler");
  io::DataSnapshot s0 = data_snapshot(0, 0), s1 = data_snapshot(1, 0);
  s1.particles[2][7] = 0.25, s1.particles[2][8] = -0.5, s1.particles[2][9] = 1.5;
  {
    std::ofstream out(d / "r.data");
    io::write_data(out, s0);
    io::write_data(out, s1);
  }
  const std::string f = (d / "r.data").string();
  const auto a = io::read_snapshot(f + ":first"), b = io::read_snapshot(f + ":last");
  EXPECT_FALSE(a.orientation_angles);
  EXPECT_TRUE(b.orientation_angles);
  ASSERT_EQ(b.orientation.size(), 5u);
  EXPECT_TRUE(a.orientation[2] == math::Mat3<double>::identity());  // cos 0 = 1, sin 0 = 0 exactly
  EXPECT_TRUE(b.orientation[1] == math::Mat3<double>::identity());
  // R(2, 0) = -sin e2 and R(0, 0) = cos e3 cos e2 (17 digits round-trip the angles exactly)
  EXPECT_EQ(b.orientation[2](2, 0), -std::sin(-0.5));
  EXPECT_EQ(b.orientation[2](0, 0), std::cos(1.5) * std::cos(-0.5));
  EXPECT_EQ(b.orientation[2](2, 2), std::cos(-0.5) * std::cos(0.25));
  fs::remove_all(d);
}

TEST(SnapshotReader, MercuryDataRoundTripPicksFirstLastIndexAndTime) {
  const auto d = temp_dir("data");
  {
    std::ofstream out(d / "x.data");
    for (int k = 0; k < 3; ++k) io::write_data(out, data_snapshot(0.1 * k, 1e-3 * k));
  }
  const std::string f = (d / "x.data").string();
  const auto first = io::read_snapshot(f + ":first"), last = io::read_snapshot(f + ":last"), mid = io::read_snapshot(f + ":#1"),
             by_time = io::read_snapshot(f + ":0.2");
  EXPECT_EQ(first.index, 0u);
  EXPECT_EQ(last.index, 2u);
  EXPECT_EQ(mid.index, 1u);
  EXPECT_EQ(by_time.index, 2u);
  EXPECT_EQ(first.count, 3u);
  // 17 significant digits round-trip a double exactly
  const auto want = data_snapshot(0.1, 1e-3);
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t a = 0; a < 3; ++a) EXPECT_EQ(mid.points.position[i][a], want.particles[i][a]);
    EXPECT_EQ(mid.points.radius[i], want.particles[i][6]);
    EXPECT_EQ(mid.points.id[i], long(i + 1));
  }
  EXPECT_EQ(mid.points.boundary, core::Boundary::periodic);  // a lone .data file
  EXPECT_EQ(mid.points.box_length[2], 3.0);
  EXPECT_THROW(io::read_snapshot(f + ":#3"), std::invalid_argument);
  EXPECT_THROW(io::read_snapshot(f + ":0.15"), std::invalid_argument);
  EXPECT_THROW(io::read_snapshot(f + ":middle"), std::invalid_argument);
  fs::remove_all(d);
}

TEST(SnapshotReader, RunDirectoryOfTheEngine) {
  const auto d = temp_dir("run");
  const auto scene = io::parse_scene(R"(description = "reader test"
[packing]
lattice = "hcp"
boundary = "walls"
n = 3
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6
[material]
density = 2000.0
stiffness = 1e5
[run]
duration = 1e-4
[output]
every = 5e-5
files = ["data"]
)",
                                     "reader.toml");
  sim::RunOptions ro;
  ro.out_dir = d.string();
  const auto res = sim::run_scene(scene, ro);
  ASSERT_TRUE(res.completed);
  const auto s0 = io::read_snapshot(d.string() + ":first"), s1 = io::read_snapshot(d.string());
  EXPECT_EQ(s0.format, "grainproof-run");
  EXPECT_EQ(s0.points.boundary, core::Boundary::walls);  // from summary.json
  EXPECT_EQ(s0.points.size(), res.summary["N"].get<std::size_t>());
  EXPECT_EQ(s1.index, s1.count - 1);
  EXPECT_EQ(s0.points.radius[0], 1.07e-3);
  fs::remove(d / "summary.json");
  EXPECT_THROW(io::read_snapshot(d.string()), std::runtime_error);
  fs::remove_all(d);
}

TEST(LammpsDump, ShuffledColumnsAndIdsComeBackSortedById) {
  io::LammpsSnapshot s;
  s.timestep = 100;
  s.box = {-1, 1, -2, 2, 0, 5};
  s.periodic = {true, true, true};
  for (int i = 0; i < 6; ++i) {
    s.id.push_back(10 * (6 - i));  // 60, 50, ..., 10
    s.position.push_back({0.1 * i, -0.2 * i, 0.3 * i + 1});
    s.radius.push_back(0.01 * (i + 1));
  }
  std::ostringstream os;
  io::write_lammps_dump(os, s, {"z", "radius", "id", "type", "x", "y"}, {3, 0, 5, 1, 4, 2});
  std::istringstream is(os.str() + os.str());  // two snapshots
  const auto back = io::read_lammps_dump(is, "test.dump");
  ASSERT_EQ(back.size(), 2u);
  const auto& b = back[0];
  EXPECT_EQ(b.timestep, 100);
  EXPECT_EQ(b.periodic, (std::array<bool, 3>{true, true, true}));
  ASSERT_EQ(b.id.size(), 6u);
  for (std::size_t r = 0; r < 6; ++r) {
    const std::size_t i = 5 - r;  // id 10 (r = 0) is original index 5
    EXPECT_EQ(b.id[r], long(10 * (r + 1)));
    EXPECT_EQ(b.position[r], s.position[i]);
    EXPECT_EQ(b.radius[r], s.radius[i]);
  }
  // through the snapshot reader
  const auto d = temp_dir("dump");
  write(d / "a.dump", os.str());
  const auto snap = io::read_snapshot((d / "a.dump").string());
  EXPECT_EQ(snap.format, "lammps-dump");
  EXPECT_TRUE(snap.orientation.empty());  // a dump carries no orientation here
  EXPECT_FALSE(snap.orientation_angles);
  EXPECT_EQ(snap.points.boundary, core::Boundary::periodic);
  EXPECT_EQ(snap.points.id.front(), 10);
  EXPECT_EQ(snap.points.box_low[1], -2.0);
  EXPECT_EQ(snap.points.box_length[2], 5.0);
  fs::remove_all(d);
}

TEST(LammpsDump, QuaternionColumnsGiveOrientations) {
  // any column order; sphere 2 turned by 0.5 rad about z: (cos 0.25, 0, 0, sin 0.25)
  const auto d = temp_dir("quat");
  const std::string c = fmt::format("{:.17g}", std::cos(0.25)), s = fmt::format("{:.17g}", std::sin(0.25));
  write(d / "q.dump",
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
        "ITEM: ATOMS quatk id x y z radius quatj quatw quati\n"
        "0 1 0.1 0.1 0.1 0.05 0 1 0\n" +
            s + " 2 0.5 0.5 0.5 0.05 0 " + c + " 0\n");
  const auto q = io::read_snapshot((d / "q.dump").string());
  EXPECT_TRUE(q.orientation_angles);
  ASSERT_EQ(q.orientation.size(), 2u);
  EXPECT_TRUE(q.orientation[0] == math::Mat3<double>::identity());  // (1, 0, 0, 0) gives 1s and 0s exactly
  EXPECT_LT(analysis::frobenius<double>(q.orientation[1] - analysis::euler_xyz_orientation(0, 0, 0.5)), 4e-16);
  fs::remove_all(d);
}

TEST(LammpsDump, WithoutRadiusNeedsOne) {
  const auto d = temp_dir("norad");
  write(d / "a.dump",
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS x y z id\n"
        "0.1 0.1 0.1 4\n0.9 0.1 0.1 3\n0.1 0.9 0.1 2\n0.1 0.1 0.9 1\n");
  EXPECT_THROW(io::read_snapshot((d / "a.dump").string()), std::runtime_error);
  io::SnapshotOptions o;
  o.radius = 0.05;
  const auto s = io::read_snapshot((d / "a.dump").string(), o);
  EXPECT_EQ(s.points.boundary, core::Boundary::walls);
  EXPECT_EQ(s.points.position[0][2], 0.9);  // id 1
  fs::remove_all(d);
}

// The message names the file and the line and says what was expected.
void expect_error(const std::string& text, const std::string& line_tag, const std::string& expected) {
  std::istringstream is(text);
  try {
    io::read_lammps_dump(is, "bad.dump");
    FAIL() << "no throw for:\n" << text;
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.dump:" + line_tag), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

TEST(LammpsDump, MalformedAndTruncatedFilesNameFileAndLine) {
  // lines 1-8; ITEM: ATOMS is line 9, the atoms lines 10 and 11
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n";
  expect_error(head + "ITEM: ATOMS id x y z\n1 0.1 0.2 0.3\n", "11", "file ends early");
  expect_error(head + "ITEM: ATOMS id x y z\n1 0.1 0.2 0.3\n2 0.1 zz 0.3\n", "11", "a number in column y");
  expect_error(head + "ITEM: ATOMS id x y\n", "9", "a \"z\"");
  expect_error(head + "ITEM: ATOMS id x y z\n1 0.1 0.2\n2 0 0 0\n", "10", "4 columns");
  expect_error("ITEM: TIMESTEP\nabc\n", "2", "one integer timestep");
  expect_error("hello\n", "1", "ITEM: TIMESTEP");
  expect_error(head.substr(0, head.size() - 4) + "1 0\n", "8", "zhi > zlo");
  std::istringstream dup(head + "ITEM: ATOMS id x y z\n1 0 0 0\n1 0.5 0 0\n");
  EXPECT_THROW(io::read_lammps_dump(dup, "dup.dump"), std::runtime_error);
}

TEST(SnapshotReader, MalformedDataNamesTheFile) {
  const auto d = temp_dir("baddata");
  write(d / "x.data", "2 0 0 0 0 1 1 1\n0 0 0 0 0 0 0.1 0 0 0 0 0 0 0\n");
  try {
    io::read_snapshot((d / "x.data").string());
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("x.data"), std::string::npos) << m;
    EXPECT_NE(m.find("line"), std::string::npos) << m;
  }
  EXPECT_THROW(io::read_snapshot((d / "nothing.data").string()), std::runtime_error);
  fs::remove_all(d);
}

}  // namespace
