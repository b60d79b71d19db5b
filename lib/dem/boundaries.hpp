// The engine's boundaries: the periodic box and its deformation, the six walls, and the eq. 119 loads that
// move them. Open packings have neither. The wall contact forces are evaluated by the contact loops
// (contact_loops.hpp); this part keeps where the boundaries are and how fast they move.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/embedding.hpp"
#include "lib/math/scalar.hpp"
#include "lib/dem/spec_check.hpp"
#include "lib/dem/system.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

// eq. 119: inward displacement of the boundary a load moves at time t.
template <class T>
T load_displacement(const Load& ld, const T& t) {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T theta = T(2) * math::pi<T>() / T(ld.period) * tau;  // omega (t - start), omega = 2 pi / period
  if (theta >= math::pi<T>()) return T(ld.amplitude);
  // eq. 119: z0 - z(t) = (z0 - zf)/2 (1 - cos omega t), written as A sin^2(omega t / 2) (no cancellation)
  const T s = sin(theta / T(2));
  return T(ld.amplitude) * s * s;
}

// d/dt of eq. 119
template <class T>
T load_velocity(const Load& ld, const T& t) {
  using std::sin;
  const T tau = t - T(ld.start);
  if (!(tau > T(0))) return T(0);
  const T omega = T(2) * math::pi<T>() / T(ld.period);
  const T theta = omega * tau;
  if (theta >= math::pi<T>()) return T(0);
  return T(ld.amplitude) / T(2) * omega * sin(theta);  // d/dt of eq. 119
}

template <class T>
struct Boundaries {
  using Vec = math::Vec3<T>;

  packing::BoundaryKind kind = packing::BoundaryKind::open;
  bool periodic = false, walls = false;
  int dim = 3;                      // 2: no z boundary (no z period, no z walls)
  std::array<bool, 3> wrap{};       // periodic along axis k (periodic and k < dim)
  bool absolute = false;            // a packing given sphere by sphere: the box and walls at absolute positions
  std::array<T, 3> low;             // periodic: the low box corner (0 for the lattices)
  std::array<T, 6> wall_rest;       // absolute: the walls at rest, the box faces x-, x+, y-, y+, z-, z+
  bool deforming = false;           // periodic and a load has been set: the pair kinds follow the box
  std::array<T, 3> L0, dL;          // periodic box at rest and its change (eq. 119 loads)
  std::array<T, 6> wall_u, wall_v;  // wall displacement and velocity (eq. 119), x-, x+, y-, y+, z-, z+
  std::array<Vec, 6> wall_force;    // force the spheres exert on each wall (N)

  // The box at rest; refuses a periodic box too small for the minimum image with the cutoff 2a + skin.
  // The lattice's boundaries (dimension: 2 for hex2d/square2d, no z period and no z walls).
  void init(const packing::Packing& pk, const Embedding<T>& emb, const T& skin, int dimension = 3) {
    start(pk.boundary, dimension);
    for (std::size_t k = 0; k < 3; ++k) L0[k] = wrap[k] ? T(pk.box_units[k]) * emb.wl[k] : T(0);
    check_edges(emb.two_a + skin, "2a + skin");
  }

