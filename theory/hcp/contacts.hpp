// The contact network of an HCP sphere (sec. 3.2.1): the 12 normal unit vectors, eqs. 62-67.
#pragma once

#include <array>
#include <string>

#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

// "1-2", "1-3", ..., "1-13": the thesis' contact order (Fig. 14).
const std::array<std::string, 12>& contact_labels();

// eqs. (62)-(67): n_{1->j} = (x_j - x_1)/|x_j - x_1| for j = 2..13, derived from the lattice
// (thesis_spheres), not typed in. Layer B gives eq. (67) for contacts 8..13.
std::array<V3, 12> contact_normals(Layer layer);

// Whether contact index c (0..11) joins sphere 1 to the other sublattice (contacts 1-8 .. 1-13).
constexpr bool is_interlayer_contact(std::size_t c) { return c >= 6; }

}  // namespace grainproof::theory
