// Instantiates the DEM engine for mpfr50 (one template, lib/dem/engine_impl.hpp).
#include "lib/dem/engine_impl.hpp"

namespace grainproof::dem {
template class Engine<math::mpfr50>;
}  // namespace grainproof::dem
