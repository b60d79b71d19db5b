// The best-fit strain definitions of sec. 2.3 in 2D (disks in the x-y plane), on planar point sets
// (planar.hpp): the same least-squares problems as the 3D ones (strain_bestfit.hpp), with the 2x2 normal
// equations the thesis writes (eqs. 32, 38). Results: StrainResult with the 2x2 gradient e_ij = du_i/dx_j
// in the top-left block (third row and column exactly zero), its symmetric part, n_used.
//
//   best-fit on particle translations, eqs. (30)-(33): e = B A^-1, A = sum_p x x^T, B = sum_p u x^T, x and u
//     relative to their means;
//   Liao, eq. (39): e = D F^-1, F = sum_c l l^T, D = sum_c Delta l^T over the contacts;
//   Cambou, eq. (40): Delta u = u_j - u_i instead of Delta; eq. (41): the same over Delaunay edges;
//   rotations, eqs. (42)-(43): Delta - Delta u = (Q_j - I)(x_c - x_j) - (Q_i - I)(x_c - x_i) with each disk's
//     rotation Q about z (rotation.hpp; the finite form).
// Periodic: a pair through image m has l = x_j + h m - x_i and Delta u = u_j - u_i + H h m (H the box's own
// gradient), so u = E x with H = E gives Delta u = E l for every pair and each definition returns E.
// Exactness for u = E x: the normal equations hold exactly in real arithmetic (B = E A, D = E F); in floating
// point the sums and Cramer's rule round, so the result is E to a few eps times cond(A).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/planar.hpp"
#include "lib/analysis/strain_bestfit.hpp"

namespace grainproof::analysis {

namespace detail2d {
template <class T>
StrainResult<T> finish(std::string name, const math::Mat3<T>& B, const math::Mat3<T>& A, std::size_t n, std::optional<T> area) {
  StrainResult<T> r;
  r.name = std::move(name);
  r.gradient = solve_planar_normal(A, B, "strain " + r.name + " (2D)");
  r.symmetric = math::symmetric_part(r.gradient);
  r.volume = area;
  r.n_used = n;
  return r;
}
// sum a (x) b over the x-y components only (z is zero on planar sets; skipping it keeps the z block exact).
template <class T>
void add_outer2(math::Mat3<T>& S, const math::Vec3<T>& a, const math::Vec3<T>& b) {
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) S(i, j) += a[i] * b[j];
}
}  // namespace detail2d

// eqs. (30)-(33) in 2D over the disks with in[p] != 0 (empty: all), reference positions as stored.
template <class T>
StrainResult<T> bestfit_translations_2d(const core::PointSet<T>& ref, const std::vector<math::Vec3<T>>& u, const std::vector<char>& in = {},
                                        std::optional<T> area = std::nullopt) {
  const std::size_t N = ref.size();
  if (u.size() != N)
    throw std::invalid_argument("strain bestfit (2D): " + std::to_string(u.size()) + " displacements for " + std::to_string(N) + " disks");
  math::Vec3<T> xm, um;
  std::size_t n = 0;
  for (std::size_t p = 0; p < N; ++p)
    if (in.empty() || in[p]) {
      xm += ref.position[p];
      um += u[p];
      ++n;
    }
  if (n < 3) throw std::invalid_argument("strain bestfit (2D): " + std::to_string(n) + " disks selected (needs >= 3)");
  xm /= T(static_cast<long>(n));
  um /= T(static_cast<long>(n));
  math::Mat3<T> A, B;
  for (std::size_t p = 0; p < N; ++p)
    if (in.empty() || in[p]) {
      const math::Vec3<T> x = ref.position[p] - xm;
      detail2d::add_outer2(A, x, x);          // eq. (32): a_jk = sum x_k x_j
      detail2d::add_outer2(B, u[p] - um, x);  // b = sum u x^T
    }
  return detail2d::finish("bestfit", B, A, n, area);  // eq. (33)
}

