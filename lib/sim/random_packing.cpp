#include "lib/sim/random_packing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/dem/engine.hpp"
#include "lib/dem/spec_check.hpp"
#include "lib/physics/sphere.hpp"

namespace grainproof::sim {

namespace {

using dem::detail::bad_value;
using dem::detail::num;

// splitmix64 (Steele, Lea, Flood 2014): seeds the generator's state from one 64-bit seed.
std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman, Vigna 2018)
struct Xoshiro256 {
  std::array<std::uint64_t, 4> s;
  explicit Xoshiro256(std::uint64_t seed) {
    for (auto& w : s) w = splitmix64(seed);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0], s[3] ^= s[1], s[1] ^= s[2], s[0] ^= s[3], s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1), exact
  // the high 64 bits of the 128-bit product draw * m, in 32-bit halves (portable C++)
  std::uint64_t below(std::uint64_t m) {
    const std::uint64_t a = next(), a0 = a & 0xFFFFFFFFULL, a1 = a >> 32, b0 = m & 0xFFFFFFFFULL, b1 = m >> 32;
    const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    const std::uint64_t mid = (p00 >> 32) + (p01 & 0xFFFFFFFFULL) + (p10 & 0xFFFFFFFFULL);
    return p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  }
};

// x^(1/3) for x > 0 by Newton's iteration in basic operations (std::cbrt is not correctly rounded everywhere):
// from the first power of 2 at or above x^(1/3) the iterates decrease monotonically to the root; stop when
// they stop decreasing.
double cube_root(double x) {
  double y = 1.0;
  while (y * y * y < x) y *= 2.0;
  while (y * y * y > 8.0 * x) y *= 0.5;
  for (int it = 0; it < 200; ++it) {
    const double next = y - (y * y * y - x) / (3.0 * y * y);
    if (!(next < y)) break;
    y = next;
  }
  return y;
}

void validate(const dem::SystemSpec& spec) {
  const dem::RandomPacking& r = *spec.random;
  if (spec.dimension != 2 && spec.dimension != 3) bad_value("packing.dimension", spec.dimension, "must be 2 or 3");
  if (r.count == 0) throw std::invalid_argument("packing.count = 0: a random packing needs at least 1 sphere");
  if (r.radii.empty()) {
    if (!(r.radius_min > 0) || !std::isfinite(r.radius_max) || !(r.radius_max >= r.radius_min))
      throw std::invalid_argument("packing.radius = [" + num(r.radius_min) + ", " + num(r.radius_max) +
                                  "]: must satisfy 0 < min <= max (m)");
  } else {
    if (r.fractions.size() != r.radii.size())
      throw std::invalid_argument("packing.fractions: " + std::to_string(r.fractions.size()) + " fractions for " +
                                  std::to_string(r.radii.size()) + " radii (one number fraction per radius)");
    double sum = 0;
    for (std::size_t k = 0; k < r.radii.size(); ++k) {
      if (!(r.radii[k] > 0) || !std::isfinite(r.radii[k]))
        bad_value("packing.radii[" + std::to_string(k) + "]", r.radii[k], "must be finite and > 0 (m)");
      if (!(r.fractions[k] >= 0) || !std::isfinite(r.fractions[k]))
        bad_value("packing.fractions[" + std::to_string(k) + "]", r.fractions[k], "must be finite and >= 0");
      sum += r.fractions[k];
    }
    if (!(sum > 0)) bad_value("packing.fractions sum", sum, "must be > 0");
  }
  if (!(r.volume_fraction > 0 && r.volume_fraction < 1))
    bad_value("packing.volume_fraction", r.volume_fraction, "must lie in (0, 1) (the target sum of sphere volumes over the box volume)");
  const auto b = spec.packing.boundary;
  if (b != packing::BoundaryKind::periodic && b != packing::BoundaryKind::walls)
    throw std::invalid_argument("packing.boundary: a random packing needs \"periodic\" or \"walls\"");
}

std::vector<double> draw_radii(const dem::RandomPacking& r, Xoshiro256& rng) {
  std::vector<double> out;
  out.reserve(r.count);
  if (r.radii.empty()) {
    for (std::size_t i = 0; i < r.count; ++i) out.push_back(r.radius_min + (r.radius_max - r.radius_min) * rng.uniform());
    return out;
  }
  // counts: floor(N f_k / sum f), the rest to the largest remainders (ties: the lower k)
  const double sum = std::accumulate(r.fractions.begin(), r.fractions.end(), 0.0);
  const std::size_t K = r.radii.size();
  std::vector<std::size_t> count(K);
  std::vector<double> rem(K);
  std::size_t given = 0;
  for (std::size_t k = 0; k < K; ++k) {
    const double exact = static_cast<double>(r.count) * r.fractions[k] / sum;
    count[k] = static_cast<std::size_t>(std::floor(exact));
    rem[k] = exact - static_cast<double>(count[k]);
    given += count[k];
  }
  std::vector<std::size_t> order(K);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rem[a] > rem[b]; });
  for (std::size_t m = 0; given < r.count; ++m, ++given) ++count[order[m % K]];
  while (given > r.count) {  // rounding of N f / sum f above N: take from the largest counts (cannot happen by more than K)
    auto it = std::max_element(count.begin(), count.end());
    --*it, --given;
  }
  for (std::size_t k = 0; k < K; ++k) out.insert(out.end(), count[k], r.radii[k]);
  for (std::size_t i = out.size(); i > 1; --i) std::swap(out[i - 1], out[rng.below(i)]);  // Fisher-Yates
  return out;
}

