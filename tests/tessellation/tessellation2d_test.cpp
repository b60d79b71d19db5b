// The 2D tessellations (lib/tessellation/tessellation2d.hpp): Delaunay and regular triangulations of disk
// centers, open and periodic (through images), and their edge tables.
#include "lib/tessellation/tessellation2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

#include "lib/analysis/planar.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/triangle_geometry.hpp"
#include "tests/fixtures/disks2d.hpp"

namespace grainproof::tessellation {
namespace {

using testing2d::disordered_disks;

Input2d input_of(const core::PointSet<double>& ps) {
  Input2d in;
  in.boundary = ps.boundary;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    in.position.push_back({ps.position[i][0] - ps.box_low[0], ps.position[i][1] - ps.box_low[1]});
    in.radius.push_back(ps.radius[i]);
  }
  in.box_length = {ps.box_length[0], ps.box_length[1]};
  return in;
}

// Sum of the (exact-position) triangle areas, with the images placed as the frame does.
double area_sum(const Tessellation2d& t, const core::PointSet<double>& ps, double* smallest = nullptr) {
  const auto P = analysis::planar(ps, 64.0);
  const auto f = make_frame(P);
  double s = 0, lo = std::numeric_limits<double>::infinity();
  for (const auto& tri : t.triangles) {
    const auto g = triangle_geometry<double>({f.position(tri[0]), f.position(tri[1]), f.position(tri[2])});
    s += g.area;
    lo = std::min(lo, g.area);
  }
  if (smallest) *smallest = lo;
  return s;
}

// The periodic Delaunay (and regular) triangulation of a disordered polydisperse set tiles the box: the
// triangle areas add up to Lx Ly. Round-off: each area is (e1 x e2)/2 of O(1) edges, exact to a few eps of
// |e|^2 ~ 4; 2N = 800 of them summed: below 1e-12 of the box area 8e2 by far (measured ~1e-15 relative).
TEST(Tessellation2d, PeriodicDelaunayCoversTheBox) {
  const auto ps = disordered_disks(20, 20, core::Boundary::periodic, 7);
  for (const Kind kind : {Kind::delaunay, Kind::regular}) {
    const auto t = tessellate2d(input_of(ps), kind);
    double smallest = 0;
    const double A = ps.box_length[0] * ps.box_length[1];
    EXPECT_NEAR(area_sum(t, ps, &smallest), A, 1e-12 * A);
    EXPECT_GT(smallest, 0.0);  // every triangle counter-clockwise
    // Euler on the torus: V - E + F = 0 and 3F = 2E, so F = 2V, V the disks that are vertices.
    if (kind == Kind::delaunay) {
      EXPECT_EQ(t.hidden, 0u);
    }
    const std::size_t V = ps.size() - t.hidden;
    EXPECT_EQ(t.triangles.size(), 2 * V);
    const auto et = edge_table2d(t);
    EXPECT_EQ(et.edges.size(), 3 * V);
    for (const auto n : et.triangles_around) EXPECT_EQ(n, 2);  // a closed surface: every edge in 2 triangles
  }
}

// Open: the triangles tile the convex hull of the centers (its area by the shoelace formula of the
// monotone-chain hull, an independent computation), every hull edge lies in one triangle.
TEST(Tessellation2d, OpenDelaunayTilesTheHull) {
  const auto ps = disordered_disks(12, 9, core::Boundary::open, 11);
  std::vector<std::pair<double, double>> p;
  for (const auto& x : ps.position) p.push_back({x[0], x[1]});
  std::sort(p.begin(), p.end());
  std::vector<std::pair<double, double>> h(2 * p.size());
  std::size_t k = 0;
  auto turn = [](auto o, auto a, auto b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  double hull = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto& a = h[i];
    const auto& b = h[(i + 1) % h.size()];
    hull += (a.first * b.second - b.first * a.second) / 2;
  }
  for (const Kind kind : {Kind::delaunay, Kind::regular}) {
    const auto t = tessellate2d(input_of(ps), kind);
    EXPECT_NEAR(area_sum(t, ps), hull, 1e-12 * hull);
    const auto et = edge_table2d(t);
    std::size_t boundary = 0;
    for (const auto n : et.triangles_around) boundary += n == 1;
    EXPECT_EQ(boundary, h.size());  // the hull's edges (no three hull points on a line here)
    // Euler in the plane: F = 2V - 2 - h, V the points that are vertices (a hull point is never hidden).
    EXPECT_EQ(t.triangles.size(), 2 * (ps.size() - t.hidden) - 2 - h.size());
  }
}

// A periodic set far from the box origin and a shifted box give the same combinatorics up to the
// translation (the dyadic grid and the images): the triangles of the lattice as sets of (sphere, image)
// differences are the same; here simply: the same triangle count and areas for the perfect hex2d lattice,
// whose Delaunay triangles are all equilateral (no co-circular degeneracy).
TEST(Tessellation2d, Hex2dLatticeIsEquilateral) {
  const auto ps = testing2d::hex2d(8, 6, 0.5, 1e-3);
  const auto t = tessellate2d(input_of(ps), Kind::delaunay);
  EXPECT_EQ(t.triangles.size(), 2 * ps.size());
  const double l = 1 - 1e-3;
  const double A = std::sqrt(3.0) / 4 * l * l;
  const auto P = analysis::planar(ps, 64.0);
  const auto f = make_frame(P);
  for (const auto& tri : t.triangles) {
    const auto g = triangle_geometry<double>({f.position(tri[0]), f.position(tri[1]), f.position(tri[2])});
    EXPECT_NEAR(g.area, A, 1e-14);  // a few eps of l^2 ~ 1
  }
}

TEST(Tessellation2d, BadInputIsAClearError) {
  Input2d in;
  in.position = {{0, 0}, {1, 0}};
  EXPECT_THROW(tessellate2d(in, Kind::delaunay), std::invalid_argument);
  in.position = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  try {
    tessellate2d(in, Kind::delaunay);
    FAIL() << "collinear points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one line"), std::string::npos) << e.what();
  }
  in.position = {{0, 0}, {1, 0}, {0, 1}, {std::nan(""), 1}};
  EXPECT_THROW(tessellate2d(in, Kind::delaunay), std::invalid_argument);
  in.position = {{0, 0}, {1, 0}, {0, 1}, {5, 1}};
  in.boundary = core::Boundary::periodic;
  in.box_length = {2, 2};
  try {
    tessellate2d(in, Kind::delaunay);
    FAIL() << "a position outside the periodic box accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the periodic box"), std::string::npos) << e.what();
  }
  in.position = {{0, 0}, {1, 0}, {0, 1}};
  in.box_length = {2, 0};
  EXPECT_THROW(tessellate2d(in, Kind::delaunay), std::invalid_argument);
  in.boundary = core::Boundary::open;
  EXPECT_THROW(tessellate2d(in, Kind::regular), std::invalid_argument);  // no radii
}

}  // namespace
}  // namespace grainproof::tessellation
