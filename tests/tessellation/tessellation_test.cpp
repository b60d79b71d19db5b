// The combinatorics of lib/tessellation: periodic images kept once, completeness, insertion-order
// independence of the degenerate HCP, hull faces of open packings, and the input checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "lib/tessellation/cell_geometry.hpp"
#include "lib/tessellation/frame.hpp"
#include "lib/tessellation/tessellation.hpp"
#include "tests/fixtures/lattices.hpp"

namespace gp = grainproof;
using gp::tessellation::Cell;
using gp::tessellation::Kind;
using gp::tessellation::Node;

namespace {

// A cell as a class: its nodes translated so that the smallest has image 0 (already so), sorted.
std::vector<std::array<int, 16>> canonical_cells(const gp::tessellation::Tessellation& t, const std::vector<std::uint32_t>& relabel = {}) {
  std::vector<std::array<int, 16>> out;
  for (Cell c : t.cells) {
    if (!relabel.empty())
      for (auto& n : c) n.sphere = relabel[n.sphere];
    std::sort(c.begin(), c.end(), gp::tessellation::node_less);
    std::array<int, 16> key{};
    for (std::size_t k = 0; k < 4; ++k) {
      key[4 * k] = int(c[k].sphere);
      for (std::size_t a = 0; a < 3; ++a) key[4 * k + 1 + a] = c[k].image[a] - c[0].image[a];
    }
    out.push_back(key);
  }
  std::sort(out.begin(), out.end());
  return out;
}

template <class T>
double total_volume(const gp::core::PointSet<T>& ps, const gp::tessellation::Tessellation& t) {
  const auto f = gp::tessellation::make_frame(ps);
  double v = 0;
  for (const auto& c : t.cells) {
    const auto g = gp::tessellation::cell_geometry<double>({f.position(c[0]), f.position(c[1]), f.position(c[2]), f.position(c[3])});
    EXPECT_GT(g.volume, 0.0);
    v += g.volume;
  }
  return v;
}

gp::tessellation::Tessellation run(const gp::core::PointSet<double>& ps, Kind kind, const gp::tessellation::Options& o = {}) {
  const auto f = gp::tessellation::make_frame(ps);
  return gp::tessellation::tessellate(gp::tessellation::combinatorial_input(ps, f), kind, o);
}

}  // namespace

// The periodic HCP has 6 Delaunay cells and 7 edges per sphere (12 cells and 14 edge classes per two-sphere
// unit: theory/hcp/space_cells.hpp), and the kept cells tile the box.
TEST(Tessellation, PeriodicHcpCountsAndVolume) {
  const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2);  // 64 spheres
  for (const Kind kind : {Kind::delaunay, Kind::regular}) {
    const auto t = run(ps, kind);
    EXPECT_EQ(t.cells.size(), 6 * ps.size());
    EXPECT_EQ(gp::tessellation::edge_table(t).edges.size(), 7 * ps.size());
    EXPECT_EQ(t.hidden, 0u);
    const double V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
    // 384 cell volumes of ~1e-9 m^3 summed in double: relative round-off a few 1e-16 each.
    EXPECT_NEAR(total_volume(ps, t), V, 1e-13 * V);
  }
}

// Every edge class is shared by as many cells as the theory's periodic system says: an HCP edge lies in
// 4 (octahedron diagonal) .. 6 cells, and the cell count around all edges is 6 per cell.
TEST(Tessellation, EdgeRingsClose) {
  const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2, 1e-3);
  const auto t = run(ps, Kind::delaunay);
  const auto e = gp::tessellation::edge_table(t);
  std::size_t sum = 0;
  for (const auto n : e.cells_around) {
    EXPECT_GE(n, 3u);
    sum += n;
  }
  EXPECT_EQ(sum, 6 * t.cells.size());
  for (const auto h : e.on_hull) EXPECT_EQ(h, 0);
  // Euler characteristic of the 3-torus: V - E + F - C = 0 with F = 2C.
  EXPECT_EQ(long(ps.size()) - long(e.edges.size()) + long(t.cells.size()), 0);
}

// A box only 2 spheres wide along x needs images beyond the neighbouring box (K >= 2 on a small margin):
// still one cell per class and the box tiled.
TEST(Tessellation, TinyBoxUsesSeveralImageShells) {
  const auto ps = gp::testing::periodic_hcp<double>(2, 1, 1, 1e-3);  // 8 spheres
  const auto t = run(ps, Kind::delaunay);
  EXPECT_EQ(t.cells.size(), 6 * ps.size());
  EXPECT_GT(t.margin, ps.box_length[0]);
  const double V = ps.box_length[0] * ps.box_length[1] * ps.box_length[2];
  EXPECT_NEAR(total_volume(ps, t), V, 1e-13 * V);
}

