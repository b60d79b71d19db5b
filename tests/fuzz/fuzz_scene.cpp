// libFuzzer target: the scene parser (lib/io/scene.hpp) on arbitrary TOML text.
#include <stdexcept>

#include "lib/io/scene.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)grainproof::io::parse_scene(grainproof::fuzz::text(data, size), "fuzz.toml");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
