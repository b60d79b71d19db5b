// A LAMMPS wall dump read directly (`grainproof analyze --ref DUMP`, lib/io/snapshot_reader.hpp) takes its walls
// from the wall file (lib/io/lammps_walls.hpp), as `grainproof import lammps` does: the line of the snapshot's
// TIMESTEP, from grainproof.walls beside the dump or the file given; without one a warning, with one that lacks the
// TIMESTEP an error naming file, step and rule. The end-to-end equality with import + analyze on a LAMMPS run is
// lammps.walls_quick (tests/lammps/check_lammps.py).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/io/lammps_dump.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grainproof_snapwalls_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const std::string header = "# grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi\n";

// Two snapshots (TIMESTEP 0 and 500) of four spheres, BOX BOUNDS ff ff ff (or pp pp pp): the box stays where the
// walls started, as LAMMPS keeps it for a region wall.
std::string dump_text(bool periodic) {
  std::ostringstream os;
  for (long step : {0L, 500L}) {
    io::LammpsSnapshot s;
    s.timestep = step;
    s.box = {0, 1, 0, 1, 0, 1};
    s.periodic = {periodic, periodic, periodic};
    for (int i = 0; i < 4; ++i) {
      s.id.push_back(i + 1);
      s.position.push_back({0.2 + 0.2 * i - 1e-3 * double(step) / 500, 0.3 + 0.1 * i, 0.5});
      s.radius.push_back(0.1);
    }
    io::write_lammps_dump(os, s, {"id", "type", "radius", "x", "y", "z"});
  }
  return os.str();
}

// Step 0: the walls at the dump's box; step 500: x+ moved in, and the other five off the box too, with digits a
// float parse must keep (17 significant).
const std::string line0 = "0 0 0 1 0 1 0 1 -1 1 -1 1 -1 1\n";
const std::string line500 = "500 0.0050000000000000001 0.012345678901234568 0.98765432109876543 0.03125 0.96875 0.1 0.9 -2 2 -3 3 -4 4\n";

void expect_box(const io::Snapshot& s, double xlo, double xhi, double ylo, double yhi, double zlo, double zhi) {
  // exact: the reader takes the file's doubles and subtracts once, as import's .data file (17 digits) + from_data do
  EXPECT_EQ(s.points.box_low[0], xlo);
  EXPECT_EQ(s.points.box_low[1], ylo);
  EXPECT_EQ(s.points.box_low[2], zlo);
  EXPECT_EQ(s.points.box_length[0], xhi - xlo);
  EXPECT_EQ(s.points.box_length[1], yhi - ylo);
  EXPECT_EQ(s.points.box_length[2], zhi - zlo);
}

TEST(SnapshotWalls, TheWallFileBesideTheDumpGivesEachSnapshotsWalls) {
  const auto d = temp_dir("beside");
  write(d / "run.dump", dump_text(false));
  write(d / "grainproof.walls", header + line0 + line500);
  const std::string f = (d / "run.dump").string();
  const auto a = io::read_snapshot(f + ":first"), b = io::read_snapshot(f + ":last"), c = io::read_snapshot(f + ":500");
  EXPECT_EQ(a.points.boundary, core::Boundary::walls);
  EXPECT_EQ(a.walls, (d / "grainproof.walls").string());
  EXPECT_EQ(b.walls, a.walls);
  EXPECT_TRUE(a.warning.empty()) << a.warning;
  EXPECT_TRUE(b.warning.empty()) << b.warning;
  expect_box(a, 0, 1, 0, 1, 0, 1);
  expect_box(b, 0.012345678901234568, 0.98765432109876543, 0.03125, 0.96875, 0.1, 0.9);
  expect_box(c, 0.012345678901234568, 0.98765432109876543, 0.03125, 0.96875, 0.1, 0.9);
  // the spheres themselves are the dump's (the wall file moves only the walls)
  EXPECT_EQ(b.points.position[3][0], 0.2 + 0.2 * 3 - 1e-3);
  fs::remove_all(d);
}

