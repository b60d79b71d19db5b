// The one periodic-image convention of lib/core/point_set.hpp: nearest images counted in the scalar type (exact
// for any number of box lengths), positions wrapped into [low, low + L) and left as they are inside, and the
// displacement between two snapshots whose box is scaled.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/point_set.hpp"

namespace {

namespace core = grainproof::core;
using V3 = grainproof::math::Vec3<double>;

core::PointSet<double> periodic_box(V3 low, V3 length) {
  core::PointSet<double> ps;
  ps.boundary = core::Boundary::periodic;
  ps.box_low = low;
  ps.box_length = length;
  return ps;
}

}  // namespace

TEST(PeriodicImages, ImageCountIsTheNearestIntegerWithTiesTowardZero) {
  EXPECT_EQ(core::image_count(0.49), 0.0);
  EXPECT_EQ(core::image_count(0.5), 0.0);
  EXPECT_EQ(core::image_count(0.51), 1.0);
  EXPECT_EQ(core::image_count(-0.5), 0.0);
  EXPECT_EQ(core::image_count(-0.51), -1.0);
  EXPECT_EQ(core::image_count(1.5), 1.0);
  EXPECT_EQ(core::image_count(-7.25), -7.0);
  // far beyond any integer type: still the nearest integer, in double
  EXPECT_EQ(core::image_count(1e300), 1e300);
  EXPECT_EQ(core::image_count(-0x1p60 - 2048.0), -0x1p60 - 2048.0);
}

TEST(PeriodicImages, WrappedCoordinatesAreExactForAnyNumberOfBoxLengths) {
  const double low = -2.5, L = 12.0;
  for (double x0 : {-2.5, -2.5 + 0x1p-20, 0.0, 3.140625, 9.5 - 0x1p-18}) {
    EXPECT_EQ(core::wrapped_coordinate(x0, low, L), x0) << "inside: as is";
    for (double k : {1.0, -1.0, 7.0, -7.0, 1e6, -1e6, 0x1p26, -0x1p26}) {
      const double x = x0 + k * L;  // exact: dyadic x0 with few bits, L = 12
      ASSERT_EQ(x - k * L, x0);
      EXPECT_EQ(core::wrapped_coordinate(x, low, L), x0) << "x0 = " << x0 << ", k = " << k;
    }
  }
  // the upper face belongs to the next box; just below the lower face wraps to just below the upper one
  EXPECT_EQ(core::wrapped_coordinate(9.5, low, L), -2.5);
  const double w = core::wrapped_coordinate(-2.5 - 0x1p-40, low, L);
  EXPECT_LT(w, 9.5);
  EXPECT_GE(w, -2.5);
}

TEST(PeriodicImages, MinimumImageOfFarDifferences) {
  const auto ps = periodic_box({0, 0, 0}, {12, 10, 8});
  const V3 d = core::minimum_image(ps, V3{1e6 * 12 + 0.75, -7 * 10 - 4.5, 3 * 8 + 4.0});
  EXPECT_EQ(d[0], 0.75);
  EXPECT_EQ(d[1], -4.5);
  EXPECT_EQ(d[2], 4.0) << "a tie (half a box) stays";
  for (double s = -20; s <= 20; s += 0.37) {
    const V3 m = core::minimum_image(ps, V3{s, s, s});
    EXPECT_LE(std::abs(m[0]), 6.0);
    EXPECT_LE(std::abs(m[1]), 5.0);
    EXPECT_LE(std::abs(m[2]), 4.0);
  }
  core::PointSet<double> walls = ps;
  walls.boundary = core::Boundary::walls;
  EXPECT_EQ(core::minimum_image(walls, V3{100, 0, 0})[0], 100.0) << "no images between walls";
}

TEST(PeriodicImages, DisplacementTakesTheNearestImageInTheScaledBox) {
  auto ref = periodic_box({0, 0, 0}, {8, 8, 8});
  auto cur = periodic_box({0, 0, 0}, {8.0625, 7.9375, 8});  // stretched and compressed by 1/128
  ref.position = {{7.75, 0.25, 4.0}};
  cur.position = {{0.125, 7.75, 4.5 + 3 * 8}};  // across the +x and -y faces, and stored 3 periods away in z
  ref.radius = cur.radius = {0.5};
  const V3 u = core::displacement(ref, cur, 0);
  EXPECT_EQ(u[0], 0.125 + 8.0625 - 7.75);
  EXPECT_EQ(u[1], 7.75 - 7.9375 - 0.25);
  EXPECT_EQ(u[2], 0.5);
  // and with the reference stored 1e6 periods away: the same
  ref.position[0][0] += 1e6 * 8;
  EXPECT_EQ(core::displacement(ref, cur, 0)[0], u[0]);
}
