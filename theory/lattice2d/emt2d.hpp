// The elastic modulus tensor (eq. 74 in 2D) and the static potential energy density (eqs. 91-115 in 2D) of the
// periodic hex2d and square2d lattices of equal disks with linear springs, per unit AREA. 2D Voigt order 11, 22,
// 12: a Voigt matrix holds tensor components C_ijkl (no factors 2), strain vectors carry engineering shear.
//
// Both lattices are Bravais lattices (one disk per primitive cell): every disk is a centre of inversion, so the
// net force of a homogeneous strain vanishes on each disk and there is no internal relaxation (relaxed = affine),
// unlike the HCP's B sublattice shift (theory/hcp/emt.hpp).
#pragma once

#include "theory/lattice2d/lattice2d.hpp"

namespace grainproof::theory::lattice2d {

struct Elasticity {
  Q23 delta_over_l;  // x = delta/l; 0: springs about their reference length (no pre-stress)
  // C = (1/A) sum over contacts, each once, of k l^2 (E_I n)^T H (E_J n), H = n n - x (I - n n) (bond Hessian / k);
  // at x = 0 the affine EMT of eq. 74: (1/A) sum_c k l^2 n_i n_j n_k n_l. Units k (2D: force per length per strain).
  Voigt3 affine;
  M2 prestress;  // sigma0 = (1/A) sum_c U'(l) l n n = -(k x / (A/l^2)) sum_c n n, units k (negative: compression)
  // The tangent d sigma_I / d eps_J of the Cauchy stress of eq. 11 in 2D (per current area, tension positive) under
  // x -> (I + eps) x: what the slope of a DEM stress-strain curve measures. Equals `affine` at x = 0.
  Voigt3 affine_cauchy;
};
Elasticity elasticity(Lattice lattice, const Q23& delta_over_l = Q23(0));

struct EnergyDensity {
  Q23 per_contact;         // eqs. (92)-(94): u of one contact, (1/2) k delta^2 (n n : n n), units k delta^2
  Q23 contacts_per_cell;   // Z/2: each contact shared by two disks, one disk per cell
  Q23 cell_total;          // eq. (112) in 2D: sum over the cell's contacts of per_contact, units k delta^2
  Q23 from_contact_count;  // eq. (115) in 2D: (Z/2) full contacts of (1/2) k delta^2, same units
  Q23 coefficient;         // eq. (114) in 2D: u = coefficient * k delta^2 / l^2 (energy per area)
};
EnergyDensity energy_density(Lattice lattice);

}  // namespace grainproof::theory::lattice2d