TEST(SnapshotWalls, AGivenWallFileOverridesTheOneBeside) {
  const auto d = temp_dir("given");
  write(d / "run.dump", dump_text(false));
  write(d / "grainproof.walls", header + line0 + line500);
  write(d / "other.walls", header + line0 + "500 0.005 0 0.75 0 1 0 1 0 0 0 0 0 0\n");
  io::SnapshotOptions o;
  o.walls = (d / "other.walls").string();
  const auto b = io::read_snapshot((d / "run.dump").string() + ":last", o);
  EXPECT_EQ(b.walls, o.walls);
  expect_box(b, 0, 0.75, 0, 1, 0, 1);
  fs::remove_all(d);
}

TEST(SnapshotWalls, WithoutAWallFileTheBoxStaysAndAWarningSaysSo) {
  const auto d = temp_dir("none");
  write(d / "run.dump", dump_text(false));
  const std::string f = (d / "run.dump").string();
  const auto b = io::read_snapshot(f + ":last");
  EXPECT_TRUE(b.walls.empty());
  expect_box(b, 0, 1, 0, 1, 0, 1);
  EXPECT_EQ(b.warning, io::missing_wall_file_warning(f));
  EXPECT_NE(b.warning.find(f + " has no wall file"), std::string::npos) << b.warning;
  EXPECT_NE(b.warning.find("where they started"), std::string::npos) << b.warning;
  fs::remove_all(d);
}

TEST(SnapshotWalls, AWallFileWithoutTheSnapshotsTimestepIsAnError) {
  const auto d = temp_dir("nostep");
  write(d / "run.dump", dump_text(false));
  const std::string walls = (d / "grainproof.walls").string(), f = (d / "run.dump").string();
  write(walls, header + line0 + "400 0.004 0 1 0 1 0 1 0 0 0 0 0 0\n");
  EXPECT_NO_THROW(io::read_snapshot(f + ":first"));  // TIMESTEP 0 has its line
  try {
    io::read_snapshot(f + ":last");
    FAIL() << "no throw for a wall file without TIMESTEP 500";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(walls + ": ", 0), 0u) << m;
    EXPECT_NE(m.find("no line for TIMESTEP 500 of " + f), std::string::npos) << m;
    EXPECT_NE(m.find("one line per dump snapshot"), std::string::npos) << m;
  }
  fs::remove_all(d);
}

TEST(SnapshotWalls, AMalformedWallFileIsNamedWithItsLine) {
  const auto d = temp_dir("bad");
  write(d / "run.dump", dump_text(false));
  const std::string walls = (d / "grainproof.walls").string();
  write(walls, header + "0 0 0 1 0 1 0 1 -1 1 -1 1 -1\n");  // 13 numbers
  try {
    io::read_snapshot((d / "run.dump").string());
    FAIL() << "no throw for a short wall line";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(walls + ":2: line = "), std::string::npos) << m;
    EXPECT_NE(m.find("found 13"), std::string::npos) << m;
  }
  fs::remove_all(d);
}

TEST(SnapshotWalls, APeriodicDumpTakesNoWallFile) {
  const auto d = temp_dir("periodic");
  write(d / "run.dump", dump_text(true));
  write(d / "grainproof.walls", header + line0 + line500);
  const std::string f = (d / "run.dump").string();
  // the one beside is not looked for (as import): the box is the dump's, no warning
  const auto b = io::read_snapshot(f + ":last");
  EXPECT_EQ(b.points.boundary, core::Boundary::periodic);
  EXPECT_TRUE(b.walls.empty());
  EXPECT_TRUE(b.warning.empty()) << b.warning;
  expect_box(b, 0, 1, 0, 1, 0, 1);
  // a given one is an error naming the file and the rule
  io::SnapshotOptions o;
  o.walls = (d / "grainproof.walls").string();
  try {
    io::read_snapshot(f + ":last", o);
    FAIL() << "no throw for a wall file with a periodic dump";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("wall file " + o.walls + ": " + f + " is not a wall dump"), std::string::npos) << m;
  }
  fs::remove_all(d);
}

}  // namespace
