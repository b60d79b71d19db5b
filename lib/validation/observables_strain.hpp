// Table 23 strain observables of the validation runner (sec. 5.3; verify/cases/README.md): Bagi (eq. 21),
// Satake (eq. 56) and best-fit (eqs. 30-33) strains of the whole packing or of its center selection, between
// the state at the start of the run phase and the final state, and the best-fit lever of an HCP's internal shift.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/analysis/bagi.hpp"
#include "lib/core/point_set.hpp"
#include "lib/analysis/satake.hpp"
#include "lib/analysis/selection.hpp"
#include "lib/analysis/strain_bestfit.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/run_util.hpp"
#include "lib/validation/runner.hpp"

namespace grainproof::validation {

// ---- Table 23 strain observables (sec. 5.3, Table 23): reference = the state before the first step,
// current = the final state, both as the engine's wrapped positions (what a snapshot file holds).

// Which strain observables a case asks for (only those are computed: the tessellations of a large
// packing are not free). Names: strain_{bagi,bestfit,satake}_{11,22,33}[_center], bestfit_lever_kk[_center].
struct StrainWants {
  bool bagi = false, satake = false, bestfit = false, any = false;
  bool bagi_lever = false, satake_lever = false, satake_count = false;  // the shift levers, the contact count
};
inline StrainWants strain_wants(const Case& c) {
  StrainWants w;
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis}) {
      w.bagi = w.bagi || f->find("strain_bagi_") != std::string::npos;
      w.satake = w.satake || f->find("strain_satake_") != std::string::npos || f->find("satake_identity_") != std::string::npos;
      w.bestfit = w.bestfit || f->find("strain_bestfit_") != std::string::npos || f->find("bestfit_lever_") != std::string::npos;
      w.bagi_lever = w.bagi_lever || f->find("bagi_lever_") != std::string::npos;
      w.satake_lever = w.satake_lever || f->find("satake_lever_") != std::string::npos;
      w.satake_count = w.satake_count || f->find("satake_count_") != std::string::npos;
      w.any = w.any || f->find("strain_imposed") != std::string::npos;
    }
  w.bagi = w.bagi || w.bagi_lever;
  w.satake = w.satake || w.satake_lever;
  w.any = w.any || w.bagi || w.satake || w.bestfit || w.satake_count;
  return w;
}

// The B sublattice of a perfect HCP reference (theory/hcp/lattice.hpp: B = A + hcp_b_offset, whose in-plane
// part is (a1 + a2)/3): the in-plane class round(3 alpha) mod 3 of alpha a1 + beta a2 = x - x_0, a1 = (l, 0),
// a2 = (l/2, sqrt3 l/2). An HCP has two classes c and c + 1 (mod 3): the second is B. Throws if the reference
// is not such a crystal (then the best-fit lever has no meaning).
template <class T>
std::vector<char> b_sublattice(const core::PointSet<T>& ps, double l) {
  const std::size_t N = ps.size();
  std::vector<int> cls(N);
  bool seen[3] = {false, false, false};
  const double s3 = std::sqrt(3.0);
  for (std::size_t p = 0; p < N; ++p) {
    const auto d = core::minimum_image(ps, math::Vec3<T>(ps.position[p] - ps.position[0]));
    const double y = static_cast<double>(d[1]) / l, x = static_cast<double>(d[0]) / l;
    const double beta = 2 * y / s3, alpha = x - beta / 2;
    const double c3 = 3 * alpha;
    // the classes are 1 apart in 3 alpha: 0.1 accepts a relaxed packing (a wall HCP: displacements < 1e-3 l)
    if (std::abs(c3 - std::round(c3)) > 0.1 || std::abs(3 * beta - std::round(3 * beta)) > 0.1)
      throw std::invalid_argument("strain observables: sphere " + std::to_string(p + 1) +
                                  " is not within 0.03 l of an HCP site of the reference (the best-fit lever needs the crystal)");
    cls[p] = ((static_cast<long>(std::llround(c3)) % 3) + 3) % 3;
    seen[cls[p]] = true;
  }
  const int present = seen[0] + seen[1] + seen[2];
  if (present != 2)
    throw std::invalid_argument("strain observables: the reference has " + std::to_string(present) +
                                " in-plane site classes, an HCP has 2");
  int a = 0;
  while (!(seen[a] && seen[(a + 1) % 3])) ++a;  // A = c, B = c + 1 (mod 3)
  std::vector<char> b(N);
  for (std::size_t p = 0; p < N; ++p) b[p] = cls[p] == (a + 1) % 3;
  return b;
}

