// libFuzzer target: the LAMMPS data-file reader (lib/io/lammps_data.hpp) on arbitrary bytes.
#include <sstream>
#include <stdexcept>

#include "lib/io/lammps_data.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream is(grainproof::fuzz::text(data, size));
  try {
    (void)grainproof::io::read_lammps_data(is, "fuzz.data");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
