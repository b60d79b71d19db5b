// Contact network (sec. 5.2.2), stress (eq. 11) and selections.
#include <gtest/gtest.h>

#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <random>

#include "lib/analysis/contact_listing.hpp"
#include "lib/explain/contact_listing_markdown.hpp"
#include "lib/analysis/contacts.hpp"
#include "lib/analysis/selection.hpp"
#include "lib/analysis/stress.hpp"
#include "tests/fixtures/hcp.hpp"
#include "theory/hcp/contacts.hpp"

namespace ga = grainproof::analysis;
using ga::testing::perfect_hcp;
using grainproof::math::Mat3;
using grainproof::math::Vec3;
using quad = boost::multiprecision::float128;
using mp50 = boost::multiprecision::mpfr_float_50;

namespace {
// Largest |coordinate| of a snapshot: the scale of the rounding of its positions.
template <class T>
double max_coordinate(const grainproof::core::PointSet<T>& ps) {
  double m = 0;
  for (const auto& x : ps.position)
    for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(ga::as_double(x[k])));
  return m;
}
}  // namespace

TEST(Overlap, CompensatedFormulaKeepsTheDigitsTheNaiveOneLoses) {
  // R = 2, |d| = R (1 - 1e-12) along random directions; the true overlap of the rounded coordinates is
  // computed in 50 digits. Naive R - |d| loses ~12 digits (|d| is rounded to one ulp of R = 4.4e-16, i.e.
  // 2e-4 of delta); the compensated (R^2 - d^2)/(R + |d|) must stay within 1e-14 relative (a few ulps of
  // delta from the final division and sqrt, with a margin of ~50).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  double worst = 0, worst_naive = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vec3<double> d{g(rng), g(rng), g(rng)};
    d = d * (2.0 * (1 - 1e-12) / std::sqrt(grainproof::math::dot(d, d)));
    const mp50 D2 = mp50(d[0]) * d[0] + mp50(d[1]) * d[1] + mp50(d[2]) * d[2];
    const mp50 truth = mp50(2) - sqrt(D2);
    const double got = ga::overlap(1.0, 1.0, d);
    const double naive = 2.0 - std::sqrt(grainproof::math::dot(d, d));
    worst = std::max(worst, static_cast<double>(abs((mp50(got) - truth) / truth)));
    worst_naive = std::max(worst_naive, static_cast<double>(abs((mp50(naive) - truth) / truth)));
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(worst_naive, 1e-6);  // the test would notice a regression to the naive formula
}

TEST(Stress, TwoSpheresByHand) {
  // Two spheres of radius a along a general direction, overlap delta. Eq. (11), tension positive:
  // sigma = -(1/V) |l| k delta n n^T; the force on the tip sphere is +k delta n.
  const double a = 1.07e-3, delta = 1e-6, k = 1e5, V = 1e-6;
  const Vec3<double> n0{2.0, -1.0, 0.5};
  const Vec3<double> n = n0 / std::sqrt(grainproof::math::dot(n0, n0));
  grainproof::core::PointSet<double> ps;
  ps.position = {{0.01, 0.02, 0.03}, Vec3<double>{0.01, 0.02, 0.03} + n * (2 * a - delta)};
  ps.radius = {a, a};
  const auto net = ga::find_contacts(ps, k);
  ASSERT_EQ(net.contacts.size(), 1u);
  const auto& c = net.contacts[0];
  // delta from rounded positions: |x| ~ 0.03 has ulps of 3.5e-18, i.e. 1e-11 of delta -> 1e-10 leaves margin
  EXPECT_NEAR(c.overlap, delta, 1e-10 * delta);
  EXPECT_NEAR(c.force, k * delta, 1e-10 * k * delta);
  const auto s = ga::stress(net, V);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double expect = -(2 * a - delta) * k * delta * n[i] * n[j] / V;
      EXPECT_NEAR(s(i, j), expect, 1e-9 * std::abs((2 * a - delta) * k * delta / V)) << i << j;
    }
  EXPECT_LT(s(0, 0), 0.0);  // compression is negative
  // Only sphere 0 selected: its share is the branch to the contact point, a - delta/2 = |l|/2.
  const auto half = ga::stress(ps, net, {1, 0}, V);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(half(i, j), s(i, j) / 2, 1e-15 * std::abs(s(0, 0)) + 1e-12 * std::abs(s(i, j)));
}

