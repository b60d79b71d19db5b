// Instantiates the DEM engine for quad (one template, lib/dem/engine_impl.hpp).
#include "lib/dem/engine_impl.hpp"

namespace grainproof::dem {
template class Engine<math::quad>;
}  // namespace grainproof::dem
