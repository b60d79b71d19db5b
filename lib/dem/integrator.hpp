// Time integration: velocity Verlet (kick-drift-kick). Without velocity-dependent forces it is the
// symplectic, time-reversible Stoermer-Verlet scheme (energy error O(dt^2), no drift). With the dashpot
// or background damping the forces at t + dt need v(t + dt), which is not known yet; they use the
// prediction v* = v(t) + dt a(t) (error O(dt^2)), which keeps the scheme second order (a plain
// half-step velocity would make it first order).
//
// A step is split in two passes over the spheres: kick_drift (the first half-kick, the drift, the affine
// remap of a deforming periodic box, the prediction v*, the force reset and the skin bookkeeping in one
// pass) and ClosingKick, the second half-kick, which the pair loop calls as each sphere's forces are final.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "lib/dem/embedding.hpp"
#include "lib/math/scalar.hpp"

namespace grainproof::dem {

template <class T>
struct VelocityVerlet {
  // v += dt/2 f/m; d += dt v; remap d about the low box corner by scale_k = (L_new - L_old)/L_old when
  // `remap` (LAMMPS fix deform ... remap x); vp = v + dt/2 f/m when vp is given; f = 0. Returns the largest
  // |d - d_build| over the spheres (double: the skin is far above round-off).
  static double kick_drift(const Embedding<T>& emb, const T& dt, const T& half_inv_mass, bool remap, const std::array<T, 3>& scale, T* d,
                           T* v, T* f, T* vp, const double* d_build) {
    double md2 = 0.0;
    for (std::size_t i = 0; i < emb.n; ++i) {
      double r2 = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t m = 3 * i + k;
        const T hk = half_inv_mass * f[m];
        v[m] += hk;
        d[m] += dt * v[m];
        if (remap && scale[k] != T(0)) d[m] += (emb.origin[k] + T(emb.site[m]) * emb.wl[k] + d[m]) * scale[k];
        if (vp) vp[m] = v[m] + hk;  // v* = v(t) + dt a(t): the predicted v(t + dt) for the dashpot
        f[m] = T(0);
        const double x = math::to_double(d[m]) - d_build[m];
        r2 += x * x;
      }
      md2 = std::max(md2, r2);
    }
    return std::sqrt(md2);
  }

  // The closing half-kick v += dt/2 f/m of sphere i, once its force is complete; in double it also sums
  // |v|^2 for the energy blow-up check (stability.hpp), which then costs no pass of its own.
  struct ClosingKick {
    T half_inv_mass;
    T* v;
    const T* f;
    double v2 = 0.0;
    void operator()(std::size_t i) {
      const std::size_t i3 = 3 * i;
      for (std::size_t m = i3; m < i3 + 3; ++m) {
        v[m] += half_inv_mass * f[m];
        if constexpr (std::is_same_v<T, double>) v2 += v[m] * v[m];
      }
    }
  };

  // A packing given sphere by sphere (d = the absolute position): kick_drift with one mass per sphere,
  // half_inv_mass[i] = dt/2 / m_i, over the Dim axes only (2D: z stays exactly 0, nothing is computed for it);
  // the remap scales about the low box corner `low`.
  template <int Dim>
  static double kick_drift_particles(std::size_t n, const T& dt, const T* half_inv_mass, bool remap, const std::array<T, 3>& scale,
                                     const std::array<T, 3>& low, T* d, T* v, T* f, T* vp, const double* d_build) {
    double md2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double r2 = 0.0;
      const T h = half_inv_mass[i];
      for (std::size_t k = 0; k < std::size_t(Dim); ++k) {
        const std::size_t m = 3 * i + k;
        const T hk = h * f[m];
        v[m] += hk;
        d[m] += dt * v[m];
        if (remap && scale[k] != T(0)) d[m] += (d[m] - low[k]) * scale[k];
        if (vp) vp[m] = v[m] + hk;
        f[m] = T(0);
        const double x = math::to_double(d[m]) - d_build[m];
        r2 += x * x;
      }
      md2 = std::max(md2, r2);
    }
    return std::sqrt(md2);
  }

  // The closing half-kick with one mass per sphere; sums |v|^2 (double) for the blow-up check.
  template <int Dim>
  struct ClosingKickPerSphere {
    const T* half_inv_mass;
    T* v;
    const T* f;
    double v2 = 0.0;
    void operator()(std::size_t i) {
      const std::size_t i3 = 3 * i;
      for (std::size_t m = i3; m < i3 + std::size_t(Dim); ++m) {
        v[m] += half_inv_mass[i] * f[m];
        if constexpr (std::is_same_v<T, double>) v2 += v[m] * v[m];
      }
    }
  };

  // No kick (the forces of the initial state).
  struct NoKick {
    void operator()(std::size_t) const {}
  };
};

}  // namespace grainproof::dem
