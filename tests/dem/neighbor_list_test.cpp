// The neighbour list (lib/dem/neighbor_list.hpp) against brute force: every sphere pair within the cutoff
// 2a + skin (all 27 periodic images tried) and every sphere-wall pair within the skin, on small displaced
// packings; the pair kinds give the exact branch vector; the rebuild criterion.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <tuple>

#include "lib/dem/boundaries.hpp"
#include "lib/dem/embedding.hpp"
#include "lib/dem/neighbor_list.hpp"
#include "lib/packing/hcp.hpp"
#include "tests/fixtures/dem.hpp"

namespace dem = grainproof::dem;
namespace math = grainproof::math;
namespace gp = grainproof::packing;
using grainproof::testing::table15_spec;

namespace {

struct Parts {
  dem::SystemSpec spec;
  dem::Embedding<double> emb;
  dem::Boundaries<double> bd;
  dem::NeighborList<double> nl;
  std::vector<double> d;
  double skin;
};

// The packing with random displacements of up to `disp` (m) per component, list built with `skin`.
Parts build(gp::Packing pk, double disp, double skin, std::uint64_t seed) {
  Parts p;
  p.spec = table15_spec(std::move(pk));
  p.skin = skin;
  p.emb.init(p.spec);
  p.bd.init(p.spec.packing, p.emb, skin);
  const auto r = grainproof::testing::random_vectors(p.emb.n, disp, seed);
  p.d.resize(3 * p.emb.n);
  for (std::size_t i = 0; i < p.emb.n; ++i)
    for (std::size_t k = 0; k < 3; ++k) p.d[3 * i + k] = r[i][k];
  p.nl.build(p.spec.packing, p.emb, p.bd, skin, p.d);
  return p;
}

std::array<double, 3> pos(const Parts& p, std::size_t i) {
  return {p.emb.coordinate(3 * i, 0, p.d[3 * i]), p.emb.coordinate(3 * i + 1, 1, p.d[3 * i + 1]),
          p.emb.coordinate(3 * i + 2, 2, p.d[3 * i + 2])};
}

using Key = std::tuple<std::uint32_t, std::uint32_t, int, int, int>;  // i, j, image M

}  // namespace

TEST(DemNeighborList, PeriodicPairsAreThoseOfBruteForceOverAllImages) {
  // skin 0.8 a: the cutoff 2.8 a reaches into the second shell (sqrt2 l = 2.83 a), displaced by up to
  // 0.1 a per component, so the list holds some second neighbours and misses others.
  const double a = 1.07e-3;
  const Parts p = build(gp::hcp_periodic(4, 2, 2), 0.1 * a, 0.8 * a, 11);
  const double cut = 2 * a + p.skin;
  std::set<Key> expected;
  std::size_t second_shell = 0;
  for (std::uint32_t i = 0; i < p.emb.n; ++i)
    for (std::uint32_t j = i + 1; j < p.emb.n; ++j)
      for (int mx = -1; mx <= 1; ++mx)
        for (int my = -1; my <= 1; ++my)
          for (int mz = -1; mz <= 1; ++mz) {
            const int m[3] = {mx, my, mz};
            const auto xi = pos(p, i), xj = pos(p, j);
            double r2 = 0;
            for (std::size_t k = 0; k < 3; ++k) {
              const double dk = xj[k] - xi[k] + m[k] * math::to_double(p.bd.L0[k]);
              r2 += dk * dk;
            }
            if (r2 < cut * cut) {
              expected.insert({i, j, mx, my, mz});
              if (r2 > 2.5 * a * 2.5 * a) ++second_shell;
            }
          }
  std::set<Key> listed;
  for (const auto& q : p.nl.pairs) listed.insert({q.i, q.j, q.image[0], q.image[1], q.image[2]});
  EXPECT_EQ(listed.size(), p.nl.pairs.size()) << "no pair twice";
  EXPECT_EQ(listed, expected);
  EXPECT_GT(second_shell, 0u) << "the test must reach beyond the nearest neighbours";
  EXPECT_EQ(p.nl.stats.pairs, p.nl.pairs.size());
  EXPECT_EQ(p.nl.row.back(), p.nl.pairs.size());
}

TEST(DemNeighborList, KindsGiveTheExactBranchVectorOfEachPair) {
  // s + (d_j - d_i) is the minimum-image branch vector; s is l w (X_j - X_i + M box) from the integer lattice,
  // so the two agree to the round-off of the positions (a few roundings of numbers below the box edge, < 10 l).
  const double a = 1.07e-3;
  const Parts p = build(gp::hcp_periodic(4, 2, 2), 0.05 * a, 0.2 * a, 5);
  for (const auto& q : p.nl.pairs) {
    const auto& k = p.nl.kinds[q.kind];
    const auto xi = pos(p, q.i), xj = pos(p, q.j);
    double s2 = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const double b = xj[c] - xi[c] + q.image[c] * math::to_double(p.bd.L0[c]);
      EXPECT_NEAR(k.s[c] + p.d[3 * q.j + c] - p.d[3 * q.i + c], b, 4 * 2.2e-16 * 10 * 2 * a);
      s2 += k.s[c] * k.s[c];
    }
    EXPECT_NEAR(k.l2q, s2, 8 * 2.2e-16 * s2);                       // q l^2 against the sum of the rounded s_c^2: a few eps each
    EXPECT_NEAR(k.c0, 4 * a * a - k.l2q, 4 * 2.2e-16 * 4 * a * a);  // c0 = (2a)^2 - |s|^2
  }
}

TEST(DemNeighborList, WallCandidatesAreTheSpheresWithinTheSkinOfAWall) {
  const double a = 1.07e-3;
  const Parts p = build(gp::hcp_walls(4, 2, 2), 0.3 * a, 0.5 * a, 3);
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected, listed;
  for (std::uint32_t i = 0; i < p.emb.n; ++i)
    for (std::uint32_t w = 0; w < 6; ++w) {
      const std::size_t ax = w / 2;
      const double wall = p.bd.wall_reference(p.spec.packing, p.emb, w) + p.bd.wall_u[w];
      const double dist = (w % 2 ? wall - pos(p, i)[ax] : pos(p, i)[ax] - wall);  // center to wall, inside > 0
      if (a - dist > -p.skin) expected.insert({i, w});
    }
  for (const auto& c : p.nl.wall_candidates) listed.insert({c.i, c.wall});
  EXPECT_EQ(listed, expected);
  EXPECT_GT(expected.size(), 0u);
}

TEST(DemNeighborList, RebuildWhenTwiceTheLargestDisplacementOrBoundaryMotionExceedsTheSkin) {
  const double a = 1.07e-3;
  Parts p = build(gp::hcp_walls(4, 2, 2), 0.0, 0.2 * a, 1);
  p.nl.max_disp = 0.099 * a;
  EXPECT_FALSE(p.nl.needs_rebuild(p.bd, p.skin));
  p.nl.max_disp = 0.101 * a;
  EXPECT_TRUE(p.nl.needs_rebuild(p.bd, p.skin));
  p.nl.max_disp = 0.05 * a;
  p.bd.wall_u[3] = 0.051 * a;  // the y+ wall moved: 2 (0.05 + 0.051) a > 0.2 a
  EXPECT_TRUE(p.nl.needs_rebuild(p.bd, p.skin));
}
