// The engine's Verlet neighbour list: sphere pairs closer than 2a + skin (cell lists, minimum image in a
// periodic box) and the sphere-wall pairs within the skin, built in double (the skin is far above
// round-off), and the rebuild criterion: rebuild when 2 max|d - d_build| + 2 (boundary motion) > skin.
// A pair carries its lattice vector as a "kind": X_j - X_i + M box with the periodic image M, whose exact
// branch vector s, |s|^2 and c0 = (2a)^2 - |s|^2 the overlap formula (contact_loops.hpp) starts from.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/embedding.hpp"
#include "lib/math/scalar.hpp"
#include "lib/math/vec.hpp"

namespace grainproof::dem {

struct EngineStats {
  std::int64_t rebuilds = 0;  // neighbour-list builds, the first one included
  std::size_t pairs = 0;      // pairs in the Verlet list
  std::size_t wall_candidates = 0;
  std::size_t lattice_vectors = 0;  // distinct site differences (pair "kinds") in the list
};

template <class T>
struct NeighborList {
  using Vec = math::Vec3<T>;
  struct Pair {
    std::uint32_t i, j;
    std::uint32_t kind;    // index into kinds: the lattice vector X_j - X_i + M box
    std::int8_t image[3];  // M
    std::uint8_t pad;
  };
  // A pair kind: one lattice vector X_j - X_i + M box together with its image M. The base values are
  // those of the box at rest; kinds holds them for the current box (refresh_kinds), so the hot loop
  // reads s, c0, |s|^2 of the deformed box from a table of a few dozen entries instead of adding
  // M (L - L0) to every pair every step.
  struct Kind {
    Vec s;                  // l w (X_j - X_i + M box) + M (L - L0)
    T c0;                   // (2a)^2 - |s|^2
    T l2q;                  // |s|^2 (= q l^2 exactly at rest)
    std::int32_t image[3];  // M
  };
  struct WallCandidate {
    std::uint32_t i;
    std::uint32_t wall;
    T c0;  // reference overlap delta - |X_i - W| w l (sphere at its site, wall at rest)
  };

  std::vector<Pair> pairs;         // sorted by (i, j), i < j
  std::vector<std::uint32_t> row;  // N + 1: pairs of sphere i are pairs[row[i] .. row[i+1])
  std::vector<Kind> kinds_base;    // kinds of the box at rest (checkpointed)
  std::vector<Kind> kinds;         // kinds of the current box (derived: refresh_kinds)
  std::vector<WallCandidate> wall_candidates;
  std::vector<double> d_build;  // 3N: displacement at the last build
  std::array<double, 3> dL_build{};
  std::array<double, 6> wall_u_build{};
  double max_disp = 0.0;  // largest |d - d_build| since the last build (the integrator's drift updates it)
  EngineStats stats;

  // Rebuild criterion: a sphere pair can have come closer by 2 max_disp, a sphere and a wall (or two
  // periodic images) by the boundary motion as well.
  bool needs_rebuild(const Boundaries<T>& bd, const T& skin) const {
    const double boundary_change = bd.change_since(dL_build, wall_u_build);
    return 2.0 * max_disp + 2.0 * boundary_change > math::to_double(skin);
  }

  // The whole list for the current state.
  void build(const packing::Packing& pk, const Embedding<T>& emb, const Boundaries<T>& bd, const T& skin, const std::vector<T>& d) {
    const double cut = math::to_double(emb.two_a + skin), cut2 = cut * cut;
    std::vector<Pair> found = find_pairs(emb, bd, cut, d, [cut2](std::uint32_t, std::uint32_t, double r2) { return r2 < cut2; });
    assign_kinds(pk, emb, found);
    pairs = std::move(found);
    index_rows(emb.n);
    refresh_kinds(bd);
    find_wall_candidates(pk, emb, bd, skin, d);
    finish_build(emb, bd, d);
  }