// Satake's eq. (56) on a selection of a perfect periodic HCP, predicted by counting contacts (no tessellation).
// Every power face of the HCP is a face of its trapezo-rhombic Dirichlet cell, all 12 of area S = sqrt2 l^2/4
// (theory/hcp/dirichlet: 6 rhombi and 6 trapezoids of equal area; the octahedra's diagonals have no face), so
// h_c = S n_c, V_c = l S / 3 and, over the n selected nearest-neighbour pairs (both spheres selected: the
// contacts eq. 56 uses in a periodic packing), a displacement u = E x + s [p in B] gives exactly
//   e_kk = E_kk (3/n) sum_c n_ck^2 + (s_k / l) (3/n) sum_c (b_n - b_m) n_ck
// (n_c from m to n, b = 1 on the B sublattice). identity[k] = (3/n) sum n_k^2 (= satake_identity_kk, a
// rational: n_k^2 is 0, 1/12, 1/4, 1/3, 2/3, 3/4 or 1), lever[k] = (3/n) sum (b_n - b_m) n_k.
struct SatakeCount {
  std::array<double, 3> identity{}, lever{};
  std::size_t pairs = 0;
};
template <class T>
SatakeCount satake_count(const core::PointSet<T>& ref, const std::vector<char>& in, const std::vector<char>& b, double l) {
  if (ref.boundary != core::Boundary::periodic)
    throw std::invalid_argument("strain observables: satake_count_* needs a periodic reference (a perfect HCP whose faces are all closed)");
  for (std::size_t k = 0; k < 3; ++k)
    if (!(static_cast<double>(ref.box_length[k]) > 2.5 * l))
      throw std::invalid_argument("strain observables: satake_count_*: box length " +
                                  std::to_string(static_cast<double>(ref.box_length[k])) + " along axis " + std::to_string(k + 1) +
                                  " is not above 2.5 l (a pair could touch through two images)");
  SatakeCount out;
  std::array<long double, 3> id{}, lv{};
  for (std::size_t p = 0; p < ref.size(); ++p) {
    if (!in[p]) continue;
    for (std::size_t q = p + 1; q < ref.size(); ++q) {
      if (!in[q]) continue;
      const auto d = core::minimum_image(ref, math::Vec3<T>(ref.position[q] - ref.position[p]));
      const double dx = static_cast<double>(d[0]), dy = static_cast<double>(d[1]), dz = static_cast<double>(d[2]);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r > 1.2 * l) continue;  // the next HCP shell is at sqrt2 l
      if (std::abs(r - l) > 1e-9 * l)
        throw std::invalid_argument("strain observables: satake_count_*: spheres " + std::to_string(p + 1) + " and " +
                                    std::to_string(q + 1) + " are " + std::to_string(r / l) +
                                    " l apart: the reference is not a perfect HCP of branch l");
      const double n[3] = {dx / r, dy / r, dz / r};
      for (std::size_t k = 0; k < 3; ++k) id[k] += n[k] * n[k], lv[k] += (b[q] - b[p]) * n[k];
      ++out.pairs;
    }
  }
  if (out.pairs == 0) throw std::invalid_argument("strain observables: satake_count_*: the selection has no contact");
  for (std::size_t k = 0; k < 3; ++k)
    out.identity[k] = static_cast<double>(3 * id[k] / out.pairs), out.lever[k] = static_cast<double>(3 * lv[k] / out.pairs);
  return out;
}

