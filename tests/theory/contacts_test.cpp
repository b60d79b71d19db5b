// The contact network derived from the lattice (eqs. 62-67).
#include <gtest/gtest.h>

#include <set>

#include "theory/hcp/contacts.hpp"

using namespace grainproof::theory;
using grainproof::exact::Q23;

TEST(Contacts, TwelveDistinctUnitNormalsSummingToZero) {
  for (Layer layer : {Layer::A, Layer::B}) {
    const auto n = contact_normals(layer);
    V3 sum;
    std::set<std::string> distinct;
    for (const auto& v : n) {
      EXPECT_EQ(grainproof::math::norm2(v), Q23(1));  // exact unit length
      sum += v;
      distinct.insert(v[0].str() + "," + v[1].str() + "," + v[2].str());
    }
    EXPECT_EQ(distinct.size(), 12u);
    EXPECT_EQ(sum, V3{});  // centrosymmetric shell
  }
}

TEST(Contacts, ThesisNumberingRule) {
  const auto a = contact_normals(Layer::A);
  // 1-2 along +x (eq. 62); 1-3 at +60 degrees in the layer (eq. 63)
  EXPECT_EQ(a[0], (V3{Q23(1), Q23(0), Q23(0)}));
  EXPECT_EQ(a[1][0], Q23::rational(1, 2));
  EXPECT_EQ(a[1][1] * a[1][1], Q23::rational(3, 4));
  // 1-8 has x > 0, 1-9 x < 0, 1-10 x = 0, all above (eq. 66); 11-13 mirror them below.
  EXPECT_GT(a[6][0].sign(), 0);
  EXPECT_LT(a[7][0].sign(), 0);
  EXPECT_EQ(a[8][0].sign(), 0);
  for (std::size_t c = 6; c < 9; ++c) {
    EXPECT_GT(a[c][2].sign(), 0);
    EXPECT_EQ(a[c + 3][0], a[c][0]);
    EXPECT_EQ(a[c + 3][1], a[c][1]);
    EXPECT_EQ(a[c + 3][2], -a[c][2]);
  }
  // the layer spacing: n_z = sqrt(2/3) for the interlayer contacts (eq. 64)
  EXPECT_EQ(a[6][2] * a[6][2], Q23::rational(2, 3));
}

TEST(Contacts, LayerBFlipsTheYComponentsOfInterlayerContacts) {  // eq. (67)
  const auto a = contact_normals(Layer::A), b = contact_normals(Layer::B);
  for (std::size_t c = 0; c < 12; ++c) {
    EXPECT_EQ(b[c][0], a[c][0]);
    EXPECT_EQ(b[c][2], a[c][2]);
    EXPECT_EQ(b[c][1], is_interlayer_contact(c) ? -a[c][1] : a[c][1]);
  }
}
