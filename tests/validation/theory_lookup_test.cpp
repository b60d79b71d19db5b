// theory('...') of the validation cases on the 2D lattices: theory_for() carries the hex2d and square2d documents,
// theory_decimal() resolves their paths exactly (60 digits) for the run's radius and overlap.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lib/validation/theory_lookup.hpp"
#include "theory/exact/q23.hpp"

using grainproof::exact::Q23;
using namespace grainproof::validation;

TEST(TheoryLookup2d, HexAndSquarePathsResolveExactly) {
  const double a = 0.5, delta = 1e-6;  // a 2D scene's radius and overlap (SI)
  const auto& doc = theory_for(a, delta);
  EXPECT_EQ(theory_decimal(doc, "hex2d/energy_density_coefficient"), Q23::sqrt3().decimal(60));
  EXPECT_EQ(theory_decimal(doc, "hex2d/emt_affine_voigt/0/0"), (Q23(3) * Q23::sqrt3() / Q23(4)).decimal(60));
  EXPECT_EQ(theory_decimal(doc, "hex2d/emt_affine_voigt/2/2"), (Q23::sqrt3() / Q23(4)).decimal(60));
  EXPECT_EQ(theory_decimal(doc, "square2d/emt_affine_voigt/0/0"), Q23(1).decimal(60));
  EXPECT_EQ(theory_decimal(doc, "square2d/energy_density_coefficient"), Q23(1).decimal(60));
  // the run's radius and overlap enter the pre-stress: x = delta / (2a - delta), the scene's doubles exactly
  const mpq_class x = mpq_class(delta) / (2 * mpq_class(a) - mpq_class(delta));
  EXPECT_EQ(theory_decimal(doc, "hex2d/emt_prestressed/delta_over_l"), Q23(x).decimal(60));
  // pi a^2 / (sqrt3/2 l^2)
  const mpq_class l = 2 * mpq_class(a) - mpq_class(delta);
  const Q23 eta = Q23(mpq_class(mpq_class(a) * mpq_class(a) / (l * l))) * Q23(2) / Q23::sqrt3();
  EXPECT_EQ(theory_decimal(doc, "hex2d/periodic_area_fraction"), grainproof::exact::PiTimes{eta}.decimal(60));
  // the HCP document is unchanged beside them: 12 full contacts of k delta^2/2 per cell of sqrt2 l^3 (eq. 114)
  EXPECT_EQ(theory_decimal(doc, "energy_density_coefficient"), (Q23(3) * Q23::sqrt2()).decimal(60));
  EXPECT_THROW(theory_decimal(doc, "hex2d/no_such_quantity"), std::invalid_argument);
  EXPECT_THROW(theory_decimal(doc, "hex2d/emt_affine_voigt/3/0"), std::invalid_argument);
  EXPECT_THROW(theory_decimal(doc, "hex2d/contact_labels"), std::invalid_argument);  // not a number
  EXPECT_EQ(&theory_for(a, delta), &doc) << "cached per radius and overlap";
}

TEST(TheoryLookup2d, PackingsOfAGivenSize) {
  const double a = 0.5, delta = 1e-6;
  const auto& doc = theory_for(a, delta);
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,4:walls/N"), "24");
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,4:walls/pair_contacts"), "53");  // 4 x 5 + 3 x 11
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,4:walls/wall_contacts/x+"), "2");
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,6:periodic/pair_contacts"), "108");
  // the periodic packing's energy density is the lattice's: sqrt3 / l^2 per k delta^2
  const mpq_class l = 2 * mpq_class(a) - mpq_class(delta);
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,6:periodic/energy_density_coefficient"),
            (Q23::sqrt3() / Q23(mpq_class(l * l))).decimal(60));
  // walls: (53 + 2 + 2 + 6 + 6) / 2 contacts' worth over L_x L_y, L_x = 5.5 l + 2 (a - delta), L_y = 3 (sqrt3/2) l + 2 (a - delta)
  const Q23 gap(mpq_class(2 * mpq_class(a) - 2 * mpq_class(delta))), lq(l);
  const Q23 area = (lq * Q23::rational(11, 2) + gap) * (lq * Q23(3) * Q23::sqrt3() / Q23(2) + gap);
  EXPECT_EQ(theory_decimal(doc, "packing2d/hex2d:6,4:walls/energy_density_coefficient"), (Q23::rational(69, 2) / area).decimal(60));
  EXPECT_THROW(theory_decimal(doc, "packing2d/hex2d:6,5:periodic/N"), std::invalid_argument);  // odd p
  EXPECT_THROW(theory_decimal(doc, "packing2d/6,4,2/N"), std::invalid_argument);               // not 2D
  EXPECT_THROW(theory_decimal(doc, "packing2d/hex2d:6,4:walls"), std::invalid_argument);       // no quantity
  EXPECT_THROW(theory_decimal(doc, "packing2d/hex2d:6,4:walls/nope"), std::invalid_argument);
}