// eq. (41) in 2D: Cambou on given pairs (Delaunay edges), l from the reference positions and cell.
template <class T>
StrainResult<T> cambou_pairs_2d(const core::PointSet<T>& ref, const std::vector<Pair>& pairs, const std::vector<math::Vec3<T>>& u,
                                const math::Mat3<T>& cell_gradient = {}, const std::vector<char>& in = {},
                                std::optional<T> area = std::nullopt, std::string name = "cambou_delaunay") {
  const Cell<T> cell = Cell<T>::of(ref);
  math::Mat3<T> F, D;
  std::size_t n = 0;
  for (const auto& pr : pairs) {
    if (pr.i >= ref.size() || pr.j >= ref.size())
      throw std::invalid_argument("strain " + name + " (2D): pair " + std::to_string(pr.i) + "-" + std::to_string(pr.j) +
                                  " names a disk beyond the " + std::to_string(ref.size()) + " of the snapshot");
    if (!in.empty() && !(in[pr.i] && in[pr.j])) continue;
    const math::Vec3<T> hm = cell.shift(pr.image);
    const math::Vec3<T> l = ref.position[pr.j] + hm - ref.position[pr.i];
    detail2d::add_outer2(F, l, l);
    detail2d::add_outer2(D, u[pr.j] - u[pr.i] + cell_gradient * hm, l);
    ++n;
  }
  return detail2d::finish(std::move(name), D, F, n, area);
}

// eqs. (39), (40), (42)-(43) in 2D over the contacts of the reference network (both disks selected).
template <class T>
ContactStrains<T> contact_strains_2d(const core::PointSet<T>& ref, const ContactNetwork<T>& net, const std::vector<math::Vec3<T>>& u,
                                     const math::Mat3<T>& cell_gradient = {}, const std::vector<math::Mat3<T>>& rotation = {},
                                     const std::vector<char>& in = {}, std::optional<T> area = std::nullopt) {
  if (u.size() != ref.size())
    throw std::invalid_argument("strain liao/cambou (2D): " + std::to_string(u.size()) + " displacements for " +
                                std::to_string(ref.size()) + " disks");
  if (!rotation.empty() && rotation.size() != ref.size())
    throw std::invalid_argument("strain liao/cambou (2D): " + std::to_string(rotation.size()) + " rotations for " +
                                std::to_string(ref.size()) + " disks (give one per disk or none)");
  const Cell<T> cell = Cell<T>::of(ref);
  const math::Mat3<T> I = math::Mat3<T>::identity();
  math::Mat3<T> F, D, R;
  std::size_t n = 0;
  for (const auto& c : net.contacts) {
    if (!in.empty() && !(in[c.i] && in[c.j])) continue;
    const math::Vec3<T>& l = c.branch;
    detail2d::add_outer2(F, l, l);
    detail2d::add_outer2(D, u[c.j] - u[c.i] + cell_gradient * cell.shift(c.image), l);  // eq. (40): Delta u
    if (!rotation.empty()) {
      // eq. (43): Delta - Delta u = (Q_j - I)(x_c - x_j) - (Q_i - I)(x_c - x_i)
      const math::Vec3<T> ci = c.normal * (ref.radius[c.i] - c.overlap / T(2));
      const math::Vec3<T> cj = -c.normal * (ref.radius[c.j] - c.overlap / T(2));
      detail2d::add_outer2(R, (rotation[c.j] - I) * cj - (rotation[c.i] - I) * ci, l);
    }
    ++n;
  }
  ContactStrains<T> out;
  out.rotations_given = !rotation.empty();
  out.cambou = detail2d::finish("cambou", D, F, n, area);
  if (out.rotations_given) {
    out.liao = detail2d::finish("liao", D + R, F, n, area);          // eq. (39)
    out.rotational = detail2d::finish("rotational", R, F, n, area);  // eq. (42)
  } else {
    out.liao = out.cambou;
    out.liao.name = "liao";
    out.rotational = detail::zero_result<T>("rotational", n, area);
  }
  return out;
}

}  // namespace grainproof::analysis
