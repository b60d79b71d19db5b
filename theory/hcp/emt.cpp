#include "theory/hcp/emt.hpp"

#include "theory/hcp/contacts.hpp"

namespace grainproof::theory {

namespace {
using M3 = math::Mat3<Q23>;

// Bond Hessian in units of k: n n^T - x (I - n n^T).
M3 bond_hessian(const V3& n, const Q23& x) {
  const M3 nn = math::outer(n, n);
  return nn - x * (M3::identity() - nn);
}

// 1/sqrt(2): l^3 / V of the two-sphere periodic cell (eq. 88: V = sqrt2 l^3).
Q23 inverse_cell_volume() { return Q23(1) / Q23::sqrt2(); }

// Change of one bond's term U'(|l|) l (x) l / |l| of eq. (11) (per V, units k/l) when the bond vector changes
// by l dv: k l^2 [ (n.dv) n n - x (dv n^T + n dv^T - (n.dv) n n) ] with U'' = k, U' = -k delta = -k x l.
M3 bond_stress_change(const V3& n, const V3& dv, const Q23& x) {
  const Q23 ndv = math::dot(n, dv);
  const M3 nn = math::outer(n, n);
  return nn * ndv - x * (math::outer(dv, n) + math::outer(n, dv) - nn * ndv);
}

std::size_t voigt_of(std::size_t I, std::size_t& j) {
  j = math::voigt_pairs[I].second;
  return math::voigt_pairs[I].first;
}
}  // namespace

Voigt fabric_of_contact(const V3& n) { return math::nnnn_voigt(n); }  // eq. (78)

Voigt fabric_sum(Layer layer) {  // eqs. (79)-(81)
  Voigt F;
  for (const auto& n : contact_normals(layer)) F += fabric_of_contact(n);
  return F;
}

HcpElasticity hcp_elasticity(const Q23& x) {
  HcpElasticity out;
  out.delta_over_l = x;
  std::array<M3, 6> E;
  for (std::size_t I = 0; I < 6; ++I) E[I] = math::unit_voigt_strain<Q23>(I);

  // The 12 contacts of one A sphere are the 12 contacts of a periodic cell, each once (the in-plane set
  // of A and B is the same and the form below is even in n).
  const auto normals = contact_normals(Layer::A);
  for (std::size_t c = 0; c < 12; ++c) {
    const V3& n = normals[c];
    const M3 H = bond_hessian(n, x);
    std::array<V3, 6> En;
    for (std::size_t I = 0; I < 6; ++I) En[I] = E[I] * n;
    for (std::size_t I = 0; I < 6; ++I) {
      const V3 HEn = H * En[I];
      for (std::size_t J = 0; J < 6; ++J) out.affine(I, J) += math::dot(En[J], HEn);
      if (is_interlayer_contact(c)) {
        for (std::size_t p = 0; p < 3; ++p) out.coupling(p, I) += HEn[p];  // bond A -> B
      }
    }
    if (is_interlayer_contact(c)) out.shift_stiffness += H;
  }
  out.affine *= inverse_cell_volume();

  // Minimise (1/2) sum_AB (E n + s)^T H (E n + s) over s: M s = -B eps (the linear term in s vanishes
  // because sum_AB n = 0, so the pre-stressed reference is an equilibrium of the sublattices).
  out.internal_shift = math::solve_exact(out.shift_stiffness, out.coupling) * Q23(-1);
  // Cauchy-stress tangents (the DEM slopes): sum of the bond stress changes minus sigma0 tr(eps) (volume change).
  for (const auto& n : normals) out.prestress -= x * math::outer(n, n);
  out.prestress *= inverse_cell_volume();
  for (std::size_t J = 0; J < 6; ++J) {
    V3 s;
    for (std::size_t p = 0; p < 3; ++p) s[p] = out.internal_shift(p, J);
    M3 affine, relaxed;
    for (std::size_t c = 0; c < 12; ++c) {
      const V3 En = E[J] * normals[c];
      affine += bond_stress_change(normals[c], En, x);
      relaxed += bond_stress_change(normals[c], is_interlayer_contact(c) ? En + s : En, x);
    }
    const Q23 trace = E[J](0, 0) + E[J](1, 1) + E[J](2, 2);
    for (std::size_t I = 0; I < 6; ++I) {
      std::size_t j = 0;
      const std::size_t i = voigt_of(I, j);
      out.affine_cauchy(I, J) = affine(i, j) * inverse_cell_volume() - out.prestress(i, j) * trace;
      out.relaxed_cauchy(I, J) = relaxed(i, j) * inverse_cell_volume() - out.prestress(i, j) * trace;
    }
  }

  out.relaxed = out.affine;
  for (std::size_t I = 0; I < 6; ++I)
    for (std::size_t J = 0; J < 6; ++J) {
      Q23 corr(0);  // B_I . M^{-1} B_J = -B_I . s_J
      for (std::size_t p = 0; p < 3; ++p) corr -= out.coupling(p, I) * out.internal_shift(p, J);
      out.relaxed(I, J) -= corr * inverse_cell_volume();
    }
  return out;
}

}  // namespace grainproof::theory
