// Wall-packing observables (Table 23 W rows, EMT from slopes of the wall packings; sec. 5.3.4, eq. 119):
// what the strain of the sphere centers is when one wall moves, measured without any strain definition.
//
// The sphere centers of a wall HCP fill a block narrower than the walls: the spheres touching the low and
// high wall of axis k lie a - delta_w inside them, so the centers' block spans
//   span_k = mean x_k of the spheres touching the high wall - that of the spheres touching the low wall
// (eqs. 131-140: (n - 1) l along x) while the imposed strain of eq. 119 divides the wall displacement by
// the wall separation L_k = span_k + 2 (a - delta_w). Moving the high wall inward by A changes the span by
//   Delta span_k = -A + Delta delta_hi + Delta delta_lo      (each touching sphere: x = W -+ (a - delta_w))
// exactly, the Delta delta being the mean overlap changes of the two walls' contacts (the wall springs are
// compressed too). The centers' strain between the touching layers is therefore
//   strain_layers_kk = Delta span_k / span_k = strain_imposed (L_k / span_k) (1 - (Delta delta_hi + Delta delta_lo) / A)
// and it is what the all-sphere Bagi strain measures (eq. 21 over the Delaunay cells = the mean gradient
// over the convex hull of the centers, whose k faces are the touching layers).
//
// Names (kk = 11, 22, 33; all from the reference = the state before the load, and the final state):
//   wall_span_kk            span_k of the reference (m)
//   wall_gap_kk             L_k - span_k of the reference (m): 2 (a - delta_w) for a perfect wall packing
//   wall_touching_kk        spheres touching the low or the high wall of axis k in the reference
//   wall_overlap_change_kk  Delta delta_hi + Delta delta_lo (m), means over those spheres, geometric overlaps
//   strain_layers_kk        Delta span_k / span_k
//   wall_nonaffine_kk       max over all spheres of |u_k - u_k^aff(x_k)|, u^aff the affine field through the
//                           two touching layers with slope strain_layers_kk (m): the non-affine part of u_k
//   wall_bestfit_weight_kk  sum over all spheres of |(A^-1 (x - xbar))_k|, A = sum (x - xbar)(x - xbar)^T (1/m): the
//                           best-fit strain (eqs. 30-33) of u = affine + w is the affine slope plus
//                           sum w (A^-1 (x - xbar))_k, at most wall_nonaffine_kk times this weight
//   wall_nonaffine_pair_kk  max over the neighbour pairs of the reference (center distance < 3a: the contacts and
//                           the octahedron diagonals, every Delaunay edge of the HCP) of the difference of it (m)
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"
#include "lib/dem/engine.hpp"
#include "lib/validation/case.hpp"
#include "lib/validation/runner.hpp"
#include "lib/validation/state_points.hpp"