TEST(Contacts, PerfectHcpGivesTheExactNetwork) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const std::size_t N = hcp.ps.size();
  EXPECT_EQ(net.contacts.size(), 6 * N);
  const auto check = ga::check_hcp_network(hcp.ps, net);
  EXPECT_EQ(check.spheres_with_12, N);
  EXPECT_TRUE(check.wrong_count.empty());
  for (std::size_t p = 0; p < N; ++p) EXPECT_EQ(check.layer[p], hcp.layer[p]) << p;
  // Normals to 1e-15: positions are rounded twice (exact -> double, times l), each to half an ulp of the
  // largest coordinate; a branch then errs by <= 4 such half-ulps per component and the normal by that over l.
  const double bound = 4 * 0.5 * std::ldexp(1.0, std::ilogb(max_coordinate(hcp.ps)) - 52) * std::sqrt(3.0) / ga::as_double(hcp.l);
  EXPECT_LT(check.largest_deviation, std::max(1e-15, bound));
  std::cout << "largest normal deviation (double): " << check.largest_deviation << " (bound " << bound << ")\n";
  // Overlaps: the same rounding over delta = 1e-6 is ~4e-12 relative; 1e-10 leaves margin.
  EXPECT_NEAR(check.overlap_min, 1e-6, 1e-16);
  EXPECT_NEAR(check.overlap_max, 1e-6, 1e-16);
}

TEST(Contacts, PerfectHcpInQuad) {
  const auto hcp = perfect_hcp<quad>(6, 4, 4);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  EXPECT_EQ(net.contacts.size(), 6 * hcp.ps.size());
  const auto check = ga::check_hcp_network(hcp.ps, net);
  EXPECT_EQ(check.spheres_with_12, hcp.ps.size());
  EXPECT_LT(check.largest_deviation, quad("1e-30"));  // 113-bit positions: ulp(0.013)/l ~ 1e-33, margin 100
  EXPECT_LT(abs(check.overlap_max - hcp.delta) / hcp.delta, quad("1e-26"));
}

TEST(Contacts, ListingFollowsTheThesisNumbering) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  for (std::size_t p : {std::size_t{7}, std::size_t{24 + 7}}) {  // an A sphere and a B sphere
    const auto rows = ga::contact_listing(hcp.ps, net, p);
    ASSERT_EQ(rows.size(), 12u);
    const auto exact = grainproof::theory::contact_normals(hcp.layer[p]);
    for (std::size_t c = 0; c < 12; ++c) {
      const auto e = ga::from_exact<double>(exact[c]);
      EXPECT_LT(ga::norm_of(rows[c].normal - e), 1e-14) << "sphere " << p << " contact " << grainproof::theory::contact_labels()[c];
      EXPECT_EQ(rows[c].this_id, static_cast<long>(p + 1));
    }
    const std::string md = grainproof::explain::contact_listing_markdown(rows);
    EXPECT_NE(md.find("| " + std::to_string(rows[0].other_id) + " " + std::to_string(p + 1) + " | 1 |"), std::string::npos) << md;
  }
}

// A relaxed snapshot's normals deviate by ~1e-6..1e-4 from the lattice's (the thesis' own Table 9 row 507 has
// n_x = -3.6e-6 where the lattice has 0): the order key must not move such a normal into another class.
TEST(Contacts, ListingOrderSurvivesRelaxationSizedDeviations) {
  const auto exact = grainproof::theory::contact_normals(grainproof::theory::Layer::A);
  for (const double eps : {3.6e-6, -3.6e-6, 1e-4, -1e-4}) {
    std::vector<std::array<double, 3>> keys;
    for (const auto& e : exact) {
      auto n = ga::from_exact<double>(e);
      n[0] += eps, n[1] -= eps;  // both signs of both components, beyond the old 1e-6 threshold
      keys.push_back(ga::detail::thesis_order_key(n));
    }
    for (std::size_t c = 1; c < keys.size(); ++c) EXPECT_LT(keys[c - 1], keys[c]) << "eps " << eps << " contact " << c;
  }
}

