// Reading the header and column variants MercuryDPM writes (lib/io/mercury.hpp): 3D and 2D .data (formats
// 14 and 8) and XBalls format 7, .fstat with marker 1 and 0 and nan radii, .ene with MercuryDPM's
// setw-aligned header, with extra columns (coupled codes), repeated (restart/append) and without header;
// and malformed or truncated files -> "<file>:<line>: expected ..., found ...".
// The sample files are written here the way MercuryDPM's operator<< writes them (default precision 6,
// right-aligned ene columns of width precision + 6); the values are small decimals, compared exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "lib/io/mercury.hpp"

namespace {

using namespace grainproof;

std::vector<io::DataSnapshot> data(const std::string& text) {
  std::istringstream is(text);
  return io::read_data(is, "v.data");
}
std::vector<io::FstatSnapshot> fstat(const std::string& text) {
  std::istringstream is(text);
  return io::read_fstat(is, "v.fstat");
}
std::vector<io::EneRecord> ene(const std::string& text) {
  std::istringstream is(text);
  return io::read_ene(is, "v.ene");
}

// MercuryDPM's ene header: each name right-aligned in a column of width 12 (precision 6 + 6).
std::string mercury_ene_header(const std::vector<std::string>& names) {
  std::ostringstream os;
  for (std::size_t k = 0; k < names.size(); ++k) os << std::setw(12) << (names[k] + (k + 1 < names.size() ? " " : "\n"));
  return os.str();
}
std::string mercury_ene_row(const std::vector<double>& v) {
  std::ostringstream os;
  for (std::size_t k = 0; k < v.size(); ++k) os << (k ? " " : "") << std::setw(12) << v[k];
  os << "\n";
  return os.str();
}
const std::vector<std::string> kEne = {"time",          "gravitEnergy",  "traKineticEnergy", "rotKineticEnergy",
                                       "elasticEnergy", "centerOfMassX", "centerOfMassY",    "centerOfMassZ"};

TEST(MercuryVariants, Data3DFormat14WithTrailingBlankAndCRLF) {
  // MercuryDPM ends the header with " " before the newline; a file edited on Windows has \r\n.
  const auto s = data("2 0.5 0 0 0 1 2 3 \r\n0.1 0.2 0.3 1 2 3 0.05 0 0 0 4 5 6 1\r\n0.4 0.5 0.6 -1 -2 -3 0.05 0 0 0 0 0 0 0\r\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].format, 14);
  EXPECT_EQ(s[0].time, 0.5);
  EXPECT_EQ(s[0].box[5], 3.0);
  ASSERT_EQ(s[0].particles.size(), 2u);
  EXPECT_EQ(s[0].particles[0][2], 0.3);
  EXPECT_EQ(s[0].particles[0][12], 6.0);
  EXPECT_EQ(s[0].particles[0][13], 1.0);
  EXPECT_EQ(s[0].particles[1][5], -3.0);
}

TEST(MercuryVariants, DataLinesOfOnlyWhitespaceAreBlank) {
  // "\r " (CR before a blank) once passed as a particle line of zero numbers (found by tests/fuzz)
  const auto s = data("1 0 0 0 0 1 1 1\n\r \n\f\n0 0 0 0 0 0 0.1 0 0 0 0 0 0 0\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].particles[0][6], 0.1);
}

TEST(MercuryVariants, Data2DFormat8) {
  // header "N time xmin ymin xmax ymax", particle "x y vx vy r angleZ omegaZ info"
  const auto s = data("1 0.25 -1 -2 1 2 \n0.1 0.2 0.3 0.4 0.05 0.6 0.7 2\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].format, 8);
  EXPECT_EQ(s[0].time, 0.25);
  const std::array<double, 6> box = {-1, -2, 0, 1, 2, 0};
  EXPECT_EQ(s[0].box, box);
  const std::array<double, 14> p = {0.1, 0.2, 0, 0.3, 0.4, 0, 0.05, 0, 0, 0.6, 0, 0, 0.7, 2};
  EXPECT_EQ(s[0].particles[0], p);
}

TEST(MercuryVariants, DataXBallsFormat7SwapsYAndZ) {
  // 3D header, particle "x z y vx vz vy r info"
  const auto s = data("1 0 0 0 0 1 1 1\n0.1 0.3 0.2 1 3 2 0.05 4\n");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].format, 7);
  const std::array<double, 14> p = {0.1, 0.2, 0.3, 1, 2, 3, 0.05, 0, 0, 0, 0, 0, 0, 4};
  EXPECT_EQ(s[0].particles[0], p);
}

TEST(MercuryVariants, DataSeveralSnapshotsAndAnEmptyOne) {
  const auto s = data("0 0 0 0 0 1 1 1\n\n1 1e-3 0 0 0 1 1 1\n0 0 0 0 0 0 0.5 0 0 0 0 0 0 0\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].particles.empty());
  EXPECT_EQ(s[1].time, 1e-3);
}

TEST(MercuryVariants, FstatMarkersNanRadiiAndWalls) {
  const std::string text =
      "# 0.1 1\n# 0 0 0 1 1 1\n# 0.05 0.05 0 0 0 0\n"
      "0.1 0 1 0.5 0.5 0.5 1e-06 0 2.5 0 -1 0 0 0 0 0\n"
      "0.1 1 0 0.5 0.5 0.5 1e-06 0 2.5 0 1 0 0 0 0 0\n"
      "0.1 0 -3 0.5 0 0.5 2e-06 0 5 0 0 -1 0 0 0 0\n"
      "# 0.2 0\n# 0 0 0 1 1 1\n# nan nan 0 0 0 0\n";  // an older file's marker; no particles -> nan radii
  const auto s = fstat(text);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].contact_point);
  ASSERT_EQ(s[0].contacts.size(), 3u);
  EXPECT_EQ(s[0].contacts[1].i, 1);
  EXPECT_EQ(s[0].contacts[1].j, 0);
  EXPECT_EQ(s[0].contacts[2].j, -3);  // wall index 2
  EXPECT_EQ(s[0].contacts[2].fn, 5.0);
  EXPECT_EQ(s[0].contacts[0].delta, 1e-6);
  EXPECT_FALSE(s[1].contact_point);
  EXPECT_TRUE(std::isnan(s[1].rmin));
  EXPECT_TRUE(s[1].contacts.empty());
}

TEST(MercuryVariants, EneMercuryHeaderAlignedWithLeadingBlanks) {
  const std::string header = mercury_ene_header(kEne);
  ASSERT_EQ(header.rfind("       time ", 0), 0u) << header;  // the case the reader once missed
  const auto r = ene(header + mercury_ene_row({0, -1, 2, 3, 4, 0.5, 0.25, 0.125}) + mercury_ene_row({0.01, -1, 1, 0, 5, 0.5, 0.25, 0.5}));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].gravitational, -1.0);
  EXPECT_EQ(r[0].elastic, 4.0);
  EXPECT_EQ(r[0].center_of_mass[2], 0.125);
  EXPECT_EQ(r[1].time, 0.01);
}

