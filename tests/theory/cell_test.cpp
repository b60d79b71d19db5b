// Unit cell, volume fractions, sphere counts and the energy density (eqs. 82-115, 126-142).
#include <gtest/gtest.h>

#include "theory/hcp/cell.hpp"
#include "theory/hcp/counts.hpp"
#include "theory/hcp/energy.hpp"

using namespace grainproof::theory;
using grainproof::exact::Q23;

namespace {
std::vector<PackingSize> cubic_series(int from, int to) {  // n = 2m, p = q = m, as Tables 6 and 8
  std::vector<PackingSize> out;
  for (int m = from; m <= to; ++m) out.push_back({2 * m, m, m});
  return out;
}
}  // namespace

TEST(UnitCell, PrismEqualsTheLatticeCell) {
  const auto c = hcp_unit_cell();
  EXPECT_EQ(c.volume, c.lattice_volume);  // eqs. 83-88 against |det(a1, a2, c)|
  EXPECT_EQ(c.volume, Q23::sqrt2());
  EXPECT_EQ(c.volume_fraction.coefficient * Q23(6), Q23::sqrt2());  // pi sqrt2 / 6 = pi / (3 sqrt2)
}

TEST(UnitCell, OverlapFractionReducesToTheTouchingPacking) {
  const mpq_class a(1, 2);
  const auto touching = hcp_overlap_fraction(a, 0);  // l = 2a = 1: the eq. 90 packing
  EXPECT_EQ(touching.sphere_volume_over_box.coefficient, hcp_unit_cell().volume_fraction.coefficient);
  EXPECT_EQ(touching.solid_fraction_lens_corrected.coefficient, touching.sphere_volume_over_box.coefficient);
  const auto pressed = hcp_overlap_fraction(mpq_class(107, 100000), mpq_class(1, 1000000));
  EXPECT_GT(pressed.sphere_volume_over_box.coefficient, touching.sphere_volume_over_box.coefficient);
  EXPECT_LT(pressed.solid_fraction_lens_corrected.coefficient, pressed.sphere_volume_over_box.coefficient);
  EXPECT_THROW(hcp_overlap_fraction(a, a), std::invalid_argument);
  EXPECT_THROW(hcp_overlap_fraction(-a, 0), std::invalid_argument);
}

TEST(Counts, WallCountMatchesAnExplicitRowByRowCount) {
  // Sec. 4.2.2: A layers have p row pairs of n and n-1 spheres; B layers p-1 pairs plus a last row of n-1.
  for (int n = 2; n < 9; ++n)
    for (int p = 1; p < 6; ++p)
      for (int q = 1; q < 4; ++q) {
        long long count = 0;
        for (int k = 0; k < q; ++k) {
          for (int j = 0; j < p; ++j) count += n + (n - 1);      // layer A
          for (int j = 0; j < p - 1; ++j) count += (n - 1) + n;  // layer B: reversed rows
          count += n - 1;                                        // last row of B
        }
        EXPECT_EQ(wall_packing({n, p, q}, 1, 0).spheres, count);
      }
}

TEST(Counts, PeriodicFractionIsSizeIndependentAndWallFractionApproachesIt) {
  const mpq_class a(107, 100000), d(1, 1000000);
  const auto ref = periodic_packing({3, 2, 2}, a, d).volume_fraction.coefficient;
  for (const auto s : cubic_series(2, 8)) EXPECT_EQ(periodic_packing(s, a, d).volume_fraction.coefficient, ref);
  EXPECT_EQ(ref, hcp_overlap_fraction(a, d).sphere_volume_over_box.coefficient);
  EXPECT_EQ(wall_volume_fraction_limit(a, d).coefficient, ref);
  Q23 previous(0);
  for (const auto s : cubic_series(2, 17)) {
    const auto f = wall_packing(s, a, d).volume_fraction.coefficient;
    EXPECT_GT(f, previous);  // grows with size (Fig. 26) ...
    EXPECT_LT(f, ref);       // ... and stays below the periodic value
    previous = f;
  }
  EXPECT_THROW(periodic_packing({2, 2, 2}, a, d), std::invalid_argument);  // sec. 4.2.1 minimum
}

TEST(Counts, LineFitIsExactForExactlyLinearData) {
  // Hand-made packings whose eta N is exactly 2N + 3 (coefficient of pi): the fit must return slope 2, intercept 3.
  std::vector<PackingVolume> pts;
  for (long N : {10L, 20L, 50L}) {
    PackingVolume v;
    v.spheres = N;
    v.volume_fraction = {Q23(mpq_class(2 * N + 3, N))};
    pts.push_back(v);
  }
  const auto fit = fit_eta_times_n(pts);
  EXPECT_EQ(fit.slope.coefficient, Q23(2));
  EXPECT_EQ(fit.intercept.coefficient, Q23(3));
}

TEST(Energy, CellTotalEqualsTwelveContactsAndGivesThreeSqrtTwo) {
  const auto e = hcp_energy_density();
  EXPECT_EQ(e.cell_total, e.from_contact_count);  // eq. 112 = eq. 115
  EXPECT_EQ(e.coefficient, Q23(6) / hcp_unit_cell().volume);
  EXPECT_EQ(e.per_contact.at("type1"), e.per_contact.at("type3"));
  EXPECT_EQ(e.per_contact.at("type2"), Q23(2) * e.per_contact.at("type1"));
}
