// The best-fit strain definitions of sec. 2.3, each returning the full displacement gradient
// e_ij = du_i/dx_j, its symmetric part, and the number of spheres or pairs used.
//
//   best-fit on particle translations, eqs. (30)-(33): minimise sum_p |u^p - e x^p|^2 with x and u taken
//     relative to their means: e = B A^-1, A = sum_p x x^T, B = sum_p u x^T;
//   Liao, on contact deformations, eq. (39): minimise sum_c |Delta^c - e l^c|^2: e = D F^-1,
//     F = sum_c l l^T, D = sum_c Delta l^T, Delta the relative displacement of the contact point;
//   Cambou, eq. (40): the same with Delta u^c = u_j - u_i, the relative displacement of the centers;
//   Cambou on Delaunay edges, eq. (41): eq. (40) over the edges of a Delaunay tessellation (an input here);
//   rotational part, eq. (42)-(43): e_rot = (sum_c (Delta^c - Delta u^c) l^T) F^-1 = Liao - Cambou, with
//     Delta - Delta u = (Q_j - I)(x_c - x_j) - (Q_i - I)(x_c - x_i) for the spheres' rotation matrices Q
//     (lib/analysis/rotation.hpp): phi_j x (x_c - x_j) - phi_i x (x_c - x_i) for small rotations phi.
// Index order: the thesis writes eqs. (33) and (39) as e_ij = z_ik sum u_j x_k, which is the transpose
// du_j/dx_i of the gradient of eq. (30) (u_i = alpha_ij x_j); we return du_i/dx_j. The symmetric parts agree.
//
// Rotations: the frictionless spheres of the thesis carry no tangential force and no torque, so they do
// not rotate; then Delta = Delta u, Liao equals Cambou and e_rot = 0 identically (returned as exact zero, with
// `rotations_given = false`). If rotations are given, eq. (43) is applied (in its finite form, see rotation.hpp).
//
// Periodic systems: a pair joined through image m of the reference cell has l = x_j + h m - x_i and relative
// displacement u_j - u_i + H h m, where H is the displacement gradient of the cell itself
// (h_cur = (I + H) h_ref); displacements u are the minimum-image (unwrapped) ones. With u = E x and H = E
// every pair gives Delta u = E l exactly, so each definition returns E.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/contacts.hpp"
#include "lib/analysis/rotation.hpp"
#include "lib/analysis/scalar_ops.hpp"

