// Deterministic splitting of the degenerate octahedral holes of a (near-)perfect lattice.
//
// In a perfect HCP or FCC the six vertices of an octahedral hole are co-spherical; a double-precision
// snapshot of it is co-spherical only up to rounding, so CGAL's exact predicates split each octahedron
// along whichever of its 3 diagonals the rounding noise favours -- differently in different layer gaps.
// This pass finds every group of 4 Delaunay cells with one circumcenter (within 1e-9 of their
// circumradius) and 6 distinct vertices, and re-splits it along the diagonal the exact theory calls "cgal"
// (theory/hcp/space_cells.hpp): the one joining the 3rd and 4th vertex in x-y-z lexicographic order
// (coordinates equal within 1e-9 R count as equal, so rounding cannot reorder them). The 4 new cells are
// positively oriented and stored as the canonical translate (tessellation.hpp). Groups that are not such an
// octahedron (the 3rd and 4th vertex not opposite, a hull face, a periodic box so small that a cell meets
// itself) are left as CGAL made them. For a non-degenerate snapshot (perturbations >> 1e-9 R) nothing changes.
// The re-split cells are Delaunay to within the tolerance: they are the exact Delaunay cells of the
// lattice the snapshot rounds.
#pragma once

#include <cstddef>

#include "lib/tessellation/tessellation.hpp"

namespace grainproof::tessellation {

// Returns the number of octahedra re-split (0 when none was degenerate).
std::size_t resplit_degenerate_octahedra(const Input& input, Tessellation& t, double relative_tolerance = 1e-9);

}  // namespace grainproof::tessellation