// Random sequential addition in the box [0, L)^d; a uniform cell grid (cells >= 2 r_max) finds the neighbours.
std::vector<std::array<double, 3>> place(const std::vector<double>& r, double L, int dim, bool periodic, Xoshiro256& rng) {
  const double rmax = *std::max_element(r.begin(), r.end());
  const int nc = std::max(1, static_cast<int>(std::floor(L / (2 * rmax))));
  const double cell = L / nc;
  const std::size_t cells = static_cast<std::size_t>(nc) * nc * (dim == 3 ? nc : 1);
  std::vector<std::vector<std::uint32_t>> grid(cells);
  std::vector<std::array<double, 3>> x(r.size(), {0.0, 0.0, 0.0});
  auto cell_index = [&](const std::array<double, 3>& p, int k) { return std::min(nc - 1, static_cast<int>(std::floor(p[k] / cell))); };
  for (std::size_t i = 0; i < r.size(); ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < 1000000 && !placed; ++attempt) {
      std::array<double, 3> p{0.0, 0.0, 0.0};
      for (int k = 0; k < dim; ++k) p[k] = periodic ? L * rng.uniform() : r[i] + (L - 2 * r[i]) * rng.uniform();
      const int c[3] = {cell_index(p, 0), cell_index(p, 1), dim == 3 ? cell_index(p, 2) : 0};
      bool free = true;
      const int dz = dim == 3 ? 1 : 0;
      for (int oz = -dz; oz <= dz && free; ++oz)
        for (int oy = -1; oy <= 1 && free; ++oy)
          for (int ox = -1; ox <= 1 && free; ++ox) {
            int q[3] = {c[0] + ox, c[1] + oy, c[2] + oz};
            bool ok = true;
            for (int k = 0; k < dim; ++k) {
              if (periodic)
                q[k] = (q[k] % nc + nc) % nc;
              else if (q[k] < 0 || q[k] >= nc)
                ok = false;
            }
            if (!ok) continue;
            for (std::uint32_t j : grid[static_cast<std::size_t>((q[2] * nc + q[1]) * nc + q[0])]) {
              double d2 = 0;
              for (int k = 0; k < dim; ++k) {
                double d = x[j][k] - p[k];
                if (periodic) d -= L * std::nearbyint(d / L);
                d2 += d * d;
              }
              const double s = r[i] + r[j];
              if (d2 < s * s) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      x[i] = p;
      grid[static_cast<std::size_t>((c[2] * nc + c[1]) * nc + c[0])].push_back(static_cast<std::uint32_t>(i));
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("packing.lattice = \"random\": could not place sphere " + std::to_string(i + 1) +
                               " without overlap in the dilute box after 10^6 tries (volume_fraction too high for the radii?)");
  }
  return x;
}

}  // namespace

dem::Particles make_random_packing(const dem::SystemSpec& spec) {
  if (!spec.random) throw std::invalid_argument("make_random_packing: the scene has no random packing (packing.lattice = \"random\")");
  validate(spec);
  const dem::RandomPacking& rp = *spec.random;
  const int dim = spec.dimension;
  const bool periodic = spec.packing.boundary == packing::BoundaryKind::periodic;
  Xoshiro256 rng(rp.seed);
  const std::vector<double> r = draw_radii(rp, rng);
  const std::size_t n = r.size();
  double solid = 0, rsum = 0, rmax = 0;
  for (double ri : r) {
    solid += dim == 3 ? physics::sphere_volume(ri) : physics::disk_area(ri);
    rsum += ri;
    rmax = std::max(rmax, ri);
  }
  const double content = solid / rp.volume_fraction;  // the box volume (area)
  const double L = dim == 3 ? cube_root(content) : std::sqrt(content);
  const double skin = 0.2 * rmax;  // the engine's default
  if (periodic && !(L > 2 * (2 * rmax + skin)))
    throw std::invalid_argument("packing.count = " + std::to_string(n) + ": the periodic box edge " + num(L) +
                                " m must exceed twice the neighbour cutoff 2 r_max + skin = " + num(2 * rmax + skin) +
                                " m (more spheres, or a narrower radius range)");
  if (!periodic && !(L > 2 * rmax))
    throw std::invalid_argument("packing.count = " + std::to_string(n) + ": the box edge " + num(L) +
                                " m is smaller than the largest diameter");
  const double L0 = 1.6 * L;
  std::vector<std::array<double, 3>> x = place(r, L0, dim, periodic, rng);
  std::vector<std::array<double, 3>> v(n, {0.0, 0.0, 0.0});

  dem::SystemSpec s;
  s.dimension = dim;
  s.packing.boundary = spec.packing.boundary;
  s.material.density = spec.material.density;
  s.material.stiffness = spec.material.stiffness;
  dem::Particles p;
  p.radius = r;
  p.box_low = {0.0, 0.0, 0.0};
  // the damping of the lightest pair and sphere
  double m_min = 0;
  {
    dem::SystemSpec probe = s;
    p.position = x;
    p.box_high = {L0, L0, dim == 3 ? L0 : 0.0};
    probe.particles = p;
    const dem::Engine<double> e(probe);
    double m1 = e.mass(0), m2 = n > 1 ? e.mass(1) : e.mass(0);
    if (m2 < m1) std::swap(m1, m2);
    for (std::size_t i = 2; i < n; ++i) {
      if (e.mass(i) < m1)
        m2 = m1, m1 = e.mass(i);
      else if (e.mass(i) < m2)
        m2 = e.mass(i);
    }
    m_min = m1;
    const double m12 = n > 1 ? m1 * m2 / (m1 + m2) : m1;
    s.material.dashpot = 0.5 * std::sqrt(s.material.stiffness * m12);
    s.material.background_damping = 0.1 * std::sqrt(s.material.stiffness * m_min);
  }
  auto run = [&](double edge, std::int64_t steps, bool until_calm) {
    if (!periodic)  // a center pushed onto a wall by a contact stays inside (the engine refuses one outside)
      for (auto& xi : x)
        for (int k = 0; k < dim; ++k) xi[static_cast<std::size_t>(k)] = std::clamp(xi[static_cast<std::size_t>(k)], 0.0, edge);
    p.position = x;
    p.box_high = {edge, edge, dim == 3 ? edge : 0.0};
    s.particles = p;
    s.initial_velocity = v;
    dem::Engine<double> e(s);
    const double calm =
        1e-12 * static_cast<double>(n) * s.material.stiffness * (rsum / static_cast<double>(n)) * (rsum / static_cast<double>(n));
    for (std::int64_t done = 0; done < steps;) {
      const std::int64_t chunk = until_calm ? std::min<std::int64_t>(500, steps - done) : steps;
      e.advance(chunk);
      done += chunk;
      if (until_calm && e.kinetic_energy() < calm) break;
    }
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = {e.position(i)[0], e.position(i)[1], e.position(i)[2]};
      v[i] = {e.velocity(i)[0], e.velocity(i)[1], e.velocity(i)[2]};
    }
  };
  constexpr int stages = 100;
  double edge = L0;
  for (int st = 1; st <= stages; ++st) {
    const double next = st == stages ? L : L0 + (L - L0) * static_cast<double>(st) / stages;
    const double scale = next / edge;
    for (auto& xi : x)
      for (int k = 0; k < dim; ++k) xi[static_cast<std::size_t>(k)] *= scale;  // about the low corner 0
    edge = next;
    run(edge, 200, false);
  }
  run(L, 40000, true);

  dem::Particles out;
  out.radius = r;
  out.box_low = {0.0, 0.0, 0.0};
  out.box_high = {L, L, dim == 3 ? L : 0.0};
  out.position.resize(n);
  out.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.id[i] = static_cast<std::int64_t>(i) + 1;
    for (int k = 0; k < 3; ++k) {
      double xk = k < dim ? x[i][static_cast<std::size_t>(k)] : 0.0;
      if (periodic && k < dim) {
        xk -= std::floor(xk / L) * L;
        if (xk >= L) xk -= L;
      } else if (k < dim) {
        xk = std::clamp(xk, 0.0, L);  // between the walls (a center beyond one only after a huge overlap)
      }
      out.position[i][static_cast<std::size_t>(k)] = xk;
    }
  }
  return out;
}

io::DataSnapshot packing_snapshot(const dem::Particles& p, int dimension) {
  io::DataSnapshot s;
  s.time = 0;
  s.box = {p.box_low[0], p.box_low[1], p.box_low[2], p.box_high[0], p.box_high[1], p.box_high[2]};
  s.format = dimension == 2 ? 8 : 14;
  s.particles.resize(p.position.size());
  for (std::size_t i = 0; i < p.position.size(); ++i)
    s.particles[i] = {p.position[i][0], p.position[i][1], p.position[i][2], 0, 0, 0, p.radius[i], 0, 0, 0, 0, 0, 0, 0};
  return s;
}

}  // namespace grainproof::sim