namespace grainproof::validation {

// Whether a case asks for any of the observables above (only then are they computed).
inline bool wants_wall_observables(const Case& c) {
  static const char* names[] = {"wall_span_",     "wall_gap_",       "wall_touching_",      "wall_overlap_change_",
                                "strain_layers_", "wall_nonaffine_", "wall_bestfit_weight_"};
  for (const auto& ck : c.checks)
    for (const std::string* f : {&ck.observable, &ck.reference, &ck.thesis})
      for (const char* n : names)
        if (f->find(n) != std::string::npos) return true;
  return false;
}

// ref: the sphere centers and walls of the reference state (before the load); engine: the final state.
template <class T, class E>  // E: dem::Engine<T> or ImportedState (state_points.hpp)
void wall_observables(const Case& c, const core::PointSet<T>* ref, const E& engine, std::map<std::string, T>& vars, RunRecord& rec) {
  if (!wants_wall_observables(c)) return;
  using std::abs;
  const auto t0 = std::chrono::steady_clock::now();
  if (!ref || ref->boundary != core::Boundary::walls || engine.spec().packing.boundary != packing::BoundaryKind::walls)
    throw std::invalid_argument(c.path + ": wall observables (wall_*, strain_layers_*) need a scene with packing.boundary = \"walls\"");
  const std::size_t N = engine.size();
  const T a = engine.radius();
  const auto lo1 = engine.box_low(), hi1 = engine.box_high();
  static const char* kk[3] = {"11", "22", "33"};
  // best-fit weights: A^-1 (x - xbar) per sphere, A = sum (x - xbar)(x - xbar)^T of the reference
  math::Vec3<T> xbar;
  for (std::size_t i = 0; i < N; ++i) xbar += ref->position[i];
  xbar /= T(static_cast<double>(N));
  T A[3][3] = {{T(0), T(0), T(0)}, {T(0), T(0), T(0)}, {T(0), T(0), T(0)}};
  for (std::size_t i = 0; i < N; ++i) {
    const math::Vec3<T> x = ref->position[i] - xbar;
    for (std::size_t p = 0; p < 3; ++p)
      for (std::size_t q = 0; q < 3; ++q) A[p][q] += x[p] * x[q];
  }
  T inv[3][3];
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q)  // cofactor of A[q][p] (the adjugate; A is symmetric anyway)
      inv[p][q] = A[(q + 1) % 3][(p + 1) % 3] * A[(q + 2) % 3][(p + 2) % 3] - A[(q + 1) % 3][(p + 2) % 3] * A[(q + 2) % 3][(p + 1) % 3];
  const T det = A[0][0] * inv[0][0] + A[0][1] * inv[1][0] + A[0][2] * inv[2][0];
  T weight[3] = {T(0), T(0), T(0)};
  for (std::size_t i = 0; i < N; ++i) {
    const math::Vec3<T> x = ref->position[i] - xbar;
    for (std::size_t p = 0; p < 3; ++p) weight[p] += abs((inv[p][0] * x[0] + inv[p][1] * x[1] + inv[p][2] * x[2]) / det);
  }
  for (std::size_t k = 0; k < 3; ++k) {
    const T lo0 = ref->box_low[k], hi0 = ref->box_low[k] + ref->box_length[k];
    T x_lo(0), x_hi(0), u_lo(0), u_hi(0), d_lo(0), d_hi(0);
    long n_lo = 0, n_hi = 0;
    std::vector<T> u(N);
    for (std::size_t i = 0; i < N; ++i) {
      const T x0 = ref->position[i][k], x1 = engine.wrapped_position(i)[k];
      u[i] = x1 - x0;
      // geometric wall overlaps a - (distance to the wall plane), reference and final
      if (a - (x0 - lo0) > T(0)) x_lo += x0, u_lo += u[i], d_lo += (a - (x1 - lo1[k])) - (a - (x0 - lo0)), ++n_lo;
      if (a - (hi0 - x0) > T(0)) x_hi += x0, u_hi += u[i], d_hi += (a - (hi1[k] - x1)) - (a - (hi0 - x0)), ++n_hi;
    }
    if (n_lo == 0 || n_hi == 0)
      throw std::invalid_argument(c.path + ": wall observables: no sphere touches the " + std::string(n_lo ? "high" : "low") +
                                  " wall of axis " + std::to_string(k) + " in the reference state");
    const T nl(static_cast<double>(n_lo)), nh(static_cast<double>(n_hi));
    x_lo /= nl, u_lo /= nl, d_lo /= nl, x_hi /= nh, u_hi /= nh, d_hi /= nh;
    const T span = x_hi - x_lo;
    const T strain = (u_hi - u_lo) / span;
    T worst(0);
    std::vector<T> w(N);
    for (std::size_t i = 0; i < N; ++i) {
      w[i] = u[i] - (u_lo + strain * (ref->position[i][k] - x_lo));
      worst = std::max(worst, T(abs(w[i])));
    }
    // neighbours of the reference: center distance below 1.5 x 2a (the Delaunay edges of an HCP: the contacts at
    // l and the octahedron diagonals at sqrt2 l, Satake's virtual contacts)
    T worst_pair(0);
    const T reach2 = T(9) * a * a;
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = i + 1; j < N; ++j) {
        const math::Vec3<T> d = ref->position[j] - ref->position[i];
        if (abs(d[k]) * abs(d[k]) >= reach2) continue;
        if (math::norm2(d) < reach2) worst_pair = std::max(worst_pair, T(abs(w[j] - w[i])));
      }
    const std::string s = kk[k];
    vars["wall_span_" + s] = span;
    vars["wall_gap_" + s] = (hi0 - lo0) - span;
    vars["wall_touching_" + s] = T(static_cast<double>(n_lo + n_hi));
    vars["wall_overlap_change_" + s] = d_lo + d_hi;
    vars["strain_layers_" + s] = strain;
    vars["wall_nonaffine_" + s] = worst;
    vars["wall_nonaffine_pair_" + s] = worst_pair;
    vars["wall_bestfit_weight_" + s] = weight[k];
  }
  rec.stages.push_back({"wall observables (touching layers, wall overlaps)",
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0});
}

}  // namespace grainproof::validation
