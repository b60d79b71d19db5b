// Shared scene texts and helpers of the scene-file tests.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lib/io/scene.hpp"

namespace grainproof::testing {

// The smallest valid periodic HCP scene (sec. 4.2.1 minimum 3 x 2 x 2), Table 15 material, a short run.
inline const char* minimal_periodic_scene() {
  return R"(
[packing]
lattice = "hcp"
boundary = "periodic"
n = 3
p = 2
q = 2
radius = 1.07e-3
overlap = 1e-6

[material]
density = 2000.0
stiffness = 1e5
dashpot = 4e-2

[run]
duration = 1e-4
dt = "auto"
)";
}

// The message of the error that parsing `text` raises, or "no error".
inline std::string scene_error_of(const std::string& text) {
  try {
    io::parse_scene(text, "bad.toml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// `s` with the first `from` replaced by `to` (a test failure if `from` is absent).
inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? s : s.replace(pos, from.size(), to);
}

}  // namespace grainproof::testing
