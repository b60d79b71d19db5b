// One wall or periodic HCP of a given size, for the studies (`grainproof theory --packing n,p,q --json`): its sphere
// count (eq. 141), walls (eqs. 138-140), the spheres touching each wall and the contact time (eq. 117) of the
// thesis material, so that no study re-derives them.
#pragma once

#include <array>
#include <string>

#include <gmpxx.h>
#include <nlohmann/json.hpp>

#include "theory/hcp/counts.hpp"
#include "theory/lattice2d/counts2d.hpp"
#include "theory/output/document.hpp"

namespace grainproof::theory {

// The rational a decimal literal names: the shortest decimal of x (0.00107 -> 107/100000), as a study typed it.
mpq_class decimal_rational(double x);

// The wall lengths L_x, L_y, L_z of eqs. (138)-(140), exact and then rounded to double.
std::array<double, 3> wall_box(PackingSize s, double radius, double overlap);

// Spheres whose center is a - delta from each wall (x-, x+, y-, y+, z-, z+), counted from eqs. (131)-(141): the x
// walls hold the odd A rows (p a layer) and the even B rows (p - 1); y- the first A rows (n), y+ the last A rows
// (even, n - 1), no B row (shifted l/(2 sqrt3) in y); z- the bottom A layer ((2n - 1) p), z+ the top B layer
// ((2n - 1)(p - 1) + n - 1).
std::array<long long, 6> wall_contact_counts(PackingSize s);

// eq. (117) contact time of two equal spheres of the material, t_c = pi / sqrt(k/m12 - eta0^2), m12 = m/2 (eq. 118)
double contact_time_of(const ThesisParameters& p);

// {"n","p","q","N","box","volume_fraction","wall_contacts":{"x-",...},"t_c","dt"} of the wall packing of size s
nlohmann::json packing_document(PackingSize s, const ThesisParameters& p);

// A 2D lattice packing of the scene keys `[packing] dimension = 2, lattice, n, p` (theory/lattice2d/counts2d.hpp),
// for the radius and overlap of p: {"lattice","n","p","boundary","N","pair_contacts","wall_contacts": {"x-",...}
// (walls only),"box","area","area_fraction","energy_density_coefficient","radius","overlap"}; u = coefficient k delta^2.
// No contact time: the 2D mass convention (density per area) has no value in Table 15.
nlohmann::json packing2d_document(lattice2d::Lattice lattice, lattice2d::PackingSize s, bool periodic, const ThesisParameters& p);

// The packing a spec names (`grainproof theory --packing SPEC`, the validation cases' theory('packing2d/SPEC/...')):
// "n,p,q" the HCP wall packing (packing_document), "LATTICE:n,p[:walls|:periodic]" a 2D lattice packing (walls by
// default). Throws std::invalid_argument naming the spec and the rule.
nlohmann::json packing_document_of(const std::string& spec, const ThesisParameters& p);

}  // namespace grainproof::theory
