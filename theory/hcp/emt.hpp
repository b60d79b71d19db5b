// The elastic modulus tensor of the HCP (sec. 3.3, eqs. 68-81), affine and with internal relaxation.
//
// HCP is a lattice with a two-sphere basis: under a homogeneous strain the B sublattice may shift
// relative to A. With nearest-neighbour springs this internal shift lowers C11 = C22 and C66 and raises
// C12 -- the thesis never considers it (sec. 5.2.4 compares slopes with the affine eq. 79 only).
// All matrices in Voigt order 11, 22, 33, 23, 13, 12 (lib/math/voigt.hpp), in units of k/l.
#pragma once

#include "lib/math/voigt.hpp"
#include "theory/hcp/lattice.hpp"

namespace grainproof::theory {

using Voigt = math::Voigt6<Q23>;
using Shift = math::Mat<Q23, 3, 6>;

// eq. (78): the fabric n_i n_j n_k n_l of one contact; eq. (79)/(81): summed over the 12 contacts of a sphere.
Voigt fabric_of_contact(const V3& n);
Voigt fabric_sum(Layer layer);

struct HcpElasticity {
  Q23 delta_over_l;                 // x = delta/l; 0: springs about their reference length (no pre-stress)
  Voigt affine;                     // C of the affine deformation, (1/V) sum_c k l^2 [...], units k/l
  Voigt relaxed;                    // C after minimising over the B sublattice shift
  Shift internal_shift;             // s = internal_shift * eps_voigt, shift of B relative to A in units of l
  math::Mat3<Q23> shift_stiffness;  // M = sum over A->B bonds of the bond Hessian / k
  Shift coupling;                   // column J: B_J = sum over A->B bonds of (H/k) (E_J n)
  // What a DEM stress-strain slope measures: the tangent d sigma_I / d eps_J of the Cauchy stress of eq. 11
  // (tension positive, current volume) under x -> (I + eps) x, without and with the internal shift. At x = 0
  // both equal `affine` / `relaxed`; with pre-stress they differ by O(x) terms, among them -sigma0 tr(eps).
  math::Mat3<Q23> prestress;  // sigma0 = (1/V) sum_c U'(l) l n n, units k/l (negative: compression)
  Voigt affine_cauchy;
  Voigt relaxed_cauchy;
};

// Elastic constants of the perfect periodic HCP with nearest-neighbour linear springs, each contact
// counted once, V = sqrt2 l^3 per two-sphere cell. With x = delta/l > 0 the springs have rest length 2a and
// carry k delta at the reference state (pre-stress); C is then the second derivative of the energy per
// volume with respect to the symmetric strain eps of x -> (I + eps) x:
//   bond Hessian H = k [ n n^T - x (I - n n^T) ],  C_IJ = (1/V) sum_c l^2 (E_I n)^T H (E_J n).
HcpElasticity hcp_elasticity(const Q23& delta_over_l = Q23(0));

}  // namespace grainproof::theory