namespace grainproof::analysis {

template <class T>
struct StrainResult {
  std::string name;         // bestfit, liao, cambou, cambou_delaunay, rotational
  math::Mat3<T> gradient;   // e_ij = du_i/dx_j
  math::Mat3<T> symmetric;  // (e + e^T)/2
  std::optional<T> volume;  // the definitions of sec. 2.3 have no volume of their own: the region's, if given
  std::size_t n_used = 0;   // spheres (bestfit) or pairs (the others)
};

// A pair of spheres for eqs. (40)-(41): l = x_j + h image - x_i.
struct Pair {
  std::size_t i = 0, j = 0;
  Image image{0, 0, 0};
};

// Displacements between two snapshots with the same order: u_p = core::displacement (periodic: the current
// position at the image nearest, in fractional coordinates, to the wrapped reference position -- a sphere
// stored any number of periods away is the same sphere; the same u as Bagi's and Satake's), and the cell's
// own gradient H = diag(L_cur / L_ref) - I (zero when not periodic).
template <class T>
struct DisplacementField {
  std::vector<math::Vec3<T>> u;
  math::Mat3<T> cell_gradient;
};
template <class T>
DisplacementField<T> displacements(const core::PointSet<T>& ref, const core::PointSet<T>& cur) {
  if (ref.size() != cur.size())
    throw std::invalid_argument("strain: reference has " + std::to_string(ref.size()) + " spheres, current " + std::to_string(cur.size()) +
                                " (the snapshots must share ids and order)");
  if (ref.boundary != cur.boundary) throw std::invalid_argument("strain: reference and current snapshots have different boundary kinds");
  DisplacementField<T> f;
  f.u.resize(ref.size());
  for (std::size_t p = 0; p < ref.size(); ++p) f.u[p] = core::displacement(ref, cur, p);  // the one convention (point_set.hpp)
  if (ref.boundary == core::Boundary::periodic)
    for (std::size_t k = 0; k < 3; ++k) f.cell_gradient(k, k) = cur.box_length[k] / ref.box_length[k] - T(1);
  return f;
}

namespace detail {
template <class T>
StrainResult<T> finish(std::string name, const math::Mat3<T>& B, const math::Mat3<T>& A, std::size_t n, std::optional<T> volume) {
  // e A = B  <=>  A e^T = B^T (A symmetric)
  StrainResult<T> r;
  r.name = std::move(name);
  r.gradient = solve3(A, B.transpose(), "strain " + r.name).transpose();
  r.symmetric = math::symmetric_part(r.gradient);
  r.volume = volume;
  r.n_used = n;
  return r;
}
template <class T>
StrainResult<T> zero_result(std::string name, std::size_t n, std::optional<T> volume) {
  StrainResult<T> r;
  r.name = std::move(name);
  r.volume = volume;
  r.n_used = n;
  return r;
}
}  // namespace detail

// eqs. (30)-(33) over the spheres with in[p] != 0 (empty: all). Positions are the reference ones wrapped into
// the periodic box (core::wrapped_position, as Bagi's frame; as stored otherwise): the fit then depends on
// where the box is cut -- see the tests -- but not on how many periods away a sphere was stored.
template <class T>
StrainResult<T> bestfit_translations(const core::PointSet<T>& ref, const std::vector<math::Vec3<T>>& u, const std::vector<char>& in = {},
                                     std::optional<T> volume = std::nullopt) {
  const std::size_t N = ref.size();
  if (u.size() != N)
    throw std::invalid_argument("strain bestfit: " + std::to_string(u.size()) + " displacements for " + std::to_string(N) + " spheres");
  const std::vector<math::Vec3<T>> pos = core::wrapped_positions(ref);
  math::Vec3<T> xm, um;
  std::size_t n = 0;
  for (std::size_t p = 0; p < N; ++p)
    if (in.empty() || in[p]) {
      xm += pos[p];
      um += u[p];
      ++n;
    }
  if (n < 4) throw std::invalid_argument("strain bestfit: " + std::to_string(n) + " spheres selected (needs >= 4)");
  xm /= T(static_cast<long>(n));
  um /= T(static_cast<long>(n));
  math::Mat3<T> A, B;
  for (std::size_t p = 0; p < N; ++p) {
    if (!(in.empty() || in[p])) continue;
    const math::Vec3<T> x = pos[p] - xm;
    const math::Vec3<T> v = u[p] - um;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        A(a, b) += x[a] * x[b];
        B(a, b) += v[a] * x[b];
      }
  }
  return detail::finish("bestfit", B, A, n, volume);
}

// eq. (41): Cambou on given pairs (Delaunay edges), l from the wrapped reference positions and the cell.
template <class T>
StrainResult<T> cambou_pairs(const core::PointSet<T>& ref, const std::vector<Pair>& pairs, const std::vector<math::Vec3<T>>& u,
                             const math::Mat3<T>& cell_gradient = {}, const std::vector<char>& in = {},
                             std::optional<T> volume = std::nullopt, std::string name = "cambou_delaunay") {
  const Cell<T> cell = Cell<T>::of(ref);
  const std::vector<math::Vec3<T>> pos = core::wrapped_positions(ref);
  math::Mat3<T> F, D;
  std::size_t n = 0;
  for (const auto& pr : pairs) {
    if (pr.i >= ref.size() || pr.j >= ref.size())
      throw std::invalid_argument("strain " + name + ": pair " + std::to_string(pr.i) + "-" + std::to_string(pr.j) +
                                  " names a sphere beyond the " + std::to_string(ref.size()) + " of the snapshot");
    if (!in.empty() && !(in[pr.i] && in[pr.j])) continue;
    const math::Vec3<T> hm = cell.shift(pr.image);
    const math::Vec3<T> l = pos[pr.j] + hm - pos[pr.i];
    const math::Vec3<T> du = u[pr.j] - u[pr.i] + cell_gradient * hm;
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        F(a, b) += l[a] * l[b];
        D(a, b) += du[a] * l[b];
      }
    ++n;
  }
  return detail::finish(std::move(name), D, F, n, volume);
}

