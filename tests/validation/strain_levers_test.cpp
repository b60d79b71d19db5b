// The Table 23 centre-selection predictions of lib/validation/observables_strain.hpp on the periodic HCP of
// P_1000 (n = 10, p = 5, q = 5), with the thesis' 48 centre spheres: a displacement u = E x + s [p in B]
// (affine plus a B-sublattice shift, the exact field of a periodic HCP under load) gives
//   Bagi    e_kk = E_kk + (s_k / l) bagi_lever_kk                               (eq. 21)
//   Satake  e_kk = E_kk satake_count_identity_kk + (s_k / l) satake_count_lever_kk  (eq. 56, by counting)
//   best-fit e_kk = E_kk + (s_k / l) bestfit_lever_kk                           (eqs. 30-33)
// to round-off, and a displacement planted wrong on one centre sphere breaks each by far more than the
// cases' tolerance (verify/cases/table23_P_*.toml). The rationals 247/244 and 184/183 are the counting
// identity of the 48-sphere selection along x and z (183 contacts: sum n_x^2 = 247/4, 92 out of plane), derived
// independently by tests/oracle/centre_selection_oracle.py.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "lib/dem/engine.hpp"
#include "lib/validation/observables_strain.hpp"
#include "lib/validation/state_points.hpp"
#include "tests/fixtures/dem.hpp"

namespace gp = grainproof;

