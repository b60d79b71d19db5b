// Shared by the close-packed generators (hcp.cpp, cubic.cpp): layers of a stacking sequence.
#pragma once

#include <string>

#include "lib/packing/packing.hpp"

namespace grainproof::packing {

// Close-packed layers stacked by `stacking` ("AB" = HCP, "ABC" = FCC), repeated `repeats` times.
// Layer m of the sequence is shifted by m (1, 1, 1) in the close-packed frame (eq. 65: the B offset
// (1/2, 1/(2 sqrt3), sqrt(2/3)) l). Row r of a layer lies at Y = 3 r + m (eqs. 122-123: row spacing
// sqrt3/2 l = 3 units); a row starts at X = (r + m) mod 2 (eqs. 120-121: even rows are shifted l/2, and
// "the x-coordinates of the second layer are the reverse of the layer below").
Packing close_packed_periodic(const std::string& lattice, const std::string& stacking, int n, int p, int repeats);

// Throws std::invalid_argument "packing.<field> = <value>: <rule>" unless ok.
void require_parameter(bool ok, const char* field, int value, const std::string& rule);

}  // namespace grainproof::packing
