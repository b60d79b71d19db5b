// Doc test of README.md's worked example: the line it shows as the output of
//   python3 -c "... print(t['emt_relaxed_voigt'][0][0])"
// must be what `grainproof theory --json` writes for that entry (theory/output/document.cpp: the relaxed C11 of
// hcp_elasticity() through to_json_number), printed as Python prints the parsed dict (keys sorted as nlohmann
// writes them, the double as its shortest round-trip repr). The README once showed a decimal that is not
// 29 sqrt2/24; this test fails whenever the example and the program disagree.
#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <string>

#include "theory/hcp/emt.hpp"
#include "theory/output/json_number.hpp"

namespace {

std::string python_repr(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip, as Python's repr
  return std::string(buf, r.ptr);
}

std::string readme_output_after(const std::string& command_fragment) {
  std::ifstream f(std::string(GRAINPROOF_SOURCE_DIR) + "/README.md");
  std::string line;
  while (std::getline(f, line))
    if (line.find(command_fragment) != std::string::npos) {
      std::getline(f, line);
      return line;
    }
  return "<README.md has no line containing " + command_fragment + ">";
}

TEST(ReadmeExample, RelaxedC11IsWhatTheoryWrites) {
  const auto c = grainproof::theory::hcp_elasticity().relaxed(0, 0);
  const auto j = grainproof::theory::to_json_number(c);
  ASSERT_EQ(j["exact"].get<std::string>(), "29*sqrt(2)/24");
  const std::string want = "{'decimal': '" + j["decimal"].get<std::string>() + "', 'exact': '" + j["exact"].get<std::string>() +
                           "', 'value': " + python_repr(j["value"].get<double>()) + "}";
  EXPECT_EQ(readme_output_after("print(t['emt_relaxed_voigt'][0][0])"), want);
}

TEST(ReadmeExample, DecimalIsTheDigitsOf29Sqrt2Over24) {
  // independent of the Q23 printer: 29 sqrt2 / 24 to 30 digits (Python decimal, 40 digits: 1.708841387867489850635373875086...)
  const auto j = grainproof::theory::to_json_number(grainproof::theory::hcp_elasticity().relaxed(0, 0));
  EXPECT_EQ(j["decimal"].get<std::string>(), "1.70884138786748985063537387509");
}

}  // namespace