  // The list of a packing given sphere by sphere (d = the absolute positions, radius r_i): the pairs with
  // |x_j - x_i| < r_i + r_j + skin (minimum image; cells 2 r_max + skin wide) and the sphere-wall pairs
  // with r_i - (distance to the wall) > -skin. Pairs carry no kind; a wall candidate's c0 is r_i.
  void build_particles(const Embedding<T>& emb, const Boundaries<T>& bd, const T& skin, const std::vector<T>& d,
                       const std::vector<T>& radius) {
    const double s = math::to_double(skin);
    std::vector<double> r(emb.n);
    for (std::size_t i = 0; i < emb.n; ++i) r[i] = math::to_double(radius[i]);
    pairs = find_pairs(emb, bd, math::to_double(emb.two_a + skin), d, [&r, s](std::uint32_t i, std::uint32_t j, double r2) {
      const double c = r[i] + r[j] + s;
      return r2 < c * c;
    });
    kinds_base.clear();
    index_rows(emb.n);
    refresh_kinds(bd);
    wall_candidates.clear();
    for (std::size_t i = 0; i < emb.n && bd.walls; ++i)
      for (std::size_t w = 0; w < bd.wall_count(); ++w) {
        const std::size_t ax = w / 2;
        const T sigma = (w % 2) ? T(1) : T(-1);
        const T gap = sigma * ((bd.wall_rest[w] + bd.wall_u[w]) - d[3 * i + ax]);  // center to wall, inside positive
        if (radius[i] - gap > -skin) wall_candidates.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), radius[i]});
      }
    finish_build(emb, bd, d);
  }

  void finish_build(const Embedding<T>& emb, const Boundaries<T>& bd, const std::vector<T>& d) {
    d_build.resize(3 * emb.n);
    for (std::size_t k = 0; k < 3 * emb.n; ++k) d_build[k] = math::to_double(d[k]);
    for (std::size_t k = 0; k < 3; ++k) dL_build[k] = math::to_double(bd.dL[k]);
    for (std::size_t w = 0; w < 6; ++w) wall_u_build[w] = math::to_double(bd.wall_u[w]);
    max_disp = 0.0;
    ++stats.rebuilds;
    stats.pairs = pairs.size();
    stats.wall_candidates = wall_candidates.size();
    stats.lattice_vectors = kinds_base.size();
  }

  void index_rows(std::size_t n) {
    row.assign(n + 1, 0);
    for (const auto& p : pairs) ++row[std::size_t(p.i) + 1];
    for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
  }

  // The image of j moves with the box: s = s0 + M dL. With u = M dL, |s|^2 = |s0|^2 + (2 s0.u + u.u)
  // and c0 = c0(rest) - (2 s0.u + u.u): the small change is formed on its own, never as a difference
  // of two nearly equal numbers (absolute error ~ eps l |dL|, as the displacements carry).
  void refresh_kinds(const Boundaries<T>& bd) {
    kinds.resize(kinds_base.size());
    for (std::size_t c = 0; c < kinds_base.size(); ++c) {
      const Kind& k0 = kinds_base[c];
      Kind& k = kinds[c];
      k = k0;
      if (!bd.deforming) continue;
      T u[3], e{0};
      bool moved = false;
      for (std::size_t m = 0; m < 3; ++m) {
        u[m] = T(k0.image[m]) * bd.dL[m];
        moved = moved || u[m] != T(0);
      }
      if (!moved) continue;
      for (std::size_t m = 0; m < 3; ++m) {
        e += T(2) * k0.s[m] * u[m] + u[m] * u[m];
        k.s[m] = k0.s[m] + u[m];
      }
      k.c0 = k0.c0 - e;
      k.l2q = k0.l2q + e;
    }
  }

 private:
  // Cell grid over the box (periodic) or the bounding box (walls, open), cells at least `cut` wide.
  struct Grid {
    std::array<double, 3> lo{}, ext{}, L{};
    std::array<int, 3> nc{};
    std::array<bool, 3> wrap{};  // periodic axes
    int cell_of(const double* xi) const {
      std::array<int, 3> c{};
      for (std::size_t k = 0; k < 3; ++k) {
        double xk = xi[k] - lo[k];
        if (wrap[k]) xk -= std::floor(xk / L[k]) * L[k];
        const int ci = ext[k] > 0 ? static_cast<int>(xk / ext[k] * nc[k]) : 0;
        c[k] = std::clamp(ci, 0, nc[k] - 1);
      }
      return (c[2] * nc[1] + c[1]) * nc[0] + c[0];
    }
    int cells() const { return nc[0] * nc[1] * nc[2]; }
    // The (distinct) cells around cell c, itself included, in increasing order.
    void neighbours(int c, std::vector<int>& out) const {
      const int cx = c % nc[0], cy = (c / nc[0]) % nc[1], cz = c / (nc[0] * nc[1]);
      out.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            int q[3] = {cx + dx, cy + dy, cz + dz};
            bool ok = true;
            for (std::size_t k = 0; k < 3; ++k) {
              if (wrap[k])
                q[k] = (q[k] % nc[k] + nc[k]) % nc[k];
              else if (q[k] < 0 || q[k] >= nc[k])
                ok = false;
            }
            if (ok) out.push_back((q[2] * nc[1] + q[1]) * nc[0] + q[0]);
          }
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
  };

  static Grid make_grid(const Boundaries<T>& bd, const std::vector<double>& x, std::size_t n, double cut) {
    Grid g;
    g.wrap = bd.wrap;
    for (std::size_t k = 0; k < 3; ++k) {
      if (bd.wrap[k]) {
        g.L[k] = math::to_double(bd.L0[k] + bd.dL[k]);
        g.lo[k] = math::to_double(bd.low[k]);
        g.ext[k] = g.L[k];
      } else {
        double mn = x[k], mx = x[k];
        for (std::size_t i = 0; i < n; ++i) mn = std::min(mn, x[3 * i + k]), mx = std::max(mx, x[3 * i + k]);
        g.lo[k] = mn;
        g.ext[k] = mx - mn;
      }
      g.nc[k] = std::max(1, static_cast<int>(std::floor(g.ext[k] / cut)));
    }
    // Keep the cell count O(N) for dilute open systems.
    while (static_cast<double>(g.nc[0]) * g.nc[1] * g.nc[2] > 4.0 * static_cast<double>(n) + 64.0) {
      auto big = std::max_element(g.nc.begin(), g.nc.end());
      *big = std::max(1, *big / 2);
    }
    return g;
  }

  // All pairs i < j with accept(i, j, |x_j - x_i|^2) (minimum image), sorted by (i, j), kind not yet assigned;
  // accept is false beyond `cut`, the cell width.
  template <class Accept>
  std::vector<Pair> find_pairs(const Embedding<T>& emb, const Boundaries<T>& bd, double cut, const std::vector<T>& d, Accept accept) const {
    const std::size_t n = emb.n;
    std::vector<double> x(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 3; ++k) x[3 * i + k] = math::to_double(emb.coordinate(3 * i + k, k, d[3 * i + k]));
    const Grid grid = make_grid(bd, x, n, cut);
    const int ncells = grid.cells();
    std::vector<int> start(static_cast<std::size_t>(ncells) + 1, 0), cell(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell[i] = grid.cell_of(&x[3 * i]);
      ++start[static_cast<std::size_t>(cell[i]) + 1];
    }
    for (int c = 0; c < ncells; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)];
    std::vector<std::uint32_t> members(n);
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
        members[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell[i])]++)] = static_cast<std::uint32_t>(i);
    }
    std::vector<Pair> out;
    out.reserve(pairs.size() + 8 * n);
    std::vector<int> nbcells;
    for (int c = 0; c < ncells; ++c) {
      grid.neighbours(c, nbcells);
      for (int a = start[static_cast<std::size_t>(c)]; a < start[static_cast<std::size_t>(c) + 1]; ++a) {
        const std::uint32_t i = members[static_cast<std::size_t>(a)];
        for (int nbc : nbcells)
          for (int b = start[static_cast<std::size_t>(nbc)]; b < start[static_cast<std::size_t>(nbc) + 1]; ++b) {
            const std::uint32_t j = members[static_cast<std::size_t>(b)];
            if (j <= i) continue;
            double r2 = 0.0;
            Pair p{i, j, 0, {0, 0, 0}, 0};
            for (std::size_t k = 0; k < 3; ++k) {
              double dk = x[3 * j + k] - x[3 * i + k];
              if (bd.wrap[k]) {
                const double m = -std::nearbyint(dk / grid.L[k]);
                dk += m * grid.L[k];
                p.image[k] = static_cast<std::int8_t>(m);
              }
              r2 += dk * dk;
            }
            if (accept(i, j, r2)) out.push_back(p);
          }
      }
    }
    std::sort(out.begin(), out.end(), [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    return out;
  }

  // Kinds of the box at rest, in order of first appearance, with their exact |s|^2 = q l^2.
  void assign_kinds(const packing::Packing& pk, const Embedding<T>& emb, std::vector<Pair>& found) {
    std::map<std::pair<packing::Int3, std::array<int, 3>>, std::uint32_t> kind_index;
    std::vector<Kind> out;
    for (auto& p : found) {
      packing::Int3 dv{};
      for (std::size_t k = 0; k < 3; ++k)
        dv[k] = std::int64_t(emb.site[3 * std::size_t(p.j) + k]) - emb.site[3 * std::size_t(p.i) + k] +
                std::int64_t(p.image[k]) * pk.box_units[k];
      const std::array<int, 3> image{p.image[0], p.image[1], p.image[2]};
      auto [it, inserted] = kind_index.try_emplace({dv, image}, static_cast<std::uint32_t>(out.size()));
      if (inserted) {
        Kind kd;
        for (std::size_t k = 0; k < 3; ++k) kd.image[k] = image[k];
        for (std::size_t k = 0; k < 3; ++k) kd.s[k] = T(dv[k]) * emb.wl[k];
        const packing::Fraction q = pk.frame.norm2(dv);
        if (q.num == q.den) {
          kd.l2q = emb.l * emb.l;
          kd.c0 = emb.c0_nn;
        } else {
          kd.l2q = emb.l * emb.l * T(q.num) / T(q.den);
          kd.c0 = emb.two_a * emb.two_a - kd.l2q;
        }
        out.push_back(kd);
      }
      p.kind = it->second;
    }
    kinds_base = std::move(out);
  }

  void find_wall_candidates(const packing::Packing& pk, const Embedding<T>& emb, const Boundaries<T>& bd, const T& skin,
                            const std::vector<T>& d) {
    wall_candidates.clear();
    if (!bd.walls) return;
    for (std::size_t i = 0; i < emb.n; ++i)
      for (std::size_t w = 0; w < bd.wall_count(); ++w) {
        const auto& wall = pk.walls[w];
        const std::size_t ax = static_cast<std::size_t>(wall.axis);
        const std::int64_t gap = std::abs(std::int64_t(emb.site[3 * i + ax]) - wall.site_coordinate);
        const T c0 = emb.delta - T(gap) * emb.wl[ax];
        const T sigma = wall.side > 0 ? T(1) : T(-1);
        if (c0 + sigma * (d[3 * i + ax] - bd.wall_u[w]) > -skin)
          wall_candidates.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w), c0});
      }
  }
};

}  // namespace grainproof::dem
