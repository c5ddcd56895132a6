// Doubles as integers on a common dyadic grid (meshers/refinement/dyadic_grid): the grid is
// the coarsest one, the integers are exact (x = m · 2^unit), signs, zeros and subnormals
// are handled, and too wide a spread or a non-finite value is refused; bit_length.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "meshers/refinement/dyadic_grid.hpp"

using namespace certimesh::refinement;

namespace {

TEST(RefineDyadicGrid, CoarsestGridAndExactIntegers) {
  const double x[5] = {0.375, -2.0, 0.0, 1.5, -0.125};
  int64_t m[5];
  int unit = 99;
  ASSERT_TRUE(to_common_grid(x, 5, 61, m, &unit));
  EXPECT_EQ(unit, -3);
  const int64_t want[5] = {3, -16, 0, 12, -1};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m[i], want[i]);
  // Even integers: the grid is coarser than 1.
  const double y[2] = {12.0, -40.0};
  ASSERT_TRUE(to_common_grid(y, 2, 61, m, &unit));
  EXPECT_EQ(unit, 2);
  EXPECT_EQ(m[0], 3);
  EXPECT_EQ(m[1], -10);
  const double zeros[3] = {0.0, -0.0, 0.0};
  ASSERT_TRUE(to_common_grid(zeros, 3, 61, m, &unit));
  EXPECT_EQ(unit, 0);
  EXPECT_EQ(m[1], 0);
}

TEST(RefineDyadicGrid, RandomDoublesRoundTrip) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-4, 4);
  int accepted = 0;
  for (int it = 0; it < 2000; ++it) {
    double x[4];
    for (auto& v : x) v = std::ldexp(std::round(std::ldexp(u(rng), 20 + int(rng() % 30))), -int(rng() % 40));
    int64_t m[4];
    int unit = 0;
    if (!to_common_grid(x, 4, 61, m, &unit)) continue;
    ++accepted;
    bool odd = false;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(std::ldexp(double(m[i]), unit), x[i]);
      EXPECT_LT(std::abs(m[i]), int64_t(1) << 61);
      odd = odd || (m[i] & 1);
    }
    EXPECT_TRUE(odd) << "not the coarsest grid";
  }
  EXPECT_GT(accepted, 1000);
}

TEST(RefineDyadicGrid, SubnormalsAndRefusals) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double s[2] = {tiny, -3 * tiny};
  int64_t m[2];
  int unit = 0;
  ASSERT_TRUE(to_common_grid(s, 2, 61, m, &unit));
  EXPECT_EQ(unit, -1074);
  EXPECT_EQ(m[1], -3);
  const double wide[2] = {1.0, 0x1p-61};  // needs 62 bits
  EXPECT_FALSE(to_common_grid(wide, 2, 61, m, &unit));
  EXPECT_TRUE(to_common_grid(wide, 2, 62, m, &unit));
  const double bad[2] = {1.0, std::numeric_limits<double>::infinity()};
  EXPECT_FALSE(to_common_grid(bad, 2, 61, m, &unit));
  const double nan[1] = {std::nan("")};
  EXPECT_FALSE(to_common_grid(nan, 1, 61, m, &unit));
}

TEST(RefineDyadicGrid, BitLength) {
  EXPECT_EQ(bit_length(0), 0);
  EXPECT_EQ(bit_length(1), 1);
  EXPECT_EQ(bit_length(-1), 1);
  EXPECT_EQ(bit_length(255), 8);
  EXPECT_EQ(bit_length(-256), 9);
  EXPECT_EQ(bit_length(i128(1) << 100), 101);
  EXPECT_EQ(bit_length(-(i128(1) << 126)), 127);
}

}  // namespace
