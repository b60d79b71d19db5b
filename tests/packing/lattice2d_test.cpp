// The 2D lattices (lib/packing/lattice2d.hpp): exact site geometry. Every neighbour distance is checked as an exact
// rational (LatticeFrame::norm2), so the overlap formula of the engine starts from an exact |s|^2 = l^2.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lib/packing/lattice2d.hpp"

namespace gp = grainproof::packing;

namespace {

// Neighbours of disk i at exact squared distance l^2 (q = 1), over all disks and the 9 in-plane images;
// and none closer (a lattice has no overlapping sites).
int touching(const gp::Packing& pk, std::size_t i) {
  int n = 0;
  const int span = pk.boundary == gp::BoundaryKind::periodic ? 1 : 0;
  for (std::size_t j = 0; j < pk.size(); ++j)
    for (int ix = -span; ix <= span; ++ix)
      for (int iy = -span; iy <= span; ++iy) {
        if (j == i && ix == 0 && iy == 0) continue;
        const gp::Fraction q = gp::site_distance2(pk, i, j, {ix, iy, 0});
        EXPECT_GE(q.num, q.den) << "sites closer than l";
        if (q.num == q.den) ++n;
      }
  return n;
}

}  // namespace

TEST(PackingLattice2d, Hex2dPeriodicHasSixNeighboursAtExactlyL) {
  const auto pk = gp::hex2d_periodic(4, 6);
  ASSERT_EQ(pk.size(), 24u);
  EXPECT_EQ(pk.lattice, "hex2d");
  EXPECT_EQ(pk.box_units, (gp::Int3{8, 6, 0}));
  for (std::size_t i = 0; i < pk.size(); ++i) {
    EXPECT_EQ(pk.sites[i][2], 0);
    EXPECT_EQ(touching(pk, i), 6) << "disk " << i + 1;
  }
  // row r: X = 2i + (r mod 2), Y = r; numbering row by row along x
  EXPECT_EQ(pk.sites[5], (gp::Int3{3, 1, 0}));
}

TEST(PackingLattice2d, Square2dHasFourNeighbours) {
  const auto pk = gp::square2d_periodic(3, 4);
  for (std::size_t i = 0; i < pk.size(); ++i) EXPECT_EQ(touching(pk, i), 4);
  const auto w = gp::square2d_walls(3, 4);
  EXPECT_EQ(touching(w, 0), 2);  // a corner
  EXPECT_EQ(w.walls[1].site_coordinate, 2);
  EXPECT_EQ(w.walls[3].site_coordinate, 3);
}

TEST(PackingLattice2d, Hex2dWallsTouchTheOutermostDisks) {
  const auto pk = gp::hex2d_walls(4, 3);
  EXPECT_EQ(pk.boundary, gp::BoundaryKind::walls);
  EXPECT_EQ(pk.walls[0].site_coordinate, 0);
  EXPECT_EQ(pk.walls[1].site_coordinate, 7);                     // the odd row's last disk, X = 2 (n - 1) + 1
  EXPECT_EQ(pk.walls[3].site_coordinate, 2);                     // the last row, Y = p - 1
  EXPECT_EQ(gp::hex2d_walls(4, 1).walls[1].site_coordinate, 6);  // one (even) row
}

TEST(PackingLattice2d, RefusesTooSmallOrOddPeriodicLattices) {
  EXPECT_THROW(gp::hex2d_periodic(2, 4), std::invalid_argument);
  EXPECT_THROW(gp::hex2d_periodic(3, 2), std::invalid_argument);  // p = 2: a disk would touch another one twice
  EXPECT_THROW(gp::hex2d_periodic(3, 5), std::invalid_argument);
  EXPECT_THROW(gp::square2d_periodic(2, 3), std::invalid_argument);
  EXPECT_THROW(gp::square2d_walls(0, 3), std::invalid_argument);
  try {
    gp::hex2d_periodic(3, 5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("packing.p = 5"), std::string::npos) << e.what();
  }
}