  // A packing given sphere by sphere: the periodic box or the walls at the box faces [box_low, box_high];
  // cut = 2 r_max + skin.
  void init_particles(const Particles& p, packing::BoundaryKind boundary, int dimension, const T& cut) {
    start(boundary, dimension);
    absolute = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const bool axis = static_cast<int>(k) < dim && kind != packing::BoundaryKind::open;
      low[k] = axis ? T(p.box_low[k]) : T(0);
      L0[k] = wrap[k] ? T(p.box_high[k]) - T(p.box_low[k]) : T(0);
      wall_rest[2 * k] = axis ? T(p.box_low[k]) : T(0);
      wall_rest[2 * k + 1] = axis ? T(p.box_high[k]) : T(0);
    }
    check_edges(cut, "2 r_max + skin");
  }

  std::size_t wall_count() const { return walls ? (dim == 2 ? 4 : 6) : 0; }

  void validate_loads(const std::vector<Load>& loads) const {
    for (const auto& ld : loads) {
      const std::string b = std::string(1, "xyz"[std::clamp(ld.axis, 0, 2)]) + (ld.side > 0 ? "+" : "-");
      if (ld.axis < 0 || ld.axis > 2) detail::bad_value("load.boundary axis", ld.axis, "must be x, y or z");
      if (dim == 2 && ld.axis == 2)
        throw std::invalid_argument("load.boundary = \"" + b + "\": a 2D packing (dimension = 2) has no z boundary");
      if (!(ld.period > 0)) detail::bad_value("load.period", ld.period, "must be > 0 (s)");
      if (!(ld.start >= 0)) detail::bad_value("load.start", ld.start, "must be >= 0 (s)");
      if (kind == packing::BoundaryKind::open)
        throw std::invalid_argument("load.boundary = \"" + b + "\": an open packing has no boundary to move");
      if (periodic && ld.side < 0)
        throw std::invalid_argument("load.boundary = \"" + b +
                                    "\": a periodic box is deformed through its high faces x+, y+, z+ (the low faces stay at 0)");
      if (periodic && !(std::abs(ld.amplitude) < 0.5 * math::to_double(L0[static_cast<std::size_t>(ld.axis)])))
        detail::bad_value("load.amplitude", ld.amplitude, "must be smaller than half the box edge");
    }
  }

  // The boundaries at time t under `loads` (eq. 119). The walls move at once; the periodic box change is
  // returned in new_dL (applied by the caller after the drift), with, for remap, the affine factor
  // scale_k = (L_new - L_old) / L_old of every axis that changes. Returns whether any position is remapped.
  bool move_to(const std::vector<Load>& loads, const T& t, bool remap_positions, std::array<T, 3>& new_dL, std::array<T, 3>& scale) {
    new_dL = dL;
    scale = {T(0), T(0), T(0)};
    bool remap = false;
    if (loads.empty()) return false;
    if (periodic) {
      new_dL = {T(0), T(0), T(0)};
      for (const auto& ld : loads) new_dL[static_cast<std::size_t>(ld.axis)] -= load_displacement(ld, t);
      if (remap_positions)
        for (std::size_t k = 0; k < 3; ++k)
          if (new_dL[k] != dL[k]) {
            scale[k] = (new_dL[k] - dL[k]) / (L0[k] + dL[k]);
            remap = true;
          }
    }
    if (walls) {
      for (std::size_t w = 0; w < 6; ++w) wall_u[w] = wall_v[w] = T(0);
      for (const auto& ld : loads) {
        const std::size_t w = static_cast<std::size_t>(2 * ld.axis + (ld.side > 0 ? 1 : 0));
        const T inward = ld.side > 0 ? T(-1) : T(1);
        wall_u[w] += inward * load_displacement(ld, t);
        wall_v[w] += inward * load_velocity(ld, t);
      }
    }
    return remap;
  }

  // Wall w at rest: a - delta beyond its last sites (eqs. 138-140).
  T wall_reference(const packing::Packing& pk, const Embedding<T>& emb, std::size_t w) const {
    if (absolute) return wall_rest[w];  // the box faces
    const auto& wall = pk.walls[w];
    const std::size_t ax = static_cast<std::size_t>(wall.axis);
    const T gap = emb.a - emb.delta;  // eqs. 138-140: a - delta beyond the last sites
    return emb.origin[ax] + T(wall.site_coordinate) * emb.wl[ax] + (wall.side > 0 ? gap : -gap);
  }

  // The largest boundary motion since the neighbour list was built (m), box edges and walls.
  double change_since(const std::array<double, 3>& dL_build, const std::array<double, 6>& wall_u_build) const {
    double change = 0.0;
    for (std::size_t k = 0; k < 3; ++k) change = std::max(change, std::abs(math::to_double(dL[k]) - dL_build[k]));
    for (std::size_t w = 0; w < 6; ++w) change = std::max(change, std::abs(math::to_double(wall_u[w]) - wall_u_build[w]));
    return change;
  }

 private:
  void start(packing::BoundaryKind boundary, int dimension) {
    kind = boundary;
    periodic = kind == packing::BoundaryKind::periodic;
    walls = kind == packing::BoundaryKind::walls;
    dim = dimension;
    absolute = false;
    for (std::size_t k = 0; k < 3; ++k) {
      wrap[k] = periodic && static_cast<int>(k) < dim;
      low[k] = T(0);
      L0[k] = T(0);
      dL[k] = T(0);
    }
    for (std::size_t w = 0; w < 6; ++w) {
      wall_u[w] = T(0);
      wall_v[w] = T(0);
      wall_rest[w] = T(0);
      wall_force[w] = Vec{};
    }
  }
  // A periodic box too small for the minimum image with the neighbour cutoff is refused.
  void check_edges(const T& cut, const char* what) const {
    for (std::size_t k = 0; k < 3; ++k)
      if (wrap[k] && !(L0[k] > T(2) * cut))
        throw std::invalid_argument("packing: periodic box edge " + std::string(1, "xyz"[k]) + " = " + detail::num(math::to_double(L0[k])) +
                                    " m must exceed twice the neighbour cutoff " + what + " = " + detail::num(math::to_double(cut)) +
                                    " m (minimum image)");
  }
};

}  // namespace grainproof::dem