// The strain observables of one selection (suffix "" or "_center").
template <class T>
void strain_observables(const StrainWants& w, const core::PointSet<T>& ref, const core::PointSet<T>& cur, const core::Selection& sel,
                        const std::string& suffix, const T& l, std::map<std::string, T>& vars, RunRecord& rec) {
  static const char* kk[3] = {"11", "22", "33"};
  auto put = [&](const std::string& name, const math::Mat3<T>& e) {
    for (std::size_t k = 0; k < 3; ++k) vars["strain_" + name + "_" + kk[k] + suffix] = e(k, k);
  };
  if (w.bagi) {
    auto t = Clock::now();
    const analysis::BagiSystem<T> bagi(ref, sel);  // eq. (21)
    put("bagi", bagi.strain(bagi.displacement_to(cur)).symmetric);
    if (w.bagi_lever) {
      // eq. (21) of u = E x + s [p in B]: Delta u = E l + s (b_n - b_m) per edge, so e_kk = E_kk + (s_k / l)
      // lever_k with lever = (l / V) sum_edges (b_n - b_m) d (the cells used; 0 for the whole periodic box)
      const auto b = b_sublattice(ref, static_cast<double>(l));
      math::Vec3<T> g;
      for (std::size_t e = 0; e < bagi.edges().edges.size(); ++e) {
        const auto& ed = bagi.edges().edges[e];
        const int db = b[ed.n] - b[ed.m];
        if (db != 0) g += bagi.complementary_area()[e] * T(db);
      }
      for (std::size_t k = 0; k < 3; ++k) vars["bagi_lever_" + std::string(kk[k]) + suffix] = l * g[k] / bagi.volume();
    }
    rec.stages.push_back({"strain bagi" + suffix + " (Delaunay, eq. 21)", since(t), 0});
  }
  if (w.satake) {
    auto t = Clock::now();
    const analysis::SatakeSystem<T> satake(ref, sel);  // eq. (56)
    put("satake", satake.strain(satake.displacement_to(cur)).symmetric);
    // (sum l (x) h)_kk / V: 1 for the whole periodic box; below 1 where faces are dropped (hull, selection edge)
    const math::Mat3<T> lh = satake.branch_dual_sum();
    for (std::size_t k = 0; k < 3; ++k) vars["satake_identity_" + std::string(kk[k]) + suffix] = lh(k, k) / satake.volume();
    if (w.satake_lever) {
      // eq. (56) of u = E x + s [p in B]: u_c = E l_c + s (b_n - b_m), so e_kk = E_kk satake_identity_kk +
      // (s_k / l) lever_k with lever = (l / V) sum_used (b_n - b_m) h_c
      const auto b = b_sublattice(ref, static_cast<double>(l));
      math::Vec3<T> g;
      for (std::size_t e = 0; e < satake.edges().edges.size(); ++e) {
        if (!satake.contact_used()[e]) continue;
        const auto& ed = satake.edges().edges[e];
        const int db = b[ed.n] - b[ed.m];
        if (db != 0) g += satake.dual_branch()[e] * T(db);
      }
      for (std::size_t k = 0; k < 3; ++k) vars["satake_lever_" + std::string(kk[k]) + suffix] = l * g[k] / satake.volume();
    }
    rec.stages.push_back({"strain satake" + suffix + " (power diagram, eq. 56)", since(t), 0});
  }
  if (w.satake_count) {
    auto t = Clock::now();
    const auto cnt = satake_count(ref, analysis::select(ref, sel), b_sublattice(ref, static_cast<double>(l)), static_cast<double>(l));
    for (std::size_t k = 0; k < 3; ++k) {
      vars["satake_count_identity_" + std::string(kk[k]) + suffix] = T(cnt.identity[k]);
      vars["satake_count_lever_" + std::string(kk[k]) + suffix] = T(cnt.lever[k]);
    }
    rec.stages.push_back({"satake count" + suffix + " (eq. 56 predicted from the selected contacts)", since(t), 0});
  }
  if (w.bestfit) {
    auto t = Clock::now();
    const auto in = analysis::select(ref, sel);
    const auto disp = analysis::displacements(ref, cur);
    put("bestfit", analysis::bestfit_translations(ref, disp.u, in).symmetric);  // eqs. (30)-(33)
    // Lever of the internal shift: u = E x + s [p in B] gives, by eqs. (30)-(33), e = E + s (x) A^-1 g with
    // g = sum_{p in B, selected} (x_p - xbar), A = sum (x_p - xbar)(x_p - xbar)^T; so e_kk = E_kk + s_k lever_k / l
    // with lever = l A^-1 g (dimensionless, a property of the reference positions alone).
    const auto b = b_sublattice(ref, static_cast<double>(l));
    math::Vec3<T> xm;
    std::size_t n = 0;
    for (std::size_t p = 0; p < ref.size(); ++p)
      if (in[p]) xm += ref.position[p], ++n;
    xm /= T(static_cast<long>(n));
    math::Mat3<T> A;
    math::Mat<T, 3, 1> g;
    for (std::size_t p = 0; p < ref.size(); ++p) {
      if (!in[p]) continue;
      const math::Vec3<T> x = ref.position[p] - xm;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) A(i, j) += x[i] * x[j];
        if (b[p]) g(i, 0) += x[i];
      }
    }
    const auto lever = analysis::solve3(A, g, "best-fit lever");
    for (std::size_t k = 0; k < 3; ++k) vars["bestfit_lever_" + std::string(kk[k]) + suffix] = l * lever(k, 0);
    rec.stages.push_back({"strain bestfit" + suffix + " (eqs. 30-33)", since(t), 0});
  }
}

}  // namespace grainproof::validation