namespace {

gp::validation::Case levers_case() {
  gp::validation::Case c;
  c.path = "strain_levers_test";
  gp::validation::Check ck;
  ck.observable = "strain_bagi_11 + strain_satake_11 + strain_bestfit_11 + bagi_lever_11 + satake_lever_11 + satake_count_lever_11";
  c.checks.push_back(ck);
  return c;
}

struct Field {
  std::array<double, 3> E;  // diagonal strain
  std::array<double, 3> s;  // shift of the B sublattice (m)
};

// cur = ref + E x + s [p in B] (+ `plant` on sphere `planted`), positions wrapped by the engine's convention
gp::core::PointSet<double> displaced(const gp::core::PointSet<double>& ref, const std::vector<char>& b, const Field& f,
                                     std::size_t planted = SIZE_MAX, double plant = 0) {
  auto cur = ref;
  for (std::size_t p = 0; p < ref.size(); ++p)
    for (std::size_t k = 0; k < 3; ++k) {
      cur.position[p][k] += f.E[k] * (ref.position[p][k] - ref.box_low[k]) + (b[p] ? f.s[k] : 0.0);
      if (p == planted && k == 1) cur.position[p][k] += plant;
    }
  for (std::size_t k = 0; k < 3; ++k) cur.box_length[k] *= 1 + f.E[k];
  return cur;
}

std::map<std::string, double> observe(const gp::core::PointSet<double>& ref, const gp::core::PointSet<double>& cur, double l) {
  std::map<std::string, double> vars;
  gp::validation::RunRecord rec;
  gp::core::Selection sel;
  sel.kind = gp::core::Selection::Kind::center;
  sel.center_count = 48;
  const auto w = gp::validation::strain_wants(levers_case());
  gp::validation::strain_observables(w, ref, cur, sel, "_center", l, vars, rec);
  return vars;
}

class StrainLevers : public ::testing::Test {
 protected:
  void SetUp() override {
    engine_ = std::make_unique<gp::dem::Engine<double>>(gp::testing::table15_spec(gp::packing::hcp_periodic(10, 5, 5)));
    ref_ = gp::validation::points_of(*engine_);
    l_ = engine_->branch();
    b_ = gp::validation::b_sublattice(ref_, l_);
  }
  std::unique_ptr<gp::dem::Engine<double>> engine_;
  gp::core::PointSet<double> ref_;
  double l_ = 0;
  std::vector<char> b_;
};

TEST_F(StrainLevers, CountIdentityIsTheTessellationsAndRational) {
  const Field f{{-5e-4, 0, 0}, {0, 0, 0}};
  const auto v = observe(ref_, displaced(ref_, b_, f), l_);
  const char* kk[3] = {"11", "22", "33"};
  for (const char* k : kk) {
    EXPECT_NEAR(v.at(std::string("satake_identity_") + k + "_center"), v.at(std::string("satake_count_identity_") + k + "_center"), 1e-13)
        << k;
    EXPECT_NEAR(v.at(std::string("satake_lever_") + k + "_center"), v.at(std::string("satake_count_lever_") + k + "_center"), 1e-13) << k;
  }
  EXPECT_NEAR(v.at("satake_count_identity_11_center"), 247.0 / 244.0, 1e-15);
  EXPECT_NEAR(v.at("satake_count_identity_22_center"), 719.0 / 732.0, 1e-15);
  EXPECT_NEAR(v.at("satake_count_identity_33_center"), 184.0 / 183.0, 1e-15);
  // the levers, exact in tests/oracle/centre_selection_oracle.py: -3/122, 5 sqrt3/366, -14 sqrt6/183
  EXPECT_NEAR(v.at("satake_count_lever_11_center"), -3.0 / 122.0, 1e-15);
  EXPECT_NEAR(v.at("satake_count_lever_22_center"), 5 * std::sqrt(3.0) / 366.0, 1e-15);
  EXPECT_NEAR(v.at("satake_count_lever_33_center"), -14 * std::sqrt(6.0) / 183.0, 1e-15);
  // the trace: sum_k n_k^2 = 1 per contact, so the three identities add up to 3 exactly
  EXPECT_NEAR(v.at("satake_count_identity_11_center") + v.at("satake_count_identity_22_center") + v.at("satake_count_identity_33_center"),
              3.0, 1e-14);
}

TEST_F(StrainLevers, AffinePlusShiftGivesThePredictions) {
  // a compression along y with a shift along y of the relaxed size, (sqrt3/6) l eps
  const double eps = -5e-4;
  const Field f{{0, eps, 0}, {0, std::sqrt(3.0) / 6 * l_ * eps, 0}};
  const auto v = observe(ref_, displaced(ref_, b_, f), l_);
  const double sy = f.s[1] / l_;
  EXPECT_NEAR(v.at("strain_bagi_22_center"), eps + sy * v.at("bagi_lever_22_center"), 1e-12 * std::abs(eps));
  EXPECT_NEAR(v.at("strain_bestfit_22_center"), eps + sy * v.at("bestfit_lever_22_center"), 1e-12 * std::abs(eps));
  EXPECT_NEAR(v.at("strain_satake_22_center"), eps * v.at("satake_count_identity_22_center") + sy * v.at("satake_count_lever_22_center"),
              1e-12 * std::abs(eps));
  // the selection sees the shift in Satake's and the best fit's strain, not in Bagi's (its lever vanishes on
  // these 48 spheres: the boundary B spheres of the cells come in y-mirrored pairs)
  EXPECT_GT(std::abs(v.at("satake_count_lever_22_center")), 1e-3);
  EXPECT_GT(std::abs(v.at("bestfit_lever_22_center")), 1e-3);
  EXPECT_LT(std::abs(v.at("bagi_lever_22_center")), 1e-12);
}

TEST_F(StrainLevers, APlantedDisplacementBreaksEachPrediction) {
  // one boundary sphere of the selection moved by 1e-2 of the strain's displacement over a branch: each strain
  // moves by ~1e-4 relative (> 1e-5 asserted), 10^5 times the cases' tolerance 1e-10
  const double eps = -5e-4;
  const Field f{{eps, 0, 0}, {0, -std::sqrt(3.0) / 6 * l_ * eps, 0}};
  std::vector<char> in = gp::analysis::select(ref_, [] {
    gp::core::Selection s;
    s.kind = gp::core::Selection::Kind::center;
    s.center_count = 48;
    return s;
  }());
  // a sphere on the selection's boundary (the farthest selected from the box centre): an interior sphere's
  // displacement drops out of eqs. 21 and 56 (its cells close around it), a boundary sphere's does not
  std::size_t planted = 0;
  double far = -1;
  for (std::size_t p = 0; p < ref_.size(); ++p) {
    if (!in[p]) continue;
    gp::math::Vec3<double> d = ref_.position[p];
    for (std::size_t k = 0; k < 3; ++k) d[k] -= ref_.box_low[k] + ref_.box_length[k] / 2;
    d = gp::core::minimum_image(ref_, d);
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (r > far) far = r, planted = p;
  }
  const Field g{{0, eps, 0}, {0, 0, 0}};
  const auto good = observe(ref_, displaced(ref_, b_, g), l_);
  const auto bad = observe(ref_, displaced(ref_, b_, g, planted, 1e-2 * std::abs(eps) * l_), l_);
  for (const char* d : {"bagi", "satake", "bestfit"}) {
    const std::string k = std::string("strain_") + d + "_22_center";
    EXPECT_GT(std::abs(bad.at(k) / eps - good.at(k) / eps), 1e-5) << k;
  }
  // and the field along x with its shift along y: nothing along x (S_11 = 0), to round-off
  const auto vx = observe(ref_, displaced(ref_, b_, f), l_);
  EXPECT_NEAR(vx.at("strain_bagi_11_center") / eps - 1, 0, 1e-11);
  EXPECT_NEAR(vx.at("strain_bestfit_11_center") / eps - 1, 0, 1e-11);
  EXPECT_NEAR(vx.at("strain_satake_11_center") / eps - vx.at("satake_count_identity_11_center"), 0, 1e-11);
}

TEST_F(StrainLevers, CountRefusesAWallPackingAndABrokenLattice) {
  auto walls = ref_;
  walls.boundary = gp::core::Boundary::walls;
  std::vector<char> all(ref_.size(), 1);
  EXPECT_THROW(gp::validation::satake_count(walls, all, b_, l_), std::invalid_argument);
  auto moved = ref_;
  moved.position[5][0] += 1e-3 * l_;
  try {
    gp::validation::satake_count(moved, all, b_, l_);
    FAIL() << "a sphere 1e-3 l off its site must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not a perfect HCP"), std::string::npos) << e.what();
  }
}

}  // namespace
