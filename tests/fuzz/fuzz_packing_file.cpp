// libFuzzer target: a packing file for [packing] file = ... (lib/io/packing_file.hpp) on arbitrary bytes: the format
// detection, the MercuryDPM .data and LAMMPS data readers into dem::Particles, and the starting-packing checks
// (cell list of the initial overlaps) for a periodic box and for walls, in 3D and in 2D.
#include <stdexcept>

#include "lib/io/packing_file.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = grainproof::fuzz::text(data, size);
  for (int dimension : {0, 2}) try {
      const auto f = grainproof::io::read_packing(text, "fuzz.data", "", dimension);
      for (bool periodic : {true, false}) try {
          grainproof::io::check_packing(f, periodic, 0.1, "packing.max_initial_overlap");
        } catch (const std::runtime_error&) {
        }
    } catch (const std::runtime_error&) {
    }
  return 0;
}