// The perfect HCP is degenerate (co-spherical octahedra): CGAL's symbolic perturbation decides, so the
// result must not depend on the insertion order (shuffled labels, one point at a time or spatially sorted).
TEST(Tessellation, InsertionOrderIndependent) {
  for (const double perturb : {0.0, 1e-15, 1e-3}) {
    const auto ps = gp::testing::periodic_hcp<double>(4, 2, 2, perturb);
    for (const Kind kind : {Kind::delaunay, Kind::regular}) {
      const auto reference = canonical_cells(run(ps, kind));
      std::mt19937 rng(7);
      for (int trial = 0; trial < 3; ++trial) {
        gp::tessellation::Options o;
        o.order.resize(ps.size());
        std::iota(o.order.begin(), o.order.end(), 0u);
        std::shuffle(o.order.begin(), o.order.end(), rng);
        o.one_at_a_time = trial % 2 == 0;
        EXPECT_EQ(canonical_cells(run(ps, kind, o)), reference) << "perturb " << perturb << " trial " << trial;
        // Relabelled spheres (the shuffled set as the input order): the same cells after mapping back.
        gp::core::PointSet<double> shuffled = ps;
        for (std::size_t i = 0; i < ps.size(); ++i) shuffled.position[i] = ps.position[o.order[i]];
        const auto t = run(shuffled, kind);
        std::vector<std::uint32_t> back(ps.size());
        for (std::size_t i = 0; i < ps.size(); ++i) back[i] = o.order[i];
        // Canonical form depends on the labels (smallest node at image 0): compare translation classes by
        // the set of sorted (sphere, relative image) keys after re-canonicalising.
        auto classes = [](std::vector<std::array<int, 16>> v) {
          for (auto& key : v) {
            std::array<std::array<int, 4>, 4> nodes;
            for (std::size_t k = 0; k < 4; ++k) nodes[k] = {key[4 * k], key[4 * k + 1], key[4 * k + 2], key[4 * k + 3]};
            std::sort(nodes.begin(), nodes.end());
            for (std::size_t k = 0; k < 4; ++k) {
              key[4 * k] = nodes[k][0];
              for (std::size_t a = 1; a < 4; ++a) key[4 * k + a] = nodes[k][a] - nodes[0][a];
            }
          }
          std::sort(v.begin(), v.end());
          return v;
        };
        EXPECT_EQ(classes(canonical_cells(t, back)), classes(reference)) << "relabelled, perturb " << perturb;
      }
    }
  }
}

// An open packing: every finite cell, the convex-hull faces marked, the hull volume tiled.
TEST(Tessellation, OpenPackingHull) {
  gp::core::PointSet<double> ps;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        const bool corner_or_face = i == 0 || i == 4 || j == 0 || j == 4 || k == 0 || k == 4;
        // Interior points jittered; boundary points on the cube faces so that the hull is the cube [0,4]^3.
        ps.position.push_back(
            {i + (corner_or_face ? 0.0 : jitter(rng)), j + (corner_or_face ? 0.0 : jitter(rng)), k + (corner_or_face ? 0.0 : jitter(rng))});
        ps.radius.push_back(0.5);
      }
  const auto t = run(ps, Kind::delaunay);
  EXPECT_NEAR(total_volume(ps, t), 64.0, 1e-12 * 64);  // hull = cube of side 4; round-off only
  std::size_t hull = 0;
  for (const auto h : t.hull_faces) hull += std::size_t(__builtin_popcount(h));
  // The cube's surface 6 * 16 unit squares, each 2 triangles (co-planar points: any split, always 2).
  EXPECT_EQ(hull, 6u * 16u * 2u);
}

TEST(Tessellation, BadInputNamed) {
  gp::tessellation::Input in;
  in.position = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  in.radius = {1, 1, 1};
  EXPECT_THROW(gp::tessellation::tessellate(in, Kind::delaunay), std::invalid_argument);
  in.position.push_back({0.5, 0.5, 0});  // 4 coplanar points
  in.radius.push_back(1);
  try {
    gp::tessellation::tessellate(in, Kind::delaunay);
    ADD_FAILURE() << "coplanar points accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos);
  }
  in.position.back() = {0, 0, 1};
  in.boundary = gp::core::Boundary::periodic;
  in.box_length = {0.5, 2, 2};  // x = 1 lies outside [0, 0.5]
  try {
    gp::tessellation::tessellate(in, Kind::delaunay);
    ADD_FAILURE() << "position outside the box accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outside the periodic box"), std::string::npos) << e.what();
  }
  in.boundary = gp::core::Boundary::open;
  gp::tessellation::Options o;
  o.order = {0, 1, 1, 2};
  EXPECT_THROW(gp::tessellation::tessellate(in, Kind::delaunay, o), std::invalid_argument);
  in.radius.pop_back();
  EXPECT_THROW(gp::tessellation::tessellate(in, Kind::regular), std::invalid_argument);
}
