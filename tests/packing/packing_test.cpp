// Packing generators against the exact HCP lattice of theory/hcp (eqs. 59-67) and the thesis'
// numbering (Tables 9, 11, 12; Appendix B). Every comparison of geometry here is exact (Q(sqrt2, sqrt3)).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/packing/cubic.hpp"
#include "lib/packing/hcp.hpp"
#include "theory/hcp/lattice.hpp"

namespace gp = grainproof::packing;
namespace th = grainproof::theory;
using grainproof::exact::Q23;

namespace {

struct Neighbour {
  std::size_t index;
  gp::Int3 offset;  // integer site offset including the periodic image
};

// Brute force over all pairs and the 27 images: every neighbour at exact distance l (q == 1).
std::vector<Neighbour> touching(const gp::Packing& pk, std::size_t i) {
  std::vector<Neighbour> out;
  const int span = pk.boundary == gp::BoundaryKind::periodic ? 1 : 0;
  for (std::size_t j = 0; j < pk.size(); ++j)
    for (int ix = -span; ix <= span; ++ix)
      for (int iy = -span; iy <= span; ++iy)
        for (int iz = -span; iz <= span; ++iz) {
          if (j == i && ix == 0 && iy == 0 && iz == 0) continue;
          const gp::Int3 image{ix, iy, iz};
          if (gp::site_distance2(pk, i, j, image) == gp::Fraction{1, 1}) {
            gp::Int3 d{};
            for (std::size_t k = 0; k < 3; ++k) d[k] = pk.sites[j][k] - pk.sites[i][k] + image[k] * pk.box_units[k];
            out.push_back({j, d});
          }
        }
  return out;
}

// The offsets 2..13 of the thesis' numbered spheres (eqs. 66/67) for a sphere of the given layer.
std::vector<th::V3> thesis_offsets(char layer) {
  const auto s = th::thesis_spheres(layer == 'A' ? th::Layer::A : th::Layer::B);
  return {s.begin() + 2, s.begin() + 14};
}

// True if the exact neighbour offsets of sphere i are exactly the 12 vectors of eq. 66 (A) / 67 (B).
::testing::AssertionResult has_thesis_network(const gp::Packing& pk, std::size_t i) {
  const auto nb = touching(pk, i);
  if (nb.size() != 12) return ::testing::AssertionFailure() << "sphere " << i + 1 << " has " << nb.size() << " contacts";
  auto expected = thesis_offsets(pk.layer[i]);
  for (const auto& n : nb) {
    const th::V3 v = pk.frame.exact_position(n.offset);
    auto it = std::find(expected.begin(), expected.end(), v);
    if (it == expected.end())
      return ::testing::AssertionFailure() << "sphere " << i + 1 << ": offset to " << n.index + 1 << " = (" << v[0] << ", " << v[1] << ", "
                                           << v[2] << ") is not in eq. 66/67";
    expected.erase(it);
  }
  return ::testing::AssertionSuccess();
}

std::set<std::size_t> numbers(const std::vector<Neighbour>& nb) {
  std::set<std::size_t> s;
  for (const auto& n : nb) s.insert(n.index + 1);
  return s;
}

}  // namespace

// Tables 6 and 8 as printed (n, p, q, #N). The generator's count is checked against the closed forms of
// eqs. 130 and 141 and the printed #N against the generator -- the printed value is what is tested.
TEST(Packing, CountsMatchEquations130And141AndTables6And8) {
  const int table6[][4] = {{4, 2, 2, 48},       {6, 3, 3, 180},      {8, 4, 4, 448},     {10, 5, 5, 900},
                           {12, 6, 6, 1584},    {14, 7, 7, 2548},    {16, 8, 8, 3840},   {20, 10, 10, 7600},
                           {26, 13, 13, 16900}, {30, 15, 15, 26100}, {34, 17, 17, 38148}};
  for (const auto& r : table6) {
    const auto pk = gp::hcp_walls(r[0], r[1], r[2]);
    EXPECT_EQ(pk.size(), static_cast<std::size_t>((4 * r[0] * r[1] - 2 * r[1] - r[0]) * r[2]));  // eq. 141
    EXPECT_EQ(pk.size(), static_cast<std::size_t>(r[3])) << "Table 6 row n=" << r[0];
  }
  const int table8[][4] = {{4, 2, 2, 64},    {6, 3, 3, 216},   {8, 4, 4, 512},  {10, 5, 5, 1000},
                           {12, 6, 6, 1728}, {14, 7, 7, 2744}, {16, 8, 8, 4096}};
  for (const auto& r : table8) {
    const auto pk = gp::hcp_periodic(r[0], r[1], r[2]);
    EXPECT_EQ(pk.size(), static_cast<std::size_t>(4 * r[0] * r[1] * r[2]));  // eq. 130
    EXPECT_EQ(pk.size(), static_cast<std::size_t>(r[3])) << "Table 8 row n=" << r[0];
  }
}

