#include "theory/hcp/energy.hpp"

#include "theory/hcp/cell.hpp"
#include "theory/hcp/contacts.hpp"

namespace grainproof::theory {

namespace {
// eq. (92) with eqs. (93)-(94): u = (1/2) sigma : eps for a (part of a) contact with stiffness k', overlap
// delta', length l': sigma = k' l' delta' / V n n, eps = delta'/l' n n, so u = (1/2) k' delta'^2 (nn : nn) / V.
// Returned in units of k delta^2 / V for k' = k_factor k and delta' = delta_factor delta.
Q23 contact_energy(const V3& n, const Q23& k_factor, const Q23& delta_factor) {
  const auto nn = math::outer(n, n);
  Q23 nn_nn(0);  // eq. (100): the trace of (n n) . (n n)^T
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) nn_nn += nn(i, j) * nn(i, j);
  return Q23::rational(1, 2) * k_factor * delta_factor * delta_factor * nn_nn;
}
}  // namespace

EnergyDensity hcp_energy_density() {
  EnergyDensity e;
  const auto s = thesis_spheres(Layer::A);
  const auto unit = [](const V3& v) { return v / sqrt_exact(math::norm2(v)); };
  const V3 n13 = unit(s[3] - s[1]), n18 = unit(s[8] - s[1]), n89 = unit(s[9] - s[8]);
  e.dyadic["1-3"] = math::outer(n13, n13);  // eq. (98)
  e.dyadic["1-8"] = math::outer(n18, n18);  // eq. (103)
  e.dyadic["8-9"] = math::outer(n89, n89);  // eq. (106)
  const Q23 half = Q23::rational(1, 2);
  // Type 1: half of the contact lies in the cell: delta' = delta/2, l' = l/2, k' = 2k (eqs. 96-97).
  e.per_contact["type1"] = contact_energy(n13, Q23(2), half);  // eq. (101)
  // Type 2: the whole contact lies in the cell (eq. 104).
  e.per_contact["type2"] = contact_energy(n18, Q23(1), Q23(1));
  // Type 3: full length, half the volume: k' = k/2 (eqs. 107-109).
  e.per_contact["type3"] = contact_energy(n89, half, Q23(1));
  for (const auto& [type, u] : e.per_contact) e.per_type[type] = Q23(6) * u;       // eqs. (102), (105), (110)
  e.cell_total = e.per_type["type1"] + e.per_type["type2"] + e.per_type["type3"];  // eqs. (111)-(112)
  e.from_contact_count = Q23(12) * half;                                           // eq. (115)
  e.coefficient = e.cell_total / hcp_unit_cell().volume;                           // eq. (114)
  return e;
}

}  // namespace grainproof::theory
