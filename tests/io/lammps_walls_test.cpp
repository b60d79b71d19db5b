// The wall file of a LAMMPS wall run (lib/io/lammps_walls.hpp): exact reading of what LAMMPS prints with
// %.17g, and a clear error (file, line, field, value, rule) for every malformed or truncated file.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "lib/io/lammps_walls.hpp"

namespace grainproof::io {
namespace {

const std::string header = "# grainproof walls: step time xlo xhi ylo yhi zlo zhi F_xlo F_xhi F_ylo F_yhi F_zlo F_zhi\n";
// two lines as LAMMPS 2021 writes them for the quick wall scene (the x+ wall moved in by 1e-5 m)
const std::string line0 =
    "0 0 0 0.0085550000000000001 0 0.0076952850160847425 0 0.0073774585598132183 -0.59999999999994957 "
    "0.59999999999968934 -0.79999999999993276 0.59999999999968934 -1.3999999999998827 0.9999999999994823\n";
const std::string line1 =
    "11105 0.0050002041501931542 0 0.0085450000000000005 0 0.0076952850160847425 0 0.0073774585598132183 "
    "-2.4952277147062643 2.4952277147090887 -1.367080667357643 1.3670806673568503 -1.7667705360394108 "
    "1.7667705360403709\n";

std::vector<LammpsWallRecord> read(const std::string& text) {
  std::istringstream in(text);
  return read_lammps_walls(in, "t.walls");
}

// The message of the error read() throws, or "" if it throws none.
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LammpsWalls, ReadsEveryFieldExactly) {
  const auto r = read(header + line0 + "\n# a comment\n" + line1);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].step, 0);
  EXPECT_EQ(r[0].time, 0.0);
  EXPECT_EQ(r[0].line, 2);
  EXPECT_EQ(r[1].step, 11105);
  EXPECT_EQ(r[1].line, 5);
  // 17 significant digits read back to the same double as the shortest decimal of that double
  EXPECT_EQ(r[1].time, 0.0050002041501931542);
  EXPECT_EQ(r[0].position[1], 0.008555);
  EXPECT_EQ(r[1].position[1], 0.008545);
  EXPECT_EQ(r[1].position[3], 0.0076952850160847425);
  EXPECT_EQ(r[1].position[5], 0.007377458559813218);
  EXPECT_EQ(r[1].position[0], 0.0);
  EXPECT_EQ(r[1].force[0], -2.4952277147062643);
  EXPECT_EQ(r[1].force[1], 2.4952277147090887);
  EXPECT_EQ(r[1].force[5], 1.7667705360403709);
}

TEST(LammpsWalls, RejectsAFileWithoutTheHeaderOrWithoutLines) {
  EXPECT_NE(error_of("").find("t.walls: empty file"), std::string::npos);
  const auto e = error_of(line0);
  EXPECT_NE(e.find("t.walls:1: header = \"0 0 0"), std::string::npos) << e;
  EXPECT_NE(e.find("must start with \"# grainproof walls:\""), std::string::npos) << e;
  EXPECT_NE(error_of(header).find("t.walls: no wall line after the header"), std::string::npos);
  EXPECT_NE(error_of(header + "\n# only comments\n").find("no wall line"), std::string::npos);
}

TEST(LammpsWalls, RejectsATruncatedOrWideLine) {
  const std::string cut = line1.substr(0, line1.find(" -2.49"));  // a file cut after the positions
  auto e = error_of(header + line0 + cut);
  EXPECT_NE(e.find("t.walls:3: line = \"11105 "), std::string::npos) << e;
  EXPECT_NE(e.find("expected 14 numbers"), std::string::npos) << e;
  EXPECT_NE(e.find("found 8"), std::string::npos) << e;
  e = error_of(header + line0.substr(0, line0.size() - 1) + " 7\n");
  EXPECT_NE(e.find("t.walls:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("found 15"), std::string::npos) << e;
}

TEST(LammpsWalls, RejectsMalformedNumbers) {
  auto e = error_of(header + "1.5" + line0.substr(1));
  EXPECT_NE(e.find("t.walls:2: step = \"1.5\": must be an integer >= 0"), std::string::npos) << e;
  e = error_of(header + "-3" + line0.substr(1));
  EXPECT_NE(e.find("step = \"-3\""), std::string::npos) << e;
  e = error_of(header + "0 0 0 0.00855x" + line0.substr(line0.find(" 0 0.0076")));
  EXPECT_NE(e.find("t.walls:2: xhi = \"0.00855x\": must be a finite number"), std::string::npos) << e;
  e = error_of(header + "0 nan" + line0.substr(3));
  EXPECT_NE(e.find("time = \"nan\": must be a finite number"), std::string::npos) << e;
  e = error_of(header + "0 -1e-3" + line0.substr(3));
  EXPECT_NE(e.find("time = \"-1e-3\": must be >= 0"), std::string::npos) << e;
  std::string bad_force = line0;
  bad_force.replace(bad_force.find("-1.3999999999998827"), 19, "inf");
  e = error_of(header + bad_force);
  EXPECT_NE(e.find("F_zlo = \"inf\": must be a finite number"), std::string::npos) << e;
}

TEST(LammpsWalls, RejectsWallsThatDoNotEncloseTheSpheres) {
  // x+ below x-: the walls cross
  std::string crossed = line0;
  crossed.replace(crossed.find("0.0085550000000000001"), 21, "-0.001");
  const auto e = error_of(header + crossed);
  EXPECT_NE(e.find("t.walls:2: xhi = \"-0.001\": must be above xlo = 0"), std::string::npos) << e;
}

TEST(LammpsWalls, RejectsStepsOrTimesThatDoNotIncrease) {
  auto e = error_of(header + line1 + line0);  // step 0 after 11105
  EXPECT_NE(e.find("t.walls:3: step = \"0\": must increase (line 2 has step 11105)"), std::string::npos) << e;
  e = error_of(header + line0 + line0);  // the same step twice
  EXPECT_NE(e.find("t.walls:3: step = \"0\": must increase"), std::string::npos) << e;
  std::string same_time = line1;
  same_time.replace(same_time.find("0.0050002041501931542"), 21, "0");
  e = error_of(header + line0 + same_time);  // a later step at the same time
  EXPECT_NE(e.find("t.walls:3: time = \"0\": must increase with the step (line 2 has time 0)"), std::string::npos) << e;
}

TEST(LammpsWalls, FileErrorsNameThePath) {
  try {
    read_lammps_walls_file("/nonexistent/grainproof.walls");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/grainproof.walls: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace grainproof::io
