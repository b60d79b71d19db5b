// Potential energy density of the HCP (sec. 3.6, eqs. 91-115).
#pragma once

#include <map>
#include <string>

#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

struct EnergyDensity {
  // eqs. (98), (103), (106): n n of the example contact of each type (1-3, 1-8, 8-9)
  std::map<std::string, math::Mat3<Q23>> dyadic;
  // eqs. (101), (104), (109): u of one contact of each type, units k delta^2 / V_cell
  std::map<std::string, Q23> per_contact;
  // eqs. (102), (105), (110): the six contacts of each type in the cell
  std::map<std::string, Q23> per_type;
  Q23 cell_total;          // eq. (112): units k delta^2 / V_cell
  Q23 from_contact_count;  // eq. (115): 12 full contacts of (1/2) k delta^2, same units
  Q23 coefficient;         // eq. (114): u = coefficient * k delta^2 / l^3
};
EnergyDensity hcp_energy_density();

}  // namespace grainproof::theory
