#include "theory/lattice2d/emt2d.hpp"

namespace grainproof::theory::lattice2d {

namespace {
// Bond Hessian in units of k: n n^T - x (I - n n^T).
M2 bond_hessian(const V2& n, const Q23& x) {
  const M2 nn = outer(n, n);
  return nn - x * (M2::identity() - nn);
}

// Change of one bond's term U'(|l|) l (x) l / |l| of eq. (11) (units k l^2) when the bond vector changes by l dv:
// k l^2 [ (n.dv) n n - x (dv n^T + n dv^T - (n.dv) n n) ], with U'' = k and U' = -k delta = -k x l.
M2 bond_stress_change(const V2& n, const V2& dv, const Q23& x) {
  const Q23 ndv = dot(n, dv);
  const M2 nn = outer(n, n);
  return nn * ndv - x * (outer(dv, n) + outer(n, dv) - nn * ndv);
}
}  // namespace

Elasticity elasticity(Lattice lattice, const Q23& x) {
  Elasticity out;
  out.delta_over_l = x;
  const Q23 inv_area = Q23(1) / cell_area(lattice);
  std::array<M2, 3> E;
  for (std::size_t I = 0; I < 3; ++I) E[I] = unit_voigt_strain(I);
  const auto branches = contact_neighbours(lattice);
  std::vector<V2> own;  // the cell's contacts, each once (|l| = 1, so the branch is the normal)
  for (const V2& b : branches)
    if (is_own_contact(b)) own.push_back(b);
  for (const V2& n : own) {
    const M2 H = bond_hessian(n, x);
    for (std::size_t I = 0; I < 3; ++I) {
      const V2 HEn = H * (E[I] * n);
      for (std::size_t J = 0; J < 3; ++J) out.affine(I, J) += dot(E[J] * n, HEn);  // eq. (74) at x = 0
    }
    out.prestress -= x * outer(n, n);
  }
  out.affine *= inv_area;
  out.prestress *= inv_area;
  for (std::size_t J = 0; J < 3; ++J) {
    M2 change;
    for (const V2& n : own) change += bond_stress_change(n, E[J] * n, x);
    const Q23 trace = E[J](0, 0) + E[J](1, 1);  // the area change of the strain (2D)
    for (std::size_t I = 0; I < 3; ++I) {
      const auto [i, j] = voigt2_pairs[I];
      out.affine_cauchy(I, J) = change(i, j) * inv_area - out.prestress(i, j) * trace;
    }
  }
  return out;
}

EnergyDensity energy_density(Lattice lattice) {
  EnergyDensity e;
  // eq. (92) with eqs. (93)-(94): u = (1/2) sigma : eps of a contact, sigma = k l delta / A n n, eps = delta / l n n:
  // (1/2) k delta^2 (n n : n n) / A, and n n : n n = |n|^4 = 1.
  const auto normals = contact_normals(lattice);
  const M2 nn = outer(normals[0], normals[0]);
  Q23 nn_nn(0);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) nn_nn += nn(i, j) * nn(i, j);
  e.per_contact = Q23::rational(1, 2) * nn_nn;
  for (const V2& n : normals) {
    if (!is_own_contact(n)) continue;
    const M2 m = outer(n, n);
    Q23 mm(0);
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 2; ++j) mm += m(i, j) * m(i, j);
    e.cell_total += Q23::rational(1, 2) * mm;
    e.contacts_per_cell += Q23(1);
  }
  e.from_contact_count = Q23(static_cast<long>(normals.size())) / Q23(2) * Q23::rational(1, 2);
  e.coefficient = e.cell_total / cell_area(lattice);  // eq. (114) in 2D
  return e;
}

}  // namespace grainproof::theory::lattice2d
