// io::import_lammps (lib/io/lammps_import.hpp), the library side of `grainproof import lammps`: a LAMMPS dump (and
// its data file, and the wall file of a wall run) as a run directory, DIR/grainproof.data + DIR/summary.json. The
// command's own output is checked end to end by lammps.round_trip and lammps.walls (tests/lammps/check_lammps.py).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/io/lammps_import.hpp"
#include "lib/io/mercury.hpp"
#include "lib/io/snapshot_reader.hpp"

namespace {

using namespace grainproof;
namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("grainproof_import_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Two snapshots (TIMESTEP 100 and 200) of two spheres of radius 0.05, ids written out of order.
std::string dump_text(const std::string& bounds) {
  std::string s;
  for (const char* step : {"100", "200"})
    s += std::string("ITEM: TIMESTEP\n") + step + "\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS " + bounds +
         "\n0 1\n0 1\n0 1\nITEM: ATOMS id radius x y z\n2 0.05 0.1 0.2 0.3\n1 0.05 0.5 0.5 0.5\n";
  return s;
}

const std::string data_text =
    "LAMMPS data file\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # sphere\n\n"
    "2 1 0.1 2500 0.1 0.2 0.3\n1 1 0.1 2500 0.5 0.5 0.5\n";

const std::string walls_text =
    "# grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi\n"
    "100 0.001 0 1 0 1 0 1 -1 1 -2 2 -3 3\n"
    "200 0.002 0 0.95 0 1 0 1 -1.5 1.5 -2 2 -3 3\n";

TEST(LammpsImport, PeriodicDumpWithDataFileGetsTheReferenceStateFirst) {
  const auto d = temp_dir("periodic");
  write(d / "run.dump", dump_text("pp pp pp"));
  write(d / "run.data", data_text);
  io::LammpsImportRequest rq;
  rq.dump = (d / "run.dump").string();
  rq.data = (d / "run.data").string();
  rq.out = (d / "out").string();
  rq.dt = 0.5;
  rq.dt_given = true;
  int warnings = 0;
  rq.warn = [&](const std::string&) { ++warnings; };
  const auto r = io::import_lammps(rq);
  EXPECT_EQ(r.snapshots, 3u);  // the data file's state at time 0, then TIMESTEP 100 and 200
  EXPECT_EQ(r.atoms, 2u);
  EXPECT_EQ(r.walls_file, "");
  EXPECT_EQ(warnings, 0);
  const auto snaps = io::read_data_file((d / "out" / "grainproof.data").string());
  ASSERT_EQ(snaps.size(), 3u);
  EXPECT_EQ(snaps[0].time, 0.0);
  EXPECT_EQ(snaps[1].time, 50.0);
  EXPECT_EQ(snaps[2].time, 100.0);
  EXPECT_EQ(snaps[0].particles[0][6], 0.05);  // the data file's diameter 0.1
  EXPECT_EQ(snaps[1].particles[0][0], 0.5);   // sorted by id: atom 1 first
  const auto j = read_json(d / "out" / "summary.json");
  EXPECT_EQ(j["N"], 2);
  EXPECT_EQ(j["steps"], 200);
  EXPECT_EQ(j["time"], 100.0);
  EXPECT_EQ(j["source"]["snapshots"], 3);
  EXPECT_TRUE(j.contains("box"));
  EXPECT_FALSE(j.contains("walls"));
}

TEST(LammpsImport, WallDumpWithoutWallFileWarnsAndKeepsTheBox) {
  const auto d = temp_dir("nowalls");
  write(d / "run.dump", dump_text("ff ff ff"));
  io::LammpsImportRequest rq;
  rq.dump = (d / "run.dump").string();
  rq.out = (d / "out").string();
  std::vector<std::string> warnings;
  rq.warn = [&](const std::string& w) { warnings.push_back(w); };
  const auto r = io::import_lammps(rq);
  EXPECT_EQ(r.snapshots, 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], io::missing_wall_file_warning(rq.dump));
  const auto j = read_json(d / "out" / "summary.json");
  EXPECT_EQ(j["walls"]["x+"]["position"], 1.0);
  EXPECT_FALSE(j["walls"]["x+"].contains("force"));
  EXPECT_EQ(j["source"]["times"], "timestep x dt");
  EXPECT_EQ(j["time"], 200.0);  // dt 1: times are timesteps
}

TEST(LammpsImport, WallFileBesideTheDumpGivesWallsForcesAndTimes) {
  const auto d = temp_dir("walls");
  write(d / "run.dump", dump_text("ff ff ff"));
  write(d / "grainproof.walls", walls_text);
  io::LammpsImportRequest rq;
  rq.dump = (d / "run.dump").string();
  rq.out = (d / "out").string();
  int warnings = 0;
  rq.warn = [&](const std::string&) { ++warnings; };
  const auto r = io::import_lammps(rq);
  EXPECT_EQ(r.walls_file, (d / "grainproof.walls").string());
  EXPECT_EQ(warnings, 0);
  const auto snaps = io::read_data_file((d / "out" / "grainproof.data").string());
  ASSERT_EQ(snaps.size(), 2u);
  EXPECT_EQ(snaps[1].time, 0.002);   // the wall file's LAMMPS time (no dt given)
  EXPECT_EQ(snaps[1].box[3], 0.95);  // xmax: the x+ wall at that step
  const auto j = read_json(d / "out" / "summary.json");
  EXPECT_EQ(j["walls"]["x+"]["position"], 0.95);
  EXPECT_EQ(j["walls"]["x+"]["force"][0], 1.5);
  EXPECT_EQ(j["source"]["walls"], r.walls_file);
}

std::string error_of(const io::LammpsImportRequest& rq) {
  try {
    io::import_lammps(rq);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LammpsImport, ErrorsNameTheFileAndTheRule) {
  const auto d = temp_dir("errors");
  write(d / "p.dump", dump_text("pp pp pp"));
  write(d / "mixed.dump", dump_text("pp ff pp"));
  write(d / "w.walls", walls_text);
  io::LammpsImportRequest rq;
  rq.dump = (d / "p.dump").string();
  rq.out = (d / "out").string();
  rq.dt = 0;
  EXPECT_EQ(error_of(rq), "--dt = 0: must be > 0 (s per timestep)");
  rq.dt = 1;
  rq.walls = (d / "w.walls").string();
  EXPECT_EQ(error_of(rq),
            "--walls " + rq.walls + ": " + rq.dump + " is periodic (BOX BOUNDS pp pp pp); a wall file belongs to a boundary f f f dump");
  rq.walls.clear();
  rq.dump = (d / "mixed.dump").string();
  EXPECT_EQ(error_of(rq), rq.dump + ": BOX BOUNDS mixes periodic and non-periodic axes (grainproof knows a periodic box or six walls)");
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
