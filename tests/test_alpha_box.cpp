// α boxes and their enumeration regime (verifier/alpha/alpha_box.hpp).
#include <gtest/gtest.h>

#include "verifier/alpha/alpha_box.hpp"

using namespace certimesh::verifier::alpha;

TEST(AlphaBox, RegimeIsMidpointOnlyOnTheLineAlphaShortOneHalf) {
  EXPECT_EQ(regime_of(0.5), Regime::Midpoint);
  EXPECT_EQ(regime_of(0.49999999999999994), Regime::Open);
  EXPECT_EQ(AlphaBox::point(0.2, 0.5).regime(), Regime::Midpoint);
  EXPECT_EQ((AlphaBox{{0.1, 0.5}, {0.3, 0.5}}).regime(), Regime::Midpoint);
  // A box reaching α_short = ½ is proven with the open regime's cases (its closure).
  EXPECT_EQ((AlphaBox{{0.1, 0.4}, {0.3, 0.5}}).regime(), Regime::Open);
}

TEST(AlphaBox, CentreContainsAndPrinting) {
  const AlphaBox b{{0.25, 0.375}, {0.5, 0.5}};
  EXPECT_FALSE(b.is_point());
  EXPECT_EQ(b.centre()[0], 0.375);
  EXPECT_EQ(b.centre()[1], 0.4375);
  EXPECT_TRUE(b.contains(0.25, 0.5));
  EXPECT_FALSE(b.contains(0.2, 0.4));
  EXPECT_EQ(b.str(), "[0.25, 0.5] x [0.375, 0.5]");
  EXPECT_EQ(shortest(0.1), "0.1");
  EXPECT_TRUE(AlphaBox::point(0.1, 0.2).is_point());
}