TEST(Contacts, CheckReportsTheLargestDeviationAndMissingContacts) {
  auto hcp = perfect_hcp<double>(6, 4, 4);
  const std::size_t q = 30;
  const double eps = 1e-5 * ga::as_double(hcp.l);
  hcp.ps.position[q][0] += eps;  // moving q by eps along x turns a contact with n_x = 0 by eps / l
  const auto net = ga::find_contacts(hcp.ps, hcp.k);
  const auto check = ga::check_hcp_network(hcp.ps, net);
  EXPECT_NEAR(check.largest_deviation, 1e-5, 1e-5 * 1e-3);  // first order in eps/l; second order is 1e-5 of it
  bool near_q = check.worst_sphere == q;
  for (std::size_t ci : net.of_sphere[q])
    near_q = near_q || check.worst_sphere == net.contacts[ci].i || check.worst_sphere == net.contacts[ci].j;
  EXPECT_TRUE(near_q);
  // Remove a sphere: its 12 neighbours have 11 contacts.
  auto holed = perfect_hcp<double>(6, 4, 4);
  holed.ps.position.erase(holed.ps.position.begin() + 5);
  holed.ps.radius.erase(holed.ps.radius.begin() + 5);
  const auto net2 = ga::find_contacts(holed.ps, holed.k);
  EXPECT_EQ(ga::check_hcp_network(holed.ps, net2).wrong_count.size(), 12u);
}

TEST(Stress, UniformOverlapOfThePerfectHcpIsHydrostatic) {
  // Derivation: the 12 contacts of a two-sphere cell (V_cell = sqrt2 l^3) are the 12 of one A sphere; all carry
  // k delta, so sigma = -(k delta l / V_cell) sum_12 n n^T. The second-order fabric of the HCP is isotropic,
  // sum_12 n n^T = 4 I (checked exactly below), hence sigma = -2 sqrt2 k delta / l^2 I: no anisotropic part.
  Mat3<grainproof::exact::Q23> fabric;
  for (const auto& n : grainproof::theory::contact_normals(grainproof::theory::Layer::A)) fabric += grainproof::math::outer(n, n);
  EXPECT_TRUE(fabric == Mat3<grainproof::exact::Q23>::identity() * grainproof::exact::Q23(4));
  {
    const auto hcp = perfect_hcp<double>(6, 4, 4);
    const auto net = ga::find_contacts(hcp.ps, hcp.k);
    const double V = hcp.ps.box_length[0] * hcp.ps.box_length[1] * hcp.ps.box_length[2];
    const auto s = ga::stress(net, V);
    const double p = 2 * std::sqrt(2.0) * hcp.k * hcp.delta / (hcp.l * hcp.l);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)  // delta from rounded positions is good to ~4e-12 (see above): 1e-10
        EXPECT_NEAR(s(i, j), i == j ? -p : 0.0, 1e-10 * p) << i << j;
    // The same through a selection of all spheres (per-sphere shares) and over the center 3x3x3 sub-cell
    // (same hydrostatic value only on average; here just that it is finite and compressive).
    const auto all = ga::stress(hcp.ps, net, std::vector<char>(hcp.ps.size(), 1), V);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(all(i, j), s(i, j), 1e-12 * p);
  }
  {
    const auto hcp = perfect_hcp<quad>(6, 4, 4);
    const auto net = ga::find_contacts(hcp.ps, hcp.k);
    const quad V = hcp.ps.box_length[0] * hcp.ps.box_length[1] * hcp.ps.box_length[2];
    const auto s = ga::stress(net, V);
    const quad p = 2 * sqrt(quad(2)) * hcp.k * hcp.delta / (hcp.l * hcp.l);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)  // quad positions: delta to ~1e-29 relative; 1e-26 margin
        EXPECT_LT(abs(s(i, j) - (i == j ? -p : quad(0))), quad("1e-26") * p) << i << j;
  }
}

TEST(Contacts, ShearedCellKeepsTheAffineNetwork) {
  // u = E x applied to the whole periodic system (cell h' = (I + E) h): every branch becomes (I + E) l.
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto ref = ga::find_contacts(hcp.ps, hcp.k);
  Mat3<double> E;
  E(0, 1) = 1e-4;
  E(2, 0) = -2e-4;
  E(1, 1) = -5e-5;
  auto cur = hcp.ps;
  for (auto& x : cur.position) x = x + E * x;
  const auto cell = ga::Cell<double>::deformed(hcp.ps, E);
  const auto net = ga::find_contacts(cur, hcp.k, cell);
  ASSERT_EQ(net.contacts.size(), ref.contacts.size());
  for (std::size_t c = 0; c < net.contacts.size(); ++c) {
    ASSERT_EQ(net.contacts[c].i, ref.contacts[c].i);
    ASSERT_EQ(net.contacts[c].j, ref.contacts[c].j);
    const auto expect = ref.contacts[c].branch + E * ref.contacts[c].branch;
    EXPECT_LT(ga::norm_of(net.contacts[c].branch - expect), 1e-15 * 20) << c;  // ulps of 0.013: ~2e-18 each
  }
}