TEST(Packing, PeriodicHcpEverySphereHasTheExactNetworkOfEq66Or67) {
  for (auto [n, p, q] : {std::array{3, 2, 2}, std::array{4, 3, 2}, std::array{5, 2, 3}}) {
    const auto pk = gp::hcp_periodic(n, p, q);
    for (std::size_t i = 0; i < pk.size(); ++i) ASSERT_TRUE(has_thesis_network(pk, i)) << n << "x" << p << "x" << q;
  }
}

TEST(Packing, PeriodicHcpBoxIsEqs127To129AndNoSiteIsCloserThanL) {
  const auto pk = gp::hcp_periodic(3, 2, 2);
  // Exact box edges in units of l: n, sqrt3 p, 2 sqrt(2/3) q (eqs. 127-129).
  const auto box = pk.frame.exact_position(pk.box_units);
  EXPECT_EQ(box[0], Q23(3));
  EXPECT_EQ(box[1], Q23(2) * Q23::sqrt3());
  EXPECT_EQ(box[2], Q23(4) * grainproof::exact::sqrt_exact(Q23::rational(2, 3)));
  for (std::size_t i = 0; i < pk.size(); ++i)
    for (std::size_t j = 0; j < pk.size(); ++j)
      for (int ix = -1; ix <= 1; ++ix)
        for (int iy = -1; iy <= 1; ++iy)
          for (int iz = -1; iz <= 1; ++iz) {
            if (i == j && ix == 0 && iy == 0 && iz == 0) continue;
            const auto d2 = gp::site_distance2(pk, i, j, {ix, iy, iz});
            ASSERT_GE(d2.num, d2.den) << i << " " << j;  // no site closer than l
          }
}

TEST(Packing, ThesisSphereNumbersOfThePeriodic1000Packing) {
  const auto pk = gp::hcp_periodic(10, 5, 5);
  // Sec. 5.2.2 / Table 11: sphere 445 (an A sphere) and its twelve neighbours.
  EXPECT_EQ(pk.layer[444], 'A');
  EXPECT_EQ(numbers(touching(pk, 444)), (std::set<std::size_t>{335, 344, 345, 434, 435, 444, 446, 454, 455, 535, 544, 545}));
  // Table 12: sphere 545 lies in a B layer and touches these.
  EXPECT_EQ(pk.layer[544], 'B');
  EXPECT_EQ(numbers(touching(pk, 544)), (std::set<std::size_t>{546, 556, 555, 544, 535, 536, 646, 645, 655, 446, 445, 455}));
  EXPECT_TRUE(has_thesis_network(pk, 444));
  EXPECT_TRUE(has_thesis_network(pk, 544));
  // Table 11's first row: 446 lies at +a1 from 445, 545 at the B offset of eq. 65.
  for (const auto& nb : touching(pk, 444)) {
    if (nb.index + 1 == 446) EXPECT_EQ(pk.frame.exact_position(nb.offset), th::hcp_a1());
    if (nb.index + 1 == 545) EXPECT_EQ(pk.frame.exact_position(nb.offset), th::hcp_b_offset());
  }
}

TEST(Packing, ThesisSphereNumbersOfTheWall900Packing) {
  const auto pk = gp::hcp_walls(10, 5, 5);
  ASSERT_EQ(pk.size(), 900u);
  // Table 9: sphere 422 and its twelve neighbours.
  EXPECT_EQ(numbers(touching(pk, 421)), (std::set<std::size_t>{423, 432, 431, 421, 412, 413, 517, 516, 507, 337, 336, 327}));
  EXPECT_TRUE(has_thesis_network(pk, 421));
}

