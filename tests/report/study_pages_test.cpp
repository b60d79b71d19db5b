// The study pages' own numbers (lib/report/scale_walls_model.hpp, number_format.hpp): the slope of the loaded axis,
// the size fits, the wall contacts of eqs. 131-141 and Python's repr, which the kept pages were printed with.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/report/number_format.hpp"
#include "lib/report/scale_walls_model.hpp"
#include "theory/output/packing_document.hpp"

namespace grainproof::report {
namespace {

using nlohmann::json;

TEST(NumberFormat, ReprIsPythons) {
  // the values of reports/lammps-crosscheck.md printed with Python's repr, and the notation switches at 1e-4 / 1e16
  EXPECT_EQ(repr(0.008545), "0.008545");
  EXPECT_EQ(repr(0.0076952850160847425), "0.0076952850160847425");
  EXPECT_EQ(repr(-0.00046753003880495303), "-0.00046753003880495303");
  EXPECT_EQ(repr(1e-05), "1e-05");
  EXPECT_EQ(repr(0.0001), "0.0001");
  EXPECT_EQ(repr(2.0), "2.0");
  EXPECT_EQ(repr(0.03), "0.03");
  EXPECT_EQ(repr(1e16), "1e+16");
  EXPECT_EQ(repr(1234567890123456.0), "1234567890123456.0");
  EXPECT_EQ(repr(1.5e-300), "1.5e-300");
  EXPECT_EQ(percent(-0.44204, 2), "-44.20 %");
}

scale::Study study() {
  return scale::study_of(json{{"period", 0.03},
                              {"amplitude", 1e-5},
                              {"samples", 40},
                              {"radius", 0.00107},
                              {"overlap", 1e-6},
                              {"stiffness", 1e5},
                              {"density", 2000.0},
                              {"stiff_wall", 1000.0},
                              {"sizes", {{10, 5, 5}}}});
}

// A run where every diagonal stress follows its own axis' slope with the strain of the loaded axis: a wrong index
// finds a wrong slope. Exact linear data: the least-squares slope is exact up to rounding (1e-9 relative leaves
// ~1e5 ulps of room for the sums over 41 points).
TEST(ScaleStudy, AnalyseFitsTheLoadedAxis) {
  const scale::Study st = study();
  const double slopes[3] = {-3.0e7, -5.0e7, -7.0e7}, L0[3] = {0.02, 0.018, 0.017};
  const double every = st.period / 2 / st.samples, relax = 20 * every;
  for (int i = 0; i < 3; ++i) {
    json ts = json::array(), boxes = json::array(), stresses = json::array();
    for (int m = 0; m <= st.samples; ++m) {
      const double eps = -1e-4 * m / st.samples;
      json high = json::array(), s = json::array();
      for (int j = 0; j < 3; ++j) {
        high.push_back(L0[j] * (1 + (j == i ? eps : 0.0)));
        json row = json::array();
        for (int k = 0; k < 3; ++k) row.push_back(j == k ? slopes[j] * eps - 4e4 : 0.0);
        s.push_back(row);
      }
      ts.push_back(relax + m * every);
      boxes.push_back({{"low", {0.0, 0.0, 0.0}}, {"high", high}});
      stresses.push_back(s);
    }
    const std::string axis = scale::all_axes[static_cast<std::size_t>(i)];
    const ScaleRun run{
        axis,
        {{"N", 900},
         {"steps", 1000},
         {"relaxed_at", relax},
         {"volume", 6e-6},
         {"volume_fraction", 0.64},
         {"series", {{"time", ts}, {"box", boxes}, {"stress", stresses}, {"kinetic_energy", std::vector<double>(ts.size(), 0.0)}}}},
        {{"wall_s", 1.0},
         {"cpu_s", 1.0},
         {"max_rss_kb", 1000},
         {"load_before", {0, 0, 0}},
         {"load_after", {0, 0, 0}},
         {"n", 10},
         {"p", 5},
         {"q", 5}}};
    const auto r = scale::analyse(run, st, 1.0);
    EXPECT_NEAR(r.caa / slopes[i], 1.0, 1e-9) << "axis " << axis;
    EXPECT_EQ(r.L, L0[i]) << "axis " << axis;
    EXPECT_LT(r.se_kl, 1e-9 * std::abs(r.caa_kl)) << "exact data: no scatter";
    EXPECT_FALSE(r.pre.has_value()) << "no output before the relaxation ended";
  }
}

TEST(ScaleStudy, SizeFitsRecoverAnExactLaw) {
  // dev = B + A/n + C/n^2 through three points is exact; the two-point law through the two biggest is its secant
  const double B = -0.01, A = -6.0, C = 25.0;
  std::vector<std::pair<int, double>> pts;
  for (int n : {10, 16, 28, 48}) pts.push_back({n, B + A / n + C / (n * n)});
  const auto f = scale::size_fits(pts);
  ASSERT_TRUE(f.three && f.two);
  EXPECT_NEAR((*f.three)[0], B, 1e-12);  // Cramer's rule on O(1) entries: round-off ~1e-15 times the condition
  EXPECT_NEAR((*f.three)[1], A, 1e-9);
  EXPECT_NEAR((*f.three)[2], C, 1e-7);
  EXPECT_NEAR((*f.two)[0] + (*f.two)[1] / 48, pts.back().second, 1e-15);
}

TEST(ScaleStudy, WallContactsAndWallsFromTheTheory) {
  // the counts the static solve of the kept study found in its network at n, p, q = 10, 5, 5 (static.json)
  const auto c = theory::wall_contact_counts({10, 5, 5});
  EXPECT_EQ(c, (std::array<long long, 6>{45, 45, 50, 45, 95, 85}));
  // eqs. 138-140 against the engine's box of the kept W_900_x run, to the rounding of a few double operations
  const auto L = theory::wall_box({10, 5, 5}, 0.00107, 1e-6);
  EXPECT_NEAR(L[0], 0.021389, 1e-15);
  EXPECT_EQ(theory::decimal_rational(0.00107), mpq_class(107, 100000));
  EXPECT_EQ(theory::decimal_rational(1e-6), mpq_class(1, 1000000));
}

}  // namespace
}  // namespace grainproof::report