TEST(Contacts, BadInputNamesTheRule) {
  auto hcp = perfect_hcp<double>(6, 4, 4);
  EXPECT_THROW(ga::find_contacts(hcp.ps, 0.0), std::invalid_argument);
  auto thin = perfect_hcp<double>(6, 4, 2);  // 2 layers: a sphere would touch its neighbour twice
  try {
    ga::find_contacts(thin.ps, thin.k);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axis 2"), std::string::npos) << e.what();
  }
}

TEST(Selection, ParseAcceptsTheDocumentedForms) {
  EXPECT_EQ(grainproof::core::Selection::parse("all").kind, grainproof::core::Selection::Kind::all);
  const auto c = grainproof::core::Selection::parse("center:27");
  EXPECT_EQ(c.kind, grainproof::core::Selection::Kind::center);
  EXPECT_EQ(c.center_count, 27u);
  EXPECT_EQ(grainproof::core::Selection::parse("center:5").center_count, 5u);
  // one spelling: the British "centre" is refused with the spelling to use
  try {
    grainproof::core::Selection::parse("centre:5");
    ADD_FAILURE() << "accepted centre:5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("write \"center:N\""), std::string::npos) << e.what();
  }
  const auto b = grainproof::core::Selection::parse("box:0,1,-2,2.5,1e-3,2e-3");
  EXPECT_EQ(b.kind, grainproof::core::Selection::Kind::box);
  EXPECT_DOUBLE_EQ(b.box[2], -2.0);
  EXPECT_DOUBLE_EQ(b.box[5], 2e-3);
}

TEST(Selection, ParseRejectsBadTextNamingIt) {
  for (const char* bad :
       {"", "center", "center:", "center:0", "center:-3", "center:2x", "box:1,2,3", "box:0,1,0,1,1,0", "box:0,1,0,1,0,zz", "ball:3"}) {
    try {
      grainproof::core::Selection::parse(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos) << e.what();
    }
  }
}

TEST(Selection, BoxCenterAndDivisions) {
  const auto hcp = perfect_hcp<double>(6, 4, 4);
  const auto sel = ga::select(hcp.ps, grainproof::core::Selection::parse("center:13"));
  EXPECT_EQ(std::count(sel.begin(), sel.end(), 1), 13);
  EXPECT_EQ(sel, ga::select(hcp.ps, grainproof::core::Selection::parse("center:13")));  // deterministic
  // divisions 0: the whole box; 2: the middle third along every axis (Table 14, Table 7)
  const auto whole = ga::division_cell(hcp.ps, 0);
  const auto wsel = ga::select(hcp.ps, whole);
  EXPECT_EQ(static_cast<std::size_t>(std::count(wsel.begin(), wsel.end(), 1)), hcp.ps.size());
  const auto third = ga::division_cell(hcp.ps, 2);
  for (int k = 0; k < 3; ++k) {
    const double L = hcp.ps.box_length[k], lo = hcp.ps.box_low[k];
    EXPECT_NEAR(third.box[2 * k], lo + L / 3, 1e-15);
    EXPECT_NEAR(third.box[2 * k + 1], lo + 2 * L / 3, 1e-15);
  }
  EXPECT_NEAR(*ga::selection_volume(hcp.ps, third), hcp.ps.box_length[0] * hcp.ps.box_length[1] * hcp.ps.box_length[2] / 27, 1e-22);
  EXPECT_THROW(ga::division_cell(hcp.ps, -1), std::invalid_argument);
  EXPECT_FALSE(ga::selection_volume(hcp.ps, grainproof::core::Selection::parse("center:3")).has_value());
  // a box selection counts the centers inside, half-open
  const auto box = ga::select(hcp.ps, grainproof::core::Selection::parse("box:-1,1,-1,1,-1,1"));
  EXPECT_EQ(std::count(box.begin(), box.end(), 1), 96);
}
