// Instantiates the DEM engine for double (one template, lib/dem/engine_impl.hpp).
#include "lib/dem/engine_impl.hpp"

namespace grainproof::dem {
template class Engine<double>;
}  // namespace grainproof::dem