TEST(MercuryVariants, EneExtraColumnsPickedByName) {
  // a coupled code's header: time mass momentum_X..Z angMomentum_X..Z, then the usual eight
  std::vector<std::string> names = {"time",       "mass",          "momentum_X",    "momentum_Y",
                                    "momentum_Z", "angMomentum_X", "angMomentum_Y", "angMomentum_Z"};
  names.insert(names.end(), kEne.begin() + 1, kEne.end());
  const auto r = ene(mercury_ene_header(names) + mercury_ene_row({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].time, 1.0);
  EXPECT_EQ(r[0].gravitational, 9.0);
  EXPECT_EQ(r[0].kinetic, 10.0);
  EXPECT_EQ(r[0].rotational, 11.0);
  EXPECT_EQ(r[0].elastic, 12.0);
  EXPECT_EQ(r[0].center_of_mass[2], 15.0);
}

TEST(MercuryVariants, EneRepeatedOrMissingHeaderAndNan) {
  const std::string row = mercury_ene_row({0, 0, 0, 0, 0, NAN, NAN, NAN});  // MercuryDPM writes nan for m = 0
  const auto appended = ene(mercury_ene_header(kEne) + row + mercury_ene_header(kEne) + row);
  EXPECT_EQ(appended.size(), 2u);
  EXPECT_TRUE(std::isnan(appended[1].center_of_mass[0]));
  const auto headerless = ene("0 1 2 3 4 5 6 7\n");  // a restarted (appended) file's own part
  ASSERT_EQ(headerless.size(), 1u);
  EXPECT_EQ(headerless[0].center_of_mass[2], 7.0);
  const auto hashed = ene(
      "# time gravitEnergy traKineticEnergy rotKineticEnergy elasticEnergy centerOfMassX centerOfMassY centerOfMassZ\n0 1 2 3 4 5 6 7\n");
  EXPECT_EQ(hashed.size(), 1u);
}

// Every reader error names the file and the line, says what was expected and quotes what it found.
template <class F>
void expect_error(F read, const std::string& text, const std::string& where, const std::string& expected) {
  try {
    read(text);
    FAIL() << "no throw for:\n" << text;
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(where + ": expected"), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

TEST(MercuryVariants, MalformedAndTruncatedFilesNameFileLineAndExpectation) {
  expect_error(data, "3 0 0 0 0 1 1 1\n0 0 0 0 0 0 0.1 0 0 0 0 0 0 0\n", "v.data:2",
               "3 particle lines after the header at line 1 (read 1)");
  expect_error(data, "1 0 0 0 0 1 1 1\n0 0 zz 0 0 0 0.1 0 0 0 0 0 0 0\n", "v.data:2", "3D particle line");
  expect_error(data, "1 0 0 0 0 1 1 1\n0 0 0 0 0 0 0.1 0 0 0 0 0 0\n", "v.data:2", "14 numbers, or 8");
  expect_error(data, "2 0 0 0 0 1 1 1\n0 0 0 0 0 0 0.1 0 0 0 0 0 0 0\n1 2 3 4 5 6 7 8\n", "v.data:3", "14 numbers");
  expect_error(data, "1 0 0 0 0 1 1 1\n0 0 0 0 0 0 0.1 0 0 0\n", "v.data:2", "14 numbers, or 8");
  expect_error(data, "1.5 0 0 0 0 1 1 1\n", "v.data:1", "particle count N");
  expect_error(data, "-1 0 0 0 0 1 1 1\n", "v.data:1", "particle count N");
  expect_error(data, "1 0 0 0 1 1\n0 0 0 0 0.1 0 0\n", "v.data:2", "2D particle line");
  expect_error(data, "hello\n", "v.data:1", "snapshot header");
  expect_error(fstat, "# 0 1\n# 0 0 0 1 1 1\n", "v.fstat:2", "radius line");
  expect_error(fstat, "# 0 1\n0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0\n", "v.fstat:2", "box line");
  expect_error(fstat, "# 0 7\n", "v.fstat:1", "marker 1");
  expect_error(fstat, "0 0 1 0 0 0 0 0 0 0 0 0 0 0 0 0\n", "v.fstat:1", "before the first contact");
  expect_error(fstat, "# 0 1\n# 0 0 0 1 1 1\n# 1 1 0 0 0 0\n0 0 1 0 0 0 0 0 0 0 0 0 0 0 0\n", "v.fstat:4", "contact line");
  expect_error(fstat, "# 0 1\n# 0 0 0 1 1 1\n# 1 1 0 0 0 0\n0 0.5 1 0 0 0 0 0 0 0 0 0 0 0 0 0\n", "v.fstat:4", "whole-number indices");
  expect_error(ene, "time gravitEnergy\n0 1\n", "v.ene:1", "traKineticEnergy");
  expect_error(ene, "0 1 2 3 4 5 6 7\n0 1 2\n", "v.ene:2", "8 numbers");
}

TEST(MercuryVariants, FileReadersNameThePath) {
  EXPECT_THROW(io::read_data_file("/nonexistent/x.data"), std::runtime_error);
  try {
    io::read_ene_file("/nonexistent/x.ene");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.ene"), std::string::npos);
  }
}

}  // namespace
