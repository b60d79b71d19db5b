// lib/validation/observables_walls.hpp on the smallest thesis wall HCP (n = 4, p = 2, q = 2: 48 spheres):
// the engine's initial state is the "current" snapshot and the reference is built from it by moving every
// center back by a known field, so each observable has a closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "lib/validation/observables_walls.hpp"
#include "tests/fixtures/dem.hpp"

namespace gp = grainproof;

namespace {

gp::validation::Case wall_case() {
  gp::validation::Case c;
  c.path = "observables_walls_test";
  gp::validation::Check ck;
  ck.observable = "strain_layers_11 + wall_nonaffine_11 + wall_bestfit_weight_11";  // asks for the observables
  c.checks.push_back(ck);
  return c;
}

// The engine's state as a wall point set, every center moved back by E (x - center), E diagonal: the
// field from this reference to the engine is u = E (x1 - c) = s (x0 - c) with s = E/(1 - E), affine.
gp::core::PointSet<double> reference(const gp::dem::Engine<double>& e, const std::array<double, 3>& E) {
  gp::core::PointSet<double> ps;
  ps.boundary = gp::core::Boundary::walls;
  const auto lo = e.box_low(), hi = e.box_high();
  for (std::size_t k = 0; k < 3; ++k) ps.box_low[k] = lo[k], ps.box_length[k] = hi[k] - lo[k];
  for (std::size_t i = 0; i < e.size(); ++i) {
    auto x = e.wrapped_position(i);
    for (std::size_t k = 0; k < 3; ++k) x[k] -= E[k] * (x[k] - (lo[k] + hi[k]) / 2);
    ps.position.push_back(x);
  }
  ps.radius.assign(e.size(), e.radius());
  return ps;
}

}  // namespace

TEST(ObservablesWalls, AffineFieldGivesItsStrainAndNoNonAffinePart) {
  const gp::dem::Engine<double> engine(gp::testing::table15_spec(gp::packing::hcp_walls(4, 2, 2)));
  ASSERT_EQ(engine.size(), 48u);
  const std::array<double, 3> E{-3e-6, 1e-6, 2e-6};  // displacements ~1e-8 m, far below the wall overlap 1e-6 m
  const auto ref = reference(engine, E);
  std::map<std::string, double> vars;
  gp::validation::RunRecord rec;
  gp::validation::wall_observables(wall_case(), &ref, engine, vars, rec);
  const double l = engine.branch(), a = engine.radius(), delta = 1e-6;
  // the sites' span between the touching layers (eqs. 131-140): (n - 1) l, (p - 1/2) sqrt3 l, (2q - 1) sqrt(2/3) l
  const double span_sites[3] = {3 * l, 1.5 * std::sqrt(3.0) * l, 3 * std::sqrt(2.0 / 3.0) * l};
  // touching spheres, eqs. 131-140: x walls q (2p - 1) n-rows each, y- the first A row (n per A layer),
  // y+ the last A row (n - 1 per A layer), z- the whole bottom A layer (n p + (n - 1) p), z+ the top B layer
  const double touching[3] = {2 * 2 * 3, 2 * 4 + 2 * 3, (4 * 2 + 3 * 2) + (3 * 2 + 4 * 1)};
  const char* kk[3] = {"11", "22", "33"};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string s = kk[k];
    const double strain = E[k] / (1 - E[k]);
    // round-off: positions ~1e-2 m carry 2e-18 m, over displacements ~1e-8 m: 1e-9 relative
    EXPECT_NEAR(vars.at("strain_layers_" + s), strain, 1e-9 * std::abs(strain)) << s;
    EXPECT_EQ(vars.at("wall_touching_" + s), touching[k]) << s;
    // the span of the reference: the sites' span (eqs. 131-140) shrunk by the field (exact up to round-off)
    EXPECT_NEAR(vars.at("wall_span_" + s), (1 - E[k]) * span_sites[k], 1e-15) << s;
    EXPECT_NEAR(vars.at("wall_gap_" + s), 2 * (a - delta) + E[k] * span_sites[k], 1e-15) << s;
    // walls at rest: the touching layers' overlap changes are their displacements, +u at the high wall, -u at the low
    // (geometric overlaps: differences of ~1e-3 m lengths, round-off ~1e-19 m against ~1e-8 m)
    EXPECT_NEAR(vars.at("wall_overlap_change_" + s), strain * vars.at("wall_span_" + s), 1e-17) << s;
    // affine: no non-affine part beyond round-off of the positions (2e-18 m)
    EXPECT_LT(vars.at("wall_nonaffine_" + s), 1e-16) << s;
    EXPECT_LT(vars.at("wall_nonaffine_pair_" + s), 1e-16) << s;
    // the best-fit weight w_k = sum |(A^-1 x~)_k| satisfies w_k max|x~_k| >= sum x~_k (A^-1 x~)_k = 1
    double xmax = 0, xbar = 0;
    for (const auto& x : ref.position) xbar += x[k] / ref.size();
    for (const auto& x : ref.position) xmax = std::max(xmax, std::abs(x[k] - xbar));
    EXPECT_GE(vars.at("wall_bestfit_weight_" + s) * xmax, 1 - 1e-12) << s;
  }
}

TEST(ObservablesWalls, OneInteriorSphereOffTheFieldIsTheNonAffinePart) {
  const gp::dem::Engine<double> engine(gp::testing::table15_spec(gp::packing::hcp_walls(4, 2, 2)));
  auto ref = reference(engine, {0.0, 0.0, 0.0});
  // a sphere touching no wall: its reference moved by h along x makes u_x = -h there and nowhere else
  std::size_t inner = ref.size();
  for (std::size_t i = 0; i < ref.size() && inner == ref.size(); ++i) {
    bool touches = false;
    for (std::size_t k = 0; k < 3; ++k)
      touches = touches || ref.position[i][k] - ref.box_low[k] < ref.radius[i] ||
                ref.box_low[k] + ref.box_length[k] - ref.position[i][k] < ref.radius[i];
    if (!touches) inner = i;
  }
  ASSERT_LT(inner, ref.size());
  const double h = 3e-9;
  ref.position[inner][0] += h;
  std::map<std::string, double> vars;
  gp::validation::RunRecord rec;
  gp::validation::wall_observables(wall_case(), &ref, engine, vars, rec);
  EXPECT_EQ(vars.at("strain_layers_11"), 0.0);  // the touching layers did not move
  // (x + h) - x carries the rounding of x + h, an ulp of ~1e-2 m: 2e-18 m
  EXPECT_NEAR(vars.at("wall_nonaffine_11"), h, 1e-17);
  EXPECT_NEAR(vars.at("wall_nonaffine_pair_11"), h, 1e-17);  // against its unmoved neighbours
  EXPECT_EQ(vars.at("wall_nonaffine_22"), 0.0);
}

TEST(ObservablesWalls, RefusesAPeriodicScene) {
  const gp::dem::Engine<double> engine(gp::testing::table15_spec(gp::packing::hcp_periodic(3, 2, 2)));
  gp::core::PointSet<double> ref;
  ref.boundary = gp::core::Boundary::periodic;
  std::map<std::string, double> vars;
  gp::validation::RunRecord rec;
  try {
    gp::validation::wall_observables(wall_case(), &ref, engine, vars, rec);
    FAIL() << "a periodic scene must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("packing.boundary = \"walls\""), std::string::npos) << e.what();
  }
  // a case that asks for none of them computes nothing, whatever the scene
  gp::validation::Case none;
  gp::validation::wall_observables<double>(none, nullptr, engine, vars, rec);
  EXPECT_TRUE(vars.empty());
}