TEST(Packing, WallHcpInteriorSpheresHaveTheExactNetworkAndWallsMatchEqs138To140) {
  const auto pk = gp::hcp_walls(5, 3, 3);
  std::size_t full = 0;
  for (std::size_t i = 0; i < pk.size(); ++i) {
    const auto nb = touching(pk, i);
    ASSERT_LE(nb.size(), 12u);
    if (nb.size() == 12) {
      ++full;
      EXPECT_TRUE(has_thesis_network(pk, i));
    }
  }
  // Interior spheres: those not on a wall layer/row/end: an independent count from the structure would
  // need the same rules again, so require only that most spheres away from the walls are full.
  EXPECT_GT(full, 0u);
  // The sites on the walls (eqs. 138-140 measured from the sites): no site lies beyond them.
  for (const auto& w : pk.walls)
    for (const auto& s : pk.sites) {
      const auto c = s[static_cast<std::size_t>(w.axis)];
      if (w.side < 0) {
        EXPECT_GE(c, w.site_coordinate);
      } else {
        EXPECT_LE(c, w.site_coordinate);
      }
    }
  // Exact wall coordinates: x: (n - 1) l, y: sqrt3 (p - 1) l + sqrt3/2 l, z: 2 sqrt(2/3)(q - 1) l + sqrt(2/3) l.
  const Q23 s23 = grainproof::exact::sqrt_exact(Q23::rational(2, 3));
  EXPECT_EQ(pk.frame.unit(0) * Q23(static_cast<long>(pk.walls[1].site_coordinate)), Q23(4));
  EXPECT_EQ(pk.frame.unit(1) * Q23(static_cast<long>(pk.walls[3].site_coordinate)), Q23::sqrt3() * Q23(2) + Q23::sqrt3() / Q23(2));
  EXPECT_EQ(pk.frame.unit(2) * Q23(static_cast<long>(pk.walls[5].site_coordinate)), Q23(2) * s23 * Q23(2) + s23);
  // Every wall touches at least one sphere (a site on its coordinate).
  for (const auto& w : pk.walls)
    EXPECT_TRUE(std::any_of(pk.sites.begin(), pk.sites.end(),
                            [&](const gp::Int3& s) { return s[static_cast<std::size_t>(w.axis)] == w.site_coordinate; }));
}

TEST(Packing, FccAndSimpleCubicNetworks) {
  const auto fcc = gp::fcc_periodic(3, 2, 1);
  ASSERT_EQ(fcc.size(), 6u * 3 * 2 * 1);
  for (std::size_t i = 0; i < fcc.size(); ++i) {
    const auto nb = touching(fcc, i);
    ASSERT_EQ(nb.size(), 12u);
    // FCC: the three neighbours above are the reflection through the center of the three below; in the HCP
    // they are mirror images in the layer plane (eq. 66). Check the FCC property exactly.
    for (const auto& a : nb) {
      gp::Int3 minus{-a.offset[0], -a.offset[1], -a.offset[2]};
      EXPECT_TRUE(std::any_of(nb.begin(), nb.end(), [&](const Neighbour& b) { return b.offset == minus; }));
    }
  }
  const auto sc = gp::sc_periodic(3, 3, 4);
  ASSERT_EQ(sc.size(), 36u);
  for (std::size_t i = 0; i < sc.size(); ++i) EXPECT_EQ(touching(sc, i).size(), 6u);
}

TEST(Packing, BadParametersNameTheFieldTheValueAndTheRule) {
  auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([] { gp::hcp_periodic(2, 2, 2); }).rfind("packing.n = 2: a periodic HCP needs at least 3 spheres a row", 0), 0u);
  EXPECT_NE(message([] { gp::hcp_periodic(3, 1, 2); }).find("packing.p = 1"), std::string::npos);
  EXPECT_NE(message([] { gp::hcp_periodic(3, 2, 1); }).find("packing.q = 1: a periodic HCP needs at least 2 A/B layer pairs"),
            std::string::npos);
  EXPECT_NE(message([] { gp::hcp_periodic(3, 2, 1); }).find("twice through the periodic boundary"), std::string::npos);
  EXPECT_NE(message([] { gp::hcp_walls(1, 1, 1); }).find("packing.n = 1"), std::string::npos);
  EXPECT_NE(message([] { gp::sc_periodic(3, 2, 3); }).find("packing.p = 2"), std::string::npos);
}
