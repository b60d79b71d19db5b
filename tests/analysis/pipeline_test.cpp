// The analysis pipeline as a library call (lib/analysis/pipeline.hpp), without the CLI: a perfect periodic HCP
// moved by a known affine field x -> (I + E) x (the periodic cell moved with it) must give E back from every
// strain definition, and the pipeline must compute only what is asked.
#include <gtest/gtest.h>

#include <algorithm>

#include "lib/analysis/pipeline.hpp"
#include "lib/analysis/scalar_ops.hpp"
#include "lib/analysis/stress.hpp"
#include "tests/fixtures/hcp.hpp"

namespace {

namespace ga = grainproof::analysis;
using grainproof::math::Mat3;

// A diagonal E (a periodic cell can only stretch along its axes: H = diag(L_cur / L_ref) - I), of the size of
// the thesis' load steps, different on each axis so a transposed or permuted result would fail.
Mat3<double> field() {
  Mat3<double> E;
  E(0, 0) = -1.0e-3;
  E(1, 1) = 2.5e-4;
  E(2, 2) = 6.0e-4;
  return E;
}

ga::AnalysisRequest affine_pair() {
  const auto hcp = ga::testing::perfect_hcp<double>(4, 4, 4);
  const Mat3<double> E = field();
  ga::AnalysisRequest q;
  q.reference.points = hcp.ps;
  q.current.points = hcp.ps;
  auto& C = q.current.points;
  for (auto& x : C.position) x += E * x;
  for (std::size_t k = 0; k < 3; ++k) {
    C.box_low[k] += E(k, k) * C.box_low[k];
    C.box_length[k] += E(k, k) * C.box_length[k];
  }
  return q;
}

double rel_err(const Mat3<double>& got, const Mat3<double>& want) { return ga::frobenius(got - want) / ga::frobenius(want); }

}  // namespace

// Round-off: each definition sums O(10^3) products of positions ~1e-2 and displacements ~1e-5, with normal
// matrices of condition ~10 (best-fit, Cambou) or exact cancellations of complementary area vectors (Bagi,
// Satake): the error is a few hundred eps at most; 1e-12 relative leaves a margin of ~10 and still fails on
// any wrong term (a missing edge or cell changes the result by ~1e-3 relative).
TEST(Pipeline, AffineFieldGivesItsStrainFromEveryDefinition) {
  auto q = affine_pair();
  q.strains = ga::strain_definitions();
  const auto r = ga::run_analysis(q);
  ASSERT_EQ(r.strains.size(), ga::strain_definitions().size());
  const Mat3<double> E = field();
  for (std::size_t d = 0; d < r.strains.size(); ++d) {
    const auto& s = r.strains[d];
    EXPECT_EQ(s.name, ga::strain_definitions()[d]) << "computed in the order of strain_definitions()";
    EXPECT_LT(rel_err(s.gradient, E), 1e-12) << s.name;
    EXPECT_LT(rel_err(s.symmetric, E), 1e-12) << s.name;
    EXPECT_GT(s.n_used, 0u) << s.name;
  }
  // The tessellation definitions have a volume of their own: the periodic box's.
  const auto& R = q.reference.points;
  const double V = R.box_length[0] * R.box_length[1] * R.box_length[2];
  for (const auto& s : r.strains)
    if (s.name == "bagi" || s.name == "satake") {
      ASSERT_TRUE(s.volume.has_value()) << s.name;
      EXPECT_NEAR(*s.volume, V, 1e-12 * V) << s.name;
    }
  ASSERT_TRUE(r.rotations.has_value());
  EXPECT_FALSE(r.rotations->present);  // no orientations given: Liao = Cambou
  EXPECT_FALSE(r.stress || r.emt || r.contacts || r.volume_fraction || r.moving_average || r.particles);
}

TEST(Pipeline, ComputesOnlyWhatIsAsked) {
  auto q = affine_pair();
  q.strains = {"bestfit"};
  std::vector<std::string> seen;
  q.on_stage = [&seen](const std::string& s) { seen.push_back(s); };
  const auto r = ga::run_analysis(q);
  EXPECT_EQ(r.stages, (std::vector<std::string>{"displacements", "bestfit"}));
  EXPECT_EQ(seen, r.stages);
  EXPECT_EQ(r.bagi, nullptr);
  EXPECT_EQ(r.satake, nullptr);
  EXPECT_FALSE(r.rotations.has_value());
  ASSERT_EQ(r.strains.size(), 1u);
  EXPECT_LT(rel_err(r.strains[0].gradient, field()), 1e-12);
}

// The current snapshot's quantities are the ones the analysis functions give when called directly: the
// pipeline adds no arithmetic of its own (bitwise equality). Current = reference, the perfect HCP with every
// contact at overlap delta (the affine field above opens some contacts: its stretch along z, 6e-4 l ~ 1.3e-6,
// exceeds delta = 1e-6).
TEST(Pipeline, StressAndEmtAreTheDirectCalls) {
  auto q = affine_pair();
  q.current = q.reference;
  const auto hcp = ga::testing::perfect_hcp<double>(4, 4, 4);
  q.stress = true;
  q.emt = ga::EmtConvention::canonical;
  q.contacts = true;
  q.sphere = 1;
  q.stiffness = hcp.k;
  const auto r = ga::run_analysis(q);
  const auto& C = q.current.points;
  const auto net = ga::find_contacts(C, hcp.k);
  const double Vc = C.box_length[0] * C.box_length[1] * C.box_length[2];
  ASSERT_TRUE(r.stress && r.emt && r.contacts && r.current_volume);
  EXPECT_EQ(*r.current_volume, *ga::selection_volume(C, grainproof::core::Selection{}));
  EXPECT_TRUE(*r.stress == ga::stress(net, *r.current_volume));
  EXPECT_TRUE(r.emt->emt.C == ga::emt_static(net, *r.current_volume, ga::EmtConvention::canonical).C);
  EXPECT_NEAR(*r.current_volume, Vc, 1e-12 * Vc);
  EXPECT_EQ(r.contacts->count, 6 * C.size());  // perfect HCP: 12 contacts a sphere, each counted once
  EXPECT_EQ(r.contacts->check.spheres_with_12, C.size());
  ASSERT_TRUE(r.contacts->listing.has_value());
  EXPECT_EQ(r.contacts->listing->size(), 12u);
}

TEST(Pipeline, RejectsAnEmptyOrInconsistentRequest) {
  auto q = affine_pair();
  EXPECT_THROW(ga::run_analysis(q), std::invalid_argument);  // nothing asked
  q.stress = true;                                           // eq. (11) needs the stiffness
  EXPECT_THROW(ga::run_analysis(q), std::invalid_argument);
  q.stress = false;
  q.strains = {"bagy"};
  EXPECT_THROW(ga::run_analysis(q), std::invalid_argument);
  q.strains = {"bestfit"};
  q.current.points.position.pop_back();
  q.current.points.radius.pop_back();
  EXPECT_THROW(ga::run_analysis(q), std::invalid_argument);  // not the same spheres
}