// Pairs given as (i, j) only: the image is the minimum one in the reference cell (of the wrapped positions).
template <class T>
std::vector<Pair> minimum_image_pairs(const core::PointSet<T>& ref, const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  const Cell<T> cell = Cell<T>::of(ref);
  const std::vector<math::Vec3<T>> pos = core::wrapped_positions(ref);
  std::vector<Pair> out;
  out.reserve(edges.size());
  for (const auto& [i, j] : edges) {
    if (i >= ref.size() || j >= ref.size())
      throw std::invalid_argument("strain: edge " + std::to_string(i) + "-" + std::to_string(j) + " names a sphere beyond the " +
                                  std::to_string(ref.size()) + " of the snapshot");
    Pair p{i, j, {0, 0, 0}};
    cell.minimum_image(pos[j] - pos[i], &p.image);
    out.push_back(p);
  }
  return out;
}

template <class T>
struct ContactStrains {
  StrainResult<T> liao;        // eq. (39)
  StrainResult<T> cambou;      // eq. (40)
  StrainResult<T> rotational;  // eq. (42): liao - cambou
  bool rotations_given = false;
};

// eqs. (39), (40), (42) over the contacts of the reference network `net` (both spheres selected).
// `rotation`: each sphere's rotation matrix Q_p from the reference to the current snapshot
// (relative_rotations; small_rotation(phi) for eq. 43's small phi), or empty (no rotations: frictionless
// spheres -- Liao = Cambou and the rotational part is exactly zero).
template <class T>
ContactStrains<T> contact_strains(const core::PointSet<T>& ref, const ContactNetwork<T>& net, const std::vector<math::Vec3<T>>& u,
                                  const math::Mat3<T>& cell_gradient = {}, const std::vector<math::Mat3<T>>& rotation = {},
                                  const std::vector<char>& in = {}, std::optional<T> volume = std::nullopt) {
  if (u.size() != ref.size())
    throw std::invalid_argument("strain liao/cambou: " + std::to_string(u.size()) + " displacements for " + std::to_string(ref.size()) +
                                " spheres");
  if (!rotation.empty() && rotation.size() != ref.size())
    throw std::invalid_argument("strain liao/cambou: " + std::to_string(rotation.size()) + " rotations for " + std::to_string(ref.size()) +
                                " spheres (give one per sphere or none)");
  const Cell<T> cell = Cell<T>::of(ref);
  math::Mat3<T> F, D, R;
  std::size_t n = 0;
  for (const auto& c : net.contacts) {
    if (!in.empty() && !(in[c.i] && in[c.j])) continue;
    const math::Vec3<T>& l = c.branch;
    const math::Vec3<T> du = u[c.j] - u[c.i] + cell_gradient * cell.shift(c.image);
    math::Vec3<T> rot;  // eq. (43): Delta - Delta u = (Q_j - I)(x_c - x_j) - (Q_i - I)(x_c - x_i)
    if (!rotation.empty()) {
      const math::Vec3<T> ci = c.normal * (ref.radius[c.i] - c.overlap / T(2));   // x_c - x_i
      const math::Vec3<T> cj = -c.normal * (ref.radius[c.j] - c.overlap / T(2));  // x_c - x_j
      // (Q - I) formed first: for a small rotation its entries are the exact phi's, Q v - v would cancel.
      const math::Mat3<T> I = math::Mat3<T>::identity();
      rot = (rotation[c.j] - I) * cj - (rotation[c.i] - I) * ci;
    }
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        F(a, b) += l[a] * l[b];
        D(a, b) += du[a] * l[b];
        R(a, b) += rot[a] * l[b];
      }
    ++n;
  }
  ContactStrains<T> out;
  out.rotations_given = !rotation.empty();
  out.cambou = detail::finish("cambou", D, F, n, volume);
  if (out.rotations_given) {
    out.liao = detail::finish("liao", D + R, F, n, volume);
    out.rotational = detail::finish("rotational", R, F, n, volume);
  } else {
    out.liao = out.cambou;
    out.liao.name = "liao";
    out.rotational = detail::zero_result<T>("rotational", n, volume);
  }
  return out;
}

}  // namespace grainproof::analysis
